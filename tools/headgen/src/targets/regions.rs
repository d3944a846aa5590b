//! Weights that say how much of a facial region a vertex belongs to: the lips and the
//! lip cut, the jaw, the left eye's lids and the left brow.

use glam::Vec3;

use crate::anatomy::Anatomy;
use crate::math::{bump, lerp, polygon_distance, smoothstep};
use crate::model::{Lid, Lip, Part, Side, Tag};

/// Whether a vertex is skin of the face proper (mask, or a lid margin's outer ring).
pub fn is_face(t: &Tag) -> bool {
    matches!(t.part, Part::Face | Part::LidMargin { inner: false, .. })
}

/// Whether a vertex is the face or the front of the mouth cavity: what lip fields move.
pub fn moves_with_lips(t: &Tag) -> bool {
    is_face(t) || matches!(t.part, Part::MouthBag { .. })
}

/// Height of the lip line at `x`, extended past the mouth corners toward the ears.
pub fn seam_y(a: &Anatomy, x: f32) -> f32 {
    let ax = x.abs();
    let xo = a.corner_outer.x;
    if ax <= xo {
        a.seam.at(ax).y
    } else {
        a.seam.at(xo).y + (ax - xo) * 0.45
    }
}

/// How far below the lip line a point is (negative above it).
pub fn below_seam(a: &Anatomy, p: Vec3) -> f32 {
    seam_y(a, p.x) - p.y
}

/// Which side of the lip cut a vertex is on: +1 upper, −1 lower, 0 on a corner.
pub fn lip_side(a: &Anatomy, p: Vec3, t: &Tag) -> f32 {
    match t.lip {
        Lip::Upper => 1.0,
        Lip::Lower => -1.0,
        Lip::Corner => 0.0,
        Lip::None => {
            if below_seam(a, p) > 0.0 {
                -1.0
            } else {
                1.0
            }
        }
    }
}

/// Weight of the upper (`upper`) or lower lip at a vertex: 1 on the lip, falling to 0
/// at `reach` cm outside its outline; vertices on the other side of the cut get 0, a
/// mouth corner counts for both lips.
pub fn lip_weight(a: &Anatomy, p: Vec3, t: &Tag, upper: bool, reach: f32) -> f32 {
    if !moves_with_lips(t) {
        return 0.0;
    }
    let side = lip_side(a, p, t);
    if (upper && side < 0.0) || (!upper && side > 0.0) {
        return 0.0;
    }
    if t.lip != Lip::None {
        return 1.0;
    }
    let poly = if upper {
        &a.upper_lip_poly
    } else {
        &a.lower_lip_poly
    };
    bump(polygon_distance(p.truncate(), poly), reach)
}

/// Weight of either lip (the larger of the two).
pub fn lips_weight(a: &Anatomy, p: Vec3, t: &Tag, reach: f32) -> f32 {
    lip_weight(a, p, t, true, reach).max(lip_weight(a, p, t, false, reach))
}

/// Fraction of the way from the lip cut (0) to the lip's outer edge (1) at a point.
pub fn across_lip(a: &Anatomy, p: Vec3, upper: bool) -> f32 {
    let s = seam_y(a, p.x);
    let o = if upper {
        a.upper_outer.at(p.x).y
    } else {
        a.lower_outer.at(p.x).y
    };
    let span = o - s;
    if span.abs() < 1e-4 {
        0.0
    } else {
        ((p.y - s) / span).clamp(0.0, 1.5)
    }
}

/// Left-half weight across the mouth: 1 well on the left, 0 well on the right, ½ at the
/// middle, so a left target and its mirror add up to 1.
pub fn left_half(x: f32) -> f32 {
    smoothstep(-0.75, 0.75, x)
}

/// 1 in the middle of the lips, easing to 0 at the mouth corners (which must stay put
/// when one lip moves alone).
pub fn corner_taper(a: &Anatomy, x: f32) -> f32 {
    let xi = a.corner_inner.x;
    1.0 - smoothstep(0.45 * xi, xi, x.abs())
}

/// How much of the jaw's motion a lip-cut vertex at `x` takes: all of it in the middle,
/// half at the corners, so the mouth opens as a rounded slot.
pub fn jaw_lens(a: &Anatomy, x: f32) -> f32 {
    let xi = a.corner_inner.x;
    0.5 + 0.5 * (1.0 - (x.abs().min(xi) / xi).powi(2)).max(0.0).sqrt()
}

/// How much of the jaw's motion a vertex takes (0..1).
pub fn jaw_weight(a: &Anatomy, p: Vec3, t: &Tag) -> f32 {
    match t.part {
        Part::TeethLower { .. } | Part::Tongue => 1.0,
        Part::MouthBag { ring } => {
            // Ring 0 is the lip cut itself; deeper rings settle on their half's weight.
            let at_cut = skin_jaw_weight(a, t.anchor, t.lip);
            let settled = match t.lip {
                Lip::Upper => 0.0,
                Lip::Lower => 1.0,
                _ => 0.5,
            };
            lerp(at_cut, settled, (f32::from(ring) / 4.0).min(1.0))
        }
        Part::Face | Part::Scalp | Part::LidMargin { inner: false, .. } => {
            skin_jaw_weight(a, p, t.lip)
        }
        _ => 0.0,
    }
}

/// The jaw weight of skin: nothing above the lip line, all of it on the chin, the lip
/// cut opening as a rounded slot, and everything near a mouth corner easing to the
/// corner's half so the corners stretch instead of tearing.
fn skin_jaw_weight(a: &Anatomy, p: Vec3, lip: Lip) -> f32 {
    let ax = p.x.abs();
    let xi = a.corner_inner.x;
    let w = match lip {
        Lip::Upper => 0.0,
        Lip::Lower => jaw_lens(a, p.x),
        Lip::Corner => return 0.5,
        Lip::None => {
            let d = below_seam(a, p);
            if d <= 0.0 {
                0.0
            } else {
                let h = 2.2 * smoothstep(0.7 * xi, a.corner_outer.x + 3.5, ax);
                let v = if h < 1e-4 { 1.0 } else { smoothstep(0.0, h, d) };
                let l = lerp(jaw_lens(a, ax.min(xi)), 1.0, smoothstep(0.0, 1.2, d));
                v * l * smoothstep(-3.0, -0.5, p.z)
            }
        }
    };
    let c = a.corner_inner;
    let near = if p.z > 2.0 {
        bump(
            ((ax - c.x).powi(2) + (p.y - c.y).powi(2)).sqrt(),
            CORNER_REACH,
        )
    } else {
        0.0
    };
    lerp(w, 0.5, near)
}

/// How far (cm) from a mouth corner the jaw weight eases to the corner's.
const CORNER_REACH: f32 = 0.8;

/// Where a vertex lies relative to the left eye's lids.
pub enum LidZone {
    /// On or above the upper lid edge, `dist` cm above it.
    Upper(f32),
    /// On or below the lower lid edge, `dist` cm below it.
    Lower(f32),
}

/// The left eye's lid zone of a vertex, or `None` when it is not on the left eye's lids.
pub fn lid_zone(a: &Anatomy, p: Vec3, t: &Tag) -> Option<LidZone> {
    if !is_face(t) || p.x <= 0.0 || p.z < a.eye.centre.z {
        return None;
    }
    match t.lid {
        Lid::Upper(Side::Left) => return Some(LidZone::Upper(0.0)),
        Lid::Lower(Side::Left) => return Some(LidZone::Lower(0.0)),
        Lid::Corner(_) | Lid::Upper(_) | Lid::Lower(_) => return None,
        Lid::None => {}
    }
    let u = a.eye.upper.at(p.x).y;
    let l = a.eye.lower.at(p.x).y;
    if p.y >= u {
        Some(LidZone::Upper(p.y - u))
    } else if p.y <= l {
        Some(LidZone::Lower(l - p.y))
    } else {
        None
    }
}

/// Vector from the upper lid edge to the lower lid edge of the left eye at `x`.
pub fn lid_gap(a: &Anatomy, x: f32) -> Vec3 {
    let d = a.eye.lower.at(x) - a.eye.upper.at(x);
    Vec3::new(0.0, d.y, d.z)
}

/// The left eye's opening height at `x` relative to its largest, 0..1.
pub fn lid_open(a: &Anatomy, x: f32) -> f32 {
    let mid = (a.eye.upper.x_min() + a.eye.upper.x_max()) * 0.5;
    let g = a.eye_gap(x);
    let gmax = a.eye_gap(mid).max(1e-4);
    (g / gmax).clamp(0.0, 1.0)
}

/// Keeps a moved lid point in front of the left eyeball: if `p + d` would sink into
/// the ball, it is pushed out to the lid clearance.
pub fn keep_off_eyeball(a: &Anatomy, p: Vec3, d: Vec3) -> Vec3 {
    if d == Vec3::ZERO {
        return d;
    }
    let c = a.eye.centre;
    let r = a.eye.radius + crate::anatomy::EYE_CLEARANCE;
    let q = p + d;
    if (q - c).length() < r && q.z > c.z {
        c + (q - c).normalize() * r - p
    } else {
        d
    }
}

/// The left brow's region: (weight, position along the brow 0 inner .. 1 outer).
/// `up` and `down` are how far (cm) the weight reaches above and below the brow.
pub fn brow(a: &Anatomy, p: Vec3, t: &Tag, up: f32, down: f32) -> (f32, f32) {
    if !is_face(t) || p.z < 0.0 {
        return (0.0, 0.0);
    }
    let sp = &a.brow.spine;
    let (x0, x1) = (sp.x_min(), sp.x_max());
    let s = (p.x - x0) / (x1 - x0);
    let dy = p.y - sp.at(p.x).y;
    let v = if dy >= 0.0 {
        bump(dy, up)
    } else {
        bump(dy, down)
    };
    (v, s)
}
