// The face shader: lit skin-like surfaces (realistic), flat tones (drawing),
// and the inverted-hull outline of the drawing style. The morph step comes
// from morph_gpu.wgsl (deltas summed here) or morph_cpu.wgsl (already applied).

struct Globals {
    view_projection: mat4x4<f32>,
    eye: vec4<f32>,
    key_direction: vec4<f32>,
    key_colour: vec4<f32>,
    fill_direction: vec4<f32>,
    fill_colour: vec4<f32>,
    sky: vec4<f32>,
    ground: vec4<f32>,
    ink: vec4<f32>,
    // x: 0 realistic, 1 drawing; y: tone bands; z: outline width in pixels; w: specular strength
    style: vec4<f32>,
    // width, height, 1 / width, 1 / height
    viewport: vec4<f32>,
    // The image's right and up directions in world space (w unused).
    screen_right: vec4<f32>,
    screen_up: vec4<f32>,
};

struct Material {
    base_colour: vec4<f32>,
    // x: roughness; y: the material's identity (for the drawing's edge lines);
    // z: alpha: -1 opaque, -2 blended, else the mask's cutoff;
    // w: the normal map's scale
    params: vec4<f32>,
    // The highlight, from the roughness: x: the shininess; y: its strength
    shine: vec4<f32>,
};

// Fixed when a pipeline is built, so each pipeline's shader holds only its own
// work: a software rasteriser runs both sides of every branch on a uniform, so
// these are no uniforms. The style: the drawing's flat tones, else lit skin.
override DRAWING: bool = false;
// Whether the material has a base colour texture (else nothing is sampled).
override TEXTURED: bool = true;
// Whether the material has a normal map (else no map is sampled or derivatives taken).
override NORMAL_MAPPED: bool = true;
// Whether the material asks to be drawn without lighting (`KHR_materials_unlit`, as
// toon and VRM avatars' materials do): its base colour as it is, in both styles.
override UNLIT: bool = false;

// The colour, and for the drawing's edge pass: the normal's components along the
// image's right and up, the distance from the eye and the material's identity.
struct SurfaceOut {
    @location(0) colour: vec4<f32>,
    @location(1) edges: vec4<f32>,
    // How far the expression turned the normal from the rest shape's, along the
    // image's right and up (z, w unused): where it deepened a valley, a crease.
    @location(2) creases: vec4<f32>,
};

struct Morphed {
    position: vec3<f32>,
    normal: vec3<f32>,
};

@group(0) @binding(0) var<uniform> globals: Globals;
@group(1) @binding(0) var<uniform> material: Material;
@group(1) @binding(3) var base_texture: texture_2d<f32>;
@group(1) @binding(4) var base_sampler: sampler;
@group(1) @binding(5) var normal_texture: texture_2d<f32>;
@group(1) @binding(6) var normal_sampler: sampler;

struct VertexIn {
    @builtin(vertex_index) index: u32,
    @location(0) position: vec3<f32>,
    @location(1) normal: vec3<f32>,
    @location(2) uv: vec2<f32>,
    @location(3) colour: vec4<f32>,
    // The normal of the rest shape (before any morph target).
    @location(4) rest_normal: vec3<f32>,
};

struct VertexOut {
    @builtin(position) clip: vec4<f32>,
    @location(0) world: vec3<f32>,
    @location(1) normal: vec3<f32>,
    @location(2) uv: vec2<f32>,
    @location(3) colour: vec4<f32>,
    @location(4) rest_normal: vec3<f32>,
};

@vertex
fn vs_surface(v: VertexIn) -> VertexOut {
    let m = morph(v.index, v.position, v.normal);
    var out: VertexOut;
    out.clip = globals.view_projection * vec4<f32>(m.position, 1.0);
    out.world = m.position;
    out.normal = m.normal;
    out.uv = v.uv;
    out.colour = v.colour;
    out.rest_normal = v.rest_normal;
    return out;
}

// The outline: back faces pushed out along the normal by a fixed width in pixels.
@vertex
fn vs_outline(v: VertexIn) -> VertexOut {
    let m = morph(v.index, v.position, v.normal);
    let n = normalize(m.normal);
    let clip = globals.view_projection * vec4<f32>(m.position, 1.0);
    let dc = globals.view_projection * vec4<f32>(n, 0.0);
    // The normal's direction on screen (the derivative of clip.xy / clip.w), in pixels.
    var dir = (dc.xy * clip.w - clip.xy * dc.w) * globals.viewport.xy;
    let len = length(dir);
    dir = select(vec2<f32>(0.0, 0.0), dir / len, len > 1e-12);
    let offset = dir * globals.style.z * 2.0 * globals.viewport.zw;
    var out: VertexOut;
    out.clip = vec4<f32>(clip.xy + offset * clip.w, clip.z, clip.w);
    out.world = m.position;
    out.normal = n;
    out.uv = v.uv;
    out.colour = v.colour;
    out.rest_normal = v.rest_normal;
    return out;
}

fn realistic(n: vec3<f32>, v: vec3<f32>, base: vec3<f32>) -> vec3<f32> {
    let key = globals.key_direction.xyz;
    let fill = globals.fill_direction.xyz;
    // Wrapped diffuse, wider in red: light scattered under skin reaches past the terminator.
    let wrap = vec3<f32>(0.45, 0.28, 0.22);
    let k = clamp((vec3<f32>(dot(n, key)) + wrap) / (1.0 + wrap), vec3<f32>(0.0), vec3<f32>(1.0));
    let f = clamp((vec3<f32>(dot(n, fill)) + wrap) / (1.0 + wrap), vec3<f32>(0.0), vec3<f32>(1.0));
    let hemi = mix(globals.ground.rgb, globals.sky.rgb, n.y * 0.5 + 0.5);
    let diffuse = base * (globals.key_colour.rgb * k * k + globals.fill_colour.rgb * f * f + hemi);
    let h = normalize(key + v);
    // Powers with whole exponents as products: a software rasteriser's pow is
    // a log and an exponential per pixel.
    let f1 = 1.0 - max(dot(h, v), 0.0);
    let f2 = f1 * f1;
    let fresnel = 0.04 + 0.96 * f2 * f2 * f1;
    let spec = pow(max(dot(n, h), 0.0), material.shine.x) * globals.style.w * material.shine.y * fresnel;
    let r1 = 1.0 - max(dot(n, v), 0.0);
    let r2 = r1 * r1;
    let rim = r2 * r2 * 0.06;
    let colour = diffuse + globals.key_colour.rgb * spec + globals.sky.rgb * rim;
    // A gentle shoulder instead of a hard clip.
    return colour / (1.0 + 0.12 * colour);
}

fn drawing(n: vec3<f32>, base: vec3<f32>) -> vec3<f32> {
    let key = globals.key_direction.xyz;
    let light = dot(n, key) * 0.5 + 0.5;
    let bands = max(globals.style.y, 1.0);
    // 3 bands: light, mid, shadow.
    let band = clamp(floor(light * bands + 0.15), 0.0, bands - 1.0) / max(bands - 1.0, 1.0);
    let tone = mix(0.68, 1.0, band);
    let lifted = mix(base, vec3<f32>(1.0, 0.97, 0.92), 0.12);
    return lifted * tone;
}

// The surface's base colour and alpha: factor × texture × vertex colour; in the
// drawing the texture is flattened, so it still reads as a drawing.
fn base_colour(in: VertexOut) -> vec4<f32> {
    if !TEXTURED {
        return material.base_colour * in.colour;
    }
    var texel: vec4<f32>;
    if DRAWING {
        texel = drawn_texel(in.uv);
    } else {
        texel = textureSample(base_texture, base_sampler, in.uv);
    }
    return material.base_colour * texel * in.colour;
}

// A texel as the drawing shows it: from a level coarser (pores, stubble and skin
// grain are not drawn; irises and lips stay). Its colours are kept: banding
// each channel on its own turned skin and beards green and yellow, and banding
// lightness put pale blotches on cheeks; the drawing's tones come from its light.
fn drawn_texel(uv: vec2<f32>) -> vec4<f32> {
    return textureSampleBias(base_texture, base_sampler, uv, 1.0);
}

// The normal, bent by the normal map in a tangent frame found from the
// derivatives of position and texture coordinates (no tangents needed); glTF's
// maps have +Y toward smaller v.
fn surface_normal(in: VertexOut, front: bool) -> vec3<f32> {
    var n = normalize(in.normal);
    if !front {
        n = -n;
    }
    if !NORMAL_MAPPED {
        return n;
    }
    let scale = material.params.w;
    let texel = textureSample(normal_texture, normal_sampler, in.uv).xyz * 2.0 - 1.0;
    let dp1 = dpdx(in.world);
    let dp2 = dpdy(in.world);
    let duv1 = dpdx(in.uv);
    let duv2 = dpdy(in.uv);
    let dp2perp = cross(dp2, n);
    let dp1perp = cross(n, dp1);
    let t = dp2perp * duv1.x + dp1perp * duv2.x;
    let b = dp2perp * duv1.y + dp1perp * duv2.y;
    let size = max(dot(t, t), dot(b, b));
    if size <= 1e-20 {
        return n;
    }
    let k = inverseSqrt(size);
    let m = vec3<f32>(texel.x * scale, -texel.y * scale, texel.z);
    return normalize(t * k * m.x + b * k * m.y + n * m.z);
}

fn shade(in: VertexOut, front: bool, base: vec4<f32>) -> vec4<f32> {
    let n = surface_normal(in, front);
    let v = normalize(globals.eye.xyz - in.world);
    var colour: vec3<f32>;
    if UNLIT {
        colour = base.rgb;
    } else if DRAWING {
        colour = drawing(n, base.rgb);
    } else {
        colour = realistic(n, v, base.rgb);
    }
    var alpha = base.a;
    if material.params.z > -1.5 {
        alpha = 1.0;
    }
    return vec4<f32>(colour, alpha);
}

// Whether a masked material hides this fragment.
fn masked(base: vec4<f32>) -> bool {
    return material.params.z >= 0.0 && base.a < material.params.z;
}

// Opaque and blended surfaces never discard, so the depth test can run before
// the shader and hidden fragments cost nothing; masked ones have their own
// entry points.
@fragment
fn fs_surface(in: VertexOut, @builtin(front_facing) front: bool) -> @location(0) vec4<f32> {
    return shade(in, front, base_colour(in));
}

@fragment
fn fs_surface_masked(in: VertexOut, @builtin(front_facing) front: bool) -> @location(0) vec4<f32> {
    let base = base_colour(in);
    if masked(base) {
        discard;
    }
    return shade(in, front, base);
}

@fragment
fn fs_surface_edges(in: VertexOut, @builtin(front_facing) front: bool) -> SurfaceOut {
    return surface_edges(in, front, base_colour(in));
}

@fragment
fn fs_surface_edges_masked(in: VertexOut, @builtin(front_facing) front: bool) -> SurfaceOut {
    let base = base_colour(in);
    if masked(base) {
        discard;
    }
    return surface_edges(in, front, base);
}

fn surface_edges(in: VertexOut, front: bool, base: vec4<f32>) -> SurfaceOut {
    var n = normalize(in.normal);
    if !front {
        n = -n;
    }
    var out: SurfaceOut;
    // The colour's alpha is the pixel's share of background for the edge pass
    // (cleared to 1, resolved from the samples): none here.
    out.colour = vec4<f32>(shade(in, front, base).rgb, 0.0);
    let across = vec2<f32>(dot(n, globals.screen_right.xyz), dot(n, globals.screen_up.xyz));
    out.edges = vec4<f32>(across, length(globals.eye.xyz - in.world), material.params.y);
    // A rest normal of no length (a degenerate vertex) counts as unturned.
    var rest = select(normalize(in.normal), normalize(in.rest_normal), dot(in.rest_normal, in.rest_normal) > 1e-12);
    if !front {
        rest = -rest;
    }
    let turn = n - rest;
    out.creases = vec4<f32>(dot(turn, globals.screen_right.xyz), dot(turn, globals.screen_up.xyz), 0.0, 0.0);
    return out;
}

@fragment
fn fs_outline(in: VertexOut) -> @location(0) vec4<f32> {
    return vec4<f32>(globals.ink.rgb, 1.0);
}

// A masked surface's outline follows its mask: where the surface is hidden, so is its line.
@fragment
fn fs_outline_masked(in: VertexOut) -> @location(0) vec4<f32> {
    if masked(base_colour(in)) {
        discard;
    }
    return vec4<f32>(globals.ink.rgb, 1.0);
}

@fragment
fn fs_outline_edges_masked(in: VertexOut) -> SurfaceOut {
    if masked(base_colour(in)) {
        discard;
    }
    return outline_edges();
}

@fragment
fn fs_outline_edges(in: VertexOut) -> SurfaceOut {
    return outline_edges();
}

fn outline_edges() -> SurfaceOut {
    var out: SurfaceOut;
    out.colour = vec4<f32>(globals.ink.rgb, 1.0);
    // Not written (the pipeline masks them): the outline is no surface.
    out.edges = vec4<f32>(0.0);
    out.creases = vec4<f32>(0.0);
    return out;
}
