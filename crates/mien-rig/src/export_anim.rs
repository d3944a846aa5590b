//! Animation-only glTF: the face reduced to what an engine needs to retarget a clip by
//! name, for exports of many lines that should not each carry the whole face again.
//!
//! The reduced face keeps every node (its name, children, transform and mesh) and every
//! mesh (its name, morph-target count, target names and default weights) at the same
//! indices, so a binding made for the face drives it unchanged; each mesh's geometry is
//! one triangle whose morph targets do not move it (all targets share one accessor of
//! zero displacements). Materials, textures, images, skins, cameras, animations and
//! extensions are left out. [`bake`](crate::bake) onto it writes a file of a few
//! kilobytes that holds the animation and the names it targets.

use serde_json::{Map, Value, json};

use crate::container;
use crate::error::LoadError;
use crate::face::Face;

/// The node fields the reduced face keeps.
const NODE_FIELDS: [&str; 7] = [
    "name",
    "children",
    "mesh",
    "translation",
    "rotation",
    "scale",
    "matrix",
];

/// `face` reduced to its node tree, mesh names and morph-target names, with one
/// triangle of geometry per mesh (see the module docs).
pub fn animation_only(face: &Face) -> Result<Face, LoadError> {
    let document = &face.document;
    let nodes: Vec<Value> = match document.get("nodes") {
        Some(Value::Array(nodes)) => nodes
            .iter()
            .map(|node| {
                let mut kept = Map::new();
                if let Value::Object(node) = node {
                    for field in NODE_FIELDS {
                        if let Some(v) = node.get(field) {
                            kept.insert(field.to_owned(), v.clone());
                        }
                    }
                }
                Value::Object(kept)
            })
            .collect(),
        _ => Vec::new(),
    };
    let meshes: Vec<Value> = face
        .meshes()
        .iter()
        .map(|mesh| {
            let mut primitive = json!({"attributes": {"POSITION": 0}});
            let mut reduced = Map::new();
            if let Some(name) = &mesh.name {
                reduced.insert("name".to_owned(), json!(name));
            }
            if mesh.target_count > 0 {
                primitive["targets"] =
                    Value::Array(vec![json!({"POSITION": 1}); mesh.target_count]);
                let weights = document
                    .get("meshes")
                    .and_then(|m| m.get(mesh.index))
                    .and_then(|m| m.get("weights"))
                    .filter(|w| w.as_array().is_some_and(|w| w.len() == mesh.target_count))
                    .cloned()
                    .unwrap_or_else(|| json!(vec![0.0; mesh.target_count]));
                reduced.insert("weights".to_owned(), weights);
            }
            reduced.insert("primitives".to_owned(), json!([primitive]));
            if mesh.target_names.len() == mesh.target_count && mesh.target_count > 0 {
                reduced.insert(
                    "extras".to_owned(),
                    json!({"targetNames": mesh.target_names}),
                );
            }
            Value::Object(reduced)
        })
        .collect();
    let triangle: [f32; 9] = [0.0, 0.0, 0.0, 0.01, 0.0, 0.0, 0.0, 0.01, 0.0];
    let mut bin = Vec::with_capacity(72);
    for v in triangle.iter().chain(&[0.0f32; 9]) {
        bin.extend_from_slice(&v.to_le_bytes());
    }
    let mut reduced = json!({
        "asset": {"version": "2.0", "generator": "mien (animation-only: the face's names, one triangle per mesh)"},
        "nodes": nodes,
        "meshes": meshes,
        "buffers": [{"byteLength": bin.len()}],
        "bufferViews": [
            {"buffer": 0, "byteOffset": 0, "byteLength": 36},
            {"buffer": 0, "byteOffset": 36, "byteLength": 36},
        ],
        "accessors": [
            {"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3",
             "min": [0.0, 0.0, 0.0], "max": [0.01, 0.01, 0.0]},
            {"bufferView": 1, "componentType": 5126, "count": 3, "type": "VEC3",
             "min": [0.0, 0.0, 0.0], "max": [0.0, 0.0, 0.0]},
        ],
    });
    for field in ["scene", "scenes"] {
        if let Some(v) = document.get(field) {
            reduced[field] = v.clone();
        }
    }
    let json = serde_json::to_vec(&reduced)
        .map_err(|e| LoadError::Invalid(format!("cannot write the reduced face: {e}")))?;
    Face::from_slice(&container::write_glb(&json, &bin))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::binding::RigBinding;
    use crate::synthetic::{SyntheticFace, SyntheticMesh};

    #[test]
    fn the_reduced_face_keeps_names_and_takes_the_same_binding() {
        let mut face = SyntheticFace::new(vec![
            SyntheticMesh::new("head", &["jawOpen", "mouthSmileLeft", "eyeBlinkLeft"]),
            SyntheticMesh::new("teeth", &["jawOpen"]),
        ]);
        face.skinned = true;
        let face = Face::from_slice(&face.to_glb()).unwrap();
        let binding = RigBinding::automatic(&face).unwrap();
        let reduced = animation_only(&face).unwrap();
        assert_eq!(reduced.meshes().len(), 2);
        assert_eq!(reduced.meshes()[0].name.as_deref(), Some("head"));
        assert_eq!(
            reduced.meshes()[0].target_names,
            face.meshes()[0].target_names
        );
        assert_eq!(reduced.skin_count(), 0);
        let names = |f: &Face| f.nodes().iter().map(|n| n.name.clone()).collect::<Vec<_>>();
        assert_eq!(names(&reduced), names(&face));
        let mut frame = mien_core::Frame::NEUTRAL;
        frame[mien_core::Channel::OpenCloseJaw] = -40.0;
        let full = crate::bake(
            &face,
            &binding,
            &[mien_core::Frame::NEUTRAL, frame],
            60.0,
            "a",
        )
        .unwrap();
        let small = crate::bake(
            &reduced,
            &binding,
            &[mien_core::Frame::NEUTRAL, frame],
            60.0,
            "a",
        )
        .unwrap();
        assert!(small.len() < full.len());
        let baked = Face::from_slice(&small).unwrap();
        assert_eq!(baked.animation_count(), 1);
    }
}
