//! The looks of the two styles (`assets/render/looks.ron`): the lights, colours and
//! shading settings `mien render` draws with and the studio's page draws with too.

use std::sync::LazyLock;

use serde::{Deserialize, Serialize};

use crate::style::Style;

/// The looks file, embedded.
const LOOKS_RON: &str = include_str!("../../../assets/render/looks.ron");

/// What differs between the styles.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct StyleLook {
    /// The background, linear RGB.
    pub background: [f32; 3],
    /// Toward the key light (not normalised).
    pub key_direction: [f32; 3],
    /// The highlight's strength (0: none).
    pub specular: f32,
}

/// The looks of both styles and the lights they share.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Looks {
    /// The file format's version (1).
    pub version: u32,
    /// The realistic style's.
    pub realistic: StyleLook,
    /// The drawing style's.
    pub drawing: StyleLook,
    /// The key light's colour, linear RGB.
    pub key_colour: [f32; 3],
    /// Toward the fill light (not normalised).
    pub fill_direction: [f32; 3],
    /// The fill light's colour.
    pub fill_colour: [f32; 3],
    /// The hemisphere light above.
    pub sky: [f32; 3],
    /// The hemisphere light below.
    pub ground: [f32; 3],
    /// The drawing's ink.
    pub ink: [f32; 3],
    /// The drawing's tone bands.
    pub tone_bands: u32,
    /// The drawing's edge lines inside the figure: where depth jumps and where the
    /// surface folds.
    pub edge_lines: EdgeLines,
    /// The drawing's crease lines: the creases an expression makes.
    pub crease_lines: CreaseLines,
}

/// Where the drawing's edge pass inks a line between two neighbouring pixels of one
/// figure (besides a change of material).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct EdgeLines {
    /// A jump in distance from the eye, as a share of the nearer distance, where a
    /// line starts (full at twice that).
    pub depth_jump: f32,
    /// A change of the normal (its components across the image) where a fold's line
    /// starts (full at 1.5 times that).
    pub fold: f32,
}

/// The drawing's lines along the bottom of the surface's valleys (a wrinkled nose, a
/// frown between the brows, the fold from nose to mouth in a smile).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CreaseLines {
    /// The curvature across a valley, in 1/m, where its line starts; the line is
    /// full at twice that.
    pub curvature_per_m: f32,
    /// The image's height over the baseline the curvature is measured across (in
    /// pixels: height / this, at least 2), so the same creases show at any size.
    pub baseline_per_height: f32,
    /// The line's darkness at full strength (0..1).
    pub darkness: f32,
}

static LOOKS: LazyLock<Looks> = LazyLock::new(|| {
    ron::from_str(LOOKS_RON).expect("assets/render/looks.ron reads (checked by a test)")
});

impl Looks {
    /// The shipped looks.
    pub fn shipped() -> &'static Looks {
        &LOOKS
    }

    /// The look of `style`.
    pub fn of(&self, style: Style) -> &StyleLook {
        match style {
            Style::Realistic => &self.realistic,
            Style::Drawing => &self.drawing,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_shipped_looks_read() {
        let looks: Looks = ron::from_str(LOOKS_RON).unwrap();
        assert_eq!(looks.version, 1);
        assert_eq!(looks.tone_bands, 3);
        assert_eq!(Looks::shipped().of(Style::Drawing).specular, 0.0);
        assert!(
            looks
                .realistic
                .background
                .iter()
                .all(|c| (0.0..=1.0).contains(c))
        );
    }
}
