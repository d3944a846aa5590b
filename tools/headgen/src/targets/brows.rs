//! Brow targets: the left brow down (and in), both inner brows up, the left outer brow up.

use glam::Vec3;

use crate::anatomy::Anatomy;
use crate::math::{bump, smoothstep};
use crate::model::Tag;
use crate::targets::regions::brow;

/// `browDownLeft`: the left brow lowers and draws toward the midline, most at its inner end.
pub fn down(a: &Anatomy, p: Vec3, t: &Tag) -> Vec3 {
    let (v, s) = brow(a, p, t, 2.4, 1.2);
    let sp = &a.brow.spine;
    let outside = (sp.x_min() - p.x).max(p.x - sp.x_max()).max(0.0);
    let w = v * bump(outside, 1.3);
    let s = s.clamp(0.0, 1.0);
    Vec3::new(-0.38 * (1.0 - 0.5 * s), -0.95 * (1.0 - 0.4 * s), 0.12) * w
}

/// `browInnerUp`: both inner brows and the skin between them rise (and draw in a little).
pub fn inner_up(a: &Anatomy, p: Vec3, t: &Tag) -> Vec3 {
    let q = Vec3::new(p.x.abs(), p.y, p.z);
    let (v, s) = brow(a, q, t, 3.2, 1.2);
    let w = v * (1.0 - smoothstep(0.0, 0.75, s));
    let medial = -0.10 * smoothstep(0.0, 1.0, p.x.abs()) * p.x.signum();
    Vec3::new(medial, 1.05, 0.06) * w
}

/// `browOuterUpLeft`: the outer part of the left brow rises.
pub fn outer_up(a: &Anatomy, p: Vec3, t: &Tag) -> Vec3 {
    let (v, s) = brow(a, p, t, 2.6, 1.0);
    let sp = &a.brow.spine;
    let beyond = (p.x - sp.x_max()).max(0.0);
    let w = v * smoothstep(0.25, 0.85, s) * bump(beyond, 1.3);
    Vec3::new(0.04, 0.95, 0.0) * w
}
