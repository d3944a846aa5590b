//! Materials as a glTF viewer shows them: base colour factor and texture (with
//! `KHR_texture_transform`), normal map, alpha mode and cutoff, double-sided,
//! unlit; and the images a texture may be drawn from, in order of preference.

use serde_json::Value;

/// How a material's alpha is used.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum AlphaMode {
    /// Alpha is ignored: the surface is opaque.
    Opaque,
    /// Fragments with alpha below `cutoff` are discarded, the rest are opaque.
    Mask {
        /// The alpha below which nothing is drawn.
        cutoff: f32,
    },
    /// Alpha-blended over what is behind (drawn after the opaque surfaces).
    Blend,
}

/// How a texture repeats beyond 0..1.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Wrap {
    /// Tiled.
    Repeat,
    /// Tiled, every other copy mirrored.
    MirroredRepeat,
    /// The edge texel stretched.
    ClampToEdge,
}

impl Wrap {
    /// The wrap of a glTF sampler's `wrapS`/`wrapT` code; glTF's default, `REPEAT`,
    /// for none or one it does not define.
    pub fn from_gltf(code: Option<u64>) -> Wrap {
        match code {
            Some(CLAMP_TO_EDGE) => Wrap::ClampToEdge,
            Some(MIRRORED_REPEAT) => Wrap::MirroredRepeat,
            _ => Wrap::Repeat,
        }
    }

    /// Its glTF sampler code.
    pub fn gltf_code(self) -> u64 {
        match self {
            Wrap::Repeat => REPEAT,
            Wrap::MirroredRepeat => MIRRORED_REPEAT,
            Wrap::ClampToEdge => CLAMP_TO_EDGE,
        }
    }
}

/// glTF's sampler codes (the OpenGL enums it takes).
const REPEAT: u64 = 10497;
const MIRRORED_REPEAT: u64 = 33648;
const CLAMP_TO_EDGE: u64 = 33071;
/// glTF's `NEAREST` magnification filter.
pub const GLTF_NEAREST: u64 = 9728;
/// glTF's `LINEAR` magnification filter.
pub const GLTF_LINEAR: u64 = 9729;
/// glTF's `LINEAR_MIPMAP_LINEAR` minification filter.
pub const GLTF_LINEAR_MIPMAP_LINEAR: u64 = 9987;

/// How a texture is sampled.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Sampler {
    /// Along U.
    pub wrap_s: Wrap,
    /// Along V.
    pub wrap_t: Wrap,
    /// Whether magnification picks the nearest texel rather than blending.
    pub nearest: bool,
}

/// One use of a texture by a material.
#[derive(Debug, Clone, PartialEq)]
pub struct TextureSlot {
    /// The texture's index in the file.
    pub texture: usize,
    /// The images the texture may be drawn from, in order of preference: its
    /// `source`, then those of `KHR_texture_basisu`, `EXT_texture_webp` and
    /// `EXT_texture_avif`.
    pub images: Vec<usize>,
    /// Which `TEXCOORD_n` it reads (after `KHR_texture_transform`'s `texCoord`).
    pub tex_coord: usize,
    /// `KHR_texture_transform` as the two rows of a 2×3 matrix applied to `(u, v, 1)`.
    pub transform: [[f32; 3]; 2],
    /// How it is sampled.
    pub sampler: Sampler,
}

/// A material of the face.
#[derive(Debug, Clone, PartialEq)]
pub struct Material {
    /// The base colour factor, linear RGBA.
    pub base_colour: [f32; 4],
    /// The base colour texture (sRGB), multiplied by the factor.
    pub base_colour_texture: Option<TextureSlot>,
    /// The tangent-space normal map and its scale.
    pub normal_texture: Option<(TextureSlot, f32)>,
    /// The metallic factor, 0..1.
    pub metallic: f32,
    /// The roughness factor, 0..1.
    pub roughness: f32,
    /// How alpha is used.
    pub alpha_mode: AlphaMode,
    /// Whether back faces are drawn too.
    pub double_sided: bool,
    /// Whether the material asks to be drawn without lighting (`KHR_materials_unlit`,
    /// or a VRM MToon material, whose fallback that is).
    pub unlit: bool,
}

impl Default for Material {
    /// glTF's default material: white, fully rough, opaque, one-sided.
    fn default() -> Self {
        Material {
            base_colour: [1.0; 4],
            base_colour_texture: None,
            normal_texture: None,
            metallic: 1.0,
            roughness: 1.0,
            alpha_mode: AlphaMode::Opaque,
            double_sided: false,
            unlit: false,
        }
    }
}

/// A finite number clamped to `lo..=hi`, else `default`.
fn number(value: Option<&Value>, default: f32, lo: f32, hi: f32) -> f32 {
    value
        .and_then(Value::as_f64)
        .map(|v| v as f32)
        .filter(|v| v.is_finite())
        .map_or(default, |v| v.clamp(lo, hi))
}

/// A whole number, where `value` is one.
fn index(value: Option<&Value>) -> Option<usize> {
    value
        .and_then(Value::as_u64)
        .and_then(|v| usize::try_from(v).ok())
}

/// Reads every material of `document` (the raw glTF JSON).
pub(crate) fn read_materials(document: &serde_json::Map<String, Value>) -> Vec<Material> {
    let list = |field: &str| {
        document
            .get(field)
            .and_then(Value::as_array)
            .cloned()
            .unwrap_or_default()
    };
    let textures = list("textures");
    let samplers = list("samplers");
    list("materials")
        .iter()
        .map(|m| read_material(m, &textures, &samplers))
        .collect()
}

fn read_material(m: &Value, textures: &[Value], samplers: &[Value]) -> Material {
    let pbr = m.get("pbrMetallicRoughness");
    let field = |name: &str| pbr.and_then(|p| p.get(name));
    let mut base_colour = [1.0f32; 4];
    if let Some(Value::Array(factor)) = field("baseColorFactor") {
        for (c, v) in base_colour.iter_mut().zip(factor) {
            *c = number(Some(v), 1.0, 0.0, 1.0);
        }
    }
    let alpha_mode = match m.get("alphaMode").and_then(Value::as_str) {
        Some("MASK") => AlphaMode::Mask {
            cutoff: number(m.get("alphaCutoff"), 0.5, 0.0, 1.0),
        },
        Some("BLEND") => AlphaMode::Blend,
        _ => AlphaMode::Opaque,
    };
    Material {
        base_colour,
        base_colour_texture: field("baseColorTexture")
            .and_then(|t| texture_slot(t, textures, samplers)),
        normal_texture: m.get("normalTexture").and_then(|t| {
            let slot = texture_slot(t, textures, samplers)?;
            Some((slot, number(t.get("scale"), 1.0, -10.0, 10.0)))
        }),
        metallic: number(field("metallicFactor"), 1.0, 0.0, 1.0),
        roughness: number(field("roughnessFactor"), 1.0, 0.0, 1.0),
        alpha_mode,
        double_sided: m.get("doubleSided").and_then(Value::as_bool) == Some(true),
        // A VRM avatar's MToon material (`VRMC_materials_mtoon`) is drawn as its
        // specification's fallback for renderers without MToon: unlit.
        unlit: ["KHR_materials_unlit", "VRMC_materials_mtoon"]
            .iter()
            .any(|name| m.get("extensions").and_then(|e| e.get(name)).is_some()),
    }
}

/// The images a texture offers, in the order mien tries them: its `source`,
/// then those of `KHR_texture_basisu`, `EXT_texture_webp` and `EXT_texture_avif`
/// (a texture of a web face may have only an extension's).
pub(crate) fn texture_images(texture: &Value) -> Vec<usize> {
    let mut images: Vec<usize> = index(texture.get("source")).into_iter().collect();
    for ext in ["KHR_texture_basisu", "EXT_texture_webp", "EXT_texture_avif"] {
        let source = texture
            .get("extensions")
            .and_then(|e| e.get(ext)?.get("source"));
        if let Some(i) = index(source) {
            images.push(i);
        }
    }
    images
}

/// A texture reference (`{"index": …, "texCoord": …}`) resolved to its images,
/// sampler and transform; `None` where it names no texture.
fn texture_slot(info: &Value, textures: &[Value], samplers: &[Value]) -> Option<TextureSlot> {
    let texture = index(info.get("index"))?;
    let t = textures.get(texture)?;
    let images = texture_images(t);
    let mut tex_coord = index(info.get("texCoord")).unwrap_or(0);
    let mut transform = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0]];
    if let Some(tt) = info
        .get("extensions")
        .and_then(|e| e.get("KHR_texture_transform"))
    {
        let pair = |name: &str, default: f32| {
            let v = tt.get(name).and_then(Value::as_array);
            let at = |k: usize| number(v.and_then(|v| v.get(k)), default, -1e6, 1e6);
            [at(0), at(1)]
        };
        let [ox, oy] = pair("offset", 0.0);
        let [sx, sy] = pair("scale", 1.0);
        let r = number(tt.get("rotation"), 0.0, -1e6, 1e6);
        let (sin, cos) = r.sin_cos();
        transform = [[cos * sx, sin * sy, ox], [-sin * sx, cos * sy, oy]];
        if let Some(t) = index(tt.get("texCoord")) {
            tex_coord = t;
        }
    }
    let s = index(t.get("sampler")).and_then(|s| samplers.get(s));
    let code = |name: &str| s.and_then(|s| s.get(name)).and_then(Value::as_u64);
    let sampler = Sampler {
        wrap_s: Wrap::from_gltf(code("wrapS")),
        wrap_t: Wrap::from_gltf(code("wrapT")),
        nearest: code("magFilter") == Some(GLTF_NEAREST),
    };
    Some(TextureSlot {
        texture,
        images,
        tex_coord,
        transform,
        sampler,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde_json::json;

    #[test]
    fn unlit_and_mtoon_materials_are_unlit() {
        let doc = json!({"materials": [
            {"extensions": {"KHR_materials_unlit": {}}},
            {"extensions": {"VRMC_materials_mtoon": {"specVersion": "1.0"}}},
            {"extensions": {"KHR_materials_clearcoat": {}}},
            {},
        ]});
        let Value::Object(doc) = doc else {
            unreachable!()
        };
        let unlit: Vec<bool> = read_materials(&doc).iter().map(|m| m.unlit).collect();
        assert_eq!(unlit, [true, true, false, false]);
    }

    #[test]
    fn textures_transforms_and_alpha_modes_are_read() {
        let doc = json!({
            "materials": [
                {
                    "pbrMetallicRoughness": {
                        "baseColorFactor": [0.5, 0.25, 1.0, 0.8],
                        "baseColorTexture": {"index": 0, "extensions": {"KHR_texture_transform": {
                            "offset": [0.5, 0.0], "scale": [2.0, 2.0], "rotation": 0.0, "texCoord": 1}}}
                    },
                    "alphaMode": "MASK", "alphaCutoff": 0.3, "doubleSided": true
                },
                {"alphaMode": "BLEND", "normalTexture": {"index": 1, "scale": 0.5}}
            ],
            "textures": [
                {"source": 2, "sampler": 0},
                {"extensions": {"KHR_texture_basisu": {"source": 0}}}
            ],
            "samplers": [{"wrapS": 33071, "magFilter": 9728}]
        });
        let Value::Object(doc) = doc else {
            unreachable!()
        };
        let materials = read_materials(&doc);
        let skin = &materials[0];
        assert_eq!(skin.base_colour, [0.5, 0.25, 1.0, 0.8]);
        assert_eq!(skin.alpha_mode, AlphaMode::Mask { cutoff: 0.3 });
        assert!(skin.double_sided);
        let slot = skin.base_colour_texture.as_ref().unwrap();
        assert_eq!(slot.images, [2]);
        assert_eq!(slot.tex_coord, 1);
        assert_eq!(slot.transform, [[2.0, 0.0, 0.5], [0.0, 2.0, 0.0]]);
        assert_eq!(slot.sampler.wrap_s, Wrap::ClampToEdge);
        assert_eq!(slot.sampler.wrap_t, Wrap::Repeat);
        assert!(slot.sampler.nearest);
        let lashes = &materials[1];
        assert_eq!(lashes.alpha_mode, AlphaMode::Blend);
        let (normal, scale) = lashes.normal_texture.as_ref().unwrap();
        assert_eq!((normal.images.as_slice(), *scale), ([0].as_slice(), 0.5));
    }
}
