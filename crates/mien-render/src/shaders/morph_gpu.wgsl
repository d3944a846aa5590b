// Morph targets on the GPU: the deltas of every target of the primitive in one
// storage buffer (per target, per vertex: position xyz, normal xyz), and the
// list of targets whose weight is not zero; only those are summed.

struct MorphEntry {
    target_index: u32,
    weight: f32,
};

struct Morphs {
    count: u32,
    vertex_count: u32,
    entries: array<MorphEntry>,
};

@group(1) @binding(1) var<storage, read> deltas: array<f32>;
@group(1) @binding(2) var<storage, read> morphs: Morphs;

fn morph(index: u32, position: vec3<f32>, normal: vec3<f32>) -> Morphed {
    var p = position;
    var n = normal;
    let count = morphs.count;
    for (var i = 0u; i < count; i = i + 1u) {
        let e = morphs.entries[i];
        let at = (e.target_index * morphs.vertex_count + index) * 6u;
        p = p + e.weight * vec3<f32>(deltas[at], deltas[at + 1u], deltas[at + 2u]);
        n = n + e.weight * vec3<f32>(deltas[at + 3u], deltas[at + 4u], deltas[at + 5u]);
    }
    return Morphed(p, n);
}
