//! The head's materials: PBR metallic-roughness factors, no textures.

use crate::math::srgb_to_linear;

/// One material per kind of tissue; each becomes one glTF material and one primitive.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum Material {
    /// Face, scalp, ears and neck.
    Skin,
    /// The red of the lips.
    Lips,
    /// The eyebrows.
    Brows,
    /// The mouth cavity.
    MouthInterior,
    /// Upper and lower teeth.
    Teeth,
    /// The tongue.
    Tongue,
    /// The white of the eye.
    Sclera,
    /// The coloured ring of the eye.
    Iris,
    /// The pupil.
    Pupil,
    /// The hair cap.
    Hair,
}

/// Every material, in the order they are written.
pub const ALL: [Material; 10] = [
    Material::Skin,
    Material::Lips,
    Material::Brows,
    Material::MouthInterior,
    Material::Teeth,
    Material::Tongue,
    Material::Sclera,
    Material::Iris,
    Material::Pupil,
    Material::Hair,
];

impl Material {
    /// The glTF material name.
    pub fn name(self) -> &'static str {
        match self {
            Material::Skin => "skin",
            Material::Lips => "lips",
            Material::Brows => "brows",
            Material::MouthInterior => "mouth_interior",
            Material::Teeth => "teeth",
            Material::Tongue => "tongue",
            Material::Sclera => "sclera",
            Material::Iris => "iris",
            Material::Pupil => "pupil",
            Material::Hair => "hair",
        }
    }

    /// Base colour as sRGB-encoded 0..1 values (converted to linear when written).
    pub fn srgb(self) -> [f32; 3] {
        match self {
            Material::Skin => [0.93, 0.72, 0.60],
            Material::Lips => [0.80, 0.45, 0.44],
            Material::Brows => [0.24, 0.15, 0.09],
            Material::MouthInterior => [0.24, 0.05, 0.06],
            Material::Teeth => [0.95, 0.93, 0.86],
            Material::Tongue => [0.62, 0.28, 0.30],
            Material::Sclera => [0.96, 0.95, 0.93],
            Material::Iris => [0.36, 0.52, 0.62],
            Material::Pupil => [0.03, 0.03, 0.04],
            Material::Hair => [0.30, 0.18, 0.10],
        }
    }

    /// Perceptual roughness, 0 (mirror) to 1 (matte).
    pub fn roughness(self) -> f32 {
        match self {
            Material::Skin => 0.6,
            Material::Lips => 0.45,
            Material::Brows => 0.8,
            Material::MouthInterior => 0.8,
            Material::Teeth => 0.3,
            Material::Tongue => 0.5,
            Material::Sclera | Material::Iris | Material::Pupil => 0.15,
            Material::Hair => 0.75,
        }
    }

    /// Base colour as linear RGBA, as glTF's `baseColorFactor` wants it.
    pub fn linear_rgba(self) -> [f32; 4] {
        let [r, g, b] = self.srgb();
        [srgb_to_linear(r), srgb_to_linear(g), srgb_to_linear(b), 1.0]
    }
}
