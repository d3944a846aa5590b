//! The camera: a portrait of the head whose meshes carry face targets, seen
//! from the front (looking along −Z at a face that looks toward +Z), so the
//! character's left is on the image's right.

use crate::math::{self, Bounds, Mat4, Vec3};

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
}

impl Camera {
    /// A camera that frames `face` (a [`portrait`] box) with a small margin in an image of `aspect`
    /// (width / height), with depth range covering `scene`.
    pub fn framing(face: &Bounds, scene: &Bounds, aspect: f32) -> Camera {
        let centre = face.centre();
        let half = face.half_extent();
        // The face box's front plane is the nearest part; fit it there.
        let fit = half[1].max(half[0] / aspect).max(1e-6) * (1.0 + MARGIN);
        let front = centre[2] + half[2];
        let distance = fit / (FOV_Y / 2.0).tan();
        let eye = [centre[0], centre[1], front + distance];
        let scene_half = scene.half_extent();
        let reach = scene_half.iter().fold(0.0f32, |a, b| a.max(*b)).max(fit);
        let near = (eye[2] - scene.max[2]).max(0.0).max(distance * 0.05) * 0.9;
        let far = (eye[2] - scene.min[2]).max(near + reach) * 1.1 + reach * 0.1;
        let view = math::look_to(eye, [0.0, 0.0, -1.0], [0.0, 1.0, 0.0]);
        let projection = math::perspective(FOV_Y, aspect, near.max(1e-4), far);
        Camera {
            eye,
            view_projection: math::mul(&projection, &view),
        }
    }
}

impl Camera {
    /// Where the world point `p` lands in an image of `width` × `height`
    /// pixels: column and row (row 0 at the top).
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
    fn the_face_box_fills_the_frame_with_a_margin() {
        let face = Bounds {
            min: [-0.08, 1.5, -0.1],
            max: [0.08, 1.75, 0.1],
        };
        let mut scene = face;
        scene.grow([0.0, 0.0, -0.2]);
        let camera = Camera::framing(&face, &scene, 1.0);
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
    }
}
