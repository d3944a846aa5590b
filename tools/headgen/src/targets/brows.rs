//! Brow targets: the left brow down (and in), both inner brows up, the left outer brow up.

use glam::Vec3;

use crate::anatomy::Anatomy;
use crate::math::{bump, smoothstep};
use crate::model::Tag;
use crate::targets::regions::brow;

/// Where along the brow (0 inner end .. 1 outer end) `browInnerUp` hands over to
/// `browOuterUp`: their weights add up to 1, so both together lift the whole brow 1 cm.
const BROW_SPLIT: (f32, f32) = (0.1, 0.6);

/// `browDownLeft`: the left brow lowers and draws toward the midline, most at its inner end.
pub fn down(a: &Anatomy, p: Vec3, t: &Tag) -> Vec3 {
    let (v, s) = brow(a, p, t, 2.4, 1.2);
    let sp = &a.brow.spine;
    let outside = (sp.x_min() - p.x).max(p.x - sp.x_max()).max(0.0);
    let w = v * bump(outside, 1.3);
    let s = s.clamp(0.0, 1.0);
    Vec3::new(-0.45 * (1.0 - 0.5 * s), -0.60 * (1.0 - 0.55 * s), 0.10) * w
}

/// `browInnerUp`: both inner brows and the skin between them rise (and draw in a little).
pub fn inner_up(a: &Anatomy, p: Vec3, t: &Tag) -> Vec3 {
    let q = Vec3::new(p.x.abs(), p.y, p.z);
    let (v, s) = brow(a, q, t, 3.2, 1.2);
    let w = v * (1.0 - smoothstep(BROW_SPLIT.0, BROW_SPLIT.1, s));
    let medial = -0.10 * smoothstep(0.0, 1.0, p.x.abs()) * p.x.signum();
    Vec3::new(medial, 1.0, 0.06) * w
}

/// `browOuterUpLeft`: the outer part of the left brow rises.
pub fn outer_up(a: &Anatomy, p: Vec3, t: &Tag) -> Vec3 {
    let (v, s) = brow(a, p, t, 2.6, 1.0);
    let sp = &a.brow.spine;
    let beyond = (p.x - sp.x_max()).max(0.0);
    let w = v * smoothstep(BROW_SPLIT.0, BROW_SPLIT.1, s) * bump(beyond, 1.3);
    Vec3::new(0.04, 1.0, 0.0) * w
}
