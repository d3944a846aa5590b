//! Left-eye targets: blink, wide, squint and gaze (the eyeball turns about its centre;
//! the lids follow looking up and down). The right eye's are their mirror images.

use glam::{Quat, Vec3};

use crate::anatomy::Anatomy;
use crate::math::{bump, ellipse_bump};
use crate::model::{Part, Side, Tag};
use crate::targets::regions::{LidZone, keep_off_eyeball, lid_gap, lid_open, lid_zone};

/// Moves the lids: the upper lid edge by `up_edge` (a vector at full opening) with the
/// lid above following up to `up_reach` cm, and likewise the lower lid.
fn lids(
    a: &Anatomy,
    p: Vec3,
    t: &Tag,
    up: impl Fn(f32) -> Vec3,
    up_reach: f32,
    low: impl Fn(f32) -> Vec3,
    low_reach: f32,
) -> Vec3 {
    let d = match lid_zone(a, p, t) {
        Some(LidZone::Upper(dist)) => up(p.x) * bump(dist, up_reach),
        Some(LidZone::Lower(dist)) => low(p.x) * bump(dist, low_reach),
        None => Vec3::ZERO,
    };
    keep_off_eyeball(a, p, d)
}

/// `eyeBlinkLeft`: the upper lid comes down over the eye to meet the lower lid, which
/// rises a little.
pub fn blink(a: &Anatomy, p: Vec3, t: &Tag) -> Vec3 {
    lids(
        a,
        p,
        t,
        |x| lid_gap(a, x) * 0.82,
        1.2,
        |x| -lid_gap(a, x) * 0.18,
        0.7,
    )
}

/// `eyeWideLeft`: the upper lid rises, the lower drops a little.
pub fn wide(a: &Anatomy, p: Vec3, t: &Tag) -> Vec3 {
    lids(
        a,
        p,
        t,
        |x| Vec3::new(0.0, 0.50 * lid_open(a, x), 0.0),
        1.3,
        |x| Vec3::new(0.0, -0.10 * lid_open(a, x), 0.0),
        0.7,
    )
}

/// The left lower lid pushed up by the cheek: its edge rises `share` of the opening,
/// the skin below following for 1.2 cm (for smiles and the cheek raiser).
pub fn lower_lid_lift(a: &Anatomy, p: Vec3, t: &Tag, share: f32) -> Vec3 {
    lids(
        a,
        p,
        t,
        |_| Vec3::ZERO,
        1.0,
        |x| -lid_gap(a, x) * share,
        1.2,
    )
}

/// How far (cm) the left lower lid edge rises at `x` in `eyeSquintLeft`: up to a
/// straight line just above the chord between the eye's corners, staying below the
/// upper lid.
fn squint_rise(a: &Anatomy, x: f32) -> f32 {
    let (x0, x1) = (a.eye.upper.x_min(), a.eye.upper.x_max());
    let (y0, y1) = (a.eye.upper.at(x0).y, a.eye.upper.at(x1).y);
    let f = ((x - x0) / (x1 - x0)).clamp(0.0, 1.0);
    let line = y0 + (y1 - y0) * f + 0.06;
    let up = a.eye.upper.at(x).y - 0.35 * a.eye_gap(x);
    (line.min(up) - a.eye.lower.at(x).y).max(0.0)
}

/// `eyeSquintLeft`: the lower lid rises and straightens and the skin under it bunches
/// up; the upper lid drops slightly.
pub fn squint(a: &Anatomy, p: Vec3, t: &Tag) -> Vec3 {
    let d = lids(
        a,
        p,
        t,
        |x| lid_gap(a, x) * 0.12,
        0.7,
        |x| Vec3::new(0.0, squint_rise(a, x), 0.0),
        1.1,
    );
    let mut extra = Vec3::ZERO;
    if let Some(LidZone::Lower(dist)) = lid_zone(a, p, t) {
        let mid = (a.eye.upper.x_min() + a.eye.upper.x_max()) * 0.5;
        let half = (a.eye.upper.x_max() - a.eye.upper.x_min()) * 0.5;
        extra = Vec3::new(0.0, 0.10, 0.06)
            * ellipse_bump(p.x - mid, dist, half + 0.6, 1.6)
            * (dist > 0.0) as u8 as f32;
    }
    d + extra
}

/// Eyeball rotation for a gaze target: `pitch` turns the front up (+) or down, `yaw`
/// turns it toward +X (+) or −X.
fn turn_eye(a: &Anatomy, p: Vec3, t: &Tag, pitch: f32, yaw: f32) -> Vec3 {
    if !matches!(
        t.part,
        Part::Eye {
            side: Side::Left,
            ..
        }
    ) {
        return Vec3::ZERO;
    }
    let c = a.eye.centre;
    let q = Quat::from_rotation_y(yaw) * Quat::from_rotation_x(-pitch);
    c + q * (p - c) - p
}

/// `eyeLookUpLeft`: the eye turns up 25°, the upper lid follows a little.
pub fn look_up(a: &Anatomy, p: Vec3, t: &Tag) -> Vec3 {
    let lid = lids(
        a,
        p,
        t,
        |x| Vec3::new(0.0, 0.14 * lid_open(a, x), 0.0),
        1.0,
        |x| Vec3::new(0.0, 0.05 * lid_open(a, x), 0.0),
        0.6,
    );
    lid + turn_eye(a, p, t, 25f32.to_radians(), 0.0)
}

/// `eyeLookDownLeft`: the eye turns down 28°, the upper lid follows it down.
pub fn look_down(a: &Anatomy, p: Vec3, t: &Tag) -> Vec3 {
    let lid = lids(
        a,
        p,
        t,
        |x| lid_gap(a, x) * 0.38,
        1.1,
        |x| Vec3::new(0.0, -0.05 * lid_open(a, x), 0.0),
        0.6,
    );
    lid + turn_eye(a, p, t, -28f32.to_radians(), 0.0)
}

/// `eyeLookInLeft`: the left eye turns 28° toward the nose (−X).
pub fn look_in(a: &Anatomy, p: Vec3, t: &Tag) -> Vec3 {
    turn_eye(a, p, t, 0.0, -28f32.to_radians())
}

/// `eyeLookOutLeft`: the left eye turns 30° away from the nose (+X).
pub fn look_out(a: &Anatomy, p: Vec3, t: &Tag) -> Vec3 {
    turn_eye(a, p, t, 0.0, 30f32.to_radians())
}
