//! The face mask: the canonical mesh with its lips closed, the mouth and eye openings cut
//! out, and every vertex tagged with its lip and lid.

use std::collections::BTreeSet;

use glam::Vec3;

use crate::landmarks::Landmarks;
use crate::materials::Material;
use crate::math::{Curve, bump};
use crate::model::{Lid, Lip, Part, Piece, Side, Tag};
use crate::obj::ObjMesh;

/// How far (cm) the closing of the lips reaches from the lip line into the lips.
const LIP_CLOSE_REACH: f32 = 1.0;
/// How far (cm) the upper lid edges are raised at neutral, at the middle of the eye.
const EYE_OPEN_UP: f32 = 0.06;
/// How far (cm) the lower lid edges are lowered at neutral.
const EYE_OPEN_DOWN: f32 = 0.07;
/// How far (cm) the opening of the eyes reaches from the lid edge.
const EYE_OPEN_REACH: f32 = 0.8;

/// The face mask piece (local indices equal the OBJ's vertex order).
pub struct Face {
    /// Positions, tags, triangles and materials.
    pub piece: Piece,
}

/// Builds the face mask from the canonical mesh and its landmarks.
pub fn build(obj: &ObjMesh, lm: &Landmarks) -> Result<Face, String> {
    let mut pos = obj.positions.clone();
    let upper = lm.get("lips_inner_upper")?.to_vec();
    let lower = lm.get("lips_inner_lower")?.to_vec();
    if upper.len() != lower.len() || upper[0] != lower[0] || upper.last() != lower.last() {
        return Err("inner lip contours must share their corners and have equal lengths".into());
    }
    close_lips(&mut pos, &upper, &lower);
    let eyes = [
        (
            Side::Left,
            lm.get("subject_left_eye_upper")?.to_vec(),
            lm.get("subject_left_eye_lower")?.to_vec(),
        ),
        (
            Side::Right,
            lm.get("subject_right_eye_upper")?.to_vec(),
            lm.get("subject_right_eye_lower")?.to_vec(),
        ),
    ];
    for (_, up, lo) in &eyes {
        open_eye(&mut pos, up, lo);
    }

    // Cut the openings: drop triangles whose corners all lie on one opening's rim.
    let mut rims: Vec<BTreeSet<u32>> = vec![upper.iter().chain(&lower).copied().collect()];
    for (_, up, lo) in &eyes {
        rims.push(up.iter().chain(lo).copied().collect());
    }
    let triangles: Vec<[u32; 3]> = obj
        .triangles
        .iter()
        .copied()
        .filter(|t| !rims.iter().any(|rim| t.iter().all(|i| rim.contains(i))))
        .collect();

    let mut tags = vec![Tag::plain(Part::Face); pos.len()];
    let (c0, c1) = (upper[0], *upper.last().unwrap_or(&upper[0]));
    for &i in &upper[1..upper.len() - 1] {
        tags[i as usize].lip = Lip::Upper;
    }
    for &i in &lower[1..lower.len() - 1] {
        tags[i as usize].lip = Lip::Lower;
    }
    tags[c0 as usize].lip = Lip::Corner;
    tags[c1 as usize].lip = Lip::Corner;
    for (side, up, lo) in &eyes {
        for &i in &up[1..up.len() - 1] {
            tags[i as usize].lid = Lid::Upper(*side);
        }
        for &i in &lo[1..lo.len() - 1] {
            tags[i as usize].lid = Lid::Lower(*side);
        }
        tags[up[0] as usize].lid = Lid::Corner(*side);
        tags[*up.last().unwrap_or(&up[0]) as usize].lid = Lid::Corner(*side);
    }

    // Lips: everything reachable from the cut without crossing the outer lip line.
    let outer: BTreeSet<u32> = lm
        .get("lips_outer_upper")?
        .iter()
        .chain(lm.get("lips_outer_lower")?)
        .copied()
        .collect();
    let mut lip_set: BTreeSet<u32> = upper.iter().chain(&lower).copied().collect();
    let mut frontier: Vec<u32> = lip_set.iter().copied().collect();
    while let Some(v) = frontier.pop() {
        if outer.contains(&v) {
            continue;
        }
        for t in &triangles {
            if t.contains(&v) {
                for &w in t {
                    if lip_set.insert(w) {
                        frontier.push(w);
                    }
                }
            }
        }
    }
    // The brows are their own strips over the skin (see `brows.rs`).
    let materials = triangles
        .iter()
        .map(|t| {
            if t.iter().all(|i| lip_set.contains(i)) {
                Material::Lips
            } else {
                Material::Skin
            }
        })
        .collect();
    Ok(Face {
        piece: Piece {
            positions: pos,
            tags,
            triangles,
            materials,
        },
    })
}

/// Closes the slightly parted lips of the canonical mesh: each pair of inner-lip points
/// meets at its midpoint, and the lips around follow with a smooth falloff.
fn close_lips(pos: &mut [Vec3], upper: &[u32], lower: &[u32]) {
    let n = upper.len();
    let mid: Vec<Vec3> = (0..n)
        .map(|k| (pos[upper[k] as usize] + pos[lower[k] as usize]) * 0.5)
        .collect();
    let du = Curve::new(
        (0..n)
            .map(|k| {
                Vec3::new(
                    pos[upper[k] as usize].x,
                    mid[k].y - pos[upper[k] as usize].y,
                    0.0,
                )
            })
            .collect(),
    );
    let dl = Curve::new(
        (0..n)
            .map(|k| {
                Vec3::new(
                    pos[lower[k] as usize].x,
                    mid[k].y - pos[lower[k] as usize].y,
                    0.0,
                )
            })
            .collect(),
    );
    let du_z = Curve::new(
        (0..n)
            .map(|k| {
                Vec3::new(
                    pos[upper[k] as usize].x,
                    mid[k].z - pos[upper[k] as usize].z,
                    0.0,
                )
            })
            .collect(),
    );
    let dl_z = Curve::new(
        (0..n)
            .map(|k| {
                Vec3::new(
                    pos[lower[k] as usize].x,
                    mid[k].z - pos[lower[k] as usize].z,
                    0.0,
                )
            })
            .collect(),
    );
    let up_line = Curve::new(upper.iter().map(|&i| pos[i as usize]).collect());
    let lo_line = Curve::new(lower.iter().map(|&i| pos[i as usize]).collect());
    let on_cut: BTreeSet<u32> = upper.iter().chain(lower).copied().collect();
    let orig = pos.to_vec();
    for (i, p) in pos.iter_mut().enumerate() {
        if on_cut.contains(&(i as u32)) || p.z < 2.0 {
            continue;
        }
        let o = orig[i];
        if o.x < up_line.x_min() || o.x > up_line.x_max() {
            continue;
        }
        let above = o.y - up_line.at(o.x).y;
        let below = lo_line.at(o.x).y - o.y;
        if above >= 0.0 {
            let w = bump(above, LIP_CLOSE_REACH);
            *p += Vec3::new(0.0, du.at(o.x).y, du_z.at(o.x).y) * w;
        } else if below >= 0.0 {
            let w = bump(below, LIP_CLOSE_REACH);
            *p += Vec3::new(0.0, dl.at(o.x).y, dl_z.at(o.x).y) * w;
        }
    }
    for k in 0..n {
        pos[upper[k] as usize] = mid[k];
        pos[lower[k] as usize] = mid[k];
    }
}

/// Opens an eye a little wider than the canonical mesh (so the upper lid rests at the top
/// of the iris): the upper lid edge rises and the lower one drops, most at the middle of
/// the eye, with the lids around following.
fn open_eye(pos: &mut [Vec3], up: &[u32], lo: &[u32]) {
    let up_line = Curve::new(up.iter().map(|&i| pos[i as usize]).collect());
    let lo_line = Curve::new(lo.iter().map(|&i| pos[i as usize]).collect());
    let (x0, x1) = (up_line.x_min(), up_line.x_max());
    let half = (x1 - x0) * 0.5;
    let mid = (x0 + x1) * 0.5;
    let orig = pos.to_vec();
    for (i, p) in pos.iter_mut().enumerate() {
        let o = orig[i];
        if o.z < 1.0 || o.x < x0 || o.x > x1 || (o.x - mid).abs() >= half {
            continue;
        }
        let across = 1.0 - ((o.x - mid) / half).powi(2);
        let on_up = up.contains(&(i as u32));
        let on_lo = lo.contains(&(i as u32));
        let above = o.y - up_line.at(o.x).y;
        let below = lo_line.at(o.x).y - o.y;
        if on_up || (!on_lo && above >= 0.0) {
            p.y += EYE_OPEN_UP * across * bump(above.max(0.0), EYE_OPEN_REACH);
        } else if on_lo || below >= 0.0 {
            p.y -= EYE_OPEN_DOWN * across * bump(below.max(0.0), EYE_OPEN_REACH);
        }
    }
}
