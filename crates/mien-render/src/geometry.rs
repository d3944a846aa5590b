//! Geometry: a glTF face read into world-space triangle lists with their morph
//! target deltas, materials and the link from the rig binding's weight layout
//! to each mesh's targets.
//!
//! Node transforms are applied once here (positions and deltas by the node's
//! matrix, normals and normal deltas by its inverse transpose), so the GPU draws
//! world-space vertices; skins are ignored (the rest pose is the bind pose).

use std::path::Path;

use gltf::mesh::Mode;
use mien_core::limits;
use mien_files::FileAccess;
use mien_rig::RigBinding;

use crate::RenderError;
use crate::math::{self, Bounds, IDENTITY, Mat4, Vec3};

/// How deep a node hierarchy may nest before it is refused as malformed.
const MAX_NODE_DEPTH: usize = 64;

/// How a primitive's material blends with what is behind it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Blend {
    /// Opaque (glTF `OPAQUE` and `MASK`).
    Opaque,
    /// Alpha-blended over what is behind (glTF `BLEND`).
    Transparent,
}

/// The parts of a glTF material the renderer uses.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Material {
    /// The base colour factor, linear RGBA.
    pub base_colour: [f32; 4],
    /// The roughness factor, 0..1.
    pub roughness: f32,
    /// Opaque or blended.
    pub blend: Blend,
    /// Whether both faces are drawn.
    pub double_sided: bool,
    /// The material's identity (its index in the file plus one; 0 for the
    /// default material): the drawing style inks where it changes.
    pub id: u32,
}

impl Default for Material {
    fn default() -> Self {
        Material {
            base_colour: [0.8, 0.8, 0.8, 1.0],
            roughness: 0.6,
            blend: Blend::Opaque,
            double_sided: false,
            id: 0,
        }
    }
}

/// Where a primitive's morph weights come from.
#[derive(Debug, Clone, PartialEq)]
pub(crate) enum WeightSource {
    /// From the binding's weight buffer, the mesh's targets starting at `offset`.
    Binding {
        /// The mesh's first weight in the buffer.
        offset: usize,
    },
    /// Fixed: the node's or mesh's default weights (a mesh the binding does not drive).
    Fixed(Vec<f32>),
}

/// One drawable primitive of one node, in world space.
#[derive(Debug, Clone)]
pub(crate) struct Primitive {
    /// Rest positions.
    pub positions: Vec<Vec3>,
    /// Rest normals (unit length).
    pub normals: Vec<Vec3>,
    /// Triangle list indices, counter-clockwise from the front.
    pub indices: Vec<u32>,
    /// Per target, per vertex: the position delta.
    pub position_deltas: Vec<Vec<Vec3>>,
    /// Per target, per vertex: the normal delta.
    pub normal_deltas: Vec<Vec<Vec3>>,
    /// Whether each target moves anything (targets that do not are never evaluated).
    pub target_moves: Vec<bool>,
    /// The material.
    pub material: Material,
    /// Where its weights come from.
    pub weights: WeightSource,
}

impl Primitive {
    /// The number of morph targets.
    pub fn target_count(&self) -> usize {
        self.position_deltas.len()
    }

    /// The weight of target `t` for the binding weight buffer `weights`.
    pub fn weight(&self, weights: &[f32], t: usize) -> f32 {
        match &self.weights {
            WeightSource::Binding { offset } => weights.get(offset + t).copied().unwrap_or(0.0),
            WeightSource::Fixed(fixed) => fixed.get(t).copied().unwrap_or(0.0),
        }
    }

    /// The rest bounds.
    pub fn bounds(&self) -> Bounds {
        let mut b = Bounds::EMPTY;
        for p in &self.positions {
            b.grow(*p);
        }
        b
    }
}

/// A face's geometry: every primitive of every node of the scene.
#[derive(Debug, Clone)]
pub(crate) struct Geometry {
    /// The primitives, in node then primitive order.
    pub primitives: Vec<Primitive>,
    /// The bounds of the primitives whose meshes the binding drives.
    pub face_bounds: Bounds,
    /// The bounds of everything.
    pub scene_bounds: Bounds,
}

impl Geometry {
    /// Reads the face in `bytes` (`.glb` or self-contained `.gltf`), linking its
    /// meshes to `binding`; `resolve` gives the bytes of buffers in other files.
    pub fn read(
        bytes: &[u8],
        binding: &RigBinding,
        resolve: &mut dyn FnMut(&str) -> Result<Vec<u8>, String>,
    ) -> Result<Geometry, RenderError> {
        let glb_or_json = gltf::Gltf::from_slice_without_validation(bytes)
            .map_err(|e| RenderError::Geometry(e.to_string()))?;
        let blob = glb_or_json.blob.clone();
        let mut root = glb_or_json.document.into_json();
        // mien-rig decides which required extensions a face may use; none of them
        // changes how geometry is stored.
        root.extensions_required.clear();
        let document =
            gltf::Document::from_json(root).map_err(|e| RenderError::Geometry(e.to_string()))?;
        let buffers = read_buffers(&document, blob, resolve)?;
        check_binding(&document, binding)?;
        let mut primitives = Vec::new();
        let roots: Vec<gltf::Node> = match document
            .default_scene()
            .or_else(|| document.scenes().next())
        {
            Some(scene) => scene.nodes().collect(),
            None => document.nodes().collect(),
        };
        for node in roots {
            visit(&node, &IDENTITY, 0, &buffers, binding, &mut primitives)?;
        }
        if primitives.is_empty() {
            return Err(RenderError::NothingToDraw);
        }
        let mut face_bounds = Bounds::EMPTY;
        let mut scene_bounds = Bounds::EMPTY;
        for p in &primitives {
            let b = p.bounds();
            scene_bounds.union(&b);
            if matches!(p.weights, WeightSource::Binding { .. }) {
                face_bounds.union(&b);
            }
        }
        if face_bounds.is_empty() {
            face_bounds = scene_bounds;
        }
        if scene_bounds.is_empty() {
            return Err(RenderError::NothingToDraw);
        }
        Ok(Geometry {
            primitives,
            face_bounds,
            scene_bounds,
        })
    }

    /// Reads the face in the file at `path` through `access`, its buffers relative to it.
    pub fn open(
        path: &Path,
        binding: &RigBinding,
        access: &FileAccess,
    ) -> Result<Geometry, RenderError> {
        let bytes = access
            .read(path, limits::MAX_BINARY_BYTES, "the face")
            .map_err(|e| RenderError::Io(e.to_string()))?;
        Geometry::read(&bytes, binding, &mut |uri| {
            access
                .read_beside(path, uri, limits::MAX_BINARY_BYTES, "the glTF buffer")
                .map_err(|e| e.to_string())
        })
    }
}

/// The bytes of every buffer: the GLB chunk, data URIs, or files through `resolve`.
fn read_buffers(
    document: &gltf::Document,
    blob: Option<Vec<u8>>,
    resolve: &mut dyn FnMut(&str) -> Result<Vec<u8>, String>,
) -> Result<Vec<Vec<u8>>, RenderError> {
    let mut blob = blob;
    let mut out = Vec::new();
    for buffer in document.buffers() {
        let data = match buffer.source() {
            gltf::buffer::Source::Bin => blob.take().ok_or_else(|| {
                RenderError::Geometry(format!(
                    "buffer {} refers to a GLB binary chunk the file lacks",
                    buffer.index()
                ))
            })?,
            gltf::buffer::Source::Uri(uri) if uri.starts_with("data:") => {
                let payload = uri.split_once(";base64,").map(|(_, p)| p).ok_or_else(|| {
                    RenderError::Geometry(format!(
                        "buffer {}: only base64 data URIs are read",
                        buffer.index()
                    ))
                })?;
                decode_base64(payload).ok_or_else(|| {
                    RenderError::Geometry(format!(
                        "buffer {}: the data URI is not valid base64",
                        buffer.index()
                    ))
                })?
            }
            gltf::buffer::Source::Uri(uri) => resolve(uri)
                .map_err(|e| RenderError::Geometry(format!("buffer {}: {e}", buffer.index())))?,
        };
        if data.len() < buffer.length() {
            return Err(RenderError::Geometry(format!(
                "buffer {} should hold {} bytes but has {}",
                buffer.index(),
                buffer.length(),
                data.len()
            )));
        }
        out.push(data);
    }
    Ok(out)
}

/// Refuses a binding made for a face with other meshes or target counts.
fn check_binding(document: &gltf::Document, binding: &RigBinding) -> Result<(), RenderError> {
    for bound in binding.meshes() {
        let mesh = document.meshes().nth(bound.mesh).ok_or_else(|| {
            RenderError::BindingMismatch(format!(
                "it names mesh {}, which the face lacks",
                bound.mesh
            ))
        })?;
        let count = mesh
            .primitives()
            .map(|p| p.morph_targets().len())
            .max()
            .unwrap_or(0);
        if count != bound.targets.len() {
            return Err(RenderError::BindingMismatch(format!(
                "{} has {} morph targets in the face but {} in the binding",
                bound.label,
                count,
                bound.targets.len()
            )));
        }
    }
    Ok(())
}

/// Reads `node` and its children under the parent transform `parent`.
fn visit(
    node: &gltf::Node,
    parent: &Mat4,
    depth: usize,
    buffers: &[Vec<u8>],
    binding: &RigBinding,
    out: &mut Vec<Primitive>,
) -> Result<(), RenderError> {
    if depth > MAX_NODE_DEPTH {
        return Err(RenderError::Geometry(format!(
            "the node hierarchy nests deeper than {MAX_NODE_DEPTH} levels (a cycle?)"
        )));
    }
    let world = math::mul(parent, &node.transform().matrix());
    if let Some(mesh) = node.mesh() {
        let bound = binding.meshes().iter().find(|m| m.mesh == mesh.index());
        let weights = match bound.and_then(|b| b.offset) {
            Some(offset) => WeightSource::Binding { offset },
            None => WeightSource::Fixed(
                node.weights()
                    .or_else(|| mesh.weights())
                    .map(<[f32]>::to_vec)
                    .unwrap_or_default(),
            ),
        };
        for primitive in mesh.primitives() {
            if let Some(p) = read_primitive(&primitive, mesh.index(), &world, buffers, &weights)? {
                out.push(p);
            }
        }
    }
    for child in node.children() {
        visit(&child, &world, depth + 1, buffers, binding, out)?;
    }
    Ok(())
}

/// Reads one primitive into world space; `None` for points and lines.
fn read_primitive(
    primitive: &gltf::Primitive,
    mesh: usize,
    world: &Mat4,
    buffers: &[Vec<u8>],
    weights: &WeightSource,
) -> Result<Option<Primitive>, RenderError> {
    let where_ = || format!("mesh {mesh} primitive {}", primitive.index());
    let mode = primitive.mode();
    if !matches!(
        mode,
        Mode::Triangles | Mode::TriangleStrip | Mode::TriangleFan
    ) {
        return Ok(None);
    }
    let reader = primitive.reader(|b| buffers.get(b.index()).map(Vec::as_slice));
    let positions: Vec<Vec3> = reader
        .read_positions()
        .ok_or_else(|| RenderError::Geometry(format!("{}: no POSITION attribute", where_())))?
        .collect();
    let n = positions.len();
    let raw: Vec<u32> = match reader.read_indices() {
        Some(indices) => indices.into_u32().collect(),
        None => (0..n as u32).collect(),
    };
    if let Some(bad) = raw.iter().find(|&&i| i as usize >= n) {
        return Err(RenderError::Geometry(format!(
            "{}: index {bad} is beyond its {n} vertices",
            where_()
        )));
    }
    let mut indices = triangle_list(mode, &raw);
    let file_normals: Option<Vec<Vec3>> = reader
        .read_normals()
        .map(|it| it.collect::<Vec<_>>())
        .filter(|v| v.len() == n);
    let rest_normals = match &file_normals {
        Some(normals) => normals.clone(),
        None => smooth_normals(&positions, &indices),
    };
    let mut position_deltas = Vec::new();
    let mut normal_deltas = Vec::new();
    let mut smooth_rest: Option<Vec<Vec3>> = None;
    for (t, (p, nrm, _)) in reader.read_morph_targets().enumerate() {
        let dp: Vec<Vec3> = match p {
            Some(it) => it.collect(),
            None => vec![[0.0; 3]; n],
        };
        if dp.len() != n {
            return Err(RenderError::Geometry(format!(
                "{}: morph target {t} has {} positions for {n} vertices",
                where_(),
                dp.len()
            )));
        }
        let dn: Vec<Vec3> = match nrm {
            Some(it) => {
                let dn: Vec<Vec3> = it.collect();
                if dn.len() != n {
                    return Err(RenderError::Geometry(format!(
                        "{}: morph target {t} has {} normals for {n} vertices",
                        where_(),
                        dn.len()
                    )));
                }
                dn
            }
            // No normal deltas: the smooth normals of the moved shape less those
            // of the rest shape, so lighting follows the morph.
            None if dp.iter().any(|d| *d != [0.0; 3]) => {
                let moved: Vec<Vec3> = positions
                    .iter()
                    .zip(&dp)
                    .map(|(a, b)| math::add(*a, *b))
                    .collect();
                let before =
                    smooth_rest.get_or_insert_with(|| smooth_normals(&positions, &indices));
                let after = smooth_normals(&moved, &indices);
                after
                    .iter()
                    .zip(before.iter())
                    .map(|(a, b)| math::sub(*a, *b))
                    .collect()
            }
            None => vec![[0.0; 3]; n],
        };
        position_deltas.push(dp);
        normal_deltas.push(dn);
    }
    // Into world space.
    let (normal_matrix, det) = math::normal_matrix(world);
    let positions: Vec<Vec3> = positions
        .iter()
        .map(|p| math::transform_point(world, *p))
        .collect();
    let normals: Vec<Vec3> = rest_normals
        .iter()
        .map(|v| math::normalize_or(math::transform_vector(&normal_matrix, *v), [0.0, 0.0, 1.0]))
        .collect();
    for d in position_deltas.iter_mut().flatten() {
        *d = math::transform_vector(world, *d);
    }
    for d in normal_deltas.iter_mut().flatten() {
        *d = math::transform_vector(&normal_matrix, *d);
    }
    if det < 0.0 {
        // A mirroring transform turns counter-clockwise triangles clockwise.
        for tri in indices.chunks_exact_mut(3) {
            tri.swap(1, 2);
        }
    }
    let target_moves = position_deltas
        .iter()
        .zip(&normal_deltas)
        .map(|(p, n)| p.iter().chain(n).any(|d| *d != [0.0; 3]))
        .collect();
    let material = read_material(&primitive.material());
    Ok(Some(Primitive {
        positions,
        normals,
        indices,
        position_deltas,
        normal_deltas,
        target_moves,
        material,
        weights: weights.clone(),
    }))
}

/// The material's base colour, roughness and blending.
fn read_material(material: &gltf::Material) -> Material {
    let pbr = material.pbr_metallic_roughness();
    let mut base_colour = pbr.base_color_factor();
    for c in &mut base_colour {
        if !c.is_finite() {
            *c = 1.0;
        }
        *c = c.clamp(0.0, 1.0);
    }
    Material {
        base_colour,
        roughness: pbr.roughness_factor().clamp(0.0, 1.0),
        blend: match material.alpha_mode() {
            gltf::material::AlphaMode::Blend => Blend::Transparent,
            _ => Blend::Opaque,
        },
        double_sided: material.double_sided(),
        id: material.index().map_or(0, |i| i as u32 + 1),
    }
}

/// The triangles of a list, strip or fan as a list.
fn triangle_list(mode: Mode, raw: &[u32]) -> Vec<u32> {
    match mode {
        Mode::TriangleStrip => (2..raw.len())
            .flat_map(|i| {
                if i % 2 == 0 {
                    [raw[i - 2], raw[i - 1], raw[i]]
                } else {
                    [raw[i - 1], raw[i - 2], raw[i]]
                }
            })
            .collect(),
        Mode::TriangleFan => (2..raw.len())
            .flat_map(|i| [raw[i - 1], raw[i], raw[0]])
            .collect(),
        _ => raw[..raw.len() / 3 * 3].to_vec(),
    }
}

/// Area-weighted smooth vertex normals of a triangle list.
pub(crate) fn smooth_normals(positions: &[Vec3], indices: &[u32]) -> Vec<Vec3> {
    let mut normals = vec![[0.0f32; 3]; positions.len()];
    for tri in indices.chunks_exact(3) {
        let [a, b, c] = [tri[0], tri[1], tri[2]].map(|i| i as usize);
        let face = math::cross(
            math::sub(positions[b], positions[a]),
            math::sub(positions[c], positions[a]),
        );
        for v in [a, b, c] {
            normals[v] = math::add(normals[v], face);
        }
    }
    normals
        .into_iter()
        .map(|n| math::normalize_or(n, [0.0, 0.0, 1.0]))
        .collect()
}

/// Decodes standard base64 (padding optional); `None` on any other character.
fn decode_base64(text: &str) -> Option<Vec<u8>> {
    let mut out = Vec::with_capacity(text.len() / 4 * 3);
    let mut acc = 0u32;
    let mut bits = 0;
    for &c in text.trim_end_matches('=').as_bytes() {
        let v = match c {
            b'A'..=b'Z' => c - b'A',
            b'a'..=b'z' => c - b'a' + 26,
            b'0'..=b'9' => c - b'0' + 52,
            b'+' => 62,
            b'/' => 63,
            _ => return None,
        };
        acc = (acc << 6) | u32::from(v);
        bits += 6;
        if bits >= 8 {
            bits -= 8;
            out.push((acc >> bits) as u8);
        }
    }
    Some(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn base64_decodes() {
        assert_eq!(decode_base64("TWFu").unwrap(), b"Man");
        assert_eq!(decode_base64("TWE=").unwrap(), b"Ma");
        assert!(decode_base64("T*E=").is_none());
    }

    #[test]
    fn strips_and_fans_become_lists() {
        assert_eq!(
            triangle_list(Mode::TriangleStrip, &[0, 1, 2, 3]),
            [0, 1, 2, 2, 1, 3]
        );
        assert_eq!(
            triangle_list(Mode::TriangleFan, &[0, 1, 2, 3]),
            [1, 2, 0, 2, 3, 0]
        );
    }

    #[test]
    fn smooth_normals_of_a_ccw_triangle_face_plus_z() {
        let n = smooth_normals(
            &[[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]],
            &[0, 1, 2],
        );
        assert_eq!(n, vec![[0.0, 0.0, 1.0]; 3]);
    }
}
