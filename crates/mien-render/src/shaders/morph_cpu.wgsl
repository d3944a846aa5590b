// Morph targets on the CPU: the vertex buffer already holds the morphed shape.

fn morph(index: u32, position: vec3<f32>, normal: vec3<f32>) -> Morphed {
    return Morphed(position, normal);
}
