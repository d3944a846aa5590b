//! Landmark-derived features of the closed face, in centimetres: the lip cut, lip
//! outlines, the character's left eye and brow, mouth corners, cheeks, nose wings and the
//! jaw hinge. Sided features are kept for the left (+X) side only; the right side's
//! targets are mirror images.

use glam::{Vec2, Vec3};

use crate::landmarks::Landmarks;
use crate::math::Curve;

/// Radius of an eyeball, in centimetres.
pub const EYE_RADIUS: f32 = 1.2;
/// How far each lid edge stays in front of the eyeball, in centimetres.
pub const EYE_CLEARANCE: f32 = 0.06;

/// The character's left eye opening and eyeball.
pub struct Eye {
    /// Upper lid edge, sorted by x (corner to corner).
    pub upper: Curve,
    /// Lower lid edge, sorted by x.
    pub lower: Curve,
    /// Centre of the eyeball.
    pub centre: Vec3,
    /// Radius of the eyeball.
    pub radius: f32,
}

/// The character's left brow.
pub struct Brow {
    /// Mid-line between the brow's upper and lower edges, sorted by x.
    pub spine: Curve,
}

/// Everything the generator places relative to the landmarks.
pub struct Anatomy {
    /// The closed lip line (upper and lower inner contours after closing), by x.
    pub seam: Curve,
    /// Outer edge of the upper lip, by x.
    pub upper_outer: Curve,
    /// Outer edge of the lower lip, by x.
    pub lower_outer: Curve,
    /// The upper lip's outline in the xy plane (outer edge, then the cut back).
    pub upper_lip_poly: Vec<Vec2>,
    /// The lower lip's outline in the xy plane.
    pub lower_lip_poly: Vec<Vec2>,
    /// Left mouth corner on the lip cut (landmark 308).
    pub corner_inner: Vec3,
    /// Left mouth corner on the outer lip line (landmark 291).
    pub corner_outer: Vec3,
    /// The left eye.
    pub eye: Eye,
    /// The left brow.
    pub brow: Brow,
    /// Axis point of the jaw's rotation (the axis is X).
    pub hinge: Vec3,
    /// Apple of the left cheek.
    pub cheek: Vec3,
    /// Left nose wing (landmark 358's neighbourhood).
    pub nose_wing: Vec3,
    /// Lowest point of the chin (landmark 152).
    pub chin: Vec3,
}

impl Anatomy {
    /// Derives the features from the closed face's positions.
    pub fn new(p: &[Vec3], lm: &Landmarks) -> Result<Anatomy, String> {
        let pts = |name: &str| -> Result<Vec<Vec3>, String> {
            Ok(lm.get(name)?.iter().map(|&i| p[i as usize]).collect())
        };
        let seam = Curve::new(pts("lips_inner_upper")?);
        let upper_outer = Curve::new(pts("lips_outer_upper")?);
        let lower_outer = Curve::new(pts("lips_outer_lower")?);
        let poly = |outer: &Curve| -> Vec<Vec2> {
            let mut v: Vec<Vec2> = outer.points().iter().map(|q| q.truncate()).collect();
            v.extend(seam.points().iter().rev().map(|q| q.truncate()));
            v
        };
        let upper_lip_poly = poly(&upper_outer);
        let lower_lip_poly = poly(&lower_outer);
        let upper = Curve::new(pts("subject_left_eye_upper")?);
        let lower = Curve::new(pts("subject_left_eye_lower")?);
        let centre = eye_centre(&upper, &lower);
        let bu = pts("subject_left_brow_upper")?;
        let bl = pts("subject_left_brow_lower")?;
        let spine = Curve::new(bu.iter().zip(&bl).map(|(a, b)| (*a + *b) * 0.5).collect());
        let corner_inner = seam.at(seam.x_max());
        let corner_outer = upper_outer.at(upper_outer.x_max());
        Ok(Anatomy {
            seam,
            upper_outer,
            lower_outer,
            upper_lip_poly,
            lower_lip_poly,
            corner_inner,
            corner_outer,
            eye: Eye {
                upper,
                lower,
                centre,
                radius: EYE_RADIUS,
            },
            brow: Brow { spine },
            hinge: Vec3::new(0.0, 0.3, -2.6),
            cheek: Vec3::new(3.5, 0.2, 4.3),
            nose_wing: p[358].lerp(p[278], 0.5),
            chin: p[152],
        })
    }

    /// Opening height of the left eye at `x` (lid edge to lid edge), for scaling lid moves.
    pub fn eye_gap(&self, x: f32) -> f32 {
        (self.eye.upper.at(x).y - self.eye.lower.at(x).y).max(0.0)
    }
}

/// The eyeball centre: in the middle of the opening, as far forward as lets every
/// lid-edge point stay `EYE_CLEARANCE` in front of the sphere.
fn eye_centre(upper: &Curve, lower: &Curve) -> Vec3 {
    let all: Vec<Vec3> = upper
        .points()
        .iter()
        .chain(lower.points())
        .copied()
        .collect();
    let x = (upper.x_min() + upper.x_max()) * 0.5;
    let y = all.iter().map(|q| q.y).sum::<f32>() / all.len() as f32;
    let mut z = f32::INFINITY;
    for q in &all {
        let d2 = (q.x - x).powi(2) + (q.y - y).powi(2);
        let r = EYE_RADIUS + EYE_CLEARANCE;
        if d2 < r * r {
            z = z.min(q.z - (r * r - d2).sqrt());
        }
    }
    Vec3::new(x, y, z)
}
