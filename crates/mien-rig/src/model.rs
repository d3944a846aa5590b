//! A face's drawable contents, read once from its glTF: every mesh's
//! primitives with their attributes and morph deltas decoded (plain, sparse,
//! quantized or meshopt-compressed alike), the nodes that show them with their
//! world transforms, the named nodes of the scene (a skeleton's head bone
//! among them), the eye bones and the materials.

use std::borrow::Cow;

use gltf::mesh::Mode;
use serde_json::Value;

use crate::accessor::{self, ViewBytes};
use crate::draco_primitive::{self, DracoPrimitive};
use crate::eye_bones::{EyeBone, EyeSide, eye_side};
use crate::material::{self, Material};
use crate::meshopt_view;

/// How deep a node hierarchy may nest before it is refused as malformed.
const MAX_NODE_DEPTH: usize = 64;

/// A 4×4 matrix, column-major as glTF stores it.
pub type Matrix = [[f32; 4]; 4];

/// Every node of the scene by index: its world matrix and its depth below the root.
type Worlds = std::collections::HashMap<usize, (Matrix, usize)>;

/// The identity matrix.
const IDENTITY: Matrix = [
    [1.0, 0.0, 0.0, 0.0],
    [0.0, 1.0, 0.0, 0.0],
    [0.0, 0.0, 1.0, 0.0],
    [0.0, 0.0, 0.0, 1.0],
];

/// One morph target of a primitive: per vertex, its deltas.
#[derive(Debug, Clone, PartialEq)]
pub struct TargetDeltas {
    /// The position deltas (zeros where the target moves no position).
    pub positions: Vec<[f32; 3]>,
    /// The normal deltas, where the file has them.
    pub normals: Option<Vec<[f32; 3]>>,
}

/// One triangle primitive of a mesh, its attributes decoded to floats in the
/// mesh's own space.
#[derive(Debug, Clone, PartialEq)]
pub struct Primitive {
    /// Rest positions.
    pub positions: Vec<[f32; 3]>,
    /// Rest normals, where the file has them.
    pub normals: Option<Vec<[f32; 3]>>,
    /// Tangents with handedness in `w`, where the file has them.
    pub tangents: Option<Vec<[f32; 4]>>,
    /// `TEXCOORD_0` and `TEXCOORD_1`, where the file has them.
    pub tex_coords: [Option<Vec<[f32; 2]>>; 2],
    /// `COLOR_0` as linear RGBA, where the file has it.
    pub colours: Option<Vec<[f32; 4]>>,
    /// Triangle-list indices, counter-clockwise from the front (strips and fans unrolled).
    pub indices: Vec<u32>,
    /// The morph targets, in target order.
    pub targets: Vec<TargetDeltas>,
    /// The material's index, or `None` for glTF's default material.
    pub material: Option<usize>,
    /// `JOINTS_0` and `WEIGHTS_0`, where the file has them.
    pub skin: Option<SkinWeights>,
}

/// Per vertex, the four skin slots it follows and their weights.
#[derive(Debug, Clone, PartialEq)]
pub struct SkinWeights {
    /// The slots, into the skin's joint list.
    pub joints: Vec<[u16; 4]>,
    /// Their weights.
    pub weights: Vec<[f32; 4]>,
}

/// One node that shows a mesh, with its transform from the scene root.
#[derive(Debug, Clone, PartialEq)]
pub struct Instance {
    /// The node's index.
    pub node: usize,
    /// The mesh's index.
    pub mesh: usize,
    /// The node's world matrix.
    pub world: Matrix,
    /// The morph weights the node (or its mesh) sets by default.
    pub weights: Vec<f32>,
    /// The nodes of its skin's joints, slot by slot (empty when it is not skinned).
    pub joints: Vec<usize>,
}

/// A named node of the scene with its world matrix (bones included).
#[derive(Debug, Clone, PartialEq)]
pub struct SceneNode {
    /// The node's index.
    pub index: usize,
    /// The node's name.
    pub name: String,
    /// Its world matrix.
    pub world: Matrix,
}

/// The drawable contents of a face.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Model {
    /// Per mesh of the file, in file order: its triangle primitives (points and
    /// lines are left out).
    pub meshes: Vec<Vec<Primitive>>,
    /// Every node of the scene that shows a mesh, in scene order.
    pub instances: Vec<Instance>,
    /// Every named node of the scene.
    pub nodes: Vec<SceneNode>,
    /// Every material of the file, in file order.
    pub materials: Vec<Material>,
    /// The skeleton's eye bones, at most one a side (see [`crate::eye_bones`]).
    pub eyes: Vec<EyeBone>,
}

impl Model {
    /// The material of `primitive`: its own, or glTF's default.
    pub fn material_of(&self, primitive: &Primitive) -> Material {
        primitive
            .material
            .and_then(|m| self.materials.get(m))
            .cloned()
            .unwrap_or_default()
    }

    /// The eye bone of `side`, if the face has one.
    pub fn eye(&self, side: EyeSide) -> Option<&EyeBone> {
        self.eyes.iter().find(|e| e.side == side)
    }

    /// Per vertex of `primitive` as `instance` shows it, the skin weight that follows
    /// each eye bone, `[left, right]`; `None` where no vertex follows one.
    pub fn eye_weights(&self, instance: &Instance, primitive: &Primitive) -> Option<Vec<[f32; 2]>> {
        let skin = primitive.skin.as_ref()?;
        if self.eyes.is_empty() || instance.joints.is_empty() {
            return None;
        }
        // Per slot of the skin: which eye it turns, if any.
        let slot_eye: Vec<Option<usize>> = instance
            .joints
            .iter()
            .map(|node| {
                self.eyes
                    .iter()
                    .find(|e| e.nodes.contains(node))
                    .map(|e| e.side.index())
            })
            .collect();
        let weights: Vec<[f32; 2]> = skin
            .joints
            .iter()
            .zip(&skin.weights)
            .map(|(js, ws)| {
                let mut out = [0.0f32; 2];
                for (j, w) in js.iter().zip(ws) {
                    if let Some(Some(eye)) = slot_eye.get(usize::from(*j))
                        && w.is_finite()
                        && *w > 0.0
                    {
                        out[*eye] += w;
                    }
                }
                out.map(|w| w.min(1.0))
            })
            .collect();
        weights
            .iter()
            .any(|w| w[0] > 0.0 || w[1] > 0.0)
            .then_some(weights)
    }
}

/// The bytes of every buffer view, meshopt streams decoded.
pub(crate) fn view_bytes<'a>(
    gltf: &gltf::Document,
    document: &serde_json::Map<String, Value>,
    buffers: &'a [Vec<u8>],
) -> Result<ViewBytes<'a>, String> {
    let raw = document.get("bufferViews").and_then(Value::as_array);
    let mut views = Vec::new();
    for view in gltf.views() {
        let json = raw.and_then(|r| r.get(view.index()));
        let compressed = json
            .map(meshopt_view::compressed)
            .transpose()
            .map_err(|e| format!("buffer view {}: {e}", view.index()))?
            .flatten();
        let entry = match compressed {
            Some(c) => {
                let buffer = buffers.get(c.buffer).ok_or_else(|| {
                    format!(
                        "buffer view {}: its compressed stream names buffer {}, which the file lacks",
                        view.index(),
                        c.buffer
                    )
                })?;
                let bytes = meshopt_view::decode(&c, buffer).map_err(|e| {
                    format!(
                        "buffer view {} (meshopt-compressed): cannot decode {e}",
                        view.index()
                    )
                })?;
                Some((Cow::Owned(bytes), Some(c.stride)))
            }
            None => buffers
                .get(view.buffer().index())
                .and_then(|b| b.get(view.offset()..view.offset().checked_add(view.length())?))
                .map(|b| (Cow::Borrowed(b), view.stride())),
        };
        views.push(entry);
    }
    Ok(ViewBytes { views })
}

/// Reads the drawable contents of `gltf` (its buffer views' bytes in `views`); the
/// eye bones the file declares, if any, are `declared_eyes`.
pub(crate) fn read(
    gltf: &gltf::Document,
    document: &serde_json::Map<String, Value>,
    views: &ViewBytes<'_>,
    declared_eyes: &[(EyeSide, usize)],
) -> Result<Model, String> {
    let mut meshes = Vec::new();
    for mesh in gltf.meshes() {
        let mut primitives = Vec::new();
        for primitive in mesh.primitives() {
            let what =
                |e: String| format!("mesh {} primitive {}: {e}", mesh.index(), primitive.index());
            let draco = draco_primitive::extension_of(document, mesh.index(), primitive.index())
                .map(|e| draco_primitive::decode(e, views))
                .transpose()
                .map_err(what)?;
            if let Some(p) = read_primitive(&primitive, views, draco.as_ref()).map_err(what)? {
                primitives.push(p);
            }
        }
        meshes.push(primitives);
    }
    let mut model = Model {
        meshes,
        materials: material::read_materials(document),
        ..Model::default()
    };
    let roots: Vec<gltf::Node> = match gltf.default_scene().or_else(|| gltf.scenes().next()) {
        Some(scene) => scene.nodes().collect(),
        None => gltf.nodes().collect(),
    };
    let mut worlds = Worlds::new();
    for node in roots {
        visit(&node, &IDENTITY, 0, &mut model, &mut worlds)?;
    }
    place_skinned(gltf, views, &worlds, &mut model)?;
    model.eyes = find_eyes(gltf, &worlds, declared_eyes);
    Ok(model)
}

/// The skeleton's eye bones: on each side, the joint the file declares (a VRM
/// humanoid's `leftEye`, in `declared`) where it is one of a skin's joints, else
/// among the joints of every skin those whose names say they turn an eye, the one
/// nearest the scene's root.
fn find_eyes(
    gltf: &gltf::Document,
    worlds: &Worlds,
    declared: &[(EyeSide, usize)],
) -> Vec<EyeBone> {
    let mut eyes: Vec<EyeBone> = Vec::new();
    for side in EyeSide::BOTH {
        let joints = || gltf.skins().flat_map(|s| s.joints().collect::<Vec<_>>());
        let declared_joint = declared
            .iter()
            .find(|(s, _)| *s == side)
            .and_then(|(_, node)| joints().find(|j| j.index() == *node))
            .and_then(|j| Some((*worlds.get(&j.index())?, j)));
        let best = declared_joint.or_else(|| {
            joints()
                .filter(|j| j.name().and_then(eye_side) == Some(side))
                .filter_map(|j| Some((*worlds.get(&j.index())?, j)))
                .min_by_key(|((_, depth), j)| (*depth, j.index()))
        });
        let Some(((world, _), joint)) = best else {
            continue;
        };
        // The joint and the nodes below it (a cycle is refused when the scene is read).
        let mut nodes = Vec::new();
        let mut stack = vec![joint.clone()];
        while let Some(n) = stack.pop() {
            if !nodes.contains(&n.index()) {
                nodes.push(n.index());
                stack.extend(n.children());
            }
        }
        // glTF's own decomposition of the rest and world transforms, scale dropped.
        let rotation = |t: gltf::scene::Transform| t.decomposed().1;
        eyes.push(EyeBone {
            side,
            node: joint.index(),
            name: joint.name().unwrap_or_default().to_owned(),
            pivot: [world[3][0], world[3][1], world[3][2]],
            rest_rotation: rotation(joint.transform()),
            world_rotation: rotation(gltf::scene::Transform::Matrix { matrix: world }),
            nodes,
        });
    }
    eyes
}

/// Places every skinned instance by its skeleton, as glTF asks: a skinned mesh node's
/// own transform is ignored and its vertices follow their joints. mien draws a face
/// without posing its skeleton, so one joint places the whole mesh, rigidly: the joint
/// that carries most of the mesh's skin weight (the head, for a face), by its world
/// matrix times its inverse bind matrix. At the bind pose every joint gives that same
/// matrix, so the mesh lands where it was modelled.
fn place_skinned(
    gltf: &gltf::Document,
    views: &ViewBytes<'_>,
    worlds: &Worlds,
    model: &mut Model,
) -> Result<(), String> {
    for instance in &mut model.instances {
        let node = gltf
            .nodes()
            .nth(instance.node)
            .expect("an instance's node exists");
        let (Some(skin), Some(mesh)) = (node.skin(), node.mesh()) else {
            continue;
        };
        let what = |e: String| format!("skin {} of node {}: {e}", skin.index(), node.index());
        let joints: Vec<gltf::Node> = skin.joints().collect();
        instance.joints = joints.iter().map(gltf::Node::index).collect();
        let primitives = model
            .meshes
            .get(mesh.index())
            .map_or(&[][..], Vec::as_slice);
        let Some(slot) = dominant_joint(primitives) else {
            continue;
        };
        let joint = joints.get(slot).ok_or_else(|| {
            what(format!(
                "a vertex names joint {slot}, and the skin has {}",
                joints.len()
            ))
        })?;
        let Some((joint_world, _)) = worlds.get(&joint.index()) else {
            // A joint outside the scene: no placement known.
            continue;
        };
        let inverse_bind = match skin.inverse_bind_matrices() {
            Some(a) => {
                let all = accessor::read_vectors::<16>(&a, views, 0.0).map_err(what)?;
                let m = all.get(slot).ok_or_else(|| {
                    what(format!(
                        "it has {} inverse bind matrices for {} joints",
                        all.len(),
                        joints.len()
                    ))
                })?;
                std::array::from_fn(|c| std::array::from_fn(|r| m[c * 4 + r]))
            }
            None => IDENTITY,
        };
        instance.world = multiply(joint_world, &inverse_bind);
    }
    Ok(())
}

/// The skin slot that carries the most weight over the vertices of `primitives`
/// (a mesh's, with their `JOINTS_0` and `WEIGHTS_0` as read), if any does.
fn dominant_joint(primitives: &[Primitive]) -> Option<usize> {
    let mut totals: Vec<f64> = Vec::new();
    for skin in primitives.iter().filter_map(|p| p.skin.as_ref()) {
        for (js, ws) in skin.joints.iter().zip(&skin.weights) {
            for (j, w) in js.iter().zip(ws) {
                if *w > 0.0 {
                    let slot = usize::from(*j);
                    if totals.len() <= slot {
                        totals.resize(slot + 1, 0.0);
                    }
                    totals[slot] += f64::from(*w);
                }
            }
        }
    }
    totals
        .iter()
        .enumerate()
        .filter(|(_, t)| **t > 0.0)
        .max_by(|a, b| a.1.total_cmp(b.1).then(b.0.cmp(&a.0)))
        .map(|(slot, _)| slot)
}

/// Records `node` and its children under the parent transform `parent` (and every
/// node's world matrix and depth in `worlds`).
fn visit(
    node: &gltf::Node,
    parent: &Matrix,
    depth: usize,
    model: &mut Model,
    worlds: &mut Worlds,
) -> Result<(), String> {
    if depth > MAX_NODE_DEPTH {
        return Err(format!(
            "the node hierarchy nests deeper than {MAX_NODE_DEPTH} levels (a cycle?)"
        ));
    }
    let world = multiply(parent, &node.transform().matrix());
    worlds.insert(node.index(), (world, depth));
    if let Some(name) = node.name() {
        model.nodes.push(SceneNode {
            index: node.index(),
            name: name.to_owned(),
            world,
        });
    }
    if let Some(mesh) = node.mesh() {
        model.instances.push(Instance {
            node: node.index(),
            mesh: mesh.index(),
            world,
            weights: node
                .weights()
                .or_else(|| mesh.weights())
                .map(<[f32]>::to_vec)
                .unwrap_or_default(),
            joints: Vec::new(),
        });
    }
    for child in node.children() {
        visit(&child, &world, depth + 1, model, worlds)?;
    }
    Ok(())
}

/// `a × b`, column-major.
pub(crate) fn multiply(a: &Matrix, b: &Matrix) -> Matrix {
    let mut out = [[0.0f32; 4]; 4];
    for (c, column) in out.iter_mut().enumerate() {
        for (r, value) in column.iter_mut().enumerate() {
            *value = (0..4).map(|k| a[k][r] * b[c][k]).sum();
        }
    }
    out
}

/// Reads the vertex attribute `accessor` (glTF semantic `semantic`) as `N`-component
/// vectors: from the primitive's decoded Draco stream where it carries that
/// attribute, else from the accessor itself.
fn vectors<const N: usize>(
    accessor: &gltf::Accessor<'_>,
    semantic: &str,
    draco: Option<&DracoPrimitive>,
    views: &ViewBytes<'_>,
    pad: f32,
) -> Result<Vec<[f32; N]>, String> {
    match draco.and_then(|d| d.vectors::<N>(semantic, accessor.normalized(), pad)) {
        Some(decoded) => decoded,
        None => accessor::read_vectors(accessor, views, pad),
    }
}

/// Reads one primitive; `None` for points and lines.
fn read_primitive(
    primitive: &gltf::Primitive<'_>,
    views: &ViewBytes<'_>,
    draco: Option<&DracoPrimitive>,
) -> Result<Option<Primitive>, String> {
    let mode = primitive.mode();
    if !matches!(
        mode,
        Mode::Triangles | Mode::TriangleStrip | Mode::TriangleFan
    ) {
        return Ok(None);
    }
    let positions: Vec<[f32; 3]> = match primitive.get(&gltf::Semantic::Positions) {
        Some(a) => vectors(&a, "POSITION", draco, views, 0.0)?,
        None => return Err("it has no POSITION attribute".to_owned()),
    };
    let n = positions.len();
    if let Some(d) = draco
        && d.vertex_count != n
    {
        return Err(format!(
            "its Draco stream decodes {} vertices where its POSITION accessor says {n}",
            d.vertex_count
        ));
    }
    let attribute = |semantic: gltf::Semantic| -> Result<Option<gltf::Accessor<'_>>, String> {
        match primitive.get(&semantic) {
            Some(a) if a.count() != n => Err(format!(
                "its {semantic:?} has {} elements for {n} vertices",
                a.count()
            )),
            other => Ok(other),
        }
    };
    let normals = attribute(gltf::Semantic::Normals)?
        .map(|a| vectors::<3>(&a, "NORMAL", draco, views, 0.0))
        .transpose()?;
    let tangents = attribute(gltf::Semantic::Tangents)?
        .map(|a| vectors::<4>(&a, "TANGENT", draco, views, 1.0))
        .transpose()?;
    let mut tex_coords = [None, None];
    for (k, slot) in tex_coords.iter_mut().enumerate() {
        *slot = attribute(gltf::Semantic::TexCoords(k as u32))?
            .map(|a| vectors::<2>(&a, &format!("TEXCOORD_{k}"), draco, views, 0.0))
            .transpose()?;
    }
    let colours = attribute(gltf::Semantic::Colors(0))?
        .map(|a| vectors::<4>(&a, "COLOR_0", draco, views, 1.0))
        .transpose()?;
    let skin = match (
        attribute(gltf::Semantic::Joints(0))?,
        attribute(gltf::Semantic::Weights(0))?,
    ) {
        (Some(j), Some(w)) => Some(SkinWeights {
            joints: vectors::<4>(&j, "JOINTS_0", draco, views, 0.0)?
                .into_iter()
                .map(|js| {
                    js.map(|j| {
                        if j.is_finite() && j >= 0.0 {
                            j.min(65535.0) as u16
                        } else {
                            0
                        }
                    })
                })
                .collect(),
            weights: vectors::<4>(&w, "WEIGHTS_0", draco, views, 0.0)?,
        }),
        _ => None,
    };
    let raw: Vec<u32> = match (draco, primitive.indices()) {
        (Some(d), _) => d.indices.clone(),
        (None, Some(a)) => accessor::read_indices(&a, views)?,
        (None, None) => (0..n as u32).collect(),
    };
    if let Some(bad) = raw.iter().find(|&&i| i as usize >= n) {
        return Err(format!("index {bad} is beyond its {n} vertices"));
    }
    let indices = triangle_list(mode, &raw);
    let mut targets = Vec::new();
    for (t, target) in primitive.morph_targets().enumerate() {
        let read = |a: Option<gltf::Accessor<'_>>| -> Result<Option<Vec<[f32; 3]>>, String> {
            let Some(a) = a else { return Ok(None) };
            let v = accessor::read_vectors::<3>(&a, views, 0.0)?;
            if v.len() != n {
                return Err(format!(
                    "morph target {t} has {} deltas for {n} vertices",
                    v.len()
                ));
            }
            Ok(Some(v))
        };
        targets.push(TargetDeltas {
            positions: read(target.positions())?.unwrap_or_else(|| vec![[0.0; 3]; n]),
            normals: read(target.normals())?,
        });
    }
    Ok(Some(Primitive {
        positions,
        normals,
        tangents,
        tex_coords,
        colours,
        indices,
        targets,
        material: primitive.material().index(),
        skin,
    }))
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

#[cfg(test)]
mod tests {
    use super::*;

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

    /// A skinned synthetic face whose mesh node and joint are moved as `edit` says.
    fn skinned(edit: impl FnOnce(&mut serde_json::Value)) -> Model {
        use crate::synthetic::{SyntheticFace, SyntheticMesh};
        let mut face = SyntheticFace::new(vec![SyntheticMesh::new("Head", &["jawOpen"])]);
        face.skinned = true;
        let mut json: serde_json::Value = serde_json::from_slice(&face.to_gltf()).unwrap();
        edit(&mut json);
        let bytes = serde_json::to_vec(&json).unwrap();
        crate::Face::from_slice_with(&bytes, |_| Err("no files".to_owned()))
            .unwrap()
            .model()
            .clone()
    }

    #[test]
    fn a_skinned_mesh_is_placed_by_its_joint_not_by_its_node() {
        let at = |model: &Model| model.instances[0].world[3];
        // At the bind pose (identity inverse bind, joint at the origin) it stays put,
        // whatever its own node says.
        let model =
            skinned(|json| json["nodes"][0]["translation"] = serde_json::json!([5.0, 0.0, 0.0]));
        assert_eq!(at(&model), [0.0, 0.0, 0.0, 1.0]);
        // The joint moved up 2: the mesh goes with it.
        let model = skinned(|json| {
            json["nodes"][0]["translation"] = serde_json::json!([5.0, 0.0, 0.0]);
            json["nodes"][1]["translation"] = serde_json::json!([0.0, 2.0, 0.0]);
        });
        assert_eq!(at(&model), [0.0, 2.0, 0.0, 1.0]);
        // An unskinned node keeps its own transform.
        let model = skinned(|json| {
            json["nodes"][0].as_object_mut().unwrap().remove("skin");
            json["nodes"][0]["translation"] = serde_json::json!([5.0, 0.0, 0.0]);
        });
        assert_eq!(at(&model), [5.0, 0.0, 0.0, 1.0]);
    }

    #[test]
    fn eye_bones_are_found_by_name_and_their_vertices_by_skin_weight() {
        use crate::eye_bones::EyeSide;
        // The joint is named as Ready Player Me names the left eye's bone.
        let model = skinned(|json| {
            json["nodes"][1]["name"] = serde_json::json!("LeftEye");
            json["nodes"][1]["translation"] = serde_json::json!([0.5, 1.5, 0.25]);
        });
        let eye = model.eye(EyeSide::Left).expect("the left eye bone");
        assert_eq!(
            (eye.name.as_str(), eye.pivot),
            ("LeftEye", [0.5, 1.5, 0.25])
        );
        assert!(model.eye(EyeSide::Right).is_none());
        let weights = model
            .eye_weights(&model.instances[0], &model.meshes[0][0])
            .expect("every vertex follows the eye");
        assert_eq!(weights, vec![[1.0, 0.0]; 3]);
        // A bone given as a matrix: its rotation is the matrix's, its scale dropped
        // (a quarter turn about +Y, scaled by 2).
        let model = skinned(|json| {
            json["nodes"][1]["name"] = serde_json::json!("LeftEye");
            json["nodes"][1]["matrix"] = serde_json::json!([
                0.0, 0.0, -2.0, 0.0, 0.0, 2.0, 0.0, 0.0, 2.0, 0.0, 0.0, 0.0, 1.0, 2.0, 3.0, 1.0
            ]);
        });
        let eye = model.eye(EyeSide::Left).unwrap();
        let s = std::f32::consts::FRAC_1_SQRT_2;
        for q in [eye.world_rotation, eye.rest_rotation] {
            assert!(
                q.iter()
                    .zip([0.0, s, 0.0, s])
                    .all(|(a, b)| (a - b).abs() < 1e-6),
                "{q:?}"
            );
        }
        assert_eq!(eye.pivot, [1.0, 2.0, 3.0]);
        // A joint with another name turns no eye.
        let model = skinned(|_| {});
        assert!(model.eyes.is_empty());
        assert_eq!(
            model.eye_weights(&model.instances[0], &model.meshes[0][0]),
            None
        );
    }

    #[test]
    fn matrices_multiply_column_major() {
        let mut translate = IDENTITY;
        translate[3] = [1.0, 2.0, 3.0, 1.0];
        let mut scale = IDENTITY;
        scale[0][0] = 2.0;
        let m = multiply(&translate, &scale);
        assert_eq!(m[0][0], 2.0);
        assert_eq!(m[3], [1.0, 2.0, 3.0, 1.0]);
    }
}
