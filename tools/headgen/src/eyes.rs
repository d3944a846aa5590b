//! Eyeballs (sclera, iris and pupil as separate layers of one sphere) and the lid
//! margins that seal each eye opening against its eyeball.

use glam::Vec3;

use crate::anatomy::Anatomy;
use crate::materials::Material;
use crate::math::mirror;
use crate::model::{Lid, Part, Piece, Side, Tag};

/// Polar angles (degrees from the eye's forward axis) of the rings of each layer:
/// pupil, iris, sclera. A layer's first ring repeats the previous layer's last one.
const LAYERS: [(&[f32], Material); 3] = [
    (&[0.0, 5.5, 11.0], Material::Pupil),
    (&[11.0, 17.0, 23.5, 30.0], Material::Iris),
    (
        &[
            30.0, 38.0, 48.0, 62.0, 78.0, 95.0, 115.0, 135.0, 155.0, 170.0, 180.0,
        ],
        Material::Sclera,
    ),
];
/// Longitude steps round each eyeball.
const AROUND: usize = 28;
/// How far inside the eyeball's surface a lid margin's inner ring lies, cm.
pub const MARGIN_DEPTH: f32 = 0.12;

/// Centre of the eyeball on `side`.
pub fn centre(a: &Anatomy, side: Side) -> Vec3 {
    match side {
        Side::Left => a.eye.centre,
        Side::Right => mirror(a.eye.centre),
    }
}

/// One eyeball, looking along +Z.
pub fn eyeball(a: &Anatomy, side: Side) -> Piece {
    let c = centre(a, side);
    let r = a.eye.radius;
    let sx = if side == Side::Left { 1.0 } else { -1.0 };
    let mut p = Piece::new();
    for (layer, (rings, material)) in LAYERS.iter().enumerate() {
        let tag = Tag::plain(Part::Eye {
            side,
            layer: layer as u8,
        });
        let mut grid: Vec<Vec<u32>> = Vec::new();
        for &deg in rings.iter() {
            let th = deg.to_radians();
            let count = if deg == 0.0 || deg == 180.0 {
                1
            } else {
                AROUND
            };
            let ring = (0..count)
                .map(|b| {
                    let ph = b as f32 / AROUND as f32 * std::f32::consts::TAU;
                    let v = Vec3::new(sx * th.sin() * ph.cos(), th.sin() * ph.sin(), th.cos());
                    p.vertex(c + v * r, tag)
                })
                .collect();
            grid.push(ring);
        }
        for k in 0..grid.len() - 1 {
            let (g0, g1) = (&grid[k], &grid[k + 1]);
            for b in 0..AROUND {
                let b1 = (b + 1) % AROUND;
                match (g0.len(), g1.len()) {
                    (1, _) => p.triangle([g0[0], g1[b], g1[b1]], *material, c, false),
                    (_, 1) => p.triangle([g0[b], g0[b1], g1[0]], *material, c, false),
                    _ => p.quad([g0[b], g0[b1], g1[b1], g1[b]], *material, c, false),
                }
            }
        }
    }
    p
}

/// Where a lid margin's inner ring sits for a lid-edge point `q` of the eye centred at `c`.
pub fn margin_point(q: Vec3, c: Vec3, radius: f32) -> Vec3 {
    c + (q - c).normalize() * (radius - MARGIN_DEPTH)
}

/// The strip from the opening's rim (given in order round the opening, with the
/// face's tags) to a ring just inside the eyeball, so no gap shows round the eye.
pub fn lid_margin(a: &Anatomy, side: Side, rim: &[(Vec3, Tag)]) -> Piece {
    let c = centre(a, side);
    let front = c + Vec3::Z * a.eye.radius;
    let mut p = Piece::new();
    let n = rim.len();
    let mut outer = Vec::new();
    let mut inner = Vec::new();
    for &(q, t) in rim {
        let lid = t.lid;
        debug_assert!(lid != Lid::None);
        outer.push(p.vertex(
            q,
            Tag {
                part: Part::LidMargin { side, inner: false },
                ..t
            },
        ));
        let tag = Tag {
            part: Part::LidMargin { side, inner: true },
            anchor: q,
            ..t
        };
        inner.push(p.vertex(margin_point(q, c, a.eye.radius), tag));
    }
    for j in 0..n {
        let j1 = (j + 1) % n;
        p.quad(
            [outer[j], outer[j1], inner[j1], inner[j]],
            Material::Skin,
            front,
            true,
        );
    }
    p
}
