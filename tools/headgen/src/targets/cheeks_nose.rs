//! Cheek and nose targets: puff, left cheek squint, left nose sneer.

use glam::Vec3;

use crate::anatomy::Anatomy;
use crate::math::{bump, ellipse_bump, smoothstep};
use crate::model::Tag;
use crate::targets::eyes::lower_lid_lift;
use crate::targets::regions::{is_face, left_half, lip_weight, lips_weight};

/// `cheekPuff`: both cheeks blow out sideways and forward; the lips push out a little.
pub fn puff(a: &Anatomy, p: Vec3, t: &Tag) -> Vec3 {
    let lips = Vec3::new(0.0, 0.0, 0.10) * lips_weight(a, p, t, 0.4);
    if !is_face(t) || p.z < 1.0 {
        return lips;
    }
    let w = ellipse_bump(p.x.abs() - 3.6, p.y + 3.0, 2.3, 2.3);
    Vec3::new(0.50 * p.x.signum(), 0.0, 0.30) * w + lips
}

/// `cheekSquintLeft`: the apple of the left cheek lifts 6 mm toward the eye and bulges
/// forward, pushing the lower lid up a third of the opening.
pub fn squint(a: &Anatomy, p: Vec3, t: &Tag) -> Vec3 {
    let lid = lower_lid_lift(a, p, t, 0.2);
    if !is_face(t) || p.z < 1.0 {
        return lid;
    }
    let c = a.cheek;
    Vec3::new(0.0, 0.60, 0.25) * ellipse_bump(p.x - c.x, p.y - c.y, 2.4, 2.2) + lid
}

/// `noseSneerLeft`: the left nose wing lifts 6 mm and the skin beside the nose 3.5 mm;
/// the skin of the nose bridge bunches up into a crease across it (the left half of it,
/// so both sneers make the whole crease), which the normal deltas shade; the inner brow
/// comes down a little and the upper lip's left half follows the wing up.
pub fn sneer(a: &Anatomy, p: Vec3, t: &Tag) -> Vec3 {
    let lip = Vec3::new(0.0, 0.25, 0.0) * (lip_weight(a, p, t, true, 0.6) * left_half(p.x));
    if !is_face(t) || p.z < 2.0 {
        return lip;
    }
    let n = a.nose_wing;
    let wing = ellipse_bump(p.x - n.x, p.y - n.y, 1.2, 1.4);
    let side = ellipse_bump(p.x - 1.1, p.y - 1.2, 1.0, 1.6);
    // The bridge: skin below the crease line pushed up, a groove along the line.
    let half = smoothstep(-0.9, 0.9, p.x);
    let across = bump(p.x, 1.5) * half;
    let dy = p.y - SNEER_CREASE_Y;
    let bunch = across * ellipse_bump(0.0, dy + 0.9, 1.0, 1.2);
    let groove = across * bump(dy, 0.6);
    let brow = across * bump(p.y - (SNEER_CREASE_Y + 1.4), 1.0);
    Vec3::new(0.06, 0.60, 0.05) * wing
        + Vec3::new(-0.04, 0.35, 0.03) * side
        + Vec3::new(0.0, 0.22, 0.06) * bunch
        + Vec3::new(0.0, -0.05, -0.28) * groove
        + Vec3::new(0.0, -0.15, 0.0) * brow
        + lip
}

/// How `noseSneerLeft` bends the normals beyond what its coarse geometry shows: along
/// the crease the skin folds to face down (so the crease shades as a line in either
/// style), just below it the bunched skin faces up.
pub fn sneer_bend(_: &Anatomy, p: Vec3, t: &Tag) -> Vec3 {
    if !is_face(t) || p.z < 2.0 {
        return Vec3::ZERO;
    }
    let across = bump(p.x, 1.5) * smoothstep(-0.9, 0.9, p.x);
    let dy = p.y - SNEER_CREASE_Y;
    Vec3::new(0.0, -1.6, -0.5) * (across * bump(dy, 0.7))
        + Vec3::new(0.0, 0.8, 0.0) * (across * bump(dy + 0.75, 0.5))
}

/// Height (cm) of the crease across the nose bridge in `noseSneer`.
/// (at a row of the mesh's vertices, so the crease is as sharp as the mesh allows).
const SNEER_CREASE_Y: f32 = 2.4;
