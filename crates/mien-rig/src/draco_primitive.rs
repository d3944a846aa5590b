//! Primitives compressed with `KHR_draco_mesh_compression`: the extension's
//! buffer view decoded by the `draco-core` crate into the attributes it names
//! and the triangles, which stand in for the accessors the extension covers
//! (their `bufferView` is absent). Morph targets are never compressed by the
//! extension; they stay plain accessors in the decoded vertex order, which
//! encoders keep for primitives that have them.

use std::collections::BTreeMap;

use draco_core::{DataType, DecoderBuffer, FaceIndex, Mesh, MeshDecoder};
use serde_json::Value;

use crate::accessor::ViewBytes;

/// The extension's name.
pub(crate) const DRACO_EXTENSION: &str = "KHR_draco_mesh_compression";

/// One decoded attribute: its components per vertex, their values vertex after
/// vertex (widened to floats) and the type they were stored as.
struct Channel {
    components: usize,
    values: Vec<f32>,
    data_type: DataType,
}

/// A decoded primitive: its attributes by glTF semantic (`POSITION`,
/// `TEXCOORD_0`, …) and its triangles' vertex indices.
pub(crate) struct DracoPrimitive {
    channels: BTreeMap<String, Channel>,
    /// Three vertex indices per triangle.
    pub indices: Vec<u32>,
    /// The number of vertices.
    pub vertex_count: usize,
}

impl DracoPrimitive {
    /// The attribute `semantic` as `N`-component vectors (fewer components are
    /// padded with `pad`, more are an error), integers scaled to 0..1 or −1..1
    /// where the accessor says `normalized`; `None` where the stream lacks it.
    pub(crate) fn vectors<const N: usize>(
        &self,
        semantic: &str,
        normalized: bool,
        pad: f32,
    ) -> Option<Result<Vec<[f32; N]>, String>> {
        let channel = self.channels.get(semantic)?;
        if channel.components > N {
            return Some(Err(format!(
                "its Draco {semantic} has {} components where {N} were expected",
                channel.components
            )));
        }
        let scale = if normalized {
            match channel.data_type {
                DataType::Uint8 => Some((255.0, 0.0)),
                DataType::Uint16 => Some((65535.0, 0.0)),
                DataType::Int8 => Some((127.0, -1.0)),
                DataType::Int16 => Some((32767.0, -1.0)),
                _ => None,
            }
        } else {
            None
        };
        let out = channel
            .values
            .chunks_exact(channel.components.max(1))
            .map(|v| {
                std::array::from_fn(|k| match (v.get(k), scale) {
                    (Some(&x), Some((max, floor))) => (x / max).max(floor),
                    (Some(&x), None) => x,
                    (None, _) => pad,
                })
            })
            .collect();
        Some(Ok(out))
    }
}

/// The primitive's `KHR_draco_mesh_compression` object in the document's JSON,
/// if it has one.
pub(crate) fn extension_of(
    document: &serde_json::Map<String, Value>,
    mesh: usize,
    primitive: usize,
) -> Option<&Value> {
    document
        .get("meshes")?
        .get(mesh)?
        .get("primitives")?
        .get(primitive)?
        .get("extensions")?
        .get(DRACO_EXTENSION)
}

/// Decodes the Draco stream `extension` names (its `bufferView`, and its
/// `attributes`: each glTF semantic's Draco attribute id).
pub(crate) fn decode(extension: &Value, views: &ViewBytes<'_>) -> Result<DracoPrimitive, String> {
    let view = extension
        .get("bufferView")
        .and_then(Value::as_u64)
        .ok_or_else(|| format!("its {DRACO_EXTENSION} names no bufferView"))?;
    let wanted: Vec<(String, u32)> = match extension.get("attributes") {
        Some(Value::Object(map)) => map
            .iter()
            .map(|(semantic, id)| {
                id.as_u64()
                    .and_then(|id| u32::try_from(id).ok())
                    .map(|id| (semantic.clone(), id))
                    .ok_or_else(|| {
                        format!("its {DRACO_EXTENSION} attribute {semantic} is no attribute id")
                    })
            })
            .collect::<Result<_, _>>()?,
        _ => return Err(format!("its {DRACO_EXTENSION} names no attributes")),
    };
    let (bytes, _) = views.get(view as usize)?;
    // A malformed stream must be an error, never the end of the process: the
    // decoder is another project's code, so a panic in it is caught here too.
    let mesh = std::panic::catch_unwind(|| {
        let mut buffer = DecoderBuffer::new(bytes);
        let mut mesh = Mesh::new();
        MeshDecoder::new()
            .decode(&mut buffer, &mut mesh)
            .map(|_| mesh)
            .map_err(|e| e.to_string())
    })
    .unwrap_or_else(|_| Err("the decoder failed on it".to_owned()))
    .map_err(|e| format!("its Draco stream (buffer view {view}) cannot be decoded: {e}"))?;
    let vertex_count = mesh.num_points();
    let mut channels = BTreeMap::new();
    for (semantic, id) in wanted {
        let attribute = (0..mesh.num_attributes())
            .map(|i| mesh.attribute(i))
            .find(|a| a.unique_id() == id)
            .ok_or_else(|| {
                format!("its Draco stream has no attribute {id}, which {semantic} names")
            })?;
        let components = usize::from(attribute.num_components());
        channels.insert(
            semantic,
            Channel {
                components,
                values: attribute.read_f32s(vertex_count, components),
                data_type: attribute.data_type(),
            },
        );
    }
    let mut indices = Vec::with_capacity(mesh.num_faces() * 3);
    for f in 0..mesh.num_faces() {
        let face = mesh.face(FaceIndex(f as u32));
        indices.extend(face.iter().map(|p| p.0));
    }
    Ok(DracoPrimitive {
        channels,
        indices,
        vertex_count,
    })
}
