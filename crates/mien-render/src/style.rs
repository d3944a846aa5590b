//! Render styles and what a frame is asked for: the look (lights, colours,
//! outline width) packed into the shader's globals.

use std::fmt;
use std::str::FromStr;

use crate::camera::{Camera, Orbit};
use crate::looks::Looks;

/// How a face is drawn.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum Style {
    /// Lit: a key light from the upper front, a fill, soft ambient, skin-like
    /// diffuse and a mild specular, on a neutral background.
    #[default]
    Realistic,
    /// An illustration: flat tones in three bands, lit from the front so they mark
    /// only form shadows, with dark outlines and the creases the expression makes, on paper.
    Drawing,
}

impl Style {
    /// Every style, in a fixed order.
    pub const ALL: [Style; 2] = [Style::Realistic, Style::Drawing];

    /// The style's name on the command line: `realistic` or `drawing`.
    pub fn name(self) -> &'static str {
        match self {
            Style::Realistic => "realistic",
            Style::Drawing => "drawing",
        }
    }

    /// The background colour, linear RGB (`assets/render/looks.ron`).
    pub(crate) fn background(self) -> [f64; 3] {
        Looks::shipped().of(self).background.map(f64::from)
    }
}

impl fmt::Display for Style {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// The error of parsing a style name.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("unknown style `{0}`: expected realistic or drawing")]
pub struct ParseStyleError(pub String);

impl FromStr for Style {
    type Err = ParseStyleError;

    fn from_str(s: &str) -> Result<Style, ParseStyleError> {
        match s {
            "realistic" => Ok(Style::Realistic),
            "drawing" => Ok(Style::Drawing),
            _ => Err(ParseStyleError(s.to_owned())),
        }
    }
}

/// What one frame is rendered as: the style, the image size in pixels and
/// where the camera stands.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct View {
    /// The style.
    pub style: Style,
    /// The image width in pixels.
    pub width: u32,
    /// The image height in pixels.
    pub height: u32,
    /// The camera around the framed face (the front portrait by default).
    pub camera: Orbit,
}

impl View {
    /// A square image of `size` pixels in `style`, the face seen from the front.
    pub fn square(style: Style, size: u32) -> View {
        View {
            style,
            width: size,
            height: size,
            camera: Orbit::FRONT,
        }
    }
}

/// The drawing style's outline width in pixels: 2 at 256 pixels, growing with the image.
pub(crate) fn outline_width(view: &View) -> f32 {
    (view.width.min(view.height) as f32 / 128.0).max(1.5)
}

/// The size of the shader's globals in bytes.
pub(crate) const GLOBALS_SIZE: usize = 16 * 16;

/// The shader's globals for `view` seen through `camera`, as bytes.
pub(crate) fn globals(view: &View, camera: &Camera) -> [u8; GLOBALS_SIZE] {
    let unit = |v: [f32; 3]| {
        let l = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
        [v[0] / l, v[1] / l, v[2] / l]
    };
    // The realistic key light comes from the upper front, a little from the
    // image's left; the fill from the other side, lower and weaker. The
    // drawing's tone bands follow a frontal key from a little above, so they
    // mark only form shadows (under the nose, lips and chin, the sides of the
    // head) and leave both halves of a face at rest alike.
    let looks = Looks::shipped();
    let look = looks.of(view.style);
    let key = unit(look.key_direction);
    let fill = unit(looks.fill_direction);
    let (style, outline) = match view.style {
        Style::Realistic => (0.0, 0.0),
        Style::Drawing => (1.0, outline_width(view)),
    };
    let (bands, specular) = (looks.tone_bands as f32, look.specular);
    let rgb1 = |c: [f32; 3]| [c[0], c[1], c[2], 1.0];
    let w = view.width as f32;
    let h = view.height as f32;
    let axis = |v: [f32; 3]| [v[0], v[1], v[2], 0.0];
    let vectors: [[f32; 4]; 12] = [
        [camera.eye[0], camera.eye[1], camera.eye[2], 1.0],
        rgb1(key),
        rgb1(looks.key_colour),
        rgb1(fill),
        rgb1(looks.fill_colour),
        rgb1(looks.sky),
        rgb1(looks.ground),
        rgb1(looks.ink),
        [style, bands, outline, specular],
        [w, h, 1.0 / w, 1.0 / h],
        axis(camera.screen_right),
        axis(camera.screen_up),
    ];
    let mut out = [0u8; GLOBALS_SIZE];
    let floats = camera
        .view_projection
        .iter()
        .flatten()
        .chain(vectors.iter().flatten());
    for (chunk, value) in out.chunks_exact_mut(4).zip(floats) {
        chunk.copy_from_slice(&value.to_le_bytes());
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn styles_round_trip_through_their_names() {
        for style in Style::ALL {
            assert_eq!(style.name().parse::<Style>(), Ok(style));
        }
        assert!("sketch".parse::<Style>().is_err());
    }
}
