//! Left mouth-corner targets: smile, frown, dimple and stretch. Each moves the corner
//! and lets the lips and cheek around it follow with an elliptical falloff.

use glam::Vec3;

use crate::anatomy::Anatomy;
use crate::math::{bump, ellipse_bump};
use crate::model::Tag;
use crate::targets::eyes::lower_lid_lift;
use crate::targets::regions::{across_lip, left_half, lip_weight, lips_weight, moves_with_lips};

/// Falloff round the left mouth corner with different reaches toward the midline and
/// outward (`rx_in`, `rx_out`) and up and down (`ry_up`, `ry_down`), cm.
fn around_corner(
    a: &Anatomy,
    p: Vec3,
    t: &Tag,
    rx_in: f32,
    rx_out: f32,
    ry_up: f32,
    ry_down: f32,
) -> f32 {
    if !moves_with_lips(t) || p.z < 1.0 {
        return 0.0;
    }
    let c = a.corner_outer;
    let (dx, dy) = (p.x - c.x, p.y - c.y);
    ellipse_bump(
        dx,
        dy,
        if dx < 0.0 { rx_in } else { rx_out },
        if dy > 0.0 { ry_up } else { ry_down },
    )
}

/// How far (cm) the left mouth corner moves in `mouthSmileLeft`: 1.4 up, 1.0 out and 0.9
/// back, about 2 cm in all.
const SMILE_CORNER: Vec3 = Vec3::new(1.0, 1.4, -0.9);

/// `mouthSmileLeft`: the left corner goes up, out and back. Along the lips the lift grows
/// with the square of the distance from the midline (so the two smiles together bend the
/// mouth line into a curve), the lower lip thins a little, the cheek above bunches up and
/// forward and pushes the lower lid up.
pub fn smile(a: &Anatomy, p: Vec3, t: &Tag) -> Vec3 {
    let xo = a.corner_outer.x;
    let around = around_corner(a, p, t, 1.5, 3.0, 3.4, 2.4);
    let along = if p.x <= xo {
        (p.x / xo).powi(2) * left_half(p.x)
    } else {
        bump(p.x - xo, 2.4)
    };
    let w = around.max(along * lips_weight(a, p, t, 1.3));
    let cheek = if moves_with_lips(t) && p.z > 1.0 {
        ellipse_bump(
            p.x - (a.corner_outer.x + 1.0),
            p.y - (a.corner_outer.y + 2.0),
            2.3,
            2.6,
        )
    } else {
        0.0
    };
    let thin = 0.15 * across_lip(a, p, false) * lip_weight(a, p, t, false, 0.3);
    SMILE_CORNER * w
        + Vec3::new(0.05, 0.45, 0.35) * cheek
        + Vec3::new(0.0, thin * w, 0.0)
        + lower_lid_lift(a, p, t, 0.19)
}

/// `mouthFrownLeft`: the left corner is pulled down.
pub fn frown(a: &Anatomy, p: Vec3, t: &Tag) -> Vec3 {
    Vec3::new(0.20, -1.00, -0.08) * around_corner(a, p, t, 2.6, 2.2, 1.6, 2.8)
}

/// `mouthDimpleLeft`: the left corner is pulled back and a little out.
pub fn dimple(a: &Anatomy, p: Vec3, t: &Tag) -> Vec3 {
    Vec3::new(0.22, 0.05, -0.35) * around_corner(a, p, t, 1.6, 1.5, 1.5, 1.5)
}

/// `mouthStretchLeft`: the left corner is pulled out and down; the lower lip stretches.
pub fn stretch(a: &Anatomy, p: Vec3, t: &Tag) -> Vec3 {
    let w = around_corner(a, p, t, 2.8, 2.6, 1.8, 2.4);
    let low = lip_weight(a, p, t, false, 0.6) * left_half(p.x);
    Vec3::new(0.85, -0.30, -0.20) * w + Vec3::new(0.0, -0.15, 0.0) * low
}
