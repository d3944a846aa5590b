//! Jaw targets (open, forward, sideways) and `mouthClose`, which brings the lips together
//! while the jaw is open.

use glam::{Quat, Vec3};

use crate::anatomy::Anatomy;
use crate::model::{Lip, Part, Tag};
use crate::targets::regions::{jaw_lens, jaw_weight, lip_weight};

/// A turn of the jaw about the hinge's X axis, in radians ...
const JAW_TURN_RAD: f32 = 0.30;

/// ... whose path, this many times over, is `jawOpen` = 1: the widest a jaw opens,
/// as ARKit has it (a face's own `aa` viseme is about 0.4 of it, speech peaks near
/// 0.45 and surprise at 0.65 through mien's map), not the widest the head shows.
const JAW_OPEN_REACH: f32 = 1.6;

/// Where a point carried rigidly by the jaw goes at full `jawOpen`.
fn jaw_rotate(a: &Anatomy, p: Vec3) -> Vec3 {
    (a.hinge + Quat::from_rotation_x(JAW_TURN_RAD) * (p - a.hinge) - p) * JAW_OPEN_REACH
}

/// `jawOpen`: the lower lip, chin, lower teeth and tongue turn down about the jaw hinge.
pub fn open(a: &Anatomy, p: Vec3, t: &Tag) -> Vec3 {
    let w = jaw_weight(a, p, t);
    if w == 0.0 {
        Vec3::ZERO
    } else {
        jaw_rotate(a, p) * w
    }
}

/// `jawForward`: the jaw slides forward.
pub fn forward(a: &Anatomy, p: Vec3, t: &Tag) -> Vec3 {
    Vec3::new(0.0, 0.0, 0.6) * jaw_weight(a, p, t)
}

/// `jawLeft`: the jaw slides toward the character's left (+X).
pub fn left(a: &Anatomy, p: Vec3, t: &Tag) -> Vec3 {
    Vec3::new(0.7, 0.0, 0.0) * jaw_weight(a, p, t)
}

/// Share of the lip gap that the upper lip closes in `mouthClose`; the lower lip takes
/// back the rest of the jaw's motion.
const CLOSE_UPPER_SHARE: f32 = 0.3;

/// `mouthClose`: with the jaw open, the lips meet: the lower lip (and the corners) take
/// back most of the jaw's motion of the lip cut and the upper lip comes down the rest,
/// so `jawOpen` = `mouthClose` gives closed lips over an open jaw.
pub fn close(a: &Anatomy, p: Vec3, t: &Tag) -> Vec3 {
    let x = if matches!(t.part, Part::MouthBag { .. }) {
        t.anchor.x
    } else {
        p.x
    };
    let xi = a.corner_inner.x;
    let s = a.seam.at(x.clamp(-xi, xi));
    let gap = jaw_rotate(a, s) * jaw_lens(a, x);
    // The upper lip only comes down; the lower lip takes back the rest, depth included.
    let upper_move = Vec3::new(0.0, gap.y * CLOSE_UPPER_SHARE, 0.0);
    let lower_move = upper_move - gap;
    if t.lip == Lip::Corner {
        return lower_move;
    }
    let up = lip_weight(a, p, t, true, 1.0);
    let low = lip_weight(a, p, t, false, 0.6);
    upper_move * up + lower_move * low
}
