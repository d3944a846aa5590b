//! Synthetic faces: tiny glTF files with known morph targets, written from a
//! description, for tests, benchmarks and trying rig maps without an artist's face.
//!
//! Every mesh is one triangle; target `i` moves vertex `i % 3` by its delta.

use serde_json::{Value, json};

use crate::buffer_writer::BufferWriter;
use crate::container;

/// The 15 Oculus viseme targets as Ready Player Me and Oculus name them, in
/// viseme order: a synthetic mesh with these names speaks through its visemes.
pub const OCULUS_VISEME_TARGETS: [&str; 15] = [
    "viseme_sil",
    "viseme_PP",
    "viseme_FF",
    "viseme_TH",
    "viseme_DD",
    "viseme_kk",
    "viseme_CH",
    "viseme_SS",
    "viseme_nn",
    "viseme_RR",
    "viseme_aa",
    "viseme_E",
    "viseme_I",
    "viseme_O",
    "viseme_U",
];

/// One morph target of a synthetic mesh.
#[derive(Debug, Clone, PartialEq)]
pub struct SyntheticTarget {
    /// The target's name, written to `extras.targetNames`.
    pub name: String,
    /// The displacement of the vertex it moves.
    pub delta: [f32; 3],
}

/// One synthetic mesh: a named triangle with morph targets.
#[derive(Debug, Clone, PartialEq)]
pub struct SyntheticMesh {
    /// The mesh's name (its node has the same name).
    pub name: String,
    /// Its morph targets.
    pub targets: Vec<SyntheticTarget>,
    /// Whether the target names are written (`extras.targetNames`).
    pub named: bool,
}

impl SyntheticMesh {
    /// A mesh whose target `i` is called `names[i]` and moves its vertex by
    /// `(0, (i + 1) / 64, 0)`, a delta exact in binary.
    pub fn new(name: &str, names: &[&str]) -> SyntheticMesh {
        SyntheticMesh {
            name: name.to_owned(),
            targets: names
                .iter()
                .enumerate()
                .map(|(i, n)| SyntheticTarget {
                    name: (*n).to_owned(),
                    delta: [0.0, (i + 1) as f32 / 64.0, 0.0],
                })
                .collect(),
            named: true,
        }
    }
}

/// A synthetic face: meshes, each shown by one node, optionally skinned.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct SyntheticFace {
    /// The meshes, each with its own node under one scene.
    pub meshes: Vec<SyntheticMesh>,
    /// Extensions listed in `extensionsUsed` and `extensionsRequired`.
    pub required_extensions: Vec<String>,
    /// Whether the first mesh is skinned to one joint (to check skins survive).
    pub skinned: bool,
    /// The joint's name, where it is not `jaw_joint` (`LeftEye`: an eye bone).
    pub joint_name: Option<String>,
    /// An image the file refers to by this URI (a texture file beside it).
    pub image_uri: Option<String>,
    /// The document's root `extensions` object, if any (a VRM avatar's `VRMC_vrm`),
    /// each listed in `extensionsUsed`; meshes are numbered in order, and each mesh's
    /// node has the mesh's index.
    pub extensions: Option<Value>,
}

impl SyntheticFace {
    /// A face made of `meshes`.
    pub fn new(meshes: Vec<SyntheticMesh>) -> SyntheticFace {
        SyntheticFace {
            meshes,
            ..SyntheticFace::default()
        }
    }

    /// A face whose first mesh, `eye`, is skinned to a joint called `bone` (say
    /// `LeftEye`), beside a `head` mesh with a jaw.
    pub fn bone_eyed(eye: &str, bone: &str) -> SyntheticFace {
        SyntheticFace {
            skinned: true,
            joint_name: Some(bone.to_owned()),
            ..SyntheticFace::new(vec![
                SyntheticMesh::new(eye, &[]),
                SyntheticMesh::new("head", &["jawOpen"]),
            ])
        }
    }

    /// The index of the skin's joint node, when the face is skinned: after the
    /// meshes' nodes.
    pub fn joint_node(&self) -> Option<usize> {
        (self.skinned && !self.meshes.is_empty()).then_some(self.meshes.len())
    }

    /// The face as a `.glb`.
    pub fn to_glb(&self) -> Vec<u8> {
        let (document, bin) = self.document(None);
        container::write_glb(&json_bytes(&document), &bin)
    }

    /// The face as a `.gltf` whose buffer is a base64 data URI.
    pub fn to_gltf(&self) -> Vec<u8> {
        let (_, bin) = self.document(None);
        let uri = format!("data:application/octet-stream;base64,{}", base64(&bin));
        json_bytes(&self.document(Some(uri)).0)
    }

    /// The face as a `.gltf` whose buffer is the file `uri`; returns the JSON and
    /// the buffer's bytes.
    pub fn to_gltf_with_buffer_file(&self, uri: &str) -> (Vec<u8>, Vec<u8>) {
        let (document, bin) = self.document(Some(uri.to_owned()));
        (json_bytes(&document), bin)
    }

    /// The document and its buffer; `uri` names the buffer outside a `.glb`.
    fn document(&self, uri: Option<String>) -> (Value, Vec<u8>) {
        let mut w = BufferWriter::default();
        let mut meshes = Vec::new();
        let mut nodes = Vec::new();
        for (m, mesh) in self.meshes.iter().enumerate() {
            let x = m as f32;
            let positions = w.vec3s(&[[x, 0.0, 0.0], [x + 1.0, 0.0, 0.0], [x, 1.0, 0.0]], true);
            let targets: Vec<Value> = mesh
                .targets
                .iter()
                .enumerate()
                .map(|(i, t)| {
                    let mut deltas = [[0.0f32; 3]; 3];
                    deltas[i % 3] = t.delta;
                    json!({"POSITION": w.vec3s(&deltas, true)})
                })
                .collect();
            let mut attributes = json!({"POSITION": positions});
            if self.skinned && m == 0 {
                attributes["JOINTS_0"] = json!(w.raw(
                    &[0u8; 12],
                    json!({"componentType": 5121, "count": 3, "type": "VEC4"})
                ));
                let weights: Vec<u8> = [1.0f32, 0.0, 0.0, 0.0]
                    .repeat(3)
                    .iter()
                    .flat_map(|v| v.to_le_bytes())
                    .collect();
                attributes["WEIGHTS_0"] = json!(w.raw(
                    &weights,
                    json!({"componentType": 5126, "count": 3, "type": "VEC4"})
                ));
            }
            let mut primitive = json!({"attributes": attributes});
            if !targets.is_empty() {
                primitive["targets"] = Value::Array(targets);
            }
            let mut mesh_json = json!({"name": mesh.name, "primitives": [primitive]});
            if mesh.named && !mesh.targets.is_empty() {
                let names: Vec<&str> = mesh.targets.iter().map(|t| t.name.as_str()).collect();
                mesh_json["extras"] = json!({"targetNames": names});
            }
            meshes.push(mesh_json);
            let mut node = json!({"name": mesh.name, "mesh": m});
            if self.skinned && m == 0 {
                node["skin"] = json!(0);
            } else {
                node["translation"] = json!([0.0, 0.0, 0.1 * m as f64]);
            }
            nodes.push(node);
        }
        let mut document = json!({
            "asset": {"version": "2.0", "generator": "mien-rig synthetic face"},
            "scene": 0,
            "meshes": meshes,
        });
        let mut roots: Vec<usize> = (0..nodes.len()).collect();
        if self.skinned && !self.meshes.is_empty() {
            let identity: Vec<u8> = (0..16)
                .flat_map(|k| if k % 5 == 0 { 1.0f32 } else { 0.0 }.to_le_bytes())
                .collect();
            let matrices = w.raw(
                &identity,
                json!({"componentType": 5126, "count": 1, "type": "MAT4"}),
            );
            nodes.push(json!({"name": self.joint_name.as_deref().unwrap_or("jaw_joint")}));
            roots.push(nodes.len() - 1);
            document["skins"] =
                json!([{"joints": [nodes.len() - 1], "inverseBindMatrices": matrices}]);
        }
        let BufferWriter {
            bin,
            views,
            accessors,
        } = w;
        let mut buffer = json!({"byteLength": bin.len()});
        if let Some(uri) = uri {
            buffer["uri"] = json!(uri);
        }
        document["nodes"] = Value::Array(nodes);
        document["scenes"] = json!([{"nodes": roots}]);
        document["buffers"] = json!([buffer]);
        document["bufferViews"] = Value::Array(views);
        document["accessors"] = Value::Array(accessors);
        if let Some(uri) = &self.image_uri {
            document["images"] = json!([{"uri": uri}]);
        }
        let mut used = self.required_extensions.clone();
        if let Some(extensions) = &self.extensions {
            document["extensions"] = extensions.clone();
            if let Value::Object(map) = extensions {
                used.extend(map.keys().cloned());
            }
        }
        if !used.is_empty() {
            document["extensionsUsed"] = json!(used);
        }
        if !self.required_extensions.is_empty() {
            document["extensionsRequired"] = json!(self.required_extensions);
        }
        (document, bin)
    }
}

/// The compact JSON text of `value`.
fn json_bytes(value: &Value) -> Vec<u8> {
    value.to_string().into_bytes()
}

/// Standard base64 with padding.
fn base64(bytes: &[u8]) -> String {
    const DIGITS: &[u8; 64] = b"ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    let mut out = String::with_capacity(bytes.len().div_ceil(3) * 4);
    for group in bytes.chunks(3) {
        let word = group
            .iter()
            .enumerate()
            .fold(0u32, |w, (i, b)| w | u32::from(*b) << (16 - 8 * i));
        for i in 0..4 {
            if i <= group.len() {
                out.push(char::from(DIGITS[(word >> (18 - 6 * i)) as usize & 63]));
            } else {
                out.push('=');
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn base64_round_trips_through_the_loader_decoder() {
        for n in 0..8 {
            let bytes: Vec<u8> = (0..n).map(|i| (i * 37 + 5) as u8).collect();
            let uri = format!("data:;base64,{}", base64(&bytes));
            assert_eq!(container::decode_data_uri(&uri), Some(bytes));
        }
        assert_eq!(base64(b"Man"), "TWFu");
        assert_eq!(base64(b"Ma"), "TWE=");
    }
}
