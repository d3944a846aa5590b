//! The per-frame morph step of one primitive: the list of targets with a
//! non-zero weight for the GPU, or the morphed vertices for the CPU path.

use crate::geometry::Primitive;

/// The bytes of the GPU's active-target list for `weights` (the binding's
/// buffer): a header `(count, vertex_count)` then `(target, weight)` pairs,
/// only for targets whose weight is not zero and that move something.
pub(crate) fn active_list(primitive: &Primitive, weights: &[f32], out: &mut Vec<u8>) {
    out.clear();
    out.extend_from_slice(&[0; 8]);
    let mut count = 0u32;
    for (t, w) in active_targets(primitive, weights) {
        out.extend_from_slice(&(t as u32).to_le_bytes());
        out.extend_from_slice(&w.to_le_bytes());
        count += 1;
    }
    out[0..4].copy_from_slice(&count.to_le_bytes());
    out[4..8].copy_from_slice(&(primitive.positions.len() as u32).to_le_bytes());
}

/// The targets `weights` move: `(target, weight)` for each whose weight is not zero
/// and that moves something.
fn active_targets<'a>(
    primitive: &'a Primitive,
    weights: &'a [f32],
) -> impl Iterator<Item = (usize, f32)> + 'a {
    (0..primitive.target_count())
        .map(|t| (t, primitive.weight(weights, t)))
        .filter(|&(t, w)| w != 0.0 && w.is_finite() && primitive.target_moves[t])
}

/// The primitive's vertices (position, normal, texture coordinates, colour, and the
/// rest shape's normal) morphed by `weights`, as the vertex buffer's bytes; with no
/// weights, the rest shape.
/// Each vertex is summed from the targets that move it, straight into `out`; `out`
/// and `active` (the targets that move, found once) are kept from frame to frame, so
/// a frame allocates nothing.
pub(crate) fn vertices(
    primitive: &Primitive,
    weights: &[f32],
    active: &mut Vec<(usize, f32)>,
    out: &mut Vec<u8>,
) {
    active.clear();
    active.extend(active_targets(primitive, weights));
    out.clear();
    out.reserve(primitive.positions.len() * crate::pipelines::VERTEX_STRIDE as usize);
    for (i, (((p, n), uv), c)) in primitive
        .positions
        .iter()
        .zip(&primitive.normals)
        .zip(&primitive.uvs)
        .zip(&primitive.colours)
        .enumerate()
    {
        let rest_normal = *n;
        let (mut p, mut n) = (*p, *n);
        for &(t, w) in active.iter() {
            let delta = |deltas: &[Vec<[f32; 3]>]| deltas[t].get(i).copied().unwrap_or_default();
            let (dp, dn) = (
                delta(&primitive.position_deltas),
                delta(&primitive.normal_deltas),
            );
            for k in 0..3 {
                p[k] += w * dp[k];
                n[k] += w * dn[k];
            }
        }
        for v in p.iter().chain(&n).chain(uv).chain(c).chain(&rest_normal) {
            out.extend_from_slice(&v.to_le_bytes());
        }
    }
}

/// Every target's deltas as the GPU's storage buffer: per target, per vertex,
/// position xyz then normal xyz.
pub(crate) fn delta_bytes(primitive: &Primitive) -> Vec<u8> {
    let mut out = Vec::with_capacity(primitive.target_count() * primitive.positions.len() * 24);
    for (dp, dn) in primitive
        .position_deltas
        .iter()
        .zip(&primitive.normal_deltas)
    {
        for (p, n) in dp.iter().zip(dn) {
            for v in p.iter().chain(n) {
                out.extend_from_slice(&v.to_le_bytes());
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::{Material, WeightSource};

    /// A two-vertex primitive with three targets, the second of which moves nothing.
    fn primitive() -> Primitive {
        Primitive {
            positions: vec![[0.0; 3], [1.0, 0.0, 0.0]],
            normals: vec![[0.0, 0.0, 1.0]; 2],
            uvs: vec![[0.25, 0.5]; 2],
            colours: vec![[1.0; 4]; 2],
            indices: vec![],
            position_deltas: vec![
                vec![[0.0, 1.0, 0.0], [0.0; 3]],
                vec![[0.0; 3]; 2],
                vec![[0.0; 3], [0.0, 0.0, 2.0]],
            ],
            normal_deltas: vec![vec![[0.0; 3]; 2]; 3],
            target_moves: vec![true, false, true],
            material: Material::default(),
            weights: WeightSource::Binding { offset: 1, mesh: 0 },
            gaze: None,
        }
    }

    fn words(bytes: &[u8]) -> Vec<u32> {
        bytes
            .chunks_exact(4)
            .map(|c| u32::from_le_bytes([c[0], c[1], c[2], c[3]]))
            .collect()
    }

    #[test]
    fn the_active_list_holds_only_non_zero_weights_of_moving_targets() {
        let mut out = Vec::new();
        // The mesh's weights start at 1: targets 0, 1, 2 read 0.0, 0.7, 0.25.
        active_list(&primitive(), &[9.0, 0.0, 0.7, 0.25], &mut out);
        assert_eq!(words(&out), [1, 2, 2, 0.25f32.to_bits()]);
    }

    #[test]
    fn cpu_morphing_sums_weighted_deltas() {
        let mut out = Vec::new();
        vertices(
            &primitive(),
            &[0.0, 0.5, 0.0, 0.25],
            &mut Vec::new(),
            &mut out,
        );
        let floats: Vec<f32> = words(&out).into_iter().map(f32::from_bits).collect();
        assert_eq!(
            floats,
            [
                0.0, 0.5, 0.0, 0.0, 0.0, 1.0, 0.25, 0.5, 1.0, 1.0, 1.0, 1.0, 0.0, 0.0, 1.0, //
                1.0, 0.0, 0.5, 0.0, 0.0, 1.0, 0.25, 0.5, 1.0, 1.0, 1.0, 1.0, 0.0, 0.0, 1.0
            ]
        );
    }
}
