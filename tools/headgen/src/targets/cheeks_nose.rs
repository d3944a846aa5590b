//! Cheek and nose targets: puff, left cheek squint, left nose sneer.

use glam::Vec3;

use crate::anatomy::Anatomy;
use crate::math::ellipse_bump;
use crate::model::Tag;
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

/// `cheekSquintLeft`: the left cheek lifts toward the eye.
pub fn squint(a: &Anatomy, p: Vec3, t: &Tag) -> Vec3 {
    if !is_face(t) || p.z < 1.0 {
        return Vec3::ZERO;
    }
    let c = a.cheek;
    Vec3::new(0.0, 0.30, 0.12) * ellipse_bump(p.x - c.x, p.y - c.y, 2.0, 1.8)
}

/// `noseSneerLeft`: the left nose wing and the skin beside the nose pull up; the upper
/// lip's left half follows a little.
pub fn sneer(a: &Anatomy, p: Vec3, t: &Tag) -> Vec3 {
    let lip = Vec3::new(0.0, 0.16, 0.0) * (lip_weight(a, p, t, true, 0.6) * left_half(p.x));
    if !is_face(t) || p.z < 2.0 {
        return lip;
    }
    let n = a.nose_wing;
    let wing = ellipse_bump(p.x - n.x, p.y - n.y, 1.1, 1.3);
    let side = ellipse_bump(p.x - 1.1, p.y - 1.4, 0.9, 1.4);
    Vec3::new(0.06, 0.45, 0.04) * wing + Vec3::new(-0.04, 0.22, 0.02) * side + lip
}
