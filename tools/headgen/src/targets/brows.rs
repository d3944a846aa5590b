//! Brow targets: the left brow down (and in), both inner brows up, the left outer brow up.

use glam::Vec3;

use crate::anatomy::Anatomy;
use crate::math::{bump, smoothstep};
use crate::model::Tag;
use crate::targets::regions::{brow, is_face};

/// Where along the brow (0 inner end .. 1 outer end) `browInnerUp` hands over to
/// `browOuterUp`: their weights add up to 1, so both together lift the whole brow 1 cm.
const BROW_SPLIT: (f32, f32) = (0.1, 0.6);

/// `browDownLeft`: the left brow lowers 7.5 mm at its inner end (3.4 mm at the outer)
/// and draws 6 mm toward the midline, bulging forward a little over the eye: AU 4 at its
/// strongest, so a frown reads at a glance.
pub fn down(a: &Anatomy, p: Vec3, t: &Tag) -> Vec3 {
    let (v, s) = brow(a, p, t, 2.4, 1.2);
    let sp = &a.brow.spine;
    let outside = (sp.x_min() - p.x).max(p.x - sp.x_max()).max(0.0);
    let w = v * bump(outside, 1.3);
    let s = s.clamp(0.0, 1.0);
    Vec3::new(-0.60 * (1.0 - 0.5 * s), -0.75 * (1.0 - 0.55 * s), 0.16) * w
}

/// How `browDownLeft` bends the normals: the frown's vertical furrow between the brows
/// (AU 4 bunches the glabella's skin into it), left of the midline, whose walls face
/// each other so it shades as a short vertical line in either style.
pub fn down_bend(a: &Anatomy, p: Vec3, t: &Tag) -> Vec3 {
    if !is_face(t) || p.z < 0.0 {
        return Vec3::ZERO;
    }
    let sp = &a.brow.spine;
    let inner = sp.at(sp.x_min());
    let x = GLABELLA_FURROW_X;
    let along = bump(p.y - (inner.y + 0.2), 1.3);
    let dx = p.x - x;
    let wall = -(dx / 0.3).clamp(-1.0, 1.0);
    Vec3::new(1.3 * wall, 0.0, -0.5) * (along * bump(dx, 0.6))
}

/// Distance (cm) of the frown's furrow from the midline: about half way to the brow's
/// inner end, as on real faces.
const GLABELLA_FURROW_X: f32 = 0.65;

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
