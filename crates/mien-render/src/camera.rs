//! The camera: a portrait of the meshes that carry face targets, seen from the
//! front (looking along −Z at a face that looks toward +Z), so the character's
//! left is on the image's right.

use crate::math::{self, Bounds, Mat4};

/// The vertical field of view, a portrait lens (about 85 mm on full frame).
const FOV_Y: f32 = 0.28;
/// The margin around the face box, as a fraction of its half size.
const MARGIN: f32 = 0.08;

/// Where the camera is and how it projects.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Camera {
    /// The eye position.
    pub eye: [f32; 3],
    /// The view-projection matrix (world to clip).
    pub view_projection: Mat4,
}

impl Camera {
    /// A camera that frames `face` with a small margin in an image of `aspect`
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
