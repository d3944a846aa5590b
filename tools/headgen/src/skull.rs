//! Closes the face mask into a head: a skull fill from the face oval round the back,
//! a neck stub and two simple ears.

use glam::{Quat, Vec3};

use crate::materials::Material;
use crate::math::{lerp, smoothstep};
use crate::model::{Part, Piece, Side, Tag};
use crate::shapes::ellipsoid;

/// Centre of the skull, in the canonical mesh's centimetres.
pub const HEAD_CENTRE: Vec3 = Vec3::new(0.0, 1.5, -4.0);
/// Semi-axes of the skull (half breadth, half height, half length), cm.
pub const HEAD_RADII: Vec3 = Vec3::new(7.9, 10.8, 10.0);
/// Rings between the face oval and the pole at the back of the head.
const RINGS: usize = 14;

/// Exponent of the skull's superellipsoid: above 2 rounds out the crown and the back
/// (an ellipsoid looks pointed on top from the front).
const SKULL_EXPONENT: f32 = 2.5;

/// Distance from the skull centre to the skull surface (a superellipsoid with semi-axes
/// `HEAD_RADII`) along the unit direction `d`.
pub fn skull_radius(d: Vec3) -> f32 {
    let q = (d / HEAD_RADII).abs();
    let p = SKULL_EXPONENT;
    1.0 / (q.x.powf(p) + q.y.powf(p) + q.z.powf(p)).powf(1.0 / p)
}

/// Spherical interpolation between unit vectors.
fn slerp(a: Vec3, b: Vec3, t: f32) -> Vec3 {
    let cos = a.dot(b).clamp(-1.0, 1.0);
    let w = cos.acos();
    if w < 1e-5 {
        return a.lerp(b, t).normalize();
    }
    ((a * ((1.0 - t) * w).sin() + b * (t * w).sin()) / w.sin()).normalize()
}

/// Adds the skull fill to the face piece: rings that run from the face oval (the
/// mask's open border, `oval` in order) round the back of the head to one pole, their
/// radius easing from the mask's border onto the skull surface.
pub fn close_head(face: &mut Piece, oval: &[u32]) {
    let pole_dir = Vec3::new(0.0, 0.1, -1.0).normalize();
    let n = oval.len();
    let mut prev: Vec<u32> = oval.to_vec();
    for k in 1..=RINGS {
        let t = k as f32 / (RINGS + 1) as f32;
        let ring: Vec<u32> = oval
            .iter()
            .map(|&i| {
                let b = face.positions[i as usize] - HEAD_CENTRE;
                let d = slerp(b.normalize(), pole_dir, t);
                let r = lerp(b.length(), skull_radius(d), smoothstep(0.0, 0.45, t));
                face.vertex(HEAD_CENTRE + d * r, Tag::plain(Part::Scalp))
            })
            .collect();
        for j in 0..n {
            let q = [prev[j], prev[(j + 1) % n], ring[(j + 1) % n], ring[j]];
            face.quad(q, Material::Skin, HEAD_CENTRE, false);
        }
        prev = ring;
    }
    let pole = face.vertex(
        HEAD_CENTRE + pole_dir * skull_radius(pole_dir),
        Tag::plain(Part::Scalp),
    );
    for j in 0..n {
        face.triangle(
            [prev[j], prev[(j + 1) % n], pole],
            Material::Skin,
            HEAD_CENTRE,
            false,
        );
    }
}

/// A neck stub: an elliptic tube from inside the head down past the chin, flaring a
/// little toward the shoulders.
pub fn neck() -> Piece {
    const SEGMENTS: usize = 32;
    const ROWS: [f32; 6] = [-5.0, -9.0, -12.0, -15.0, -18.0, -20.0];
    let centre = Vec3::new(0.0, 0.0, -3.4);
    let mut p = Piece::new();
    let mut rows = Vec::new();
    for &y in &ROWS {
        let flare = 1.0 + 0.25 * smoothstep(-15.0, -20.0, y);
        let row: Vec<u32> = (0..SEGMENTS)
            .map(|j| {
                let a = j as f32 / SEGMENTS as f32 * std::f32::consts::TAU;
                let v = Vec3::new(5.0 * flare * a.sin(), y, centre.z + 5.3 * flare * a.cos());
                p.vertex(v, Tag::plain(Part::Neck))
            })
            .collect();
        rows.push(row);
    }
    for r in 0..rows.len() - 1 {
        let y = (ROWS[r] + ROWS[r + 1]) * 0.5;
        for j in 0..SEGMENTS {
            let q = [
                rows[r][j],
                rows[r][(j + 1) % SEGMENTS],
                rows[r + 1][(j + 1) % SEGMENTS],
                rows[r + 1][j],
            ];
            p.quad(q, Material::Skin, Vec3::new(0.0, y, centre.z), false);
        }
    }
    p
}

/// A simple ear: a flattened ellipsoid on the side of the head, its back edge turned
/// out from the skull.
pub fn ear(side: Side) -> Piece {
    let s = if side == Side::Left { 1.0 } else { -1.0 };
    let centre = Vec3::new(7.85 * s, 0.9, -4.1);
    // Local frame: height (tilted back), thickness, width (front to back, turned out).
    let turn = Quat::from_rotation_y(s * 0.45) * Quat::from_rotation_x(-0.2);
    let mut p = Piece::new();
    let tag = Tag::plain(Part::Ear(side));
    ellipsoid(
        &mut p,
        centre,
        turn,
        Vec3::new(0.38, 2.9, 1.5),
        10,
        20,
        tag,
        Material::Skin,
        side == Side::Right,
    );
    p
}
