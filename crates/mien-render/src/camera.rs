//! The camera: a portrait of the head whose meshes carry face targets, seen
//! from the front (looking along −Z at a face that the geometry has turned to
//! look toward +Z), so the character's left is on the image's right; or from
//! another side and distance where an [`Orbit`] asks.

use std::fmt;
use std::str::FromStr;

use crate::math::{self, Bounds, Mat4, Vec3};

/// Where the camera stands around the framed face: turned by `yaw` and `pitch`
/// from the front, at `distance` times the portrait's distance.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Orbit {
    /// Degrees around the vertical; positive moves the camera toward the
    /// character's left (the face turns to the image's left). −180..=180.
    pub yaw_deg: f32,
    /// Degrees above (positive) or below the face. −89..=89.
    pub pitch_deg: f32,
    /// The distance as a multiple of the portrait's (1: the head fills the frame). 0.1..=20.
    pub distance: f32,
}

impl Default for Orbit {
    fn default() -> Self {
        Orbit::FRONT
    }
}

impl Orbit {
    /// The portrait from the front.
    pub const FRONT: Orbit = Orbit {
        yaw_deg: 0.0,
        pitch_deg: 0.0,
        distance: 1.0,
    };
}

impl fmt::Display for Orbit {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "yaw={},pitch={},distance={}",
            self.yaw_deg, self.pitch_deg, self.distance
        )
    }
}

/// The error of parsing an [`Orbit`].
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("{0}")]
pub struct ParseOrbitError(String);

impl FromStr for Orbit {
    type Err = ParseOrbitError;

    /// Parses `yaw=30,pitch=-10,distance=1.5` (any of the three, in any order;
    /// the others keep the front view's).
    fn from_str(s: &str) -> Result<Orbit, ParseOrbitError> {
        let mut orbit = Orbit::FRONT;
        for part in s.split(',').map(str::trim).filter(|p| !p.is_empty()) {
            let (key, value) = part.split_once('=').ok_or_else(|| {
                ParseOrbitError(format!(
                    "`{part}`: expected key=value, e.g. yaw=30,pitch=10,distance=1.5"
                ))
            })?;
            let number: f32 = value
                .trim()
                .parse()
                .ok()
                .filter(|v: &f32| v.is_finite())
                .ok_or_else(|| ParseOrbitError(format!("`{part}`: {value} is not a number")))?;
            let (slot, range) = match key.trim() {
                "yaw" => (&mut orbit.yaw_deg, -180.0..=180.0),
                "pitch" => (&mut orbit.pitch_deg, -89.0..=89.0),
                "distance" => (&mut orbit.distance, 0.1..=20.0),
                other => {
                    return Err(ParseOrbitError(format!(
                        "unknown camera setting `{other}` (expected yaw, pitch or distance)"
                    )));
                }
            };
            if !range.contains(&number) {
                return Err(ParseOrbitError(format!(
                    "`{part}`: {key} must be within {}..={}",
                    range.start(),
                    range.end()
                )));
            }
            *slot = number;
        }
        Ok(orbit)
    }
}

/// The vertical field of view, a portrait lens (about 85 mm on full frame).
const FOV_Y: f32 = 0.28;
/// The margin around the portrait box, as a fraction of its half size.
const MARGIN: f32 = 0.08;
/// How far above the expression box the portrait looks for the top of the
/// head (forehead, crown, hair), in expression-box sizes.
const HEAD_ABOVE: f32 = 1.0;
/// How far either side of the expression box's centre the portrait looks for
/// the sides of the head (temples, ears, hair), in expression-box sizes.
const HEAD_HALF_WIDTH: f32 = 0.8;
/// The room left below the chin, as a fraction of the portrait's height.
const BELOW_CHIN: f32 = 0.04;

/// The box a portrait frames: the expression box (every vertex a driven
/// target moves, at rest and at full weight, so an open jaw stays in the
/// picture) grown by the scene's points at the head's height — from the
/// bottom of the expression box up to [`HEAD_ABOVE`] box sizes above it, and
/// within [`HEAD_HALF_WIDTH`] box sizes either side of its centre — so the
/// whole head's width and the top of its hair are inside, while a neck, a
/// body or shoulders below the chin are not; then a little room below the
/// chin. `fallback` is framed where the expression box is empty or flat.
pub(crate) fn portrait(
    expression: &Bounds,
    points: impl IntoIterator<Item = Vec3>,
    fallback: &Bounds,
) -> Bounds {
    let size = (expression.max[1] - expression.min[1]).max(expression.max[0] - expression.min[0]);
    if expression.is_empty() || size.is_nan() || size <= 1e-6 || !size.is_finite() {
        return *fallback;
    }
    let centre_x = expression.centre()[0];
    let (bottom, top) = (expression.min[1], expression.max[1] + HEAD_ABOVE * size);
    let mut portrait = *expression;
    for p in points {
        if (bottom..=top).contains(&p[1]) && (p[0] - centre_x).abs() <= HEAD_HALF_WIDTH * size {
            portrait.grow(p);
        }
    }
    portrait.min[1] -= BELOW_CHIN * (portrait.max[1] - portrait.min[1]);
    portrait
}

/// Where the camera is and how it projects.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Camera {
    /// The eye position.
    pub eye: [f32; 3],
    /// The view-projection matrix (world to clip).
    pub view_projection: Mat4,
    /// The image's right and up directions in world space (unit length).
    pub screen_right: [f32; 3],
    pub screen_up: [f32; 3],
    /// The vertical field of view (radians).
    pub fov_y: f32,
    /// The near and far planes' distances.
    pub near: f32,
    pub far: f32,
}

impl Camera {
    /// A camera that frames `face` (a [`portrait`] box) with a small margin in an image of `aspect`
    /// (width / height), with depth range covering `scene`, from where `orbit` says.
    pub fn framing(face: &Bounds, scene: &Bounds, aspect: f32, orbit: &Orbit) -> Camera {
        let centre = face.centre();
        let half = face.half_extent();
        // The face box's front plane is the nearest part; fit it there.
        let fit = half[1].max(half[0] / aspect).max(1e-6) * (1.0 + MARGIN);
        let front = centre[2] + half[2];
        let distance = fit / (FOV_Y / 2.0).tan();
        let scene_half = scene.half_extent();
        let reach = scene_half.iter().fold(0.0f32, |a, b| a.max(*b)).max(fit);
        let (eye, forward, near, far) = if *orbit == Orbit::FRONT {
            let eye = [centre[0], centre[1], front + distance];
            let near = (eye[2] - scene.max[2]).max(0.0).max(distance * 0.05) * 0.9;
            let far = (eye[2] - scene.min[2]).max(near + reach) * 1.1 + reach * 0.1;
            (eye, [0.0, 0.0, -1.0], near, far)
        } else {
            let (yaw, pitch) = (orbit.yaw_deg.to_radians(), orbit.pitch_deg.to_radians());
            let out = [
                yaw.sin() * pitch.cos(),
                pitch.sin(),
                yaw.cos() * pitch.cos(),
            ];
            let d = (front - centre[2] + distance) * orbit.distance;
            let eye = math::add(centre, math::scale(out, d));
            let radius = math::dot(scene_half, scene_half).sqrt().max(fit);
            let to_scene = math::sub(scene.centre(), eye);
            let span = math::dot(to_scene, to_scene).sqrt();
            let near = (span - radius).max(d * 0.05) * 0.9;
            let far = (span + radius).max(near + reach) * 1.1;
            (eye, math::scale(out, -1.0), near, far)
        };
        let view = math::look_to(eye, forward, [0.0, 1.0, 0.0]);
        let (screen_right, screen_up, _) = math::view_axes(forward, [0.0, 1.0, 0.0]);
        let near = near.max(1e-4);
        let projection = math::perspective(FOV_Y, aspect, near, far);
        Camera {
            eye,
            view_projection: math::mul(&projection, &view),
            screen_right,
            screen_up,
            fov_y: FOV_Y,
            near,
            far,
        }
    }
}

impl Camera {
    /// Where the world point `p` lands in an image of `width` × `height`
    /// pixels: column and row (row 0 at the top).
    /// The whole pixels of a `width` × `height` image that `bounds` can cover,
    /// `margin` pixels wider on every side, as `(x, y, width, height)`; `None`
    /// where a corner lies at or behind the eye (then it can cover any pixel)
    /// or nothing of it is in the image.
    pub(crate) fn pixel_box(
        &self,
        bounds: &Bounds,
        width: u32,
        height: u32,
        margin: u32,
    ) -> Option<(u32, u32, u32, u32)> {
        let m = &self.view_projection;
        let (mut left, mut top) = (f32::INFINITY, f32::INFINITY);
        let (mut right, mut bottom) = (f32::NEG_INFINITY, f32::NEG_INFINITY);
        for corner in 0..8 {
            let p: [f32; 3] = std::array::from_fn(|k| {
                if corner >> k & 1 == 0 {
                    bounds.min[k]
                } else {
                    bounds.max[k]
                }
            });
            let mut c = [0.0f32; 4];
            for (r, value) in c.iter_mut().enumerate() {
                *value = m[0][r] * p[0] + m[1][r] * p[1] + m[2][r] * p[2] + m[3][r];
            }
            if c[3].is_nan() || c[3] <= 1e-6 {
                return None;
            }
            let x = (c[0] / c[3] * 0.5 + 0.5) * width as f32;
            let y = (0.5 - c[1] / c[3] * 0.5) * height as f32;
            left = left.min(x);
            right = right.max(x);
            top = top.min(y);
            bottom = bottom.max(y);
        }
        let clip = |v: f32, max: u32| v.clamp(0.0, max as f32) as u32;
        let margin = margin as f32;
        let (x0, x1) = (
            clip((left - margin).floor(), width),
            clip((right + margin).ceil(), width),
        );
        let (y0, y1) = (
            clip((top - margin).floor(), height),
            clip((bottom + margin).ceil(), height),
        );
        (x1 > x0 && y1 > y0).then_some((x0, y0, x1 - x0, y1 - y0))
    }

    /// The distance along the view direction (clip w) of `bounds`' nearest
    /// corner: primitives drawn in its order are drawn front to back, so the
    /// depth test rejects hidden fragments before they are shaded.
    pub(crate) fn nearest_depth(&self, bounds: &Bounds) -> f32 {
        let m = &self.view_projection;
        (0..8)
            .map(|corner| {
                let p: [f32; 3] = std::array::from_fn(|k| {
                    if corner >> k & 1 == 0 {
                        bounds.min[k]
                    } else {
                        bounds.max[k]
                    }
                });
                m[0][3] * p[0] + m[1][3] * p[1] + m[2][3] * p[2] + m[3][3]
            })
            .fold(f32::INFINITY, f32::min)
    }

    pub(crate) fn pixel_of(&self, p: [f32; 3], width: u32, height: u32) -> [f32; 2] {
        let m = &self.view_projection;
        let mut c = [0.0f32; 4];
        for (r, value) in c.iter_mut().enumerate() {
            *value = m[0][r] * p[0] + m[1][r] * p[1] + m[2][r] * p[2] + m[3][r];
        }
        let w = if c[3].abs() > 1e-12 { c[3] } else { 1e-12 };
        [
            (c[0] / w * 0.5 + 0.5) * width as f32,
            (0.5 - c[1] / w * 0.5) * height as f32,
        ]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `p` in normalised device coordinates.
    fn ndc(camera: &Camera, p: [f32; 3]) -> [f32; 3] {
        let m = &camera.view_projection;
        let mut c = [0.0f32; 4];
        for (r, value) in c.iter_mut().enumerate() {
            *value = m[0][r] * p[0] + m[1][r] * p[1] + m[2][r] * p[2] + m[3][r];
        }
        [c[0] / c[3], c[1] / c[3], c[2] / c[3]]
    }

    #[test]
    fn a_portrait_holds_the_head_but_not_the_neck_or_what_is_far_off() {
        // A face 0.12 high and 0.1 wide, on a head with ears, a crown and hair
        // above it, a neck below, and a hand far to the side.
        let expression = Bounds {
            min: [-0.05, 1.5, 0.0],
            max: [0.05, 1.62, 0.1],
        };
        let points = [
            [0.085, 1.58, -0.02], // the left ear
            [-0.085, 1.58, -0.02],
            [0.0, 1.72, -0.03],  // the crown
            [0.0, 1.735, -0.03], // the hair on it
            [0.0, 1.3, -0.05],   // the neck
            [0.6, 1.6, 0.0],     // a hand beside the head
            [0.0, 2.0, 0.0],     // a lamp far above
        ];
        let fallback = Bounds {
            min: [-1.0; 3],
            max: [1.0; 3],
        };
        let p = portrait(&expression, points, &fallback);
        assert_eq!(p.max[1], 1.735, "the top of the hair");
        assert_eq!([p.min[0], p.max[0]], [-0.085, 0.085], "ear to ear");
        assert!(
            p.min[1] < 1.5 && p.min[1] > 1.48,
            "just below the chin: {p:?}"
        );
        let flat = Bounds {
            min: [0.0; 3],
            max: [0.0; 3],
        };
        assert_eq!(portrait(&flat, points, &fallback), fallback);
        assert_eq!(portrait(&Bounds::EMPTY, points, &fallback), fallback);
    }

    #[test]
    fn a_pixel_box_holds_every_pixel_its_bounds_reach() {
        let face = Bounds {
            min: [-0.08, 1.5, -0.1],
            max: [0.08, 1.75, 0.1],
        };
        let camera = Camera::framing(&face, &face, 1.0, &Orbit::FRONT);
        let (x, y, w, h) = camera.pixel_box(&face, 200, 100, 3).unwrap();
        for corner in [[-0.08, 1.5, 0.1], [0.08, 1.75, -0.1], [0.0, 1.6, 0.0]] {
            let [px, py] = camera.pixel_of(corner, 200, 100);
            assert!(
                px >= x as f32 + 3.0 && px <= (x + w) as f32 - 3.0,
                "{px} in {x}+{w}"
            );
            assert!(
                py >= y as f32 && py <= (y + h) as f32 && y + h <= 100,
                "{py} in {y}+{h}"
            );
        }
        assert!(
            w < 200,
            "a square face in a wide image leaves its sides out"
        );
        // A box round the eye can cover any pixel; one wholly off the image none.
        let round_eye = Bounds {
            min: [
                camera.eye[0] - 1.0,
                camera.eye[1] - 1.0,
                camera.eye[2] - 1.0,
            ],
            max: [
                camera.eye[0] + 1.0,
                camera.eye[1] + 1.0,
                camera.eye[2] + 1.0,
            ],
        };
        assert_eq!(camera.pixel_box(&round_eye, 200, 100, 0), None);
        let off = Bounds {
            min: [50.0, 1.5, -0.1],
            max: [51.0, 1.6, 0.0],
        };
        assert_eq!(camera.pixel_box(&off, 200, 100, 0), None);
    }

    #[test]
    fn the_face_box_fills_the_frame_with_a_margin() {
        let face = Bounds {
            min: [-0.08, 1.5, -0.1],
            max: [0.08, 1.75, 0.1],
        };
        let mut scene = face;
        scene.grow([0.0, 0.0, -0.2]);
        let camera = Camera::framing(&face, &scene, 1.0, &Orbit::FRONT);
        let top = ndc(&camera, [0.0, 1.75, 0.1]);
        assert!(top[1] > 0.85 && top[1] < 1.0, "{top:?}");
        let left = ndc(&camera, [0.08, 1.625, 0.1]);
        assert!(
            left[0] > 0.0,
            "the character's left (+X) is on the image's right"
        );
        let feet = ndc(&camera, [0.0, 0.0, -0.2]);
        assert!(
            feet[2] > 0.0 && feet[2] < 1.0,
            "the whole scene is within the depth range"
        );
        // From the character's left, further off: the face's left side is nearer
        // the image's centre and the whole scene stays in depth.
        let orbit: Orbit = "yaw=60,distance=2".parse().unwrap();
        let side = Camera::framing(&face, &scene, 1.0, &orbit);
        assert!(side.eye[0] > 0.0, "the camera is on the character's left");
        let nose = ndc(&side, [0.0, 1.6, 0.1]);
        assert!(
            nose[0] < 0.0,
            "the nose points to the image's left: {nose:?}"
        );
        let feet = ndc(&side, [0.0, 0.0, -0.2]);
        assert!(feet[2] > 0.0 && feet[2] < 1.0);
    }

    #[test]
    fn orbits_parse_and_refuse_nonsense() {
        let o: Orbit = "pitch=10, yaw=-30".parse().unwrap();
        assert_eq!((o.yaw_deg, o.pitch_deg, o.distance), (-30.0, 10.0, 1.0));
        assert_eq!("".parse::<Orbit>().unwrap(), Orbit::FRONT);
        for bad in ["yaw", "roll=3", "pitch=95", "distance=0", "yaw=abc"] {
            assert!(bad.parse::<Orbit>().is_err(), "{bad}");
        }
    }
}
