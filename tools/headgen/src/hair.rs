//! A hair cap: a shell over the skull above a hairline, its thickness growing from zero
//! at the hairline, found by casting rays from the skull centre onto the skin.

use glam::Vec3;

use crate::materials::Material;
use crate::math::{lerp, smoothstep};
use crate::model::{Part, Piece, Tag};
use crate::raycast;
use crate::skull::{HEAD_CENTRE, skull_radius};

/// Longitude steps round the head (a multiple of 4 keeps front, back and sides on grid lines).
const AROUND: usize = 56;
/// Latitude rows from the hairline to the crown.
const ROWS: usize = 14;
/// Thickness of the cap away from the hairline, cm.
const THICKNESS: f32 = 0.9;
/// Extra volume on the crown, cm.
const CROWN: f32 = 0.5;

/// Hairline elevation (degrees above the skull centre's horizon) against azimuth
/// (degrees from the front, either side): high over the forehead, over the ears, low at
/// the nape.
const HAIRLINE: [(f32, f32); 15] = [
    (0.0, 34.0),
    (20.0, 34.5),
    (40.0, 31.5),
    (55.0, 24.0),
    (68.0, 15.0),
    (80.0, 10.0),
    (92.0, 10.0),
    (102.0, 15.0),
    (115.0, 14.0),
    (125.0, 5.0),
    (135.0, -22.0),
    (145.0, -42.0),
    (160.0, -57.0),
    (172.0, -61.0),
    (180.0, -62.0),
];

/// Hairline elevation at an azimuth, eased between the table's points.
fn hairline(azimuth_deg: f32) -> f32 {
    let a = azimuth_deg.abs();
    for w in HAIRLINE.windows(2) {
        if a <= w[1].0 {
            let t = smoothstep(w[0].0, w[1].0, a);
            return lerp(w[0].1, w[1].1, t);
        }
    }
    HAIRLINE[HAIRLINE.len() - 1].1
}

/// Distance along `dir` from `origin` to the farthest of `triangles` it crosses.
fn farthest_hit(
    origin: Vec3,
    dir: Vec3,
    positions: &[Vec3],
    triangles: &[[u32; 3]],
) -> Option<f32> {
    // The farthest crossing; the first of equals.
    raycast::hits(origin, dir, positions, triangles)
        .map(|(d, _, _)| d)
        .fold(None, |best: Option<f32>, d| {
            if best.is_none_or(|b| d > b) {
                Some(d)
            } else {
                best
            }
        })
}

/// Builds the cap over the skin given by `positions` and `triangles` (face and skull).
pub fn build(positions: &[Vec3], triangles: &[[u32; 3]]) -> Piece {
    let mut p = Piece::new();
    let dir_at = |az: f32, el: f32| {
        let (az, el) = (az.to_radians(), el.to_radians());
        Vec3::new(el.cos() * az.sin(), el.sin(), el.cos() * az.cos())
    };
    let shell = |d: Vec3, lift: f32| {
        let r =
            farthest_hit(HEAD_CENTRE, d, positions, triangles).unwrap_or_else(|| skull_radius(d));
        HEAD_CENTRE + d * (r + lift)
    };
    let mut rows: Vec<Vec<u32>> = Vec::new();
    for r in 0..ROWS {
        let f = r as f32 / ROWS as f32;
        let row = (0..AROUND)
            .map(|j| {
                let az = j as f32 * 360.0 / AROUND as f32;
                let az = if az > 180.0 { az - 360.0 } else { az };
                let h = hairline(az);
                let el = lerp(h, 90.0, f.powf(1.25));
                let lift = if r == 0 {
                    -0.08
                } else {
                    THICKNESS * smoothstep(0.0, 0.3, f) + CROWN * smoothstep(20.0, 90.0, el)
                };
                p.vertex(shell(dir_at(az, el), lift), Tag::plain(Part::Hair))
            })
            .collect();
        rows.push(row);
    }
    let up = Vec3::Y;
    let crown = p.vertex(shell(up, THICKNESS + CROWN), Tag::plain(Part::Hair));
    for r in 0..ROWS - 1 {
        for j in 0..AROUND {
            let j1 = (j + 1) % AROUND;
            p.quad(
                [rows[r][j], rows[r][j1], rows[r + 1][j1], rows[r + 1][j]],
                Material::Hair,
                HEAD_CENTRE,
                false,
            );
        }
    }
    for j in 0..AROUND {
        let j1 = (j + 1) % AROUND;
        p.triangle(
            [rows[ROWS - 1][j], rows[ROWS - 1][j1], crown],
            Material::Hair,
            HEAD_CENTRE,
            false,
        );
    }
    p
}
