//! `tongueOut`: the tongue slides forward out of the mouth, its tip most.

use glam::Vec3;

use crate::anatomy::Anatomy;
use crate::math::smoothstep;
use crate::model::{Part, Tag};

/// `tongueOut`: the front of the tongue moves forward 2.4 cm and up over the lower teeth.
pub fn out(_a: &Anatomy, p: Vec3, t: &Tag) -> Vec3 {
    if t.part != Part::Tongue {
        return Vec3::ZERO;
    }
    let c = t.anchor;
    let f = smoothstep(c.z - 1.5, c.z + 2.1, p.z);
    Vec3::new(0.0, 0.55 * f, 2.4 * f)
}
