// The drawing style's edge lines: ink where the material changes (lips, eyes,
// brows, hairline), where the surface folds (the lips' seam), where depth
// jumps (an ear against the head) and along the bottom of a valley of the surface
// (the creases an expression makes: a wrinkled nose, a frown between the brows,
// the fold from nose to mouth in a smile), found in the surface pass's edge target; and
// every surface's silhouette against the background, where the outline pass
// (back faces pushed out) draws none: round two-sided surfaces (hair cards,
// lashes, cloth: a card has no back to push out) and open shells (a face mask).
// The edge target's w is the material's identity (0: background).

struct EdgeParams {
    // rgb: ink (linear); a: unused
    ink: vec4<f32>,
    // x: the line's reach in pixels; y: depth-jump threshold (relative); z: fold
    // threshold; w: the outline's width in pixels
    params: vec4<f32>,
    // Crease lines: x: the curvature (1/m) where a line starts (it is full at
    // twice that); y: the baseline in pixels the curvature is measured over; z:
    // the line's darkness; w: 2 tan(fov_y / 2), so that a pixel at distance z
    // spans z × w / height on the surface
    creases: vec4<f32>,
};

@group(0) @binding(0) var colour_in: texture_2d<f32>;
@group(0) @binding(1) var edges_in: texture_2d<f32>;
@group(0) @binding(2) var<uniform> edge_params: EdgeParams;
// r: 1 where every pixel within the silhouette test's reach along the row is
// surface, 0 where one is background; g: how far along the row the nearest
// surface is; b and a: how deep in a valley across the row and across the column
// the pixel is (the rows pass writes them all).
@group(0) @binding(3) var rows_in: texture_2d<f32>;
// How far the expression turned each pixel's normal from the rest shape's, along
// the image's right and up (the rows pass reads it).
@group(0) @binding(4) var creases_in: texture_2d<f32>;

@vertex
fn vs_fullscreen(@builtin(vertex_index) index: u32) -> @builtin(position) vec4<f32> {
    // One triangle that covers the screen.
    let x = f32((index << 1u) & 2u) * 2.0 - 1.0;
    let y = f32(index & 2u) * 2.0 - 1.0;
    return vec4<f32>(x, y, 0.0, 1.0);
}

fn edge_at(centre: vec4<f32>, at: vec2<i32>, size: vec2<i32>) -> f32 {
    let p = clamp(at, vec2<i32>(0, 0), size - vec2<i32>(1, 1));
    let other = textureLoad(edges_in, p, 0);
    // Background pixels have material 0; the silhouette is the outline pass's.
    if centre.w < 0.5 || other.w < 0.5 {
        return 0.0;
    }
    var ink = 0.0;
    let material_step = abs(other.w - centre.w);
    if material_step > 0.2 {
        // Softer than the silhouette, so small features (eyes) stay open.
        ink = max(ink, 0.7 * smoothstep(0.2, 0.6, material_step));
    }
    let near = max(min(centre.z, other.z), 1e-6);
    let depth_jump = abs(other.z - centre.z) / near;
    ink = max(ink, smoothstep(edge_params.params.y, edge_params.params.y * 2.0, depth_jump));
    let fold = length(other.xy - centre.xy);
    ink = max(ink, 0.8 * smoothstep(edge_params.params.z, edge_params.params.z * 1.5, fold));
    return ink;
}

@fragment
fn fs_edges(@builtin(position) position: vec4<f32>) -> @location(0) vec4<f32> {
    let size = vec2<i32>(textureDimensions(colour_in));
    let p = vec2<i32>(position.xy);
    let colour = textureLoad(colour_in, p, 0);
    let centre = textureLoad(edges_in, p, 0);
    let r = i32(edge_params.params.x);
    let width = edge_params.params.w;
    let reach = max(r + 1, outline_reach());
    // Near the silhouette (background or the outline within reach) the outline
    // draws the line; multisampled coverage there would read as edges.
    // The square neighbourhood's test in two steps: the rows pass found each
    // row's, so a column of them is the square's; and the distance to the nearest
    // surface, from each row's nearest.
    // The least of them, with no branch in the loop: a software rasteriser
    // runs a block of pixels together, and most of them read every row anyway.
    var surface = 1.0;
    var nearest = 1e6;
    for (var dy = -reach; dy <= reach; dy = dy + 1) {
        let q = clamp(p + vec2<i32>(0, dy), vec2<i32>(0, 0), size - vec2<i32>(1, 1));
        let row = textureLoad(rows_in, q, 0);
        surface = min(surface, select(1.0, row.r, abs(dy) <= r + 1));
        let dx = row.g * f32(outline_reach() + 1);
        nearest = min(nearest, dx * dx + f32(dy * dy));
    }
    if surface < 0.5 {
        // The silhouette: ink on the background side (the colour's alpha is the
        // pixel's share of background) as wide as the outline pass draws it, its
        // outer edge smoothed; where that pass drew it, ink on ink.
        // (None where the outline pass draws it alone: width 0.)
        let ink = select(0.0, clamp(width + 0.5 - sqrt(nearest), 0.0, 1.0), width > 0.0) * colour.a;
        return vec4<f32>(mix(colour.rgb, edge_params.ink.rgb, ink), 1.0);
    }
    var ink = 0.0;
    // One side of each edge only, so a line is `r` pixels wide.
    ink = max(ink, edge_at(centre, p + vec2<i32>(r, 0), size));
    ink = max(ink, edge_at(centre, p + vec2<i32>(0, r), size));
    ink = max(ink, edge_at(centre, p + vec2<i32>(r, r), size) * 0.7);
    ink = max(ink, crease_line(p, size));
    return vec4<f32>(mix(colour.rgb, edge_params.ink.rgb, ink), 1.0);
}

// A crease line's ink at `p`: a line as wide as the other edge lines (and half a
// pixel, so that at one pixel it reads as strongly as they do) down the valley's
// bottom, where the crease's depth across the row (or the column) peaks,
// placed to a fraction of a pixel between the peak and its neighbours, so its
// edges are smooth.
fn crease_line(p: vec2<i32>, size: vec2<i32>) -> f32 {
    let width = edge_params.params.x + 0.5;
    let across_row = crease_cover(depths_along(p, size, vec2<i32>(1, 0)), width);
    let across_column = crease_cover(depths_along(p, size, vec2<i32>(0, 1)), width);
    return edge_params.creases.z * max(across_row, across_column);
}

// The crease's depth at the five pixels from p - 2d to p + 2d: across the row (the
// rows pass's b) along a row, across the column (its a) along a column.
fn depths_along(p: vec2<i32>, size: vec2<i32>, d: vec2<i32>) -> array<f32, 5> {
    var out: array<f32, 5>;
    for (var k = -2; k <= 2; k = k + 1) {
        let texel = rows_at(p + d * k, size);
        out[k + 2] = select(texel.a, texel.b, d.x != 0);
    }
    return out;
}

// How much of the middle pixel of `depths` (five along one direction) a line of
// `width` pixels covers, centred on a peak of the depths at the middle one or a
// neighbour (found to a fraction of a pixel by a parabola through the peak and
// its two neighbours), times the line's strength there (the depths are shares of
// 4 × the threshold: a line starts at 0.25 and is full at 0.5).
fn crease_cover(depths: array<f32, 5>, width: f32) -> f32 {
    var cover = 0.0;
    for (var j = 1; j <= 3; j = j + 1) {
        let l = depths[j - 1];
        let m = depths[j];
        let r = depths[j + 1];
        let curve = l - 2.0 * m + r;
        let shift = select(0.0, clamp(0.5 * (l - r) / curve, -0.5, 0.5), curve < -1e-6);
        let centre = f32(j - 2) + shift;
        let overlap = clamp(min(0.5, centre + 0.5 * width) - max(-0.5, centre - 0.5 * width), 0.0, 1.0);
        let peak = m >= l && m > r;
        cover = max(cover, select(0.0, overlap * smoothstep(0.25, 0.5, m), peak));
    }
    return cover;
}

// The rows pass's texel at `q`, clamped to the image.
fn rows_at(q: vec2<i32>, size: vec2<i32>) -> vec4<f32> {
    return textureLoad(rows_in, clamp(q, vec2<i32>(0, 0), size - vec2<i32>(1, 1)), 0);
}

// How deep in a crease across the direction `d` (in pixels: right and down) the
// surface at `p` lies: how far the normals a baseline before and after it turn
// toward each other, over the distance on the surface between them (a
// curvature, in 1/m, whatever the image's size and the camera's distance), as
// far as the expression turned them so: the valleys of the rest shape (where the
// nose meets the cheek, the eyes' sockets) are no creases, nor is a slope the
// expression merely tilts. As a share of 4 × the threshold; 0 on a convex surface
// and where the baseline crosses a material change, the background or a depth jump.
fn crease_depth(centre: vec4<f32>, p: vec2<i32>, size: vec2<i32>, d: vec2<i32>) -> f32 {
    let k = i32(edge_params.creases.y);
    let last = size - vec2<i32>(1, 1);
    let pa = clamp(p - d * k, vec2<i32>(0, 0), last);
    let pb = clamp(p + d * k, vec2<i32>(0, 0), last);
    let a = textureLoad(edges_in, pa, 0);
    let b = textureLoad(edges_in, pb, 0);
    let near = max(centre.z, 1e-6);
    let one_surface = centre.w >= 0.5 && abs(a.w - centre.w) < 0.01 && abs(b.w - centre.w) < 0.01
        && max(abs(a.z - near), abs(b.z - near)) / near < edge_params.params.y;
    // The normal's second component is along the image's up, d's along its down.
    let along = vec2<f32>(f32(d.x), -f32(d.y));
    let turn = dot(a.xy - b.xy, along);
    let turned = dot(textureLoad(creases_in, pa, 0).xy - textureLoad(creases_in, pb, 0).xy, along);
    // A pixel at distance z spans z × creases.w / height on the surface.
    let span = f32(2 * k) * near * edge_params.creases.w / f32(size.y);
    let depth = min(turn, turned) / span / (4.0 * edge_params.creases.x);
    return select(0.0, clamp(depth, 0.0, 1.0), one_surface);
}

// How far the search for the nearest surface reaches, in pixels: the outline's
// width and the half pixel its smoothing takes.
fn outline_reach() -> i32 {
    return i32(ceil(edge_params.params.w + 0.5));
}

// The first step of the silhouette test: whether every pixel within reach
// along the row is surface (r: 1) or one is background (0), and how far the
// nearest surface along the row is (g: in units of outline_reach() + 1; 1 where
// none is within reach); and how deep in a valley across the row (b) and the
// column (a) the pixel lies, for the crease lines.
@fragment
fn fs_rows(@builtin(position) position: vec4<f32>) -> @location(0) vec4<f32> {
    let size = vec2<i32>(textureDimensions(edges_in));
    let p = vec2<i32>(position.xy);
    let r = i32(edge_params.params.x);
    let outline = outline_reach();
    let reach = max(r + 1, outline);
    var surface = 1.0;
    var nearest = f32(outline + 1);
    for (var dx = -reach; dx <= reach; dx = dx + 1) {
        let q = clamp(p + vec2<i32>(dx, 0), vec2<i32>(0, 0), size - vec2<i32>(1, 1));
        let w = textureLoad(edges_in, q, 0).w;
        surface = min(surface, select(1.0, step(0.5, w), abs(dx) <= r + 1));
        nearest = select(nearest, min(nearest, f32(abs(dx))), w > 0.25);
    }
    let centre = textureLoad(edges_in, p, 0);
    return vec4<f32>(
        surface,
        nearest / f32(outline + 1),
        crease_depth(centre, p, size, vec2<i32>(1, 0)),
        crease_depth(centre, p, size, vec2<i32>(0, 1)),
    );
}
