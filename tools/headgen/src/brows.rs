//! The eyebrows: a tapered, slightly arched strip for each brow laid just in front of
//! the skin along the brow's landmarks — a rounded head at the inner end, the arch's peak
//! about two thirds of the way out, a fine tail — so the brows read as brows instead of
//! the mesh's blocky bands. The strip's vertices are face skin to the target fields, so
//! they move exactly as the skin under them does.

use glam::Vec3;

use crate::anatomy::Anatomy;
use crate::materials::Material;
use crate::math::{lerp, mirror, smoothstep};
use crate::model::{Part, Piece, Tag};
use crate::raycast;
use crate::skull::HEAD_CENTRE;

/// Steps along each brow, inner end to tail.
const ALONG: usize = 28;
/// Rows across each brow (lower edge, middle, upper edge).
const ACROSS: usize = 3;
/// Thickness (cm) at the brow's head, at the arch and at the tail.
const THICK_HEAD: f32 = 0.78;
const THICK_ARCH: f32 = 0.52;
const THICK_TAIL: f32 = 0.10;
/// Where along the brow (0 inner .. 1 outer) the arch peaks, and how much (cm) it lifts
/// the brow over the landmarks' line there.
const ARCH_AT: f32 = 0.62;
const ARCH_LIFT: f32 = 0.16;
/// How far the tail ends below the line through the landmarks (cm): a brow's tail droops.
const TAIL_DROP: f32 = 0.12;
/// How far (cm) the strip floats in front of the skin.
const LIFT: f32 = 0.07;

/// The brow strips over the skin given by `positions` and `triangles` (the face mask).
pub fn build(a: &Anatomy, positions: &[Vec3], triangles: &[[u32; 3]]) -> Piece {
    let sp = &a.brow.spine;
    let (x0, x1) = (sp.x_min(), sp.x_max());
    // The left brow's points on the skin, in rows across and columns along.
    let mut left: Vec<Vec<Vec3>> = Vec::new();
    for r in 0..ACROSS {
        let across = r as f32 / (ACROSS - 1) as f32; // 0 lower edge .. 1 upper edge
        let row = (0..=ALONG)
            .map(|k| {
                let u = k as f32 / ALONG as f32;
                // Columns bunch toward the rounded head and the tip.
                let u = 0.5 - 0.5 * (std::f32::consts::PI * u).cos();
                let x = lerp(x0, x1, u);
                let centre = sp.at(x).y + arch(u);
                let t = thickness(u);
                // The lower edge runs straighter than the upper, which carries the arch.
                let y = centre + lerp(-0.42 * t, 0.58 * t, across);
                on_skin(Vec3::new(x, y, 0.0), positions, triangles)
            })
            .collect();
        left.push(row);
    }
    let mut p = Piece::new();
    let tag = Tag::plain(Part::Face);
    for sign in [1.0f32, -1.0] {
        let ids: Vec<Vec<u32>> = left
            .iter()
            .map(|row| {
                row.iter()
                    .map(|&q| p.vertex(if sign > 0.0 { q } else { mirror(q) }, tag))
                    .collect()
            })
            .collect();
        for r in 0..ACROSS - 1 {
            for k in 0..ALONG {
                p.quad(
                    [ids[r][k], ids[r][k + 1], ids[r + 1][k + 1], ids[r + 1][k]],
                    Material::Brows,
                    HEAD_CENTRE,
                    false,
                );
            }
        }
    }
    p
}

/// The brow's thickness at `u` (0 inner .. 1 outer): a rounded head, a slow thinning to
/// the arch, then a taper to a fine tail.
fn thickness(u: f32) -> f32 {
    let head = (u / 0.07).min(1.0).sqrt();
    let body = if u < ARCH_AT {
        lerp(THICK_HEAD, THICK_ARCH, smoothstep(0.0, ARCH_AT, u))
    } else {
        lerp(THICK_ARCH, THICK_TAIL, smoothstep(ARCH_AT, 1.0, u))
    };
    (head * body).max(0.04)
}

/// The lift of the brow's middle over the landmarks' line at `u`: the arch, and the tail
/// drooping past it.
fn arch(u: f32) -> f32 {
    let rise = smoothstep(0.0, ARCH_AT, u) * ARCH_LIFT;
    let fall = smoothstep(ARCH_AT, 1.0, u) * (ARCH_LIFT + TAIL_DROP);
    rise - fall
}

/// The point of the skin seen from the front at (`p.x`, `p.y`), lifted off it along its
/// normal; `p` itself (pushed forward) where no skin is hit.
fn on_skin(p: Vec3, positions: &[Vec3], triangles: &[[u32; 3]]) -> Vec3 {
    let origin = Vec3::new(p.x, p.y, 50.0);
    let dir = Vec3::NEG_Z;
    // The nearest crossing; the first of equals.
    let mut best: Option<(f32, Vec3)> = None;
    for (d, e1, e2) in raycast::hits(origin, dir, positions, triangles) {
        if best.is_none_or(|(b, _)| d < b) {
            let n = e1.cross(e2).normalize_or_zero();
            best = Some((d, if n.z < 0.0 { -n } else { n }));
        }
    }
    match best {
        Some((d, n)) => origin + dir * d + n * LIFT,
        None => Vec3::new(p.x, p.y, 10.0),
    }
}
