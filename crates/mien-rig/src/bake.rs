//! Baking: frames turned into a glTF animation of morph-target weights, appended
//! to the source face, which is otherwise kept as it was.
//!
//! The output is one `.glb`: the source's JSON with every object kept, the
//! source's buffers merged into the BIN chunk (a `.glb`'s own BIN chunk stays at
//! offset 0, byte for byte), then a time accessor (with `min` and `max`) and one
//! weights accessor per driven mesh, and an animation whose `LINEAR` samplers
//! drive the `weights` of every node that shows a driven mesh, and, with
//! [`bake_with_eyes`], the `rotation` of the eye bones the gaze channels turn.

use mien_core::Frame;
use serde_json::{Map, Value, json};

use crate::eye_bones::{EyeBone, EyeTurn};
use crate::{BakeError, EyeRotations, Face, RigBinding, container};

/// The glTF component type of `f32` values.
const FLOAT: u32 = 5126;

/// Bakes `frames`, frame `i` at `t = i / fps` seconds, into a `.glb` of `face`
/// with an animation called `name`; the same inputs give the same bytes.
pub fn bake(
    face: &Face,
    binding: &RigBinding,
    frames: &[Frame],
    fps: f64,
    name: &str,
) -> Result<Vec<u8>, BakeError> {
    bake_with_eyes(face, binding, frames, fps, name, &[])
}

/// [`bake`], and `eyes`' bones turned by the frames' gaze channels: each a
/// `rotation` channel of its node, its rest rotation followed by the turn about
/// the face's axes (a viewer's skinning then turns the eye's vertices).
pub fn bake_with_eyes(
    face: &Face,
    binding: &RigBinding,
    frames: &[Frame],
    fps: f64,
    name: &str,
    eyes: &[EyeTurn],
) -> Result<Vec<u8>, BakeError> {
    if !(fps.is_finite() && fps > 0.0) {
        return Err(BakeError::FrameRate(fps));
    }
    if frames.is_empty() {
        return Err(BakeError::NoFrames);
    }
    if !binding.fits(face) {
        return Err(BakeError::ForeignBinding);
    }
    let times = frame_times(frames.len(), fps)?;
    let weights = sample(binding, frames);

    let mut document = face.document.clone();
    let mut bin = merge_buffers(face, &mut document);
    let mut views = embed_images(face, &mut document, &mut bin);

    let image_views = views.len();
    let mut accessors = Vec::new();
    let time_view = append_floats(&mut bin, &times);
    views.push(time_view);
    accessors.push(json!({
        "componentType": FLOAT,
        "count": times.len(),
        "type": "SCALAR",
        "min": [f64::from(times[0])],
        "max": [f64::from(times[times.len() - 1])],
    }));
    for mesh_weights in &weights {
        views.push(append_floats(&mut bin, mesh_weights));
        accessors.push(json!({
            "componentType": FLOAT,
            "count": mesh_weights.len(),
            "type": "SCALAR",
        }));
    }
    let turned: Vec<(usize, Vec<f32>)> = eyes
        .iter()
        .filter_map(|turn| {
            let bone = face.model().eye(turn.side)?;
            Some((bone.node, eye_rotations(bone, turn, frames)))
        })
        .collect();
    for (_, rotations) in &turned {
        views.push(append_floats(&mut bin, rotations));
        accessors.push(json!({
            "componentType": FLOAT,
            "count": rotations.len() / 4,
            "type": "VEC4",
        }));
    }
    if u32::try_from(bin.len()).is_err() {
        return Err(BakeError::TooLarge);
    }

    let view_base = array_len(&document, "bufferViews");
    let accessor_base = array_len(&document, "accessors");
    let views = views
        .into_iter()
        .map(|(offset, length)| json!({"buffer": 0, "byteOffset": offset, "byteLength": length}));
    push_all(&mut document, "bufferViews", views.collect());
    let accessors = accessors
        .into_iter()
        .enumerate()
        .map(|(view, mut accessor)| {
            accessor["bufferView"] = json!(view_base + image_views + view);
            accessor
        });
    push_all(&mut document, "accessors", accessors.collect());
    let mut samplers = Vec::new();
    let mut channels = Vec::new();
    for (i, (mesh, _)) in binding.driven_meshes().enumerate() {
        samplers.push(json!({
            "input": accessor_base,
            "output": accessor_base + 1 + i,
            "interpolation": "LINEAR",
        }));
        for node in &mesh.nodes {
            channels.push(json!({"sampler": i, "target": {"node": node, "path": "weights"}}));
        }
    }
    for (k, (node, _)) in turned.iter().enumerate() {
        samplers.push(json!({
            "input": accessor_base,
            "output": accessor_base + 1 + weights.len() + k,
            "interpolation": "LINEAR",
        }));
        channels.push(json!({
            "sampler": samplers.len() - 1,
            "target": {"node": node, "path": "rotation"},
        }));
    }
    let animation = json!({"name": name, "samplers": samplers, "channels": channels});
    push_all(&mut document, "animations", vec![animation]);
    set_buffer_length(&mut document, bin.len());

    let json = serde_json::to_vec(&Value::Object(document)).map_err(|_| BakeError::TooLarge)?;
    let glb = container::write_glb(&json, &bin);
    if u32::try_from(glb.len()).is_err() {
        return Err(BakeError::TooLarge);
    }
    Ok(glb)
}

/// `bone`'s rotation relative to its parent at every frame (`[x, y, z, w]` each):
/// its rest rotation, then the frame's `turn` in the world.
fn eye_rotations(bone: &EyeBone, turn: &EyeTurn, frames: &[Frame]) -> Vec<f32> {
    let mut out = Vec::with_capacity(frames.len() * 4);
    for frame in frames {
        let [yaw, pitch, _] = EyeRotations::of(frame).of_side(turn.side);
        out.extend(bone.turned(turn.world_rotation(yaw, pitch)));
    }
    out
}

/// The time of each frame at single precision, `i / fps`, strictly increasing.
pub(crate) fn frame_times(count: usize, fps: f64) -> Result<Vec<f32>, BakeError> {
    let times: Vec<f32> = (0..count).map(|i| (i as f64 / fps) as f32).collect();
    if let Some(i) = times
        .windows(2)
        .position(|w| w[1] <= w[0] || !w[1].is_finite())
    {
        return Err(BakeError::TimesCollide(i, i + 1));
    }
    Ok(times)
}

/// Every driven mesh's weights, frame after frame (`frames × targets` values each).
fn sample(binding: &RigBinding, frames: &[Frame]) -> Vec<Vec<f32>> {
    let meshes: Vec<(usize, usize)> = binding
        .driven_meshes()
        .map(|(mesh, offset)| (offset, mesh.targets.len()))
        .collect();
    let mut out: Vec<Vec<f32>> = meshes
        .iter()
        .map(|(_, n)| Vec::with_capacity(n * frames.len()))
        .collect();
    let mut buffer = vec![0.0f32; binding.weight_count()];
    for frame in frames {
        // The buffer has the binding's own length, so the step cannot refuse it.
        if binding.weights(frame, &mut buffer).is_ok() {
            for ((offset, n), mesh) in meshes.iter().zip(out.iter_mut()) {
                mesh.extend_from_slice(&buffer[*offset..offset + n]);
            }
        }
    }
    out
}

/// Whether buffer `index` of `document` is a meshopt fallback (a stand-in with
/// no bytes of its own: its views are decoded from their compressed streams).
fn is_fallback(document: &Map<String, Value>, index: usize) -> bool {
    let Some(extensions) = document
        .get("buffers")
        .and_then(|b| b.get(index))
        .and_then(|b| b.get("extensions"))
    else {
        return false;
    };
    crate::meshopt_view::MESHOPT_EXTENSIONS.iter().any(|name| {
        extensions.get(name).and_then(|e| e.get("fallback")) == Some(&Value::Bool(true))
    })
}

/// Merges every buffer of the source into one BIN buffer (buffer 0), moving the
/// buffer views that pointed elsewhere; meshopt fallback buffers stay buffers
/// of their own without bytes (buffers 1…). Returns the BIN bytes, 4-byte aligned.
fn merge_buffers(face: &Face, document: &mut Map<String, Value>) -> Vec<u8> {
    let mut bin = Vec::new();
    // Per source buffer: where it lands (buffer, offset).
    let mut placed = Vec::new();
    let mut fallbacks = Vec::new();
    for (index, data) in face.buffers.iter().enumerate() {
        // A .glb's BIN chunk holds real bytes, whatever its buffer says.
        let bin_chunk = index == 0 && face.format == crate::SourceFormat::Glb;
        if is_fallback(document, index) && !bin_chunk {
            fallbacks.push(index);
            placed.push((fallbacks.len(), 0));
            continue;
        }
        placed.push((0, bin.len()));
        bin.extend_from_slice(data);
        bin.resize(bin.len().next_multiple_of(4), 0);
    }
    let single_bin = face.buffers.len() == 1
        && document
            .get("buffers")
            .and_then(|b| b.get(0))
            .and_then(|b| b.get("uri"))
            .is_none();
    if !single_bin {
        let moved = |buffer: usize, offset: usize| {
            let (to, base) = placed.get(buffer).copied().unwrap_or((0, 0));
            (json!(to), json!(offset + base))
        };
        if let Some(Value::Array(views)) = document.get_mut("bufferViews") {
            for view in views.iter_mut() {
                let Value::Object(view) = view else { continue };
                let buffer = view.get("buffer").and_then(Value::as_u64).unwrap_or(0) as usize;
                let offset = view.get("byteOffset").and_then(Value::as_u64).unwrap_or(0) as usize;
                let (to, at) = moved(buffer, offset);
                view.insert("buffer".to_owned(), to);
                view.insert("byteOffset".to_owned(), at);
                // A meshopt stream names its own buffer: moved the same way.
                for name in crate::meshopt_view::MESHOPT_EXTENSIONS {
                    if let Some(Value::Object(ext)) =
                        view.get_mut("extensions").and_then(|e| e.get_mut(name))
                    {
                        let buffer =
                            ext.get("buffer").and_then(Value::as_u64).unwrap_or(0) as usize;
                        let offset =
                            ext.get("byteOffset").and_then(Value::as_u64).unwrap_or(0) as usize;
                        let (to, at) = moved(buffer, offset);
                        ext.insert("buffer".to_owned(), to);
                        ext.insert("byteOffset".to_owned(), at);
                    }
                }
            }
        }
        let source: Vec<Value> = document
            .get("buffers")
            .and_then(Value::as_array)
            .cloned()
            .unwrap_or_default();
        let mut first = match source
            .iter()
            .enumerate()
            .find(|(i, _)| !fallbacks.contains(i))
        {
            Some((_, Value::Object(b))) => b.clone(),
            _ => Map::new(),
        };
        first.remove("uri");
        first.remove("extensions");
        let mut buffers = vec![Value::Object(first)];
        for index in &fallbacks {
            let mut b = match source.get(*index) {
                Some(Value::Object(b)) => b.clone(),
                _ => Map::new(),
            };
            b.remove("uri");
            buffers.push(Value::Object(b));
        }
        document.insert("buffers".to_owned(), Value::Array(buffers));
    }
    bin
}

/// Appends the images the source kept in files to the BIN chunk, pointing each
/// image at its new buffer view; returns the views, to be appended in order.
fn embed_images(
    face: &Face,
    document: &mut Map<String, Value>,
    bin: &mut Vec<u8>,
) -> Vec<(usize, usize)> {
    let view_base = array_len(document, "bufferViews");
    let mut views = Vec::new();
    let Some(Value::Array(images)) = document.get_mut("images") else {
        return views;
    };
    for (index, mime, bytes) in &face.external_images {
        let Some(Value::Object(image)) = images.get_mut(*index) else {
            continue;
        };
        let offset = bin.len();
        bin.extend_from_slice(bytes);
        bin.resize(bin.len().next_multiple_of(4), 0);
        image.remove("uri");
        image.insert("bufferView".to_owned(), json!(view_base + views.len()));
        image.insert("mimeType".to_owned(), json!(mime));
        views.push((offset, bytes.len()));
    }
    views
}

/// Appends `values` as little-endian floats; returns the view's offset and length.
fn append_floats(bin: &mut Vec<u8>, values: &[f32]) -> (usize, usize) {
    let offset = bin.len();
    bin.reserve(values.len() * 4);
    for v in values {
        bin.extend_from_slice(&v.to_le_bytes());
    }
    (offset, values.len() * 4)
}

/// The length of the top-level array `field`, 0 where there is none.
fn array_len(document: &Map<String, Value>, field: &str) -> usize {
    document
        .get(field)
        .and_then(Value::as_array)
        .map_or(0, Vec::len)
}

/// Appends `items` to the top-level array `field`, creating it where there is
/// none (or where the source holds something else under that name).
fn push_all(document: &mut Map<String, Value>, field: &str, items: Vec<Value>) {
    let mut list = match document.remove(field) {
        Some(Value::Array(list)) => list,
        _ => Vec::new(),
    };
    list.extend(items);
    document.insert(field.to_owned(), Value::Array(list));
}

/// Sets buffer 0's `byteLength` to the BIN chunk's length.
fn set_buffer_length(document: &mut Map<String, Value>, length: usize) {
    let mut buffers = match document.remove("buffers") {
        Some(Value::Array(list)) => list,
        _ => Vec::new(),
    };
    match buffers.first_mut() {
        Some(Value::Object(first)) => {
            first.insert("byteLength".to_owned(), json!(length));
        }
        _ => buffers.insert(0, json!({"byteLength": length})),
    }
    document.insert("buffers".to_owned(), Value::Array(buffers));
}
