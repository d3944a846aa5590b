//! Parametric building blocks: a latitude-longitude ellipsoid with single-vertex poles.

use glam::{Quat, Vec3};

use crate::materials::Material;
use crate::model::{Piece, Tag};

/// Adds a closed ellipsoid to `piece`: semi-axes `radii` in a local frame turned by
/// `turn`, `rings` latitude steps (poles on local ±Y) and `around` longitude steps; `mirror_x`
/// negates local x so a left-side part and its right twin are exact mirror images.
#[allow(clippy::too_many_arguments)]
pub fn ellipsoid(
    piece: &mut Piece,
    centre: Vec3,
    turn: Quat,
    radii: Vec3,
    rings: usize,
    around: usize,
    tag: Tag,
    material: Material,
    mirror_x: bool,
) {
    let sx = if mirror_x { -1.0 } else { 1.0 };
    let at = |th: f32, ph: f32| {
        let local = Vec3::new(
            radii.x * th.sin() * ph.cos() * sx,
            radii.y * th.cos(),
            radii.z * th.sin() * ph.sin(),
        );
        centre + turn * local
    };
    let top = piece.vertex(at(0.0, 0.0), tag);
    let mut grid = Vec::new();
    for a in 1..rings {
        let th = a as f32 / rings as f32 * std::f32::consts::PI;
        let ring: Vec<u32> = (0..around)
            .map(|b| {
                piece.vertex(
                    at(th, b as f32 / around as f32 * std::f32::consts::TAU),
                    tag,
                )
            })
            .collect();
        grid.push(ring);
    }
    let bottom = piece.vertex(at(std::f32::consts::PI, 0.0), tag);
    for b in 0..around {
        let b1 = (b + 1) % around;
        piece.triangle([top, grid[0][b], grid[0][b1]], material, centre, false);
        piece.triangle(
            [bottom, grid[rings - 2][b], grid[rings - 2][b1]],
            material,
            centre,
            false,
        );
        for a in 0..rings - 2 {
            piece.quad(
                [grid[a][b], grid[a][b1], grid[a + 1][b1], grid[a + 1][b]],
                material,
                centre,
                false,
            );
        }
    }
}
