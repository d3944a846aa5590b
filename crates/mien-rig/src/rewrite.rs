//! A loaded face written again as glTF in the encodings web-delivered faces
//! use — quantized attributes (`KHR_mesh_quantization`), meshopt-compressed
//! buffer views (`EXT_meshopt_compression`, encoded with the `meshopt` crate),
//! sparse morph targets — turned to another up axis, textured, or declared a VRM
//! avatar with its own target names: real faces for testing every path of the
//! reader and the renderer.

use std::collections::BTreeMap;

use serde_json::{Value, json};

use crate::Face;
use crate::buffer_writer::{ARRAY_BUFFER, BufferWriter, ELEMENT_ARRAY_BUFFER};
use crate::container;
use crate::material::{AlphaMode, GLTF_LINEAR, GLTF_LINEAR_MIPMAP_LINEAR};
use crate::target_name::key;

/// How [`rewrite`] writes the face.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Rewrite {
    /// Positions and deltas as normalised shorts, normals as normalised bytes,
    /// with a node transform that restores their size (`KHR_mesh_quantization`).
    pub quantize: bool,
    /// Every vertex and index view compressed with meshopt (`EXT_meshopt_compression`).
    pub meshopt: bool,
    /// Morph targets as sparse accessors (only the vertices they move).
    pub sparse: bool,
    /// Turn the vertices so that the face's up is −Z and it looks along +Y,
    /// with no node rotation to undo it.
    pub minus_z_up: bool,
    /// An image for the first material's base colour texture, mapped by a
    /// planar projection from the front (the image's top at the top of the
    /// head): a PNG, a KTX2 with Basis Universal data or a WebP (then the texture
    /// names it through `KHR_texture_basisu` or `EXT_texture_webp`, as web faces do).
    pub texture: Option<Vec<u8>>,
    /// The first material's alpha mode instead of its own (with `texture`,
    /// whose alpha then masks or blends the surface).
    pub alpha_mode: Option<AlphaMode>,
    /// A PNG for the first material's normal map, mapped like `texture`
    /// (which it needs).
    pub normal_png: Option<Vec<u8>>,
    /// Declare the face a VRM 1.0 avatar whose targets have names no shipped map
    /// knows: every target renamed `Shape_<mesh>_<index>`, the VRM presets bound to
    /// the targets whose ARKit names mean them ([`VRM_FROM_ARKIT`]), and the bones
    /// VRM requires of a humanoid as a skeleton the face is not skinned to.
    pub vrm: bool,
    /// Every material two-sided (as hair cards, lashes and cloth are).
    pub double_sided: bool,
    /// No materials: every primitive drawn with glTF's default material.
    pub without_materials: bool,
    /// Every material drawn without lighting (`KHR_materials_unlit`, as toon and VRM
    /// avatars' materials are).
    pub unlit: bool,
}

/// The VRM presets a rewritten face declares with [`Rewrite::vrm`], each bound to
/// the targets of these ARKit names (at weight 1, on every mesh that has them).
pub const VRM_FROM_ARKIT: &[(&str, &[&str])] = &[
    (
        "happy",
        &[
            "mouthSmileLeft",
            "mouthSmileRight",
            "cheekSquintLeft",
            "cheekSquintRight",
        ],
    ),
    ("sad", &["browInnerUp", "mouthFrownLeft", "mouthFrownRight"]),
    ("angry", &["browDownLeft", "browDownRight"]),
    (
        "surprised",
        &[
            "browOuterUpLeft",
            "browOuterUpRight",
            "eyeWideLeft",
            "eyeWideRight",
        ],
    ),
    ("aa", &["jawOpen"]),
    ("oh", &["mouthFunnel"]),
    ("ou", &["mouthPucker"]),
    ("ih", &["mouthStretchLeft", "mouthStretchRight"]),
    ("blinkLeft", &["eyeBlinkLeft"]),
    ("blinkRight", &["eyeBlinkRight"]),
];

/// The BIN chunk being written and the JSON lists that describe it: mien's buffer
/// writer, with views meshopt-compressed where asked.
#[derive(Default)]
struct Writer {
    out: BufferWriter,
    meshopt: bool,
}

impl Writer {
    /// Appends a view of `data` (elements of `stride` bytes, `count` of them;
    /// `encoded` its meshopt stream where compressed) and returns its index.
    fn view(
        &mut self,
        data: &[u8],
        stride: usize,
        target: Option<u32>,
        encoded: Option<(Vec<u8>, &str)>,
    ) -> usize {
        let index = match encoded.filter(|_| self.meshopt) {
            Some((stream, mode)) => {
                let bin = &mut self.out.bin;
                bin.resize(bin.len().next_multiple_of(4), 0);
                let offset = bin.len();
                bin.extend_from_slice(&stream);
                // The fallback buffer (1) holds nothing: readers decode the stream.
                let mut view = json!({"buffer": 1, "byteOffset": 0, "byteLength": data.len()});
                view["extensions"] = json!({"EXT_meshopt_compression": {
                    "buffer": 0, "byteOffset": offset, "byteLength": stream.len(),
                    "byteStride": stride, "count": data.len() / stride, "mode": mode
                }});
                if let Some(t) = target {
                    view["target"] = json!(t);
                }
                self.out.views.push(view);
                self.out.views.len() - 1
            }
            None => self.out.view(data, target),
        };
        if target == Some(ARRAY_BUFFER) {
            self.out.views[index]["byteStride"] = json!(stride);
        }
        index
    }

    fn accessor(&mut self, accessor: Value) -> usize {
        self.out.accessor(accessor)
    }

    /// Vertex vectors: floats, or normalised shorts/bytes; returns the accessor.
    fn vectors(&mut self, values: &[[f32; 3]], kind: Quant, min_max: bool) -> usize {
        let (bytes, stride, component, normalized) = encode_vectors(values, kind);
        let stream = match kind {
            Quant::Float => meshopt::encode_vertex_buffer(values).ok(),
            Quant::Short => meshopt::encode_vertex_buffer(&as_shorts(&bytes)).ok(),
            Quant::Byte => meshopt::encode_vertex_buffer(&as_bytes4(&bytes)).ok(),
        };
        let view = self.view(
            &bytes,
            stride,
            Some(ARRAY_BUFFER),
            stream.map(|s| (s, "ATTRIBUTES")),
        );
        let mut accessor = json!({
            "bufferView": view, "componentType": component, "count": values.len(), "type": "VEC3"
        });
        if normalized {
            accessor["normalized"] = json!(true);
        }
        if min_max {
            let (lo, hi) = stored_bounds(&bytes, stride, kind);
            accessor["min"] = json!(lo);
            accessor["max"] = json!(hi);
        }
        self.accessor(accessor)
    }
}

/// How a vector attribute is stored.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Quant {
    Float,
    /// Normalised `i16`, padded to 8 bytes.
    Short,
    /// Normalised `i8`, padded to 4 bytes.
    Byte,
}

impl Quant {
    /// The bytes one element takes in a vertex view.
    fn stride(self) -> usize {
        match self {
            Quant::Float => 12,
            Quant::Short => 8,
            Quant::Byte => 4,
        }
    }
}

/// The bytes, stride, component type and normalisation of `values` stored as `kind`.
fn encode_vectors(values: &[[f32; 3]], kind: Quant) -> (Vec<u8>, usize, u32, bool) {
    let mut out = Vec::new();
    match kind {
        Quant::Float => {
            for v in values {
                for c in v {
                    out.extend_from_slice(&c.to_le_bytes());
                }
            }
            (out, 12, 5126, false)
        }
        Quant::Short => {
            for v in values {
                for c in v {
                    out.extend_from_slice(
                        &((c.clamp(-1.0, 1.0) * 32767.0).round() as i16).to_le_bytes(),
                    );
                }
                out.extend_from_slice(&[0, 0]);
            }
            (out, 8, 5122, true)
        }
        Quant::Byte => {
            for v in values {
                for c in v {
                    out.push((c.clamp(-1.0, 1.0) * 127.0).round() as i8 as u8);
                }
                out.push(0);
            }
            (out, 4, 5120, true)
        }
    }
}

fn as_shorts(bytes: &[u8]) -> Vec<[i16; 4]> {
    bytes
        .chunks_exact(8)
        .map(|c| [0, 1, 2, 3].map(|k| i16::from_le_bytes([c[2 * k], c[2 * k + 1]])))
        .collect()
}

fn as_bytes4(bytes: &[u8]) -> Vec<[u8; 4]> {
    bytes
        .chunks_exact(4)
        .map(|c| [c[0], c[1], c[2], c[3]])
        .collect()
}

/// The per-component minimum and maximum of the stored values, as glTF's
/// `min` and `max` give them (integer components as the integers stored).
fn stored_bounds(bytes: &[u8], stride: usize, kind: Quant) -> ([f32; 3], [f32; 3]) {
    let mut lo = [f32::INFINITY; 3];
    let mut hi = [f32::NEG_INFINITY; 3];
    for e in bytes.chunks_exact(stride) {
        for k in 0..3 {
            let v = match kind {
                Quant::Float => {
                    f32::from_le_bytes([e[4 * k], e[4 * k + 1], e[4 * k + 2], e[4 * k + 3]])
                }
                Quant::Short => f32::from(i16::from_le_bytes([e[2 * k], e[2 * k + 1]])),
                Quant::Byte => f32::from(e[k] as i8),
            };
            lo[k] = lo[k].min(v);
            hi[k] = hi[k].max(v);
        }
    }
    (lo, hi)
}

/// `v` turned so that +Y goes to −Z and +Z to +Y (when `turn`).
fn turned(v: [f32; 3], turn: bool) -> [f32; 3] {
    if turn { [v[0], v[2], -v[1]] } else { v }
}

/// Writes `face` again as a `.glb` as `options` say: one node per mesh (node
/// transforms baked into the vertices), its materials' factors and modes, its
/// target names.
pub fn rewrite(face: &Face, options: &Rewrite) -> Vec<u8> {
    let model = face.model();
    let mut w = Writer {
        meshopt: options.meshopt,
        ..Writer::default()
    };
    let mut meshes = Vec::new();
    let mut nodes = Vec::new();
    let mut vrm_binds: BTreeMap<&str, Vec<Value>> = BTreeMap::new();
    for instance in &model.instances {
        let Some(source) = model.meshes.get(instance.mesh) else {
            continue;
        };
        let m = &instance.world;
        let place = |p: [f32; 3], w: f32| -> [f32; 3] {
            let v =
                [0, 1, 2].map(|r| m[0][r] * p[0] + m[1][r] * p[1] + m[2][r] * p[2] + m[3][r] * w);
            turned(v, options.minus_z_up)
        };
        // The mesh's box, for quantization and the planar texture projection.
        let mut lo = [f32::INFINITY; 3];
        let mut hi = [f32::NEG_INFINITY; 3];
        for p in source.iter().flat_map(|p| &p.positions) {
            let v = place(*p, 1.0);
            for k in 0..3 {
                lo[k] = lo[k].min(v[k]);
                hi[k] = hi[k].max(v[k]);
            }
        }
        let centre = [0, 1, 2].map(|k| (lo[k] + hi[k]) / 2.0);
        let half = [0, 1, 2]
            .map(|k| (hi[k] - lo[k]) / 2.0)
            .into_iter()
            .fold(1e-6f32, f32::max);
        let mut primitives = Vec::new();
        for p in source {
            let positions: Vec<[f32; 3]> = p.positions.iter().map(|v| place(*v, 1.0)).collect();
            let stored: Vec<[f32; 3]> = if options.quantize {
                positions
                    .iter()
                    .map(|v| [0, 1, 2].map(|k| (v[k] - centre[k]) / half))
                    .collect()
            } else {
                positions.clone()
            };
            let position = w.vectors(
                &stored,
                if options.quantize {
                    Quant::Short
                } else {
                    Quant::Float
                },
                true,
            );
            let mut attributes = json!({"POSITION": position});
            if let Some(normals) = &p.normals {
                let normals: Vec<[f32; 3]> = normals.iter().map(|n| unit(place(*n, 0.0))).collect();
                attributes["NORMAL"] = json!(w.vectors(
                    &normals,
                    if options.quantize {
                        Quant::Byte
                    } else {
                        Quant::Float
                    },
                    false
                ));
            }
            if options.texture.is_some() && p.material == Some(0) {
                // From the front: u across the character from its right to its
                // left, v down from the top of the head.
                let (up, across) = if options.minus_z_up { (2, 0) } else { (1, 0) };
                let uv: Vec<u8> = positions
                    .iter()
                    .flat_map(|v| {
                        let u = (v[across] - lo[across]) / (hi[across] - lo[across]).max(1e-6);
                        let t = if options.minus_z_up {
                            (v[up] - lo[up]) / (hi[up] - lo[up]).max(1e-6)
                        } else {
                            1.0 - (v[up] - lo[up]) / (hi[up] - lo[up]).max(1e-6)
                        };
                        [u, t].into_iter().flat_map(f32::to_le_bytes)
                    })
                    .collect();
                let values: Vec<[f32; 2]> = uv
                    .chunks_exact(8)
                    .map(|c| {
                        [
                            f32::from_le_bytes([c[0], c[1], c[2], c[3]]),
                            f32::from_le_bytes([c[4], c[5], c[6], c[7]]),
                        ]
                    })
                    .collect();
                let stream = meshopt::encode_vertex_buffer(&values)
                    .ok()
                    .map(|s| (s, "ATTRIBUTES"));
                let view = w.view(&uv, 8, Some(ARRAY_BUFFER), stream);
                attributes["TEXCOORD_0"] = json!(w.accessor(json!({
                    "bufferView": view, "componentType": 5126, "count": positions.len(), "type": "VEC2"
                })));
            }
            let mut targets = Vec::new();
            for t in &p.targets {
                let deltas: Vec<[f32; 3]> = t
                    .positions
                    .iter()
                    .map(|d| {
                        let d = place(*d, 0.0);
                        if options.quantize {
                            d.map(|c| c / half)
                        } else {
                            d
                        }
                    })
                    .collect();
                let kind = if options.quantize {
                    Quant::Short
                } else {
                    Quant::Float
                };
                let accessor = if options.sparse {
                    let mut moved: Vec<u32> = (0..deltas.len() as u32)
                        .filter(|&i| deltas[i as usize] != [0.0; 3])
                        .collect();
                    // A sparse accessor holds at least one value: a target that
                    // moves nothing stores vertex 0's zero.
                    if moved.is_empty() {
                        moved.push(0);
                    }
                    let index_bytes: Vec<u8> = moved.iter().flat_map(|i| i.to_le_bytes()).collect();
                    let values: Vec<[f32; 3]> = moved.iter().map(|&i| deltas[i as usize]).collect();
                    let (value_bytes, _, component, normalized) = encode_vectors(&values, kind);
                    // Sparse values are tightly packed: drop the padding.
                    let packed: Vec<u8> = match kind {
                        Quant::Float => value_bytes,
                        Quant::Short => value_bytes
                            .chunks_exact(8)
                            .flat_map(|c| c[..6].to_vec())
                            .collect(),
                        Quant::Byte => value_bytes
                            .chunks_exact(4)
                            .flat_map(|c| c[..3].to_vec())
                            .collect(),
                    };
                    let indices = w.view(&index_bytes, 4, None, None);
                    let values_view = w.view(&packed, 1, None, None);
                    // Vertices the target leaves are zeros, and count in the bounds.
                    let all = moved.len() == deltas.len();
                    let (l, h) =
                        stored_bounds(&encode_vectors(&values, kind).0, kind.stride(), kind);
                    let (lo, hi) = if all {
                        (l, h)
                    } else {
                        (
                            [0, 1, 2].map(|k| l[k].min(0.0)),
                            [0, 1, 2].map(|k| h[k].max(0.0)),
                        )
                    };
                    let mut a = json!({
                        "componentType": component, "count": deltas.len(), "type": "VEC3",
                        "min": lo, "max": hi
                    });
                    if !moved.is_empty() {
                        a["sparse"] = json!({
                            "count": moved.len(),
                            "indices": {"bufferView": indices, "componentType": 5125},
                            "values": {"bufferView": values_view}
                        });
                    }
                    if normalized {
                        a["normalized"] = json!(true);
                    }
                    w.accessor(a)
                } else {
                    w.vectors(&deltas, kind, true)
                };
                let mut target = json!({"POSITION": accessor});
                if let Some(normals) = &t.normals {
                    let deltas: Vec<[f32; 3]> = normals.iter().map(|n| place(*n, 0.0)).collect();
                    let kind = if options.quantize {
                        Quant::Short
                    } else {
                        Quant::Float
                    };
                    target["NORMAL"] = json!(w.vectors(&deltas, kind, false));
                }
                targets.push(target);
            }
            let index_bytes: Vec<u8> = p.indices.iter().flat_map(|i| i.to_le_bytes()).collect();
            let stream = meshopt::encode_index_buffer(&p.indices, positions.len())
                .ok()
                .map(|s| (s, "TRIANGLES"));
            let view = w.view(&index_bytes, 4, Some(ELEMENT_ARRAY_BUFFER), stream);
            let indices = w.accessor(json!({
                "bufferView": view, "componentType": 5125, "count": p.indices.len(), "type": "SCALAR"
            }));
            let mut primitive = json!({"attributes": attributes, "indices": indices});
            if !targets.is_empty() {
                primitive["targets"] = json!(targets);
            }
            if let Some(material) = p.material.filter(|_| !options.without_materials) {
                primitive["material"] = json!(material);
            }
            primitives.push(primitive);
        }
        let names = face
            .meshes()
            .get(instance.mesh)
            .map(|m| m.target_names.clone())
            .unwrap_or_default();
        let mut mesh = json!({"primitives": primitives});
        if let Some(name) = face
            .meshes()
            .get(instance.mesh)
            .and_then(|m| m.name.clone())
        {
            mesh["name"] = json!(name);
        }
        if options.vrm {
            let node = nodes.len();
            for (preset, arkit) in VRM_FROM_ARKIT {
                let keys: Vec<String> = arkit.iter().map(|n| key(n, &[])).collect();
                for (index, name) in names.iter().enumerate() {
                    if keys.contains(&key(name, &[])) {
                        vrm_binds
                            .entry(*preset)
                            .or_default()
                            .push(json!({"node": node, "index": index, "weight": 1.0}));
                    }
                }
            }
            let renamed: Vec<String> = (0..names.len())
                .map(|i| format!("Shape_{}_{i}", meshes.len()))
                .collect();
            mesh["extras"] = json!({"targetNames": renamed});
        } else if !names.is_empty() {
            mesh["extras"] = json!({"targetNames": names});
        }
        meshes.push(mesh);
        let mut node = json!({"mesh": meshes.len() - 1});
        if options.quantize {
            node["translation"] = json!(centre);
            node["scale"] = json!([half, half, half]);
        }
        nodes.push(node);
    }
    let materials: Vec<Value> = model
        .materials
        .iter()
        .enumerate()
        .map(|(i, m)| {
            let mut pbr = json!({
                "baseColorFactor": m.base_colour,
                "metallicFactor": m.metallic,
                "roughnessFactor": m.roughness
            });
            if i == 0 && options.texture.is_some() {
                pbr["baseColorFactor"] = json!([1.0, 1.0, 1.0, 1.0]);
                pbr["baseColorTexture"] = json!({"index": 0});
            }
            let mut out = json!({"pbrMetallicRoughness": pbr});
            if i == 0 && options.texture.is_some() && options.normal_png.is_some() {
                out["normalTexture"] = json!({"index": 1});
            }
            let alpha_mode = match options.alpha_mode {
                Some(mode) if i == 0 => mode,
                _ => m.alpha_mode,
            };
            match alpha_mode {
                AlphaMode::Opaque => {}
                AlphaMode::Mask { cutoff } => {
                    out["alphaMode"] = json!("MASK");
                    out["alphaCutoff"] = json!(cutoff);
                }
                AlphaMode::Blend => out["alphaMode"] = json!("BLEND"),
            }
            if m.double_sided || options.double_sided {
                out["doubleSided"] = json!(true);
            }
            if m.unlit || options.unlit {
                out["extensions"] = json!({"KHR_materials_unlit": {}});
            }
            out
        })
        .collect();
    let mut document = json!({
        "asset": {"version": "2.0", "generator": "mien-rig rewrite"},
        "scene": 0,
        "scenes": [{"nodes": (0..nodes.len()).collect::<Vec<_>>()}],
        "nodes": nodes,
        "meshes": meshes,
    });
    if !options.without_materials {
        document["materials"] = json!(materials);
    }
    // A KTX2 or WebP image is named through its extension, as web faces do.
    let extension = options
        .texture
        .as_deref()
        .and_then(|t| match crate::picture::sniff(t) {
            Some("image/ktx2") => Some(("image/ktx2", "KHR_texture_basisu")),
            Some("image/webp") => Some(("image/webp", "EXT_texture_webp")),
            _ => None,
        });
    if let Some(image) = &options.texture {
        let view = w.view(image, 1, None, None);
        let (mime, texture) = match extension {
            Some((mime, name)) => (
                mime,
                json!({"extensions": {name: {"source": 0}}, "sampler": 0}),
            ),
            None => ("image/png", json!({"source": 0, "sampler": 0})),
        };
        let mut images = vec![json!({"bufferView": view, "mimeType": mime})];
        let mut textures = vec![texture];
        if let Some(normal) = &options.normal_png {
            let view = w.view(normal, 1, None, None);
            images.push(json!({"bufferView": view, "mimeType": "image/png"}));
            textures.push(json!({"source": 1, "sampler": 0}));
        }
        document["images"] = json!(images);
        document["textures"] = json!(textures);
        document["samplers"] = json!([{
            "magFilter": GLTF_LINEAR,
            "minFilter": GLTF_LINEAR_MIPMAP_LINEAR
        }]);
    }
    let mut extensions = Vec::new();
    if options.quantize {
        extensions.push("KHR_mesh_quantization");
    }
    if options.meshopt {
        extensions.push("EXT_meshopt_compression");
    }
    if let Some((_, name)) = extension {
        extensions.push(name);
    }
    let mut used = extensions.clone();
    if options.vrm {
        let presets: serde_json::Map<String, Value> = vrm_binds
            .into_iter()
            .map(|(preset, binds)| (preset.to_owned(), json!({"morphTargetBinds": binds})))
            .collect();
        let bones = humanoid_skeleton(&mut document);
        document["extensions"] = json!({"VRMC_vrm": {
            "specVersion": "1.0",
            "meta": {
                "name": "mien rewrite",
                "authors": ["mien"],
                "licenseUrl": "https://vrm.dev/licenses/1.0/",
                "avatarPermission": "everyone",
                "commercialUsage": "corporation",
                "allowRedistribution": true,
                "modification": "allowModificationRedistribution",
            },
            "humanoid": {"humanBones": bones},
            "expressions": {"preset": presets},
        }});
        used.push("VRMC_vrm");
    }
    if options.unlit || model.materials.iter().any(|m| m.unlit) {
        used.push("KHR_materials_unlit");
    }
    if !used.is_empty() {
        document["extensionsUsed"] = json!(used);
    }
    if !extensions.is_empty() {
        document["extensionsRequired"] = json!(extensions);
    }
    let BufferWriter {
        mut bin,
        views,
        accessors,
    } = w.out;
    bin.resize(bin.len().next_multiple_of(4), 0);
    let mut buffers = vec![json!({"byteLength": bin.len()})];
    if options.meshopt {
        let fallback: usize = views
            .iter()
            .filter(|v| v["buffer"] == json!(1))
            .map(|v| v["byteLength"].as_u64().unwrap_or(0) as usize)
            .max()
            .unwrap_or(0);
        buffers.push(json!({
            "byteLength": fallback.max(4),
            "extensions": {"EXT_meshopt_compression": {"fallback": true}}
        }));
    }
    document["buffers"] = json!(buffers);
    document["bufferViews"] = json!(views);
    document["accessors"] = json!(accessors);
    container::write_glb(document.to_string().as_bytes(), &bin)
}

/// The bones VRM 1.0 requires of every humanoid, each with its parent (`None` for
/// the root) and its offset from it in metres (a standing figure about 1.6 m tall).
const HUMANOID_BONES: [(&str, Option<&str>, [f32; 3]); 15] = [
    ("hips", None, [0.0, 0.95, 0.0]),
    ("spine", Some("hips"), [0.0, 0.1, 0.0]),
    ("head", Some("spine"), [0.0, 0.45, 0.0]),
    ("leftUpperArm", Some("spine"), [0.18, 0.35, 0.0]),
    ("leftLowerArm", Some("leftUpperArm"), [0.28, 0.0, 0.0]),
    ("leftHand", Some("leftLowerArm"), [0.25, 0.0, 0.0]),
    ("rightUpperArm", Some("spine"), [-0.18, 0.35, 0.0]),
    ("rightLowerArm", Some("rightUpperArm"), [-0.28, 0.0, 0.0]),
    ("rightHand", Some("rightLowerArm"), [-0.25, 0.0, 0.0]),
    ("leftUpperLeg", Some("hips"), [0.09, -0.05, 0.0]),
    ("leftLowerLeg", Some("leftUpperLeg"), [0.0, -0.42, 0.0]),
    ("leftFoot", Some("leftLowerLeg"), [0.0, -0.42, 0.0]),
    ("rightUpperLeg", Some("hips"), [-0.09, -0.05, 0.0]),
    ("rightLowerLeg", Some("rightUpperLeg"), [0.0, -0.42, 0.0]),
    ("rightFoot", Some("rightLowerLeg"), [0.0, -0.42, 0.0]),
];

/// Adds the bones VRM 1.0 requires to `document` (nodes named after them, in a
/// tree of their own under the scene, moving nothing: the face is not skinned to
/// them) and returns the humanoid's `humanBones`; the character's left is +X.
fn humanoid_skeleton(document: &mut Value) -> Value {
    let first = document["nodes"].as_array().map_or(0, Vec::len);
    let index = |name: &str| {
        first
            + HUMANOID_BONES
                .iter()
                .position(|(n, _, _)| *n == name)
                .unwrap_or(0)
    };
    let mut bones = serde_json::Map::new();
    for (name, _, offset) in HUMANOID_BONES {
        let children: Vec<usize> = HUMANOID_BONES
            .iter()
            .filter(|(_, parent, _)| *parent == Some(name))
            .map(|(child, _, _)| index(child))
            .collect();
        let mut node = json!({"name": name, "translation": offset});
        if !children.is_empty() {
            node["children"] = json!(children);
        }
        if let Some(nodes) = document["nodes"].as_array_mut() {
            nodes.push(node);
        }
        bones.insert(name.to_owned(), json!({"node": index(name)}));
    }
    if let Some(roots) = document["scenes"][0]["nodes"].as_array_mut() {
        roots.push(json!(first));
    }
    Value::Object(bones)
}

fn unit(v: [f32; 3]) -> [f32; 3] {
    let l = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
    if l > 0.0 {
        v.map(|c| c / l)
    } else {
        [0.0, 0.0, 1.0]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn head() -> Face {
        Face::open(
            &std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../assets/faces/head.glb"),
        )
        .unwrap()
    }

    /// The largest displacement of every target of the first mesh.
    fn displacements(face: &Face) -> Vec<f32> {
        face.meshes()[0].primitives[0]
            .targets
            .iter()
            .map(|t| t.max_displacement.unwrap())
            .collect()
    }

    #[test]
    fn every_encoding_reads_back_as_the_same_face() {
        let head = head();
        let plain = displacements(&head);
        assert!(plain.iter().filter(|d| **d > 0.0).count() > 40);
        for options in [
            Rewrite {
                sparse: true,
                ..Rewrite::default()
            },
            Rewrite {
                quantize: true,
                ..Rewrite::default()
            },
            Rewrite {
                meshopt: true,
                ..Rewrite::default()
            },
            Rewrite {
                quantize: true,
                meshopt: true,
                sparse: false,
                ..Rewrite::default()
            },
            Rewrite {
                quantize: true,
                sparse: true,
                ..Rewrite::default()
            },
        ] {
            let glb = rewrite(&head, &options);
            let face = Face::from_slice(&glb).unwrap_or_else(|e| panic!("{options:?}: {e}"));
            assert_eq!(face.meshes()[0].target_names, head.meshes()[0].target_names);
            let model = face.model();
            let original = head.model();
            // Positions in the world agree within quantization (1/32767 of the head's half size).
            let world = |m: &crate::model::Model, p: [f32; 3]| {
                let w = &m.instances[0].world;
                [0, 1, 2].map(|r| w[0][r] * p[0] + w[1][r] * p[1] + w[2][r] * p[2] + w[3][r])
            };
            let a = world(original, original.meshes[0][0].positions[10]);
            let b = world(model, model.meshes[0][0].positions[10]);
            for k in 0..3 {
                assert!((a[k] - b[k]).abs() < 1e-4, "{options:?}: {a:?} vs {b:?}");
            }
            // Sparse, quantized or compressed, every target's true displacement is reported
            // (quantized ones in the mesh's own units, 1 / its node's scale).
            let scale = model.instances[0].world[0][0];
            for (d, want) in displacements(&face).iter().zip(&plain) {
                assert!(
                    (d * scale - want).abs() < 2e-4,
                    "{options:?}: {d} × {scale} vs {want}"
                );
            }
        }
    }

    #[test]
    fn a_corrupt_meshopt_stream_is_an_error_naming_the_view() {
        let glb = rewrite(
            &head(),
            &Rewrite {
                meshopt: true,
                ..Rewrite::default()
            },
        );
        // Flip bytes in the middle of the BIN chunk, inside the streams.
        let mut broken = glb.clone();
        let json_length = u32::from_le_bytes([glb[12], glb[13], glb[14], glb[15]]) as usize;
        let bin = 20 + json_length + 8;
        for b in &mut broken[bin..bin + 64] {
            *b ^= 0x5A;
        }
        let error = Face::from_slice(&broken).unwrap_err().to_string();
        assert!(error.contains("meshopt"), "{error}");
    }
}
