//! Geometry: a face's decoded model (mien-rig reads the glTF, once) laid out
//! as world-space triangle lists with their morph deltas, texture coordinates,
//! vertex colours and materials, linked to the rig binding's weight layout, and
//! turned upright (see [`orientation`](crate::orientation)).
//!
//! Node transforms are applied once here (positions and deltas by the node's
//! matrix, normals and normal deltas by its inverse transpose), so the GPU draws
//! world-space vertices; skins are ignored (the rest pose is the bind pose).

use mien_rig::material::{AlphaMode, TextureSlot};
use mien_rig::model::Primitive as ModelPrimitive;
use mien_rig::{Face, RigBinding};

use crate::RenderError;
use crate::math::{self, Bounds, Mat4, Vec3};
use crate::orientation;

/// How a primitive's material treats alpha.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) enum Blend {
    /// Opaque (glTF `OPAQUE`).
    Opaque,
    /// Opaque where alpha reaches the cutoff, nothing elsewhere (glTF `MASK`).
    Mask(f32),
    /// Alpha-blended over what is behind, drawn after the opaque surfaces (glTF `BLEND`).
    Transparent,
}

/// The parts of a glTF material the renderer uses.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Material {
    /// The base colour factor, linear RGBA.
    pub base_colour: [f32; 4],
    /// The roughness factor, 0..1.
    pub roughness: f32,
    /// Opaque, masked or blended.
    pub blend: Blend,
    /// Whether both faces are drawn.
    pub double_sided: bool,
    /// The material's identity (its index in the file plus one; one past the
    /// file's materials for the default material, since 0 is the background's):
    /// the drawing style inks where it changes.
    pub id: u32,
    /// The base colour texture's index in the face's list of textures the
    /// renderer uploads ([`Geometry::textures`]), if any.
    pub texture: Option<usize>,
    /// The normal map's index in that list and its scale, if any.
    pub normal_map: Option<(usize, f32)>,
    /// Whether it is drawn without lighting (`KHR_materials_unlit`).
    pub unlit: bool,
}

impl Default for Material {
    fn default() -> Self {
        Material {
            base_colour: [0.8, 0.8, 0.8, 1.0],
            roughness: 0.6,
            blend: Blend::Opaque,
            double_sided: false,
            id: 1,
            texture: None,
            normal_map: None,
            unlit: false,
        }
    }
}

impl Material {
    /// Whether the surface is drawn in the opaque pass.
    pub fn is_opaque(&self) -> bool {
        !matches!(self.blend, Blend::Transparent)
    }

    /// The highlight, from the roughness: its shininess (a Blinn–Phong exponent, 90
    /// polished to 6 rough) and its strength (energy-normalised, weaker when rough).
    pub fn shine(&self) -> [f32; 2] {
        let roughness = self.roughness.clamp(0.05, 1.0);
        let shininess = 90.0 + (6.0 - 90.0) * roughness;
        [shininess, (1.15 - roughness) * (shininess + 8.0) / 8.0]
    }
}

/// Where a primitive's morph weights come from.
#[derive(Debug, Clone, PartialEq)]
pub(crate) enum WeightSource {
    /// From the binding's weight buffer, the mesh's targets starting at `offset`.
    Binding {
        /// The mesh's first weight in the buffer.
        offset: usize,
        /// The mesh's index in the face.
        mesh: usize,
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
    /// Texture coordinates for the base colour texture, its transform applied.
    pub uvs: Vec<[f32; 2]>,
    /// Vertex colours, linear RGBA (white where the file has none).
    pub colours: Vec<[f32; 4]>,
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
    /// Where its eyes' turns are (see [`eye_turn`](crate::eye_turn)): the first of
    /// the targets added for them, and where their weights start in the buffer.
    pub gaze: Option<(usize, usize)>,
}

impl Primitive {
    /// The number of morph targets.
    pub fn target_count(&self) -> usize {
        self.position_deltas.len()
    }

    /// The weight of target `t` for the binding weight buffer `weights`.
    pub fn weight(&self, weights: &[f32], t: usize) -> f32 {
        if let Some((first, base)) = self.gaze
            && t >= first
        {
            return weights.get(base + t - first).copied().unwrap_or(0.0);
        }
        match &self.weights {
            WeightSource::Binding { offset, .. } => weights.get(offset + t).copied().unwrap_or(0.0),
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

    /// The box its vertices can reach under any frame: each rest position widened on
    /// every axis by its deltas' sizes there, at full weight (driven weights and eye
    /// turns lie in 0..1) or at the file's own weight (for a mesh no map drives).
    pub fn reach(&self) -> Bounds {
        let scale = |t: usize| match &self.weights {
            WeightSource::Fixed(fixed) => fixed.get(t).map_or(1.0, |w| w.abs().max(1.0)),
            WeightSource::Binding { .. } => 1.0,
        };
        let mut b = Bounds::EMPTY;
        for (v, p) in self.positions.iter().enumerate() {
            let mut spread = [0.0f32; 3];
            for (t, deltas) in self.position_deltas.iter().enumerate() {
                let (d, w) = (deltas[v], scale(t));
                for k in 0..3 {
                    spread[k] += d[k].abs() * w;
                }
            }
            b.grow(std::array::from_fn(|k| p[k] - spread[k]));
            b.grow(std::array::from_fn(|k| p[k] + spread[k]));
        }
        b
    }
}

/// A base colour texture to upload: the face's image, decoded, and how to sample it.
#[derive(Debug, Clone)]
pub(crate) struct Texture {
    /// The decoded image.
    pub picture: mien_rig::picture::Picture,
    /// How it is sampled.
    pub sampler: mien_rig::material::Sampler,
    /// Whether it holds colours (sRGB) rather than normals (linear).
    pub srgb: bool,
}

/// Below this share of its one-sided opaque surface facing away from the front, a
/// face is an open shell facing the camera (a mask: about 1 % of it faces away),
/// not a closed head (about half of it does), and the outline pass finds too few
/// back faces to outline it.
const OPEN_SHELL_AWAY_SHARE: f32 = 0.2;

/// The share of the one-sided opaque primitives' area whose triangles face away
/// from the front (−Z, the face being upright and looking along +Z); 0 where there
/// is none.
fn away_share(primitives: &[Primitive]) -> f32 {
    let (mut away, mut all) = (0.0f64, 0.0f64);
    for p in primitives
        .iter()
        .filter(|p| p.material.is_opaque() && !p.material.double_sided)
    {
        for t in p.indices.chunks_exact(3) {
            let [a, b, c] = [0, 1, 2].map(|k| p.positions.get(t[k] as usize).copied());
            let (Some(a), Some(b), Some(c)) = (a, b, c) else {
                continue;
            };
            let n = math::cross(math::sub(b, a), math::sub(c, a));
            let area = f64::from(math::dot(n, n).sqrt());
            all += area;
            if n[2] < 0.0 {
                away += area;
            }
        }
    }
    if all > 0.0 { (away / all) as f32 } else { 0.0 }
}

/// A face's geometry: every primitive of every node of the scene.
#[derive(Debug, Clone)]
pub(crate) struct Geometry {
    /// The primitives, in node then primitive order.
    pub primitives: Vec<Primitive>,
    /// The base colour textures the primitives use.
    pub textures: Vec<Texture>,
    /// The bounds of the primitives whose meshes the binding drives.
    pub face_bounds: Bounds,
    /// The bounds of everything.
    pub scene_bounds: Bounds,
    /// The box everything can reach under any frame ([`Primitive::reach`]).
    pub reach_bounds: Bounds,
    /// Whether the drawing's edge pass must draw the silhouette against the
    /// background itself: the outline pass pushes back faces out, which a two-sided
    /// surface (a hair card) and an open shell facing the camera (a face mask) lack.
    pub silhouette_by_edges: bool,
    /// What loading could not show as the file asks (textures it cannot decode).
    pub warnings: Vec<String>,
    /// The rotation (rows: the character's left, up and forward, in the file's
    /// space) that turned the face upright.
    pub upright: [Vec3; 3],
    /// Each eye's full turn (yaw, pitch in degrees), for eyes that bones turn (left, right).
    pub eye_degrees: [[f32; 2]; 2],
}

impl Geometry {
    /// The box of every vertex a driven target moves, at rest and at full weight;
    /// the face box where no target moves anything.
    pub fn expression_bounds(&self) -> Bounds {
        let mut bounds = Bounds::EMPTY;
        for p in &self.primitives {
            if !matches!(p.weights, WeightSource::Binding { .. }) {
                continue;
            }
            for deltas in &p.position_deltas {
                for (rest, d) in p.positions.iter().zip(deltas) {
                    if *d != [0.0; 3] {
                        bounds.grow(*rest);
                        bounds.grow([rest[0] + d[0], rest[1] + d[1], rest[2] + d[2]]);
                    }
                }
            }
        }
        if bounds.is_empty() {
            self.face_bounds
        } else {
            bounds
        }
    }

    /// The box a portrait frames (see [`camera::portrait`](crate::camera::portrait)).
    pub fn portrait_bounds(&self) -> Bounds {
        crate::camera::portrait(
            &self.expression_bounds(),
            self.primitives
                .iter()
                .flat_map(|p| p.positions.iter().copied()),
            &self.face_bounds,
        )
    }

    /// Lays out `face`'s model for `binding`, upright.
    pub fn from_face(face: &Face, binding: &RigBinding) -> Result<Geometry, RenderError> {
        check_binding(face, binding)?;
        let model = face.model();
        let mut textures: Vec<Texture> = Vec::new();
        let mut texture_of: Vec<(usize, bool, Option<usize>)> = Vec::new();
        let mut warnings = Vec::new();
        let mut primitives = Vec::new();
        let mut eye_weights = Vec::new();
        for instance in &model.instances {
            let bound = binding.meshes().iter().find(|m| m.mesh == instance.mesh);
            let weights = match bound.and_then(|b| b.offset) {
                Some(offset) => WeightSource::Binding {
                    offset,
                    mesh: instance.mesh,
                },
                None => WeightSource::Fixed(instance.weights.clone()),
            };
            let Some(source) = model.meshes.get(instance.mesh) else {
                continue;
            };
            for p in source {
                let gltf_material = model.material_of(p);
                let base_slot = gltf_material.base_colour_texture.as_ref();
                let normal_slot = gltf_material.normal_texture.as_ref();
                let texture = base_slot.and_then(|slot| {
                    texture_for(
                        face,
                        slot,
                        true,
                        &mut textures,
                        &mut texture_of,
                        &mut warnings,
                    )
                });
                // One set of texture coordinates reaches the shader: a normal map
                // on another set (or transform) than the base colour's is left out.
                let slot = base_slot.or(normal_slot.map(|(s, _)| s));
                let normal_map = match (normal_slot, slot) {
                    (Some((n, scale)), Some(s))
                        if n.tex_coord == s.tex_coord && n.transform == s.transform =>
                    {
                        texture_for(
                            face,
                            n,
                            false,
                            &mut textures,
                            &mut texture_of,
                            &mut warnings,
                        )
                        .map(|t| (t, *scale))
                    }
                    (Some((n, _)), _) => {
                        let note = format!(
                            "the normal map of texture {} is left out: it uses other texture coordinates than the base colour",
                            n.texture
                        );
                        if !warnings.contains(&note) {
                            warnings.push(note);
                        }
                        None
                    }
                    (None, _) => None,
                };
                let material = Material {
                    base_colour: gltf_material.base_colour,
                    roughness: gltf_material.roughness,
                    blend: match gltf_material.alpha_mode {
                        AlphaMode::Opaque => Blend::Opaque,
                        AlphaMode::Mask { cutoff } => Blend::Mask(cutoff),
                        AlphaMode::Blend => Blend::Transparent,
                    },
                    double_sided: gltf_material.double_sided,
                    // The default material (none named) is a surface too: 0 would
                    // read as background, and a face without materials would show
                    // no folds or depth jumps in the drawing style.
                    id: p
                        .material
                        .map_or(model.materials.len() as u32 + 1, |i| i as u32 + 1),
                    texture,
                    normal_map,
                    unlit: gltf_material.unlit,
                };
                primitives.push(place(p, &instance.world, slot, material, &weights));
                eye_weights.push(model.eye_weights(instance, p));
            }
        }
        if primitives.is_empty() {
            return Err(RenderError::NothingToDraw);
        }
        let frame = orientation::make_upright(&mut primitives, binding, &model.nodes);
        let pivots = crate::eye_turn::pivots(face, binding)
            .map(|p| p.map(|p| frame.map(|row| math::dot(row, p))));
        let declared = face
            .vrm()
            .and_then(|v| v.bone_ranges)
            .map(|r| r.full_turn(mien_rig::eye_bones::full_scale()));
        let eye_degrees = crate::eye_turn::add_turns(
            &mut primitives,
            &eye_weights,
            pivots,
            binding.weight_count(),
            declared,
        );
        let mut face_bounds = Bounds::EMPTY;
        let mut scene_bounds = Bounds::EMPTY;
        let mut reach_bounds = Bounds::EMPTY;
        let silhouette_by_edges = primitives
            .iter()
            .any(|p| p.material.double_sided && p.material.is_opaque())
            || away_share(&primitives) < OPEN_SHELL_AWAY_SHARE;
        for p in &primitives {
            let b = p.bounds();
            scene_bounds.union(&b);
            reach_bounds.union(&p.reach());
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
            textures,
            face_bounds,
            scene_bounds,
            reach_bounds,
            silhouette_by_edges,
            warnings,
            upright: frame,
            eye_degrees,
        })
    }
}

/// The index of the uploaded texture for `slot`, decoding its first image that
/// decodes; `None` (and a warning, once) where none does.
fn texture_for(
    face: &Face,
    slot: &TextureSlot,
    srgb: bool,
    textures: &mut Vec<Texture>,
    texture_of: &mut Vec<(usize, bool, Option<usize>)>,
    warnings: &mut Vec<String>,
) -> Option<usize> {
    if let Some((_, _, known)) = texture_of
        .iter()
        .find(|(t, s, _)| *t == slot.texture && *s == srgb)
    {
        return *known;
    }
    let mut reasons = Vec::new();
    let mut found = None;
    for &image in &slot.images {
        match face.picture(image) {
            Ok(picture) => {
                textures.push(Texture {
                    picture,
                    sampler: slot.sampler,
                    srgb,
                });
                found = Some(textures.len() - 1);
                break;
            }
            Err(e) => reasons.push(e),
        }
    }
    if found.is_none() {
        warnings.push(format!(
            "texture {} is drawn in its material's colour: {}",
            slot.texture,
            if reasons.is_empty() {
                "it names no image".to_owned()
            } else {
                reasons.join("; ")
            }
        ));
    }
    texture_of.push((slot.texture, srgb, found));
    found
}

/// Refuses a binding made for a face with other meshes or target counts.
fn check_binding(face: &Face, binding: &RigBinding) -> Result<(), RenderError> {
    for bound in binding.meshes() {
        let mesh = face.meshes().get(bound.mesh).ok_or_else(|| {
            RenderError::BindingMismatch(format!(
                "it names mesh {}, which the face lacks",
                bound.mesh
            ))
        })?;
        if mesh.target_count != bound.targets.len() {
            return Err(RenderError::BindingMismatch(format!(
                "{} has {} morph targets in the face but {} in the binding",
                bound.label,
                mesh.target_count,
                bound.targets.len()
            )));
        }
    }
    Ok(())
}

/// `p` placed in the world by `world`, its texture coordinates chosen and
/// transformed for `slot`.
fn place(
    p: &ModelPrimitive,
    world: &Mat4,
    slot: Option<&TextureSlot>,
    material: Material,
    weights: &WeightSource,
) -> Primitive {
    let n = p.positions.len();
    let mut indices = p.indices.clone();
    let rest_normals = match &p.normals {
        Some(normals) => normals.clone(),
        None => smooth_normals(&p.positions, &indices),
    };
    let mut position_deltas = Vec::with_capacity(p.targets.len());
    let mut normal_deltas = Vec::with_capacity(p.targets.len());
    let mut smooth_rest: Option<Vec<Vec3>> = None;
    for target in &p.targets {
        let dp = target.positions.clone();
        let dn = match &target.normals {
            Some(dn) => dn.clone(),
            // No normal deltas: the smooth normals of the moved shape less those
            // of the rest shape, so lighting follows the morph.
            None if dp.iter().any(|d| *d != [0.0; 3]) => {
                let moved: Vec<Vec3> = p
                    .positions
                    .iter()
                    .zip(&dp)
                    .map(|(a, b)| math::add(*a, *b))
                    .collect();
                let before =
                    smooth_rest.get_or_insert_with(|| smooth_normals(&p.positions, &indices));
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
    let (normal_matrix, det) = math::normal_matrix(world);
    let positions: Vec<Vec3> = p
        .positions
        .iter()
        .map(|v| math::transform_point(world, *v))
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
    let uvs = match slot.and_then(|s| p.tex_coords.get(s.tex_coord)?.as_ref().map(|uv| (s, uv))) {
        Some((slot, uv)) => {
            let [a, b] = slot.transform;
            uv.iter()
                .map(|[u, v]| [a[0] * u + a[1] * v + a[2], b[0] * u + b[1] * v + b[2]])
                .collect()
        }
        None => vec![[0.0; 2]; n],
    };
    let colours = p.colours.clone().unwrap_or_else(|| vec![[1.0; 4]; n]);
    Primitive {
        positions,
        normals,
        uvs,
        colours,
        indices,
        position_deltas,
        normal_deltas,
        target_moves,
        material,
        weights: weights.clone(),
        gaze: None,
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn smooth_normals_of_a_ccw_triangle_face_plus_z() {
        let n = smooth_normals(
            &[[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]],
            &[0, 1, 2],
        );
        assert_eq!(n, vec![[0.0, 0.0, 1.0]; 3]);
    }
}
