//! Ray–triangle intersection (Möller–Trumbore) over a triangle mesh.

use glam::Vec3;

/// Every crossing of the ray from `origin` along `dir` with `triangles`, in
/// triangle order: the distance along `dir` (> 0) and the triangle's edge vectors.
pub fn hits<'a>(
    origin: Vec3,
    dir: Vec3,
    positions: &'a [Vec3],
    triangles: &'a [[u32; 3]],
) -> impl Iterator<Item = (f32, Vec3, Vec3)> + 'a {
    triangles.iter().filter_map(move |t| {
        let [a, b, c] = t.map(|i| positions[i as usize]);
        let (e1, e2) = (b - a, c - a);
        let pv = dir.cross(e2);
        let det = e1.dot(pv);
        if det.abs() < 1e-9 {
            return None;
        }
        let tv = origin - a;
        let u = tv.dot(pv) / det;
        if !(0.0..=1.0).contains(&u) {
            return None;
        }
        let qv = tv.cross(e1);
        let v = dir.dot(qv) / det;
        if v < 0.0 || u + v > 1.0 {
            return None;
        }
        let d = e2.dot(qv) / det;
        (d > 0.0).then_some((d, e1, e2))
    })
}
