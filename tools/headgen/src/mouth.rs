//! The mouth interior: a dark cavity sealed to the lip cut, upper and lower teeth as
//! simple arched slabs, and a tongue.

use glam::{Quat, Vec3};

use crate::anatomy::Anatomy;
use crate::materials::Material;
use crate::math::bump;
use crate::model::{Lid, Lip, Part, Piece, Tag};
use crate::shapes::ellipsoid;

/// Rings of the cavity behind the lip cut: (x scale, lift away from the cut toward the
/// lip's own side, depth behind the cut), cm. Ring 0 is the cut itself.
const BAG_RINGS: [(f32, f32, f32); 5] = [
    (1.0, 0.0, 0.0),
    (0.96, 0.30, 0.30),
    (0.92, 0.85, 1.0),
    (0.85, 1.3, 2.6),
    (0.55, 1.0, 4.4),
];
/// Depth of the cavity's back wall behind the middle of the cut, cm.
const BAG_DEPTH: f32 = 5.0;
/// Half-width of the visible dental arch, cm.
const ARCH_HALF_WIDTH: f32 = 1.75;
/// Columns per side of the arch (the step is 0.125 cm, so tooth edges fall on columns).
const ARCH_STEPS: i32 = 14;
/// Distance from the lip cut back to the upper incisors' front face, cm.
const TEETH_BEHIND_LIPS: f32 = 0.55;
/// Where neighbouring teeth meet (|x|, cm): central incisors, lateral incisors.
const TOOTH_EDGES: [f32; 3] = [0.0, 0.875, 1.5];

/// The cavity: rings that run from the lip cut (`rim`: the cut's vertices in order round
/// the mouth with the face's tags) back into the head, closed by a back wall.
pub fn cavity(a: &Anatomy, rim: &[(Vec3, Tag)]) -> Piece {
    let mid = a.seam.at(0.0);
    let inside = Vec3::new(0.0, mid.y, mid.z - 2.5);
    let mut p = Piece::new();
    let n = rim.len();
    let mut prev: Vec<u32> = Vec::new();
    for (k, &(sx, lift, depth)) in BAG_RINGS.iter().enumerate() {
        let ring: Vec<u32> = rim
            .iter()
            .map(|&(q, t)| {
                let s = match t.lip {
                    Lip::Upper => 1.0,
                    Lip::Lower => -1.0,
                    _ => 0.0,
                };
                let v = Vec3::new(q.x * sx, q.y + s * lift, q.z - depth);
                let tag = Tag {
                    part: Part::MouthBag { ring: k as u8 },
                    lip: t.lip,
                    lid: t.lid,
                    anchor: q,
                };
                p.vertex(if k == 0 { q } else { v }, tag)
            })
            .collect();
        if k > 0 {
            for j in 0..n {
                let j1 = (j + 1) % n;
                p.quad(
                    [prev[j], prev[j1], ring[j1], ring[j]],
                    Material::MouthInterior,
                    inside,
                    true,
                );
            }
        }
        prev = ring;
    }
    let back_tag = Tag {
        part: Part::MouthBag {
            ring: BAG_RINGS.len() as u8,
        },
        lip: Lip::None,
        lid: Lid::None,
        anchor: mid,
    };
    let back = p.vertex(Vec3::new(0.0, mid.y, mid.z - BAG_DEPTH), back_tag);
    for j in 0..n {
        p.triangle(
            [prev[j], prev[(j + 1) % n], back],
            Material::MouthInterior,
            inside,
            true,
        );
    }
    p
}

/// Lift of a tooth's biting edge at `x`: small notches where neighbouring teeth meet.
fn notch(x: f32) -> f32 {
    let d = TOOTH_EDGES
        .iter()
        .map(|&e| (x.abs() - e).abs())
        .fold(f32::INFINITY, f32::min);
    0.07 * bump(d, 0.14)
}

/// One arched slab of teeth following the lip cut's curve. The upper row's biting edge is
/// 3 mm below the lip line; the lower row sits behind it, its edge 1 mm higher (overbite);
/// each row reaches about 1 cm away from the lip line into the gum.
fn teeth_row(a: &Anatomy, upper: bool) -> Piece {
    let (front_back, thick, edge, height) = if upper {
        (TEETH_BEHIND_LIPS, 0.32, -0.30, 1.05)
    } else {
        (TEETH_BEHIND_LIPS + 0.34, 0.28, -0.20, 0.95)
    };
    let dir = if upper { 1.0 } else { -1.0 };
    let mut p = Piece::new();
    // Four facets (front, biting edge, back, root side), each with its own vertices.
    let mut cols: Vec<[[u32; 2]; 4]> = Vec::new();
    let mut centres = Vec::new();
    for k in -ARCH_STEPS..=ARCH_STEPS {
        let x = ARCH_HALF_WIDTH * k as f32 / ARCH_STEPS as f32;
        let s = a.seam.at(x.clamp(-1.95, 1.95));
        let zf = s.z - front_back - 0.12 * (x / ARCH_HALF_WIDTH).powi(2);
        let zb = zf - thick;
        let ye = a.seam.at(0.0).y + edge + dir * notch(x);
        let yr = ye + dir * height;
        let corners = [
            Vec3::new(x, ye, zf),
            Vec3::new(x, yr, zf),
            Vec3::new(x, yr, zb),
            Vec3::new(x, ye, zb),
        ];
        // facet f spans corners (edge pairs): front 0-1, root 1-2, back 2-3, biting 3-0.
        let mut col = [[0u32; 2]; 4];
        for (f, slot) in col.iter_mut().enumerate() {
            let part = if upper {
                Part::TeethUpper { facet: f as u8 }
            } else {
                Part::TeethLower { facet: f as u8 }
            };
            let tag = Tag::plain(part);
            slot[0] = p.vertex(corners[f], tag);
            slot[1] = p.vertex(corners[(f + 1) % 4], tag);
        }
        cols.push(col);
        centres.push(Vec3::new(x, (ye + yr) * 0.5, (zf + zb) * 0.5));
    }
    for k in 0..cols.len() - 1 {
        let inside = (centres[k] + centres[k + 1]) * 0.5;
        for (c0, c1) in cols[k].iter().zip(&cols[k + 1]) {
            p.quad([c0[0], c0[1], c1[1], c1[0]], Material::Teeth, inside, false);
        }
    }
    p
}

/// Upper teeth (fixed to the skull).
pub fn upper_teeth(a: &Anatomy) -> Piece {
    teeth_row(a, true)
}

/// Lower teeth (carried by the jaw).
pub fn lower_teeth(a: &Anatomy) -> Piece {
    teeth_row(a, false)
}

/// Centre of the tongue.
pub fn tongue_centre(a: &Anatomy) -> Vec3 {
    let s = a.seam.at(0.0);
    Vec3::new(0.0, s.y - 0.95, s.z - 3.45)
}

/// The tongue: an ellipsoid resting on the floor of the mouth behind the lower teeth.
pub fn tongue(a: &Anatomy) -> Piece {
    let c = tongue_centre(a);
    let mut p = Piece::new();
    let tag = Tag {
        anchor: c,
        ..Tag::plain(Part::Tongue)
    };
    // Local Y is the tongue's long axis (front to back); local Z its height.
    let turn = Quat::from_rotation_x(std::f32::consts::FRAC_PI_2);
    ellipsoid(
        &mut p,
        c,
        turn,
        Vec3::new(1.45, 2.1, 0.55),
        12,
        20,
        tag,
        Material::Tongue,
        false,
    );
    p
}
