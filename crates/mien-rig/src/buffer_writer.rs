//! Writing a glTF document's binary data: one buffer (a `.glb`'s BIN chunk) with its
//! buffer views and accessors, grown as the document is built (synthetic faces, the
//! plain face the studio's page loads).

use serde_json::{Value, json};

/// `ARRAY_BUFFER`: a view of vertex attributes.
pub const ARRAY_BUFFER: u32 = 34962;
/// `ELEMENT_ARRAY_BUFFER`: a view of indices.
pub const ELEMENT_ARRAY_BUFFER: u32 = 34963;

/// A buffer's bytes, views and accessors as they grow.
#[derive(Debug, Default)]
pub struct BufferWriter {
    /// The buffer's bytes.
    pub bin: Vec<u8>,
    /// The buffer views (`bufferViews`).
    pub views: Vec<Value>,
    /// The accessors.
    pub accessors: Vec<Value>,
}

impl BufferWriter {
    /// Appends `bytes` at a 4-byte boundary as a buffer view (for `target`, where it
    /// has one); returns its index.
    pub fn view(&mut self, bytes: &[u8], target: Option<u32>) -> usize {
        self.bin.resize(self.bin.len().next_multiple_of(4), 0);
        let mut view =
            json!({ "buffer": 0, "byteOffset": self.bin.len(), "byteLength": bytes.len() });
        if let Some(target) = target {
            view["target"] = json!(target);
        }
        self.bin.extend_from_slice(bytes);
        self.views.push(view);
        self.views.len() - 1
    }

    /// Appends the accessor `accessor` (which names its view); returns its index.
    pub fn accessor(&mut self, accessor: Value) -> usize {
        self.accessors.push(accessor);
        self.accessors.len() - 1
    }

    /// Appends `bytes` as a view with no target and the accessor `accessor` on it;
    /// returns the accessor's index.
    pub fn raw(&mut self, bytes: &[u8], mut accessor: Value) -> usize {
        accessor["bufferView"] = json!(self.view(bytes, None));
        self.accessor(accessor)
    }

    /// Appends float vertex attributes of `kind` (`VEC2`, `VEC3`, `VEC4`); returns
    /// the accessor's index.
    pub fn floats(&mut self, values: &[f32], kind: &str) -> usize {
        let width = match kind {
            "SCALAR" => 1,
            "VEC2" => 2,
            "VEC3" => 3,
            _ => 4,
        };
        let bytes: Vec<u8> = values.iter().flat_map(|v| v.to_le_bytes()).collect();
        let view = self.view(&bytes, Some(ARRAY_BUFFER));
        self.accessor(json!({
            "bufferView": view,
            "componentType": 5126,
            "count": values.len() / width,
            "type": kind,
        }))
    }

    /// Appends float `VEC3`s, with their `min` and `max` where `bounded` (glTF asks
    /// them of positions); returns the accessor's index.
    pub fn vec3s(&mut self, values: &[[f32; 3]], bounded: bool) -> usize {
        let index = self.floats(values.as_flattened(), "VEC3");
        if bounded && !values.is_empty() {
            let mut min = [f32::INFINITY; 3];
            let mut max = [f32::NEG_INFINITY; 3];
            for v in values {
                for k in 0..3 {
                    min[k] = min[k].min(v[k]);
                    max[k] = max[k].max(v[k]);
                }
            }
            self.accessors[index]["min"] = json!(min);
            self.accessors[index]["max"] = json!(max);
        }
        index
    }

    /// Appends triangle indices; returns the accessor's index.
    pub fn indices(&mut self, indices: &[u32]) -> usize {
        let bytes: Vec<u8> = indices.iter().flat_map(|i| i.to_le_bytes()).collect();
        let view = self.view(&bytes, Some(ELEMENT_ARRAY_BUFFER));
        self.accessor(json!({
            "bufferView": view,
            "componentType": 5125,
            "count": indices.len(),
            "type": "SCALAR",
        }))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn views_are_aligned_and_positions_bounded() {
        let mut w = BufferWriter::default();
        let joints = w.raw(
            &[1, 2, 3],
            json!({ "componentType": 5121, "count": 3, "type": "SCALAR" }),
        );
        let positions = w.vec3s(&[[0.0, 1.0, -2.0], [3.0, -1.0, 0.5]], true);
        let indices = w.indices(&[0, 1, 0]);
        assert_eq!((joints, positions, indices), (0, 1, 2));
        assert_eq!(w.views[1]["byteOffset"], json!(4), "aligned to 4 bytes");
        assert_eq!(w.views[1]["target"], json!(ARRAY_BUFFER));
        assert!(w.views[0].get("target").is_none());
        assert_eq!(w.accessors[1]["min"], json!([0.0, -1.0, -2.0]));
        assert_eq!(w.accessors[1]["max"], json!([3.0, 1.0, 0.5]));
        assert_eq!(w.accessors[1]["count"], json!(2));
        assert_eq!(w.bin.len(), 4 + 24 + 12);
    }
}
