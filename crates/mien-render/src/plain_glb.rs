//! The face as mien draws it, written back as a plain binary glTF, for a page (the
//! studio's) that shows it with a stock glTF loader: upright and in world space as the
//! renderer lays it out, every encoding decoded (meshopt, quantized attributes, KTX2
//! and Basis Universal), base colour textures as PNG with their transforms applied to
//! the texture coordinates, one mesh per primitive with its morph targets, in each
//! mesh's `extras.mien` where its weights come from, and the portrait camera of
//! `mien render` (a square image, from the front) as the file's camera. The page then
//! needs no decoders, and shows the face `mien render` draws and frames, not its own
//! reading of the file.

use mien_rig::material::{GLTF_LINEAR, GLTF_LINEAR_MIPMAP_LINEAR, GLTF_NEAREST};
use mien_rig::{BufferWriter, Face, RigBinding};
use serde_json::{Value, json};

use crate::RenderError;
use crate::camera::{Camera, Orbit};
use crate::geometry::{Blend, Geometry, Primitive, WeightSource};
use crate::image::Image;

/// `face` bound by `binding` as a plain `.glb` (see the module's documentation).
///
/// Each mesh's `extras.mien` is `{"offset": K, "count": N}` when its weights are the
/// binding's weight buffer from `K` on (targets past `N` rest at 0), else
/// `{"fixed": true}` (its `weights` hold them); a mesh with eyes its bones turn also
/// has `"gaze": {"first": F, "base": B}`: its targets from `F` on are the eyes' turns,
/// weighed by the weights from `B` on (after the binding's; see [`gaze_weights`](crate::gaze_weights)). Each material's `extras.mien` holds its
/// identity in the source (`id`: the drawing style inks where it changes), its
/// highlight (`shine`: shininess and strength, as the renderer shades it) and whether
/// it is drawn without lighting (`unlit`, with `KHR_materials_unlit`); the scene's
/// `extras.mien.silhouette_by_edges` says whether the drawing's edge pass draws the
/// silhouette against the background (see `Geometry::silhouette_by_edges`).
pub fn plain_glb(face: &Face, binding: &RigBinding) -> Result<Vec<u8>, RenderError> {
    let geometry = Geometry::from_face(face, binding)?;
    let mut out = BufferWriter::default();
    let mut images = Vec::new();
    let mut textures = Vec::new();
    let mut samplers = Vec::new();
    for texture in &geometry.textures {
        let picture = &texture.picture;
        let png = Image::from_rgba(picture.width, picture.height, picture.rgba.clone())
            .ok_or_else(|| RenderError::Png("a texture has the wrong size".to_owned()))?
            .to_png()?;
        let view = out.view(&png, None);
        images.push(json!({ "bufferView": view, "mimeType": "image/png" }));
        let sampler = &texture.sampler;
        samplers.push(json!({
            "magFilter": if sampler.nearest { GLTF_NEAREST } else { GLTF_LINEAR },
            "minFilter": GLTF_LINEAR_MIPMAP_LINEAR,
            "wrapS": sampler.wrap_s.gltf_code(),
            "wrapT": sampler.wrap_t.gltf_code(),
        }));
        textures.push(json!({ "source": images.len() - 1, "sampler": samplers.len() - 1 }));
    }
    let mut meshes = Vec::new();
    let mut materials = Vec::new();
    for primitive in &geometry.primitives {
        materials.push(material(primitive));
        let names = match primitive.weights {
            WeightSource::Binding { mesh, .. } => face
                .meshes()
                .iter()
                .find(|m| m.index == mesh)
                .map(|m| m.target_names.clone())
                .unwrap_or_default(),
            WeightSource::Fixed(_) => Vec::new(),
        };
        meshes.push(mesh(&mut out, primitive, materials.len() - 1, &names));
    }
    let mut nodes: Vec<Value> = (0..meshes.len()).map(|i| json!({ "mesh": i })).collect();
    // glTF cameras look along their node's -Z with +Y up: the front portrait's view.
    let portrait = Camera::framing(
        &geometry.portrait_bounds(),
        &geometry.scene_bounds,
        1.0,
        &Orbit::FRONT,
    );
    nodes.push(json!({ "name": "portrait", "camera": 0, "translation": portrait.eye }));
    let mut document = json!({
        "asset": {
            "version": "2.0",
            "generator": concat!("mien ", env!("CARGO_PKG_VERSION"), " (the face as mien draws it)"),
        },
        "scene": 0,
        "scenes": [{
            "nodes": (0..nodes.len()).collect::<Vec<_>>(),
            "extras": { "mien": { "silhouette_by_edges": geometry.silhouette_by_edges } },
        }],
        "nodes": nodes,
        "cameras": [{
            "type": "perspective",
            "perspective": {
                "yfov": portrait.fov_y,
                "aspectRatio": 1.0,
                "znear": portrait.near,
                "zfar": portrait.far,
            },
        }],
        "meshes": meshes,
        "materials": materials,
        "accessors": out.accessors,
        "bufferViews": out.views,
        "buffers": [{ "byteLength": out.bin.len() }],
    });
    if geometry.primitives.iter().any(|p| p.material.unlit) {
        document["extensionsUsed"] = json!(["KHR_materials_unlit"]);
    }
    if !images.is_empty() {
        document["images"] = Value::Array(images);
        document["textures"] = Value::Array(textures);
        document["samplers"] = Value::Array(samplers);
    }
    // A JSON value always prints.
    Ok(mien_rig::write_glb(
        document.to_string().as_bytes(),
        &out.bin,
    ))
}

/// The glTF material of `primitive`.
fn material(primitive: &Primitive) -> Value {
    let m = &primitive.material;
    let mut pbr = json!({
        "baseColorFactor": m.base_colour,
        "metallicFactor": 0.0,
        "roughnessFactor": m.roughness,
    });
    if let Some(texture) = m.texture {
        pbr["baseColorTexture"] = json!({ "index": texture });
    }
    let mut material = json!({
        "pbrMetallicRoughness": pbr,
        "doubleSided": m.double_sided,
        "extras": { "mien": { "id": m.id, "shine": m.shine(), "unlit": m.unlit } },
    });
    if m.unlit {
        material["extensions"] = json!({ "KHR_materials_unlit": {} });
    }
    match m.blend {
        Blend::Opaque => {}
        Blend::Mask(cutoff) => {
            material["alphaMode"] = json!("MASK");
            material["alphaCutoff"] = json!(cutoff);
        }
        Blend::Transparent => material["alphaMode"] = json!("BLEND"),
    }
    material
}

/// The glTF mesh of `primitive` with its targets' `names` (where the source names them),
/// its data appended to `out`.
fn mesh(out: &mut BufferWriter, primitive: &Primitive, material: usize, names: &[String]) -> Value {
    let mut attributes = json!({
        "POSITION": out.vec3s(&primitive.positions, true),
        "NORMAL": out.vec3s(&primitive.normals, false),
        "TEXCOORD_0": out.floats(primitive.uvs.as_flattened(), "VEC2"),
    });
    if primitive.colours.iter().any(|c| *c != [1.0; 4]) {
        attributes["COLOR_0"] = out.floats(primitive.colours.as_flattened(), "VEC4").into();
    }
    let targets: Vec<Value> = primitive
        .position_deltas
        .iter()
        .zip(&primitive.normal_deltas)
        .map(|(dp, dn)| json!({ "POSITION": out.vec3s(dp, true), "NORMAL": out.vec3s(dn, false) }))
        .collect();
    let indices = out.indices(&primitive.indices);
    let mut primitive_json = json!({
        "attributes": attributes,
        "indices": indices,
        "material": material,
        "mode": 4,
    });
    // The source's own targets come first; the eyes' turns, if any, after them.
    let own = primitive.gaze.map_or(targets.len(), |(first, _)| first);
    let (weights, mut source) = match &primitive.weights {
        WeightSource::Binding { offset, .. } => (
            vec![0.0; targets.len()],
            json!({ "offset": offset, "count": own }),
        ),
        WeightSource::Fixed(fixed) => {
            let mut weights = fixed.clone();
            weights.resize(own, 0.0);
            weights.resize(targets.len(), 0.0);
            (weights, json!({ "fixed": true }))
        }
    };
    if let Some((first, base)) = primitive.gaze {
        source["gaze"] = json!({ "first": first, "base": base });
    }
    let mut mesh = json!({ "extras": { "mien": source } });
    if !names.is_empty() && names.len() == targets.len() {
        mesh["extras"]["targetNames"] = json!(names);
    }
    if !targets.is_empty() {
        primitive_json["targets"] = Value::Array(targets);
        mesh["weights"] = json!(weights);
    }
    mesh["primitives"] = json!([primitive_json]);
    mesh
}

#[cfg(test)]
mod tests {
    use super::*;

    fn shipped() -> (Face, RigBinding) {
        let bytes = std::fs::read(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/../../assets/faces/head.glb"
        ))
        .unwrap();
        let face = Face::from_slice(&bytes).unwrap();
        let binding = RigBinding::automatic(&face).unwrap();
        (face, binding)
    }

    #[test]
    fn the_plain_face_reads_back_as_the_same_geometry_and_weight_layout() {
        let (face, binding) = shipped();
        let glb = plain_glb(&face, &binding).unwrap();
        assert_eq!(plain_glb(&face, &binding).unwrap(), glb, "deterministic");
        let plain = Face::from_slice(&glb).unwrap();
        let length = u32::from_le_bytes(glb[12..16].try_into().unwrap()) as usize;
        let document: Value = serde_json::from_slice(&glb[20..20 + length]).unwrap();
        let original = Geometry::from_face(&face, &binding).unwrap();
        let mut driven_targets = 0;
        for (k, p) in original.primitives.iter().enumerate() {
            let mesh = &document["meshes"][k];
            match &p.weights {
                WeightSource::Binding { offset, .. } => {
                    assert_eq!(mesh["extras"]["mien"]["offset"], json!(offset));
                    driven_targets += p.target_count();
                }
                WeightSource::Fixed(_) => assert_eq!(mesh["extras"]["mien"]["fixed"], json!(true)),
            }
        }
        assert!(driven_targets > 0);
        // The portrait camera of `mien render`, from the front of a square image.
        let portrait = Camera::framing(
            &original.portrait_bounds(),
            &original.scene_bounds,
            1.0,
            &Orbit::FRONT,
        );
        let node = document["nodes"]
            .as_array()
            .unwrap()
            .last()
            .unwrap()
            .clone();
        assert_eq!(node["camera"], json!(0));
        assert_eq!(node["translation"], json!(portrait.eye));
        assert_eq!(
            document["cameras"][0]["perspective"]["znear"],
            json!(portrait.near)
        );
        // Read back by mien: the same vertices, already upright and in world space.
        let plain_binding = RigBinding::automatic(&plain).unwrap();
        let again = Geometry::from_face(&plain, &plain_binding).unwrap();
        assert_eq!(again.primitives.len(), original.primitives.len());
        for (a, b) in again.primitives.iter().zip(&original.primitives) {
            assert_eq!(a.indices, b.indices);
            assert_eq!(a.target_count(), b.target_count());
            for (p, q) in a.positions.iter().zip(&b.positions) {
                for k in 0..3 {
                    assert!((p[k] - q[k]).abs() < 1e-5, "{p:?} {q:?}");
                }
            }
        }
    }

    #[test]
    fn eyes_their_bones_turn_keep_their_weights_after_the_bindings() {
        use mien_rig::synthetic::SyntheticFace;
        let synthetic = SyntheticFace::bone_eyed("EyeLeft", "LeftEye");
        let face = Face::from_slice(&synthetic.to_glb()).unwrap();
        let binding = RigBinding::automatic(&face).unwrap();
        let glb = plain_glb(&face, &binding).unwrap();
        let length = u32::from_le_bytes(glb[12..16].try_into().unwrap()) as usize;
        let document: Value = serde_json::from_slice(&glb[20..20 + length]).unwrap();
        // The eye's mesh: no targets of its own, then the eyes' four turns each.
        let eye = &document["meshes"][0];
        assert_eq!(
            eye["extras"]["mien"],
            json!({"fixed": true, "gaze": {"first": 0, "base": binding.weight_count()}})
        );
        assert_eq!(eye["primitives"][0]["targets"].as_array().unwrap().len(), 8);
        // The head's slice of the weights is its own target alone.
        let head = &document["meshes"][1];
        assert_eq!(head["extras"]["mien"], json!({"offset": 0, "count": 1}));
        let mut frame = mien_core::Frame::NEUTRAL;
        frame[mien_core::Channel::YawEyeballLeft] = -40.0;
        assert_eq!(
            crate::gaze_weights(&binding, &frame),
            Some([0.0, 0.4, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0])
        );
    }
}
