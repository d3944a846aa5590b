//! Lip targets: funnel, pucker, sideways shift, roll, shrug, press, lower-lip down and
//! upper-lip up.

use glam::Vec3;

use crate::anatomy::Anatomy;
use crate::math::{bump, ellipse_bump, smoothstep};
use crate::model::Tag;
use crate::targets::regions::{
    across_lip, corner_taper, is_face, left_half, lip_weight, lips_weight, moves_with_lips, seam_y,
};

/// `mouthFunnel`: the lips round into an open funnel: corners in, lips forward and apart.
pub fn funnel(a: &Anatomy, p: Vec3, t: &Tag) -> Vec3 {
    let w = lips_weight(a, p, t, 0.9);
    let xi = a.corner_inner.x;
    let open = bump(p.x, xi * 1.15);
    let up = lip_weight(a, p, t, true, 0.7);
    let low = lip_weight(a, p, t, false, 0.7);
    Vec3::new(-0.30 * p.x, 0.0, 0.45) * w + Vec3::new(0.0, 0.24 * open, 0.0) * up
        - Vec3::new(0.0, 0.32 * open, 0.0) * low
}

/// `mouthPucker`: the lips narrow and push forward, closed.
pub fn pucker(a: &Anatomy, p: Vec3, t: &Tag) -> Vec3 {
    let w = lips_weight(a, p, t, 1.0);
    let s = seam_y(a, p.x);
    Vec3::new(-0.40 * p.x, -0.12 * (p.y - s).clamp(-1.0, 1.0), 0.65) * w
}

/// `mouthLeft`: the whole mouth shifts toward the character's left (+X).
pub fn shift_left(a: &Anatomy, p: Vec3, t: &Tag) -> Vec3 {
    if !moves_with_lips(t) || p.z < 1.0 {
        return Vec3::ZERO;
    }
    let m = a.seam.at(0.0);
    let w = smoothstep(0.0, 0.55, ellipse_bump(p.x, p.y - m.y, 4.0, 2.6));
    Vec3::new(0.75, 0.0, -0.05) * w
}

/// Rolls one lip in over the teeth: its outer edge moves toward the cut and back.
fn roll(a: &Anatomy, p: Vec3, t: &Tag, upper: bool) -> Vec3 {
    let w = lip_weight(a, p, t, upper, 0.35);
    if w == 0.0 {
        return Vec3::ZERO;
    }
    let f = across_lip(a, p, upper);
    let taper = 1.0 - smoothstep(0.6 * a.corner_inner.x, a.corner_outer.x, p.x.abs());
    let toward = if upper { -0.38 } else { 0.42 };
    Vec3::new(0.0, toward * f.min(1.0), -0.28 - 0.16 * f.min(1.0)) * (w * taper)
}

/// `mouthRollLower`: the lower lip rolls in.
pub fn roll_lower(a: &Anatomy, p: Vec3, t: &Tag) -> Vec3 {
    roll(a, p, t, false)
}

/// `mouthRollUpper`: the upper lip rolls in.
pub fn roll_upper(a: &Anatomy, p: Vec3, t: &Tag) -> Vec3 {
    roll(a, p, t, true)
}

/// `mouthShrugLower`: the chin boss and lower lip push up (the upper lip gives a little).
pub fn shrug_lower(a: &Anatomy, p: Vec3, t: &Tag) -> Vec3 {
    if !moves_with_lips(t) || p.z < 2.0 {
        return Vec3::ZERO;
    }
    let yr = a.seam.at(0.0).y - 0.5;
    let v = if p.y > yr {
        bump(p.y - yr, 1.1)
    } else {
        smoothstep(a.chin.y, a.chin.y + 2.5, p.y)
    };
    Vec3::new(0.0, 0.45, 0.28) * (v * bump(p.x, 3.0))
}

/// `mouthShrugUpper`: the upper lip pushes up and forward (the lower lip follows a little).
pub fn shrug_upper(a: &Anatomy, p: Vec3, t: &Tag) -> Vec3 {
    if !moves_with_lips(t) || p.z < 2.0 {
        return Vec3::ZERO;
    }
    let yr = a.seam.at(0.0).y + 0.35;
    let v = if p.y < yr {
        bump(yr - p.y, 1.0)
    } else {
        bump(p.y - yr, 1.2)
    };
    Vec3::new(0.0, 0.22, 0.18) * (v * bump(p.x, 2.8))
}

/// `mouthPressLeft`: the left half of the lips presses together and thins.
pub fn press(a: &Anatomy, p: Vec3, t: &Tag) -> Vec3 {
    let w = lips_weight(a, p, t, 0.5) * left_half(p.x);
    if w == 0.0 {
        return Vec3::ZERO;
    }
    let s = seam_y(a, p.x);
    Vec3::new(0.08, -0.55 * (p.y - s).clamp(-1.2, 1.2), -0.12) * w
}

/// `mouthLowerDownLeft`: the left half of the lower lip is pulled down off the teeth.
pub fn lower_down(a: &Anatomy, p: Vec3, t: &Tag) -> Vec3 {
    let w = lip_weight(a, p, t, false, 1.1) * left_half(p.x) * corner_taper(a, p.x);
    Vec3::new(0.0, -0.65, 0.10) * w
}

/// `mouthUpperUpLeft`: the left half of the upper lip is raised off the teeth; the nose
/// wing above lifts a little.
pub fn upper_up(a: &Anatomy, p: Vec3, t: &Tag) -> Vec3 {
    let w = lip_weight(a, p, t, true, 1.1) * left_half(p.x) * corner_taper(a, p.x);
    // Most at the lip's middle-outer thirds.
    let thirds = 0.8 + 0.2 * smoothstep(0.0, 0.8, p.x.abs());
    let wing = if is_face(t) && p.z > 2.0 {
        ellipse_bump(p.x - a.nose_wing.x, p.y - a.nose_wing.y, 1.0, 1.0)
    } else {
        0.0
    };
    Vec3::new(0.0, 0.75, 0.10) * (w * thirds) + Vec3::new(0.0, 0.18, 0.0) * wing
}
