// mien studio's face, drawn in a worker on the page's canvas (an OffscreenCanvas): the
// page posts the morph-target weights mien computed and the look; the worker blends the
// targets, draws, and says when the frame is drawn. Drawing here keeps the page's own
// thread free while a software rasteriser works: the two no longer wait on each other.
// Nothing here models emotions.

import * as THREE from "/vendor/three.module.js";

let renderer = null;
let software = false;
let pixelRatio = 1;
// What the page asked for last: the look and whether the point is being dragged.
const view = { size: 512, style: "realistic", dragging: false, bands: 3 };
// Multisampling is left to a real GPU: on a software rasteriser it would cost most of
// each frame while dragging.
function makeRenderer(canvas) {
  software = softwareRasteriser();
  // The drawing buffer is kept after each frame so that the face can be read back (a
  // screenshot, a test's check of its pixels) at any time, not only while it is drawn.
  renderer = new THREE.WebGLRenderer({ canvas, antialias: !software, preserveDrawingBuffer: true, alpha: false });
  renderer.setPixelRatio(pixelRatio);
  renderer.outputColorSpace = THREE.SRGBColorSpace;
}
function softwareRasteriser() {
  const probe = new OffscreenCanvas(1, 1).getContext("webgl2");
  const info = probe && probe.getExtension("WEBGL_debug_renderer_info");
  const name = info ? String(probe.getParameter(info.UNMASKED_RENDERER_WEBGL)) : "";
  const lose = probe && probe.getExtension("WEBGL_lose_context");
  if (lose) lose.loseContext();
  return /swiftshader|llvmpipe|software/i.test(name);
}
// On a software rasteriser the face is drawn at DRAG_SCALE of its resolution while the
// point is dragged (a third of the pixels, so that it keeps up with the hand) and sharp
// again when the point is let go.
const DRAG_SCALE = 0.6;
const scene = new THREE.Scene();
const camera = new THREE.PerspectiveCamera(THREE.MathUtils.radToDeg(0.28), 1, 0.01, 100);
let faceMeshes = []; // { mesh, outline, slot, surface, edges, morph }
// Whether the drawing's edge pass draws the silhouette against the background (the
// face's scene extras: a face with two-sided cards or an open shell, as mien render).
let silhouetteByEdges = false;
let faceLoaded = false;

// The looks of `mien render` (assets/render/looks.ron, sent in the studio's info):
// the same lights, colours and shading, in linear RGB; set by `useLooks` on load.
const unit = (v) => new THREE.Vector3(...v).normalize();
const LOOK = {};
const shared = {
  eye: { value: new THREE.Vector3() },
  keyDirection: { value: new THREE.Vector3() },
  keyColour: { value: new THREE.Vector3() },
  fillDirection: { value: new THREE.Vector3() },
  fillColour: { value: new THREE.Vector3() },
  sky: { value: new THREE.Vector3() },
  ground: { value: new THREE.Vector3() },
  ink: { value: new THREE.Vector3() },
  // The drawing's crease lines: the curvature where a line starts (1/m), the image's
  // height over the baseline, the line's darkness (looks.crease_lines).
  creases: { value: new THREE.Vector3() },
  // The drawing's edge lines: the depth-jump and fold thresholds (looks.edge_lines).
  edgeLines: { value: new THREE.Vector2() },
  styleParams: { value: new THREE.Vector4(0, 3, 0, 0.35) },
  viewport: { value: new THREE.Vector2(512, 512) },
};

/** Takes the looks mien sent (see crates/mien-render/src/looks.rs). */
function useLooks(looks) {
  for (const [name, style] of [["realistic", 0], ["drawing", 1]]) {
    const look = looks[name];
    LOOK[name] = { background: look.background, key: unit(look.key_direction), style, specular: look.specular };
  }
  shared.keyColour.value.set(...looks.key_colour);
  shared.fillDirection.value.copy(unit(looks.fill_direction));
  shared.fillColour.value.set(...looks.fill_colour);
  shared.sky.value.set(...looks.sky);
  shared.ground.value.set(...looks.ground);
  shared.ink.value.set(...looks.ink);
  view.bands = looks.tone_bands;
  const v = looks.crease_lines;
  shared.creases.value.set(v.curvature_per_m, v.baseline_per_height, v.darkness);
  shared.edgeLines.value.set(looks.edge_lines.depth_jump, looks.edge_lines.fold);
}

const VERTEX = /* glsl */ `
#include <common>
#include <morphtarget_pars_vertex>
uniform vec4 styleParams;
uniform vec2 viewport;
uniform float outline;
attribute vec3 restNormal;
varying vec3 vWorld;
varying vec3 vNormal;
varying vec3 vRestNormal;
varying vec2 vUv;
varying vec4 vColour;
void main() {
  vUv = uv;
#if defined( USE_COLOR_ALPHA )
  vColour = color;
#elif defined( USE_COLOR )
  vColour = vec4(color, 1.0);
#else
  vColour = vec4(1.0);
#endif
  #include <beginnormal_vertex>
  #include <morphnormal_vertex>
  #include <begin_vertex>
  #include <morphtarget_vertex>
  vec4 world = modelMatrix * vec4(transformed, 1.0);
  vec3 n = normalize(mat3(modelMatrix) * objectNormal);
  vWorld = world.xyz;
  vNormal = n;
  // The rest shape's normal (blendOnCpu keeps it), for the drawing's creases.
  vRestNormal = dot(restNormal, restNormal) > 0.0 ? normalize(mat3(modelMatrix) * restNormal) : n;
  vec4 clip = projectionMatrix * viewMatrix * world;
  if (outline > 0.5) {
    // Back faces pushed out along the normal by a fixed width in pixels.
    vec4 dc = projectionMatrix * viewMatrix * vec4(n, 0.0);
    vec2 dir = (dc.xy * clip.w - clip.xy * dc.w) * viewport;
    float len = length(dir);
    dir = len > 1e-12 ? dir / len : vec2(0.0);
    vec2 offset = dir * styleParams.z * 2.0 / viewport;
    clip.xy += offset * clip.w;
  }
  gl_Position = clip;
}`;

const FRAGMENT = /* glsl */ `
uniform vec3 eye;
uniform vec3 keyDirection;
uniform vec3 keyColour;
uniform vec3 fillDirection;
uniform vec3 fillColour;
uniform vec3 sky;
uniform vec3 ground;
uniform vec3 ink;
uniform vec4 styleParams;
uniform vec4 baseColour;
uniform sampler2D map;
uniform float hasMap;
uniform float alphaCutoff;
uniform float blended;
// The highlight as mien shades the material: shininess and strength (its extras).
uniform vec2 shine;
// Drawn without lighting (KHR_materials_unlit; its extras say so too).
uniform float unlit;
uniform float outline;
varying vec3 vWorld;
varying vec3 vNormal;
varying vec2 vUv;
varying vec4 vColour;

// The base colour as face.wgsl's base_colour: factor × texture × vertex colour; the
// drawing reads the texture a mip level coarser.
vec4 surfaceColour() {
  vec4 c = baseColour * vColour;
  if (hasMap > 0.5) c *= styleParams.x < 0.5 ? texture2D(map, vUv) : texture2D(map, vUv, 1.0);
  return c;
}

vec3 realistic(vec3 n, vec3 v, vec3 base) {
  vec3 wrap = vec3(0.45, 0.28, 0.22);
  vec3 k = clamp((vec3(dot(n, keyDirection)) + wrap) / (1.0 + wrap), 0.0, 1.0);
  vec3 f = clamp((vec3(dot(n, fillDirection)) + wrap) / (1.0 + wrap), 0.0, 1.0);
  vec3 hemi = mix(ground, sky, n.y * 0.5 + 0.5);
  vec3 diffuse = base * (keyColour * k * k + fillColour * f * f + hemi);
  vec3 h = normalize(keyDirection + v);
  float c = 1.0 - max(dot(h, v), 0.0);
  float c2 = c * c;
  float fresnel = 0.04 + 0.96 * c2 * c2 * c;
  float spec = pow(max(dot(n, h), 0.0), shine.x) * styleParams.w * shine.y * fresnel;
  float g = 1.0 - max(dot(n, v), 0.0);
  float rim = g * g * g * g * 0.06;
  vec3 colour = diffuse + keyColour * spec + sky * rim;
  return colour / (1.0 + 0.12 * colour);
}

vec3 drawing(vec3 n, vec3 base) {
  float light = dot(n, keyDirection) * 0.5 + 0.5;
  float bands = max(styleParams.y, 1.0);
  float band = clamp(floor(light * bands + 0.15), 0.0, bands - 1.0) / max(bands - 1.0, 1.0);
  float tone = mix(0.68, 1.0, band);
  vec3 lifted = mix(base, vec3(1.0, 0.97, 0.92), 0.12);
  return lifted * tone;
}

void main() {
  vec4 base = surfaceColour();
  // A masked surface is hidden below its cutoff, and so is its outline.
  if (alphaCutoff >= 0.0 && base.a < alphaCutoff) discard;
  if (outline > 0.5) {
    gl_FragColor = vec4(ink, 1.0);
  } else {
    vec3 n = normalize(vNormal);
    if (!gl_FrontFacing) n = -n;
    vec3 v = normalize(eye - vWorld);
    vec3 c = unlit > 0.5 ? base.rgb : styleParams.x < 0.5 ? realistic(n, v, base.rgb) : drawing(n, base.rgb);
    gl_FragColor = vec4(c, blended > 0.5 ? base.a : 1.0);
  }
  #include <colorspace_fragment>
}`;

// The face's own material (the glTF's, as the loader read it from /face: the base
// colour factor and texture, vertex colours, alpha mode and sides) in the looks above.
function faceMaterial(original, outline) {
  const colour = original && original.color ? original.color : new THREE.Color(0.8, 0.8, 0.8);
  const opacity = original && original.opacity !== undefined ? original.opacity : 1;
  const map = original && original.map ? original.map : null;
  const blended = !outline && !!(original && original.transparent);
  return new THREE.ShaderMaterial({
    uniforms: {
      ...shared,
      baseColour: { value: new THREE.Vector4(colour.r, colour.g, colour.b, opacity) },
      map: { value: map },
      hasMap: { value: map ? 1 : 0 },
      alphaCutoff: { value: original && original.alphaTest > 0 ? original.alphaTest : -1 },
      blended: { value: blended ? 1 : 0 },
      shine: { value: new THREE.Vector2(...(original && original.userData.mien ? original.userData.mien.shine : [6, 0.15])) },
      outline: { value: outline ? 1 : 0 },
      unlit: { value: original && original.userData.mien && original.userData.mien.unlit ? 1 : 0 },
    },
    vertexShader: VERTEX,
    fragmentShader: FRAGMENT,
    vertexColors: !!(original && original.vertexColors),
    transparent: blended,
    depthWrite: !blended,
    side: outline ? THREE.BackSide : original && original.side === THREE.DoubleSide ? THREE.DoubleSide : THREE.FrontSide,
  });
}

// The drawing style's edge lines (shaders/edges.wgsl): a pass that writes each pixel's
// normal (along the image's right and up), distance and material, and how far the
// expression turned the normal from the rest shape's; then ink where the material
// changes, the surface folds, the depth jumps or the expression made a crease, away
// from the silhouette (the outline draws that).
const EDGES_FRAGMENT = /* glsl */ `
uniform vec3 eye;
uniform float materialId;
varying vec3 vWorld;
varying vec3 vNormal;
varying vec3 vRestNormal;
layout(location = 0) out highp vec4 edgesOut;
layout(location = 1) out highp vec4 creases;
void main() {
  vec3 n = normalize(vNormal);
  vec3 rest = vRestNormal;
  if (!gl_FrontFacing) {
    n = -n;
    rest = -rest;
  }
  vec2 across = (viewMatrix * vec4(n, 0.0)).xy;
  edgesOut = vec4(across, length(eye - vWorld), materialId);
  creases = vec4((viewMatrix * vec4(n - rest, 0.0)).xy, 0.0, 1.0);
}`;

// The silhouette test's first step (as shaders/edges.wgsl's rows pass): 1 where every
// pixel within reach along the row is surface, 0 where one is background (r), and how
// far along the row the nearest surface is (g, in units of the outline's reach + 1);
// and how deep in a crease across the row (b) and the column (a) the pixel lies.
const ROWS_FRAGMENT = /* glsl */ `
uniform sampler2D edges;
uniform sampler2D creases;
uniform vec4 edgeParams;
uniform vec4 creaseParams; // threshold (1/m), baseline (pixels), darkness, 2 tan(fov / 2)
// As shaders/edges.wgsl's crease_depth: the normals a baseline before and after the
// pixel turned toward each other, as far as the expression turned them so, over the
// distance between them on the surface, as a share of 4 x the threshold.
float creaseDepth(vec4 centre, ivec2 p, ivec2 size, ivec2 d) {
  int k = int(creaseParams.y);
  ivec2 pa = clamp(p - d * k, ivec2(0), size - 1);
  ivec2 pb = clamp(p + d * k, ivec2(0), size - 1);
  vec4 a = texelFetch(edges, pa, 0);
  vec4 b = texelFetch(edges, pb, 0);
  float near = max(centre.z, 1e-6);
  bool oneSurface = centre.w >= 0.5 && abs(a.w - centre.w) < 0.01 && abs(b.w - centre.w) < 0.01
    && max(abs(a.z - near), abs(b.z - near)) / near < edgeParams.y;
  // Rows run up the image here: d is along the image's right and up, as the normals.
  vec2 along = vec2(d);
  float turn = dot(a.xy - b.xy, along);
  float turned = dot(texelFetch(creases, pa, 0).xy - texelFetch(creases, pb, 0).xy, along);
  float span = float(2 * k) * near * creaseParams.w / float(size.y);
  float depth = min(turn, turned) / span / (4.0 * creaseParams.x);
  return oneSurface ? clamp(depth, 0.0, 1.0) : 0.0;
}
void main() {
  ivec2 size = textureSize(edges, 0);
  ivec2 p = ivec2(gl_FragCoord.xy);
  int r = int(edgeParams.x);
  int outline = int(ceil(edgeParams.w + 0.5));
  int reach = max(r + 1, outline);
  float surface = 1.0;
  float nearest = float(outline + 1);
  for (int dx = -reach; dx <= reach; dx++) {
    float w = texelFetch(edges, clamp(p + ivec2(dx, 0), ivec2(0), size - 1), 0).w;
    if (abs(dx) <= r + 1) surface = min(surface, step(0.5, w));
    if (w > 0.25) nearest = min(nearest, float(abs(dx)));
  }
  vec4 centre = texelFetch(edges, p, 0);
  gl_FragColor = vec4(surface, nearest / float(outline + 1), creaseDepth(centre, p, size, ivec2(1, 0)), creaseDepth(centre, p, size, ivec2(0, 1)));
}`;

const INK_FRAGMENT = /* glsl */ `
uniform sampler2D edges;
uniform sampler2D rows;
uniform vec3 ink;
uniform vec4 edgeParams; // reach in pixels, depth-jump threshold, fold threshold, outline width
uniform vec4 creaseParams;
// A crease line as wide as the other edge lines (plus half a pixel) down the valley's
// bottom, placed to a fraction of a pixel where the crease's depth across the row (or
// the column) peaks (as shaders/edges.wgsl's crease_line).
float creaseCover(float d[5], float width) {
  float cover = 0.0;
  for (int j = 1; j <= 3; j++) {
    float l = d[j - 1];
    float m = d[j];
    float r = d[j + 1];
    float curve = l - 2.0 * m + r;
    float shift = curve < -1e-6 ? clamp(0.5 * (l - r) / curve, -0.5, 0.5) : 0.0;
    float centre = float(j - 2) + shift;
    float overlap = clamp(min(0.5, centre + 0.5 * width) - max(-0.5, centre - 0.5 * width), 0.0, 1.0);
    if (m >= l && m > r) cover = max(cover, overlap * smoothstep(0.25, 0.5, m));
  }
  return cover;
}
float creaseLine(ivec2 p, ivec2 size) {
  float row[5];
  float column[5];
  for (int k = -2; k <= 2; k++) {
    row[k + 2] = texelFetch(rows, clamp(p + ivec2(k, 0), ivec2(0), size - 1), 0).b;
    column[k + 2] = texelFetch(rows, clamp(p + ivec2(0, k), ivec2(0), size - 1), 0).a;
  }
  float width = edgeParams.x + 0.5;
  return creaseParams.z * max(creaseCover(row, width), creaseCover(column, width));
}
float edgeAt(vec4 centre, ivec2 at, ivec2 size) {
  vec4 other = texelFetch(edges, clamp(at, ivec2(0), size - 1), 0);
  if (centre.w < 0.5 || other.w < 0.5) return 0.0;
  float amount = 0.0;
  float step = abs(other.w - centre.w);
  if (step > 0.2) amount = max(amount, 0.7 * smoothstep(0.2, 0.6, step));
  float near = max(min(centre.z, other.z), 1e-6);
  float jump = abs(other.z - centre.z) / near;
  amount = max(amount, smoothstep(edgeParams.y, edgeParams.y * 2.0, jump));
  float fold = length(other.xy - centre.xy);
  amount = max(amount, 0.8 * smoothstep(edgeParams.z, edgeParams.z * 1.5, fold));
  return amount;
}
void main() {
  ivec2 size = textureSize(edges, 0);
  ivec2 p = ivec2(gl_FragCoord.xy);
  vec4 centre = texelFetch(edges, p, 0);
  int r = int(edgeParams.x);
  int outline = int(ceil(edgeParams.w + 0.5));
  int reach = max(r + 1, outline);
  // The square's test in two steps: a column of the rows pass's answers; and the
  // distance to the nearest surface.
  float surface = 1.0;
  float nearest = 1e6;
  for (int dy = -reach; dy <= reach; dy++) {
    vec4 row = texelFetch(rows, clamp(p + ivec2(0, dy), ivec2(0), size - 1), 0);
    if (abs(dy) <= r + 1) surface = min(surface, row.r);
    float dx = row.g * float(outline + 1);
    nearest = min(nearest, dx * dx + float(dy * dy));
  }
  if (surface < 0.5) {
    // Every surface's silhouette against the background, where the outline (back
    // faces pushed out) draws none: round hair cards and open shells.
    if (centre.w >= 0.5 || edgeParams.w <= 0.0) discard;
    gl_FragColor = vec4(ink, clamp(edgeParams.w + 0.5 - sqrt(nearest), 0.0, 1.0));
    #include <colorspace_fragment>
    return;
  }
  float amount = edgeAt(centre, p + ivec2(r, 0), size);
  amount = max(amount, edgeAt(centre, p + ivec2(0, -r), size));
  amount = max(amount, edgeAt(centre, p + ivec2(r, -r), size) * 0.7);
  amount = max(amount, creaseLine(p, size));
  gl_FragColor = vec4(ink, amount);
  #include <colorspace_fragment>
}`;

let edgePass = null;
function makeEdgePass() {
  const gl = renderer.getContext();
  const floats = renderer.extensions.has("EXT_color_buffer_float") || renderer.extensions.has("EXT_color_buffer_half_float");
  if (!floats || !(gl instanceof WebGL2RenderingContext)) return null;
  // Two textures: the edges (normal, distance, material) and the creases.
  const target = new THREE.WebGLRenderTarget(1, 1, { type: THREE.HalfFloatType, depthBuffer: true, count: 2 });
  const rowsTarget = new THREE.WebGLRenderTarget(1, 1, { depthBuffer: false });
  // Set for each frame from the looks and the view.
  const edgeParams = { value: new THREE.Vector4() };
  const creaseParams = { value: new THREE.Vector4() };
  const rows = fullscreenScene(
    { edges: { value: target.textures[0] }, creases: { value: target.textures[1] }, edgeParams, creaseParams },
    ROWS_FRAGMENT,
    false,
  );
  const overlay = fullscreenScene(
    { edges: { value: target.textures[0] }, rows: { value: rowsTarget.texture }, ink: shared.ink, edgeParams, creaseParams },
    INK_FRAGMENT,
    true,
  );
  return { target, rowsTarget, rows, overlay, edgeParams, creaseParams, camera: new THREE.Camera() };
}

// A scene of one screen-filling quad drawn by `fragmentShader` with `uniforms`.
function fullscreenScene(uniforms, fragmentShader, transparent) {
  const material = new THREE.ShaderMaterial({
    uniforms,
    vertexShader: "void main() { gl_Position = vec4(position.xy, 0.0, 1.0); }",
    fragmentShader,
    transparent,
    depthTest: false,
    depthWrite: false,
  });
  const quad = new THREE.Mesh(new THREE.PlaneGeometry(2, 2), material);
  quad.frustumCulled = false;
  const scene = new THREE.Scene();
  scene.add(quad);
  return scene;
}

// The face at /face is the one mien draws (crates/mien-render/src/plain_glb.rs):
// upright, in world space, decoded, one mesh per primitive, each naming in
// `extras.mien` its slice of the weights mien sends ({offset, count}) or that its own
// weights hold ({fixed}), each material its identity (`extras.mien.id`), and the scene
// whether the drawing inks its silhouette in the edge pass (`silhouette_by_edges`).
async function loadFace(url) {
  const bytes = await (await fetch(url)).arrayBuffer();
  const loader = new THREE.GLTFLoader();
  const gltf = await new Promise((resolve, reject) => loader.parse(bytes, "", resolve, reject));
  scene.clear();
  faceMeshes = [];
  silhouetteByEdges = !!(gltf.scene.userData.mien && gltf.scene.userData.mien.silhouette_by_edges);
  gltf.scene.updateMatrixWorld(true);
  const meshes = [];
  gltf.scene.traverse((object) => object.isMesh && meshes.push(object));
  for (const object of meshes) {
    const slot = object.userData.mien || { fixed: true };
    const original = object.material;
    const identity = original && original.userData.mien ? original.userData.mien.id : 0;
    object.material = faceMaterial(original, false);
    const edges = new THREE.ShaderMaterial({
      uniforms: {
        ...shared,
        materialId: { value: identity },
        outline: { value: 0 },
      },
      vertexShader: VERTEX,
      fragmentShader: EDGES_FRAGMENT,
      glslVersion: THREE.GLSL3,
      side: object.material.side,
    });
    const outline = new THREE.Mesh(object.geometry, faceMaterial(original, true));
    outline.visible = false;
    object.add(outline);
    const rest = object.morphTargetInfluences ? Array.from(object.morphTargetInfluences) : [];
    faceMeshes.push({ mesh: object, outline, slot, rest, surface: object.material, edges });
  }
  scene.add(gltf.scene);
  frame(gltf);
  for (const f of faceMeshes) {
    f.morph = blendOnCpu(f.mesh.geometry);
    // A mesh mien does not drive shows its own weights.
    if (f.slot.fixed) blend(f.morph, (k) => f.rest[k] || 0);
    for (const m of [f.mesh, f.outline]) {
      delete m.morphTargetInfluences;
      delete m.morphTargetDictionary;
      // The blended vertices move off the rest pose's bounds.
      m.frustumCulled = false;
    }
  }
  faceLoaded = true;
}

// Morph targets are blended here, in JavaScript, and only where each target moves,
// instead of in the vertex shader: on a software rasteriser (a browser without a GPU)
// the shader's fetch of every target for every vertex of every pass cost most of each
// frame, while the few targets a face has on at once touch a small part of it.
function blendOnCpu(geometry) {
  const targets = geometry.morphAttributes.position || [];
  const targetNormals = geometry.morphAttributes.normal || [];
  const read = (attribute) => {
    const out = new Float32Array(attribute.count * 3);
    for (let i = 0; i < attribute.count; i++) {
      out[3 * i] = attribute.getX(i);
      out[3 * i + 1] = attribute.getY(i);
      out[3 * i + 2] = attribute.getZ(i);
    }
    return out;
  };
  const restPosition = read(geometry.attributes.position);
  const restNormal = geometry.attributes.normal ? read(geometry.attributes.normal) : null;
  // The rest shape's normal stays with the vertices, for the drawing's creases.
  geometry.setAttribute("restNormal", new THREE.BufferAttribute(restNormal ? restNormal.slice() : new Float32Array(geometry.attributes.position.count * 3), 3));
  const moves = targets.map((target, k) => {
    const dp = read(target);
    const dn = restNormal && targetNormals[k] ? read(targetNormals[k]) : null;
    if (!geometry.morphTargetsRelative) {
      for (let i = 0; i < dp.length; i++) dp[i] -= restPosition[i];
      if (dn) for (let i = 0; i < dn.length; i++) dn[i] -= restNormal[i];
    }
    const moved = [];
    for (let i = 0; i < dp.length / 3; i++) {
      const any = dp[3 * i] || dp[3 * i + 1] || dp[3 * i + 2] || (dn && (dn[3 * i] || dn[3 * i + 1] || dn[3 * i + 2]));
      if (any) moved.push(i);
    }
    const at = Uint32Array.from(moved, (i) => 3 * i);
    const pick = (d) => {
      if (!d) return null;
      const out = new Float32Array(at.length * 3);
      at.forEach((v, j) => out.set(d.subarray(v, v + 3), 3 * j));
      return out;
    };
    return { at, position: pick(dp), normal: pick(dn) };
  });
  const dynamic = (rest) => new THREE.BufferAttribute(rest.slice(), 3).setUsage(THREE.DynamicDrawUsage);
  const position = dynamic(restPosition);
  geometry.setAttribute("position", position);
  const normal = restNormal ? dynamic(restNormal) : null;
  if (normal) geometry.setAttribute("normal", normal);
  geometry.morphAttributes = {};
  return { restPosition, restNormal, moves, position, normal, weights: new Float32Array(targets.length).fill(NaN) };
}

/** Sets `morph`'s vertices to its rest pose plus `weight(k)` of each target k. */
function blend(morph, weight) {
  let same = true;
  for (let k = 0; k < morph.weights.length; k++) same = same && morph.weights[k] === weight(k);
  if (same) return;
  const p = morph.position.array;
  const n = morph.normal ? morph.normal.array : null;
  p.set(morph.restPosition);
  if (n) n.set(morph.restNormal);
  morph.moves.forEach((move, k) => {
    const w = weight(k);
    morph.weights[k] = w;
    if (!w) return;
    const { at, position, normal } = move;
    for (let j = 0; j < at.length; j++) {
      const v = at[j];
      p[v] += w * position[3 * j];
      p[v + 1] += w * position[3 * j + 1];
      p[v + 2] += w * position[3 * j + 2];
      if (n && normal) {
        n[v] += w * normal[3 * j];
        n[v + 1] += w * normal[3 * j + 1];
        n[v + 2] += w * normal[3 * j + 2];
      }
    }
  });
  morph.position.needsUpdate = true;
  if (morph.normal) morph.normal.needsUpdate = true;
}

// The portrait framing of `mien render`: the face file's own camera (mien put it there,
// crates/mien-render/src/plain_glb.rs), where it has one.
function frame(gltf) {
  const portrait = gltf.cameras && gltf.cameras[0];
  if (!portrait) return;
  portrait.updateMatrixWorld(true);
  camera.position.setFromMatrixPosition(portrait.matrixWorld);
  camera.quaternion.setFromRotationMatrix(portrait.matrixWorld);
  camera.fov = portrait.fov;
  camera.near = portrait.near;
  camera.far = portrait.far;
  camera.updateProjectionMatrix();
  shared.eye.value.copy(camera.position);
}

// A mesh's weights: the binding's slice of `weights` (or its own, fixed), and where
// the face's bones turn its eyes, the eyes' turns from `slot.gaze.base` on.
function applyWeights(weights) {
  for (const { slot, morph, rest } of faceMeshes) {
    if (!morph || !morph.moves.length || (slot.fixed && !slot.gaze)) continue;
    const gaze = slot.gaze;
    blend(morph, (k) => {
      if (gaze && k >= gaze.first) return weights[gaze.base + k - gaze.first] || 0;
      if (slot.fixed) return rest[k] || 0;
      return k < slot.count ? weights[slot.offset + k] : 0;
    });
  }
}

let renderedSize = 0;
function render() {
  const size = view.size;
  const look = LOOK[view.style];
  const ratio = software && view.dragging ? pixelRatio * DRAG_SCALE : pixelRatio;
  if (size !== renderedSize || ratio !== renderer.getPixelRatio()) {
    // Resizing reallocates the drawing buffer: only when the view's size or the
    // resolution changed.
    renderer.setPixelRatio(ratio);
    renderer.setSize(size, size, false);
    renderedSize = size;
  }
  const dpr = renderer.getPixelRatio();
  shared.viewport.value.set(size * dpr, size * dpr);
  shared.keyDirection.value.copy(look.key);
  const outlineWidth = Math.max((size * dpr) / 128, 1.5);
  shared.styleParams.value.set(look.style, view.bands, look.style ? outlineWidth : 0, look.specular);
  for (const { outline } of faceMeshes) outline.visible = view.style === "drawing";
  renderer.setClearColor(new THREE.Color().setRGB(...look.background, THREE.LinearSRGBColorSpace), 1);
  if (view.style === "drawing" && edgePass) {
    const px = size * dpr;
    if (edgePass.target.width !== px) {
      edgePass.target.setSize(px, px);
      edgePass.rowsTarget.setSize(px, px);
    }
    edgePass.edgeParams.value.x = Math.max(Math.round(px / 384), 1);
    edgePass.edgeParams.value.y = shared.edgeLines.value.x;
    edgePass.edgeParams.value.z = shared.edgeLines.value.y;
    edgePass.edgeParams.value.w = silhouetteByEdges ? outlineWidth : 0;
    const creases = shared.creases.value;
    const fov = THREE.MathUtils.degToRad(camera.fov);
    edgePass.creaseParams.value.set(creases.x, Math.max(Math.round(px / creases.y), 2), creases.z, 2 * Math.tan(fov / 2));
    for (const f of faceMeshes) {
      f.mesh.material = f.edges;
      f.outline.visible = false;
    }
    renderer.setRenderTarget(edgePass.target);
    renderer.setClearColor(0x000000, 0);
    renderer.clear();
    renderer.render(scene, camera);
    renderer.setRenderTarget(edgePass.rowsTarget);
    renderer.render(edgePass.rows, edgePass.camera);
    renderer.setRenderTarget(null);
    for (const f of faceMeshes) {
      f.mesh.material = f.surface;
      f.outline.visible = true;
    }
    renderer.setClearColor(new THREE.Color().setRGB(...look.background, THREE.LinearSRGBColorSpace), 1);
    renderer.render(scene, camera);
    renderer.autoClear = false;
    renderer.render(edgePass.overlay, edgePass.camera);
    renderer.autoClear = true;
  } else {
    renderer.render(scene, camera);
  }
}

// Messages: `load` (the canvas, the face's URL, the looks, the device pixel ratio),
// then `draw` (weights, when they changed, and the look). Draws asked for while one is
// being made are made once, with the newest; each `drawn` and `shown` answer says how
// many asks it covers.
let asked = 0;
let due = false;
let weights = null;
onmessage = ({ data }) => {
  if (data.type === "load") {
    pixelRatio = data.pixelRatio;
    useLooks(data.looks);
    makeRenderer(data.canvas);
    edgePass = makeEdgePass();
    loadFace(data.url).then(
      () => postMessage({ type: "loaded" }),
      (e) => postMessage({ type: "error", message: `the face did not load: ${e.message || e}` }),
    );
    return;
  }
  if (data.type !== "draw") return;
  asked++;
  if (data.weights) weights = data.weights;
  Object.assign(view, { size: data.size, style: data.style, dragging: data.dragging });
  if (due) return;
  due = true;
  setTimeout(() => {
    due = false;
    const started = performance.now();
    if (weights) applyWeights(weights);
    render();
    const covered = asked;
    asked = 0;
    postMessage({ type: "drawn", covered, ms: performance.now() - started });
    // And once the frame has gone to the page (this canvas's next frame is due): the
    // page's canvas shows it when the page hears of it.
    requestAnimationFrame(() => postMessage({ type: "shown", covered }));
  }, 0);
};

