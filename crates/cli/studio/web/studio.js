// mien studio: the page draws and sends its controls' state; every number (channels,
// morph weights, the Expression Units and the fired rules) comes from the server, which
// computes it with mien's own code. Nothing here models emotions.

import * as THREE from "/vendor/three.module.js";

const $ = (id) => document.getElementById(id);
// Writes `text` into `el` only when it differs: an unchanged text costs no layout.
const setText = (el, text) => {
  if (el.textContent !== text) el.textContent = text;
};

// ---------------------------------------------------------------- state

const state = {
  info: null,
  rules: 0, // index into info.rule_sets
  t: 0,
  mode: "timeline", // "timeline" (follow its tracks), "point" or "mix"
  point: [0, 0, 0], // arousal, valence, agency
  mix: {}, // emotion -> percent
  dampening: {}, // "layer/region" -> gain
  style: "realistic",
  track: 0,
  playing: false,
};
// For tests and the curious: counts, the last answer, and whether nothing is due.
const stats = {
  answers: 0,
  shown: 0,
  renders: 0,
  requests: 0,
  last: null,
  audio: () => (audio ? { state: audio.context.state, voices: audio.buffers.length, playing: playing ? playing.sources.length : 0 } : null),
  idle: () => inFlight === 0 && !pending && !curvesDue && !showDue && !tableTimer,
};
window.studioStats = stats;
let lastAnswer = null;
let curves = null;

// ---------------------------------------------------------------- server

async function post(path, body) {
  const response = await fetch(path, {
    method: "POST",
    headers: { "Content-Type": "application/json" },
    body: JSON.stringify(body),
  });
  const text = await response.text();
  if (!response.ok) throw new Error(text.trim());
  return JSON.parse(text);
}

function requestBody(withTime) {
  const body = { rules: state.rules };
  if (withTime) body.t = state.t;
  if (state.mode === "point" || !state.info.timeline) {
    if (state.mode === "mix") body.mix = { ...state.mix };
    else body.point = [...state.point];
  } else if (state.mode === "mix") {
    body.mix = { ...state.mix };
  }
  body.dampening = Object.entries(state.dampening)
    .filter(([, g]) => g !== 1)
    .map(([key, gain]) => {
      const [layer, region] = key.split("/");
      return { layer, region, gain };
    });
  return body;
}

// Frames come over the live channel (a WebSocket: one connection, a message each way
// per frame) and, where it is not open, from POST /api/frame. Answers come back in the
// order asked.
let live = null;
const liveWaiting = []; // { body, resolve, reject }, oldest first
function openLive() {
  return new Promise((opened) => {
    const socket = new WebSocket(`ws://${location.host}/api/live`);
    socket.onopen = () => {
      live = socket;
      opened(true);
    };
    socket.onmessage = (message) => {
      const waiting = liveWaiting.shift();
      if (!waiting) return;
      const answer = JSON.parse(message.data);
      if (answer.error) waiting.reject(new Error(answer.error));
      else waiting.resolve(answer);
    };
    socket.onclose = () => {
      live = null;
      opened(false);
      // What was asked and not answered is asked again over HTTP.
      for (const w of liveWaiting.splice(0)) post("/api/frame", w.body).then(w.resolve, w.reject);
    };
  });
}
function askFrame(body) {
  if (!live) return post("/api/frame", body);
  return new Promise((resolve, reject) => {
    liveWaiting.push({ body, resolve, reject });
    live.send(JSON.stringify(body));
  });
}

// At most two frame requests in flight (one computing while the other travels); a
// change while both are out sends the newest state when one comes back, so dragging
// never queues stale frames, and an answer older than one already shown is dropped.
const MAX_IN_FLIGHT = 2;
let inFlight = 0;
let pending = false;
let sentSeq = 0;
let shownSeq = 0;
function update() {
  if (!state.info) return;
  if (inFlight >= MAX_IN_FLIGHT) {
    pending = true;
    return;
  }
  inFlight++;
  pending = false;
  stats.requests++;
  const seq = ++sentSeq;
  const sent = performance.now();
  askFrame(requestBody(true))
    .then((answer) => {
      stats.answers++;
      stats.roundTripMs = performance.now() - sent;
      if (seq < shownSeq) return;
      shownSeq = seq;
      lastAnswer = answer;
      stats.last = answer;
      showError(null);
      scheduleShow();
    })
    .catch((e) => showError(e.message))
    .finally(() => {
      inFlight--;
      if (pending) update();
    });
}

// The newest answer is drawn at the next animation frame: several answers between two
// frames are drawn once.
let showDue = false;
function scheduleShow() {
  if (showDue) return;
  showDue = true;
  requestAnimationFrame(() => {
    showDue = false;
    if (lastAnswer) showAnswer(lastAnswer);
  });
}

let curvesTimer = 0;
let curvesStamp = 0;
let curvesDue = false;
function updateCurves() {
  if (!state.info || !state.info.timeline) return;
  clearTimeout(curvesTimer);
  curvesDue = true;
  curvesTimer = setTimeout(() => {
    post("/api/curves", requestBody(false))
      .then((c) => {
        curves = c;
        curves.stamp = ++curvesStamp;
        plotImage = null;
        drawPad(lastShownPoint());
        drawPlot();
      })
      .catch((e) => showError(e.message))
      .finally(() => (curvesDue = false));
  }, 60);
}

function lastShownPoint() {
  if (!lastAnswer || !lastAnswer.tracks.length) return null;
  return lastAnswer.tracks[Math.min(state.track, lastAnswer.tracks.length - 1)].point;
}

function showError(message) {
  const banner = $("error");
  const reloadError = state.info && state.info.error;
  const ruleError = state.info && state.info.rule_sets[state.rules] && state.info.rule_sets[state.rules].error;
  const text = [message, reloadError, ruleError].filter(Boolean).join("\n");
  banner.hidden = !text;
  banner.textContent = text;
}

// ---------------------------------------------------------------- the face

const view = $("face-view");
// Multisampling is left to a real GPU: on a software rasteriser it would cost most of
// each frame while dragging.
const software = softwareRasteriser();
// The drawing buffer is kept after each frame so that the face can be read back (a
// screenshot, a test's check of its pixels) at any time, not only while it is drawn.
const renderer = new THREE.WebGLRenderer({ antialias: !software, preserveDrawingBuffer: true, alpha: false, desynchronized: true });
function softwareRasteriser() {
  const probe = document.createElement("canvas").getContext("webgl2");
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
const pixelRatio = Math.min(window.devicePixelRatio || 1, 2);
renderer.setPixelRatio(pixelRatio);
renderer.outputColorSpace = THREE.SRGBColorSpace;
view.appendChild(renderer.domElement);
const scene = new THREE.Scene();
const camera = new THREE.PerspectiveCamera(THREE.MathUtils.radToDeg(0.28), 1, 0.01, 100);
let faceMeshes = []; // { mesh, outline, gltfMesh }
let faceLoaded = false;

// The looks of `mien render` (crates/mien-render/src/style.rs and shaders/face.wgsl):
// the same lights, colours and shading, in linear RGB.
const unit = (v) => new THREE.Vector3(...v).normalize();
const LOOK = {
  realistic: { background: [0.56, 0.57, 0.58], key: unit([-0.42, 0.55, 0.72]), style: 0, specular: 0.35 },
  drawing: { background: [0.96, 0.94, 0.89], key: unit([0.0, 0.6, 0.8]), style: 1, specular: 0 },
};
const shared = {
  eye: { value: new THREE.Vector3() },
  keyDirection: { value: LOOK.realistic.key.clone() },
  keyColour: { value: new THREE.Vector3(1.55, 1.47, 1.38) },
  fillDirection: { value: unit([0.65, 0.05, 0.6]) },
  fillColour: { value: new THREE.Vector3(0.32, 0.35, 0.42) },
  sky: { value: new THREE.Vector3(0.26, 0.27, 0.3) },
  ground: { value: new THREE.Vector3(0.13, 0.11, 0.1) },
  ink: { value: new THREE.Vector3(0.018, 0.012, 0.01) },
  styleParams: { value: new THREE.Vector4(0, 3, 0, 0.35) },
  viewport: { value: new THREE.Vector2(512, 512) },
};

const VERTEX = /* glsl */ `
#include <common>
#include <morphtarget_pars_vertex>
uniform vec4 styleParams;
uniform vec2 viewport;
uniform float outline;
varying vec3 vWorld;
varying vec3 vNormal;
void main() {
  #include <beginnormal_vertex>
  #include <morphnormal_vertex>
  #include <begin_vertex>
  #include <morphtarget_vertex>
  vec4 world = modelMatrix * vec4(transformed, 1.0);
  vec3 n = normalize(mat3(modelMatrix) * objectNormal);
  vWorld = world.xyz;
  vNormal = n;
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
uniform vec3 baseColour;
uniform float roughness;
uniform float outline;
varying vec3 vWorld;
varying vec3 vNormal;

vec3 realistic(vec3 n, vec3 v, vec3 base) {
  vec3 wrap = vec3(0.45, 0.28, 0.22);
  vec3 k = clamp((vec3(dot(n, keyDirection)) + wrap) / (1.0 + wrap), 0.0, 1.0);
  vec3 f = clamp((vec3(dot(n, fillDirection)) + wrap) / (1.0 + wrap), 0.0, 1.0);
  vec3 hemi = mix(ground, sky, n.y * 0.5 + 0.5);
  vec3 diffuse = base * (keyColour * k * k + fillColour * f * f + hemi);
  float r = clamp(roughness, 0.05, 1.0);
  vec3 h = normalize(keyDirection + v);
  float shininess = mix(90.0, 6.0, r);
  float c = 1.0 - max(dot(h, v), 0.0);
  float c2 = c * c;
  float fresnel = 0.04 + 0.96 * c2 * c2 * c;
  float spec = pow(max(dot(n, h), 0.0), shininess) * styleParams.w * (1.15 - r) * fresnel
      * (shininess + 8.0) / 8.0;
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
  if (outline > 0.5) {
    gl_FragColor = vec4(ink, 1.0);
  } else {
    vec3 n = normalize(vNormal);
    if (!gl_FrontFacing) n = -n;
    vec3 v = normalize(eye - vWorld);
    vec3 c = styleParams.x < 0.5 ? realistic(n, v, baseColour) : drawing(n, baseColour);
    gl_FragColor = vec4(c, 1.0);
  }
  #include <colorspace_fragment>
}`;

function faceMaterial(original, outline) {
  const colour = original && original.color ? original.color : new THREE.Color(0.8, 0.8, 0.8);
  return new THREE.ShaderMaterial({
    uniforms: {
      ...shared,
      baseColour: { value: new THREE.Vector3(colour.r, colour.g, colour.b) },
      roughness: { value: original && original.roughness !== undefined ? original.roughness : 1 },
      outline: { value: outline ? 1 : 0 },
    },
    vertexShader: VERTEX,
    fragmentShader: FRAGMENT,
    side: outline ? THREE.BackSide : original && original.side === THREE.DoubleSide ? THREE.DoubleSide : THREE.FrontSide,
  });
}

// The drawing style's edge lines (shaders/edges.wgsl): a pass that writes each pixel's
// normal, distance and material, then ink where the material changes, the surface folds
// or the depth jumps, away from the silhouette (the outline draws that).
const EDGES_FRAGMENT = /* glsl */ `
uniform vec3 eye;
uniform float materialId;
varying vec3 vWorld;
varying vec3 vNormal;
void main() {
  vec3 n = normalize(vNormal);
  if (!gl_FrontFacing) n = -n;
  gl_FragColor = vec4(n.x, n.y, length(eye - vWorld), materialId);
}`;

const INK_FRAGMENT = /* glsl */ `
uniform sampler2D edges;
uniform vec3 ink;
uniform vec3 edgeParams; // reach in pixels, depth-jump threshold, crease threshold
float edgeAt(vec4 centre, ivec2 at, ivec2 size) {
  vec4 other = texelFetch(edges, clamp(at, ivec2(0), size - 1), 0);
  if (centre.w < 0.5 || other.w < 0.5) return 0.0;
  float amount = 0.0;
  float step = abs(other.w - centre.w);
  if (step > 0.2) amount = max(amount, 0.7 * smoothstep(0.2, 0.6, step));
  float near = max(min(centre.z, other.z), 1e-6);
  float jump = abs(other.z - centre.z) / near;
  amount = max(amount, smoothstep(edgeParams.y, edgeParams.y * 2.0, jump));
  float crease = length(other.xy - centre.xy);
  amount = max(amount, 0.8 * smoothstep(edgeParams.z, edgeParams.z * 1.5, crease));
  return amount;
}
void main() {
  ivec2 size = textureSize(edges, 0);
  ivec2 p = ivec2(gl_FragCoord.xy);
  vec4 centre = texelFetch(edges, p, 0);
  int r = int(edgeParams.x);
  for (int dy = -r - 1; dy <= r + 1; dy++) {
    for (int dx = -r - 1; dx <= r + 1; dx++) {
      if (texelFetch(edges, clamp(p + ivec2(dx, dy), ivec2(0), size - 1), 0).w < 0.5) discard;
    }
  }
  float amount = edgeAt(centre, p + ivec2(r, 0), size);
  amount = max(amount, edgeAt(centre, p + ivec2(0, -r), size));
  amount = max(amount, edgeAt(centre, p + ivec2(r, -r), size) * 0.7);
  gl_FragColor = vec4(ink, amount);
  #include <colorspace_fragment>
}`;

const edgePass = makeEdgePass();
function makeEdgePass() {
  const gl = renderer.getContext();
  const floats = renderer.extensions.has("EXT_color_buffer_float") || renderer.extensions.has("EXT_color_buffer_half_float");
  if (!floats || !(gl instanceof WebGL2RenderingContext)) return null;
  const target = new THREE.WebGLRenderTarget(1, 1, { type: THREE.HalfFloatType, depthBuffer: true });
  const material = new THREE.ShaderMaterial({
    uniforms: { edges: { value: target.texture }, ink: shared.ink, edgeParams: { value: new THREE.Vector3(1, 0.025, 0.55) } },
    vertexShader: "void main() { gl_Position = vec4(position.xy, 0.0, 1.0); }",
    fragmentShader: INK_FRAGMENT,
    transparent: true,
    depthTest: false,
    depthWrite: false,
  });
  const quad = new THREE.Mesh(new THREE.PlaneGeometry(2, 2), material);
  quad.frustumCulled = false;
  const overlay = new THREE.Scene();
  overlay.add(quad);
  return { target, material, overlay, camera: new THREE.Camera() };
}

async function loadFace(info) {
  const bytes = await (await fetch(info.face.url)).arrayBuffer();
  const loader = new THREE.GLTFLoader();
  const gltf = await new Promise((resolve, reject) => loader.parse(bytes, "", resolve, reject));
  scene.clear();
  faceMeshes = [];
  gltf.scene.updateMatrixWorld(true);
  const meshes = [];
  gltf.scene.traverse((object) => object.isMesh && meshes.push(object));
  for (const object of meshes) {
    const association = gltf.parser.associations.get(object);
    const gltfMesh = association ? association.meshes : undefined;
    const original = object.material;
    const materialIndex = gltf.parser.associations.get(original);
    object.material = faceMaterial(original, false);
    const edges = new THREE.ShaderMaterial({
      uniforms: {
        ...shared,
        materialId: { value: materialIndex && materialIndex.materials !== undefined ? materialIndex.materials + 1 : 0.0 },
        outline: { value: 0 },
      },
      vertexShader: VERTEX,
      fragmentShader: EDGES_FRAGMENT,
      side: object.material.side,
    });
    const outline = new THREE.Mesh(object.geometry, faceMaterial(original, true));
    outline.visible = false;
    object.add(outline);
    faceMeshes.push({ mesh: object, outline, gltfMesh, surface: object.material, edges });
  }
  scene.add(gltf.scene);
  frame(info);
  for (const f of faceMeshes) {
    f.morph = blendOnCpu(f.mesh.geometry);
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

// The portrait framing of `mien render` (crates/mien-render/src/camera.rs): the box of
// every vertex a driven target moves, grown by the head around it, seen from the front.
function frame(info) {
  const driven = new Set(info.face.meshes.map((m) => m[0]));
  const expression = new THREE.Box3();
  const points = [];
  const p = new THREE.Vector3();
  const d = new THREE.Vector3();
  for (const { mesh, gltfMesh } of faceMeshes) {
    const position = mesh.geometry.attributes.position;
    const targets = mesh.geometry.morphAttributes.position || [];
    const relative = mesh.geometry.morphTargetsRelative;
    for (let i = 0; i < position.count; i++) {
      p.fromBufferAttribute(position, i).applyMatrix4(mesh.matrixWorld);
      points.push(p.clone());
      if (!driven.has(gltfMesh)) continue;
      for (const target of targets) {
        d.fromBufferAttribute(target, i);
        const moved = relative ? d.lengthSq() > 0 : !d.equals(p);
        if (moved) {
          const rest = new THREE.Vector3().fromBufferAttribute(position, i);
          const end = relative ? rest.clone().add(d) : d.clone();
          expression.expandByPoint(rest.applyMatrix4(mesh.matrixWorld));
          expression.expandByPoint(end.applyMatrix4(mesh.matrixWorld));
        }
      }
    }
  }
  const whole = new THREE.Box3().setFromPoints(points);
  let box = whole;
  const size = Math.max(expression.max.y - expression.min.y, expression.max.x - expression.min.x);
  if (!expression.isEmpty() && size > 1e-6 && Number.isFinite(size)) {
    const cx = (expression.min.x + expression.max.x) / 2;
    const bottom = expression.min.y;
    const top = expression.max.y + 1.0 * size;
    box = expression.clone();
    for (const q of points) {
      if (q.y >= bottom && q.y <= top && Math.abs(q.x - cx) <= 0.8 * size) box.expandByPoint(q);
    }
    box.min.y -= 0.04 * (box.max.y - box.min.y);
  }
  const centre = box.getCenter(new THREE.Vector3());
  const half = box.getSize(new THREE.Vector3()).multiplyScalar(0.5);
  const fit = Math.max(half.y, half.x, 1e-6) * 1.08;
  const distance = fit / Math.tan(0.14);
  camera.position.set(centre.x, centre.y, centre.z + half.z + distance);
  camera.lookAt(centre.x, centre.y, centre.z + half.z);
  const reach = Math.max(...whole.getSize(new THREE.Vector3()).toArray()) + fit;
  camera.near = Math.max(distance * 0.05, 1e-4) * 0.9;
  camera.far = distance + reach * 3;
  camera.updateProjectionMatrix();
  shared.eye.value.copy(camera.position);
}

function applyWeights(weights) {
  for (const { gltfMesh, morph } of faceMeshes) {
    if (!morph || !morph.moves.length) continue;
    const slot = state.info.face.meshes.find((m) => m[0] === gltfMesh);
    const [, offset, count] = slot || [0, 0, 0];
    blend(morph, (k) => (k < count ? weights[offset + k] : 0));
  }
}

let renderedSize = 0;
function render() {
  const size = Math.max(64, Math.round(view.clientWidth || 512));
  const look = LOOK[state.style];
  const ratio = software && dragging ? pixelRatio * DRAG_SCALE : pixelRatio;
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
  shared.styleParams.value.set(look.style, 3, look.style ? outlineWidth : 0, look.specular);
  for (const { outline } of faceMeshes) outline.visible = state.style === "drawing";
  renderer.setClearColor(new THREE.Color().setRGB(...look.background, THREE.SRGBColorSpace), 1);
  const started = performance.now();
  if (state.style === "drawing" && edgePass) {
    const px = size * dpr;
    if (edgePass.target.width !== px) edgePass.target.setSize(px, px);
    edgePass.material.uniforms.edgeParams.value.x = Math.max(Math.round(px / 384), 1);
    for (const f of faceMeshes) {
      f.mesh.material = f.edges;
      f.outline.visible = false;
    }
    renderer.setRenderTarget(edgePass.target);
    renderer.setClearColor(0x000000, 0);
    renderer.clear();
    renderer.render(scene, camera);
    renderer.setRenderTarget(null);
    for (const f of faceMeshes) {
      f.mesh.material = f.surface;
      f.outline.visible = true;
    }
    renderer.setClearColor(new THREE.Color().setRGB(...look.background, THREE.SRGBColorSpace), 1);
    renderer.render(scene, camera);
    renderer.autoClear = false;
    renderer.render(edgePass.overlay, edgePass.camera);
    renderer.autoClear = true;
  } else {
    renderer.render(scene, camera);
  }
  stats.renderMs = performance.now() - started;
  stats.renders++;
}

// ---------------------------------------------------------------- showing an answer

function showAnswer(answer) {
  const started = performance.now();
  showFace(answer);
  const faceDone = performance.now();
  const track = answer.tracks[Math.min(state.track, answer.tracks.length - 1)];
  // Following the timeline or a mix, the point (and the agency slider) shows where the
  // state is; a drag then starts from there.
  if (track && state.mode !== "point") {
    state.point = [...track.point];
    $("agency").value = String(Math.round(track.point[2]));
    $("agency-value").textContent = track.point[2].toFixed(0);
  }
  drawPad(track ? track.point : null);
  const padDone = performance.now();
  showTableSoon(answer);
  const tableDone = performance.now();
  setText($("ron"), answer.dampening_ron);
  setText($("time"), `${answer.t.toFixed(2)} s`);
  drawPlot();
  const end = performance.now();
  stats.showMs = end - started;
  stats.parts = { face: faceDone - started, pad: padDone - faceDone, table: tableDone - padDone, plot: end - tableDone };
  stats.shown++;
}

function showFace(answer) {
  if (faceLoaded) {
    applyWeights(answer.weights);
    render();
    document.body.dataset.ready = "true";
  }
}

function fmt(v, digits = 2) {
  return Number(v).toFixed(digits);
}

// While the point is dragged the table follows ten times a second (its numbers could
// not be read faster, and rewriting it costs as much as drawing the face), in the same
// frames as the face; when the answers stop, it catches up with the last one.
const TABLE_INTERVAL_MS = 100;
let tableShownAt = -Infinity;
let tableTimer = 0;
function showTableSoon(answer) {
  clearTimeout(tableTimer);
  tableTimer = 0;
  if (!dragging || performance.now() - tableShownAt >= TABLE_INTERVAL_MS) {
    tableShownAt = performance.now();
    showTable(answer);
    return;
  }
  tableTimer = setTimeout(() => {
    tableTimer = 0;
    tableShownAt = performance.now();
    showTable(lastAnswer);
  }, TABLE_INTERVAL_MS);
}

function showTable(answer) {
  const info = state.info;
  const pick = $("track");
  if (answer.tracks.length > 1) {
    $("track-pick").hidden = false;
    const names = answer.tracks.map((t) => t.name).join("\n");
    if (pick.dataset.names !== names) {
      pick.dataset.names = names;
      pick.replaceChildren(...answer.tracks.map((t, i) => new Option(t.name, String(i))));
      pick.value = String(state.track);
    }
  } else {
    $("track-pick").hidden = true;
  }
  const track = answer.tracks[Math.min(state.track, answer.tracks.length - 1)];
  // The table is rebuilt when its rows change (another rule set, track or set of fired
  // rules); otherwise only its numbers change.
  const key = `${state.rules}/${state.track}/${track ? track.targets.join("|") + "/" + track.fired.map((r) => r.id).join("|") : ""}`;
  if (key !== tableKey) {
    tableKey = key;
    buildTable(info, track);
  }
  const cells = $("eu-table").querySelectorAll("[data-v]");
  const values = [];
  if (track) values.push(...track.actions);
  values.push(answer.LipAperture);
  const fired = track ? track.fired : [];
  cells.forEach((cell) => {
    const [kind, index] = cell.dataset.v.split(":");
    const n = Number(index);
    if (kind === "action") setText(cell, fmt(values[n]));
    else if (kind === "bar") {
      const v = values[n];
      const width = `${(Math.min(Math.abs(v), 100) * 0.6).toFixed(1)}px`;
      if (cell.style.width !== width) cell.style.width = width;
      const name = v < 0 ? "bar neg" : "bar";
      if (cell.className !== name) cell.className = name;
    } else if (kind === "strength") setText(cell, fmt(fired[n].strength, 3));
    else if (kind === "output") setText(cell, fmt(fired[n].output));
    else if (kind === "inputs") setText(cell, memberships(fired[n]));
  });
}

let tableKey = "";
function buildTable(info, track) {
  const rows = [];
  rows.push(`<table><thead><tr><th>action</th><th class="num">value</th><th class="bar-head"></th></tr></thead><tbody>`);
  const names = track ? [...track.targets, "LipAperture"] : ["LipAperture"];
  names.forEach((name, i) => {
    rows.push(
      `<tr data-action="${name}"><td>${name}</td><td class="num" data-v="action:${i}"></td>` +
        `<td>${name === "LipAperture" ? "" : `<span class="bar" data-v="bar:${i}"></span>`}</td></tr>`,
    );
  });
  rows.push("</tbody></table>");
  if (track) {
    rows.push(`<h3>Rules fired (${track.fired.length})</h3>`);
    // One box per rule rather than a table's row: a box scrolled out of sight is
    // neither laid out nor painted (content-visibility), and a rule set fires a hundred.
    rows.push(`<div class="fired"><div class="rule head"><span>rule (memberships)</span><span class="num">strength</span><span class="num">output</span></div>`);
    track.fired.forEach((r, i) => {
      rows.push(
        `<div class="rule"><span>${escapeHtml(r.id)}<span class="inputs" data-v="inputs:${i}"></span></span>` +
          `<span class="num" data-v="strength:${i}"></span><span class="num" data-v="output:${i}"></span></div>`,
      );
    });
    rows.push("</div>");
  }
  $("eu-table").innerHTML = rows.join("");
}

function memberships(rule) {
  return rule.inputs
    .map((i) => `${i.dimension} ${{ below: "<", above: ">" }[i.comparison] || ""}${i.label} ${fmt(i.membership, 3)}`)
    .join(", ");
}

function escapeHtml(text) {
  return String(text).replace(/[&<>"']/g, (c) => ({ "&": "&amp;", "<": "&lt;", ">": "&gt;", '"': "&quot;", "'": "&#39;" })[c]);
}

// ---------------------------------------------------------------- the pad

const pad = $("pad");
const SVG = "http://www.w3.org/2000/svg";
function svg(tag, attrs, parent) {
  const el = document.createElementNS(SVG, tag);
  for (const [k, v] of Object.entries(attrs)) el.setAttribute(k, v);
  if (parent) parent.appendChild(el);
  return el;
}

// Valence runs left to right, arousal bottom to top, both -100..100.
const padX = (valence) => valence;
const padY = (arousal) => -arousal;

// The pad's background (grid, emotions, path) is rebuilt only when what it shows
// changes; a drag only moves the point.
// The point itself is a box over the pad moved by a transform: the compositor moves it
// without repainting the pad.
let padKey = "";
const padMarker = $("pad-marker");
let padSize = [0, 0];
new ResizeObserver(([entry]) => {
  const box = entry.borderBoxSize && entry.borderBoxSize[0];
  padSize = box ? [box.inlineSize, box.blockSize] : [pad.clientWidth, pad.clientHeight];
  drawPad(lastShownPoint());
}).observe(pad);
function drawPad(shown) {
  if (!state.info) return;
  const point = shown || state.point;
  const key = `${state.info.generation}/${state.rules}/${state.track}/${curves ? curves.stamp : ""}`;
  if (key !== padKey) {
    padKey = key;
    drawPadBackground();
  }
  const [w, h] = padSize;
  const x = ((padX(point[1]) + 110) / 220) * w;
  const y = ((padY(point[0]) + 110) / 220) * h;
  padMarker.style.transform = `translate(${x.toFixed(1)}px, ${y.toFixed(1)}px)`;
  padMarker.hidden = false;
  setText($("point-text"), `arousal ${fmt(point[0], 1)}  valence ${fmt(point[1], 1)}  agency ${fmt(point[2], 1)}`);
}

function drawPadBackground() {
  pad.replaceChildren();
  for (let g = -100; g <= 100; g += 50) {
    svg("line", { x1: g, y1: -100, x2: g, y2: 100, class: g === 0 ? "axis" : "grid" }, pad);
    svg("line", { x1: -100, y1: g, x2: 100, y2: g, class: g === 0 ? "axis" : "grid" }, pad);
  }
  const labels = [
    [96, -3, "end", "valence +"],
    [-96, -3, "start", "valence −"],
    [3, -95, "start", "arousal +"],
    [3, 101, "start", "arousal −"],
  ];
  for (const [x, y, anchor, text] of labels) {
    svg("text", { x, y, "text-anchor": anchor, class: "label" }, pad).textContent = text;
  }
  if (curves && curves.points[state.track] && state.info.timeline) {
    const d = curves.points[state.track]
      .map(([a, v], i) => `${i ? "L" : "M"}${padX(v).toFixed(2)},${padY(a).toFixed(2)}`)
      .join("");
    svg("path", { d, class: "path" }, pad);
  }
  const rules = state.info.rule_sets[state.rules];
  for (const e of rules ? rules.emotions : []) {
    const g = svg("g", { class: "emotion", "data-emotion": e.name }, pad);
    const [a, v] = e.point;
    svg("circle", { cx: padX(v), cy: padY(a), r: 2.2 }, g);
    svg("text", { x: padX(v) + 3.5, y: padY(a) + 2.5 }, g).textContent = e.name;
  }
}

// The pad's box, measured when a drag starts (measuring at every move would force a
// layout each time).
let padBox = null;
function padPoint(event) {
  const r = padBox || pad.getBoundingClientRect();
  const x = ((event.clientX - r.left) / r.width) * 220 - 110;
  const y = ((event.clientY - r.top) / r.height) * 220 - 110;
  const clamp = (v) => Math.max(-100, Math.min(100, v));
  return { valence: clamp(x), arousal: clamp(-y) };
}

function setManual(mode) {
  state.mode = mode;
  if (state.info.timeline) {
    $("source").hidden = false;
    $("source-text").textContent =
      mode === "mix" ? "The mix holds the emotion (the voice still plays)." : "The pad holds the emotion (the voice still plays).";
  }
}

let dragging = false;
pad.addEventListener("pointerdown", (event) => {
  dragging = true;
  padBox = pad.getBoundingClientRect();
  try {
    pad.setPointerCapture(event.pointerId);
  } catch {
    // A synthetic pointer (a test's) cannot be captured; the drag works without.
  }
  movePoint(event);
});
pad.addEventListener("pointermove", (event) => {
  if (dragging) movePoint(event);
});
// The curves (the path and the plots) cost a whole timeline: they follow a control
// when it is let go, not at every step of a drag.
for (const end of ["pointerup", "pointercancel"]) {
  pad.addEventListener(end, () => {
    if (!dragging) return;
    dragging = false;
    padBox = null;
    // Sharp again, at once, with the last answer's weights.
    if (faceLoaded && software) render();
    updateCurves();
  });
}
function movePoint(event) {
  const { valence, arousal } = padPoint(event);
  if (state.mode !== "point") {
    // Leaving the timeline or a mix: the pad starts from the point shown.
    setManual("point");
    clearMixSliders();
  }
  state.point = [arousal, valence, Number($("agency").value)];
  // The marker moves with the face, when the answer for this point is shown: one
  // repaint per face, not one per pointer event.
  update();
}
$("agency").addEventListener("change", () => updateCurves());
$("agency").addEventListener("input", () => {
  const agency = Number($("agency").value);
  $("agency-value").textContent = String(agency);
  if (state.mode !== "point") setManual("point");
  state.point = [state.point[0], state.point[1], agency];
  clearMixSliders();
  update();
});

$("follow").addEventListener("click", () => {
  state.mode = "timeline";
  $("source").hidden = true;
  clearMixSliders();
  update();
  updateCurves();
});

// ---------------------------------------------------------------- mix sliders

function buildMix() {
  const box = $("mix");
  const rules = state.info.rule_sets[state.rules];
  box.replaceChildren();
  state.mix = {};
  for (const e of rules.emotions) {
    const label = document.createElement("label");
    label.innerHTML = `<span></span><input type="range" min="0" max="100" step="1" value="0"><output>0</output>`;
    label.querySelector("span").textContent = e.name;
    const input = label.querySelector("input");
    input.dataset.testid = `mix-${e.name}`;
    input.setAttribute("data-testid", `mix-${e.name}`);
    input.addEventListener("input", () => {
      label.querySelector("output").textContent = input.value;
      state.mix[e.name] = Number(input.value);
      setManual("mix");
      update();
    });
    input.addEventListener("change", () => updateCurves());
    box.appendChild(label);
  }
}

function clearMixSliders() {
  for (const input of $("mix").querySelectorAll("input")) {
    if (input.value !== "0") input.value = "0";
    setText(input.nextElementSibling, "0");
  }
  state.mix = {};
}

// ---------------------------------------------------------------- dampening

function buildDampening() {
  const table = $("dampening");
  table.replaceChildren();
  const head = table.insertRow();
  head.insertCell().textContent = "region";
  for (const layer of state.info.layers) head.insertCell().textContent = layer;
  for (const region of state.info.regions) {
    const row = table.insertRow();
    row.insertCell().textContent = region;
    for (const layer of state.info.layers) {
      const key = `${layer}/${region}`;
      if (state.dampening[key] === undefined) state.dampening[key] = 1;
      const cell = row.insertCell();
      const input = document.createElement("input");
      Object.assign(input, { type: "range", min: "0", max: "1", step: "0.01", value: String(state.dampening[key]) });
      input.setAttribute("data-testid", `dampen-${layer}-${region}`);
      input.setAttribute("aria-label", `${layer} ${region}`);
      const out = document.createElement("output");
      out.textContent = fmt(state.dampening[key]);
      input.addEventListener("input", () => {
        state.dampening[key] = Number(input.value);
        out.textContent = fmt(input.value);
        update();
      });
      input.addEventListener("change", () => updateCurves());
      cell.append(input, " ", out);
    }
  }
}

$("copy-ron").addEventListener("click", async () => {
  const text = lastAnswer ? lastAnswer.dampening_ron : "";
  try {
    await navigator.clipboard.writeText(text);
    $("status").textContent = "Copied the dampening as timeline RON.";
  } catch {
    const range = document.createRange();
    range.selectNodeContents($("ron"));
    getSelection().removeAllRanges();
    getSelection().addRange(range);
    $("status").textContent = "Selected the RON below: copy it with Ctrl-C.";
  }
});

// ---------------------------------------------------------------- channel plot

function buildPlotChoices() {
  const select = $("plot-channels");
  const wanted = new Set(["OpenCloseJaw", "LowerRaiseMouthCornerLeft", "LowerRaiseEyebrowInnerLeft"]);
  select.replaceChildren(...state.info.channels.map((c) => {
    const o = new Option(c, c);
    o.selected = wanted.has(c);
    return o;
  }));
  select.addEventListener("change", () => {
    plotImage = null;
    drawPlot();
  });
}

const PLOT_COLOURS = ["#3568a8", "#2f8a56", "#a8328e", "#8a6a2f", "#5b5b5b", "#c23b22"];
// The chart is drawn once per curves (or choice of channels) into an image; an answer
// only moves the time cursor over it.
let plotImage = null;
let plotDrawn = "";
function drawPlot() {
  const canvas = $("channel-plot");
  if (!curves || !state.info.timeline) return;
  // Drawn again only when the curves or the time moved (not at every step of a drag).
  const drawn = `${curves.stamp}/${state.t}`;
  if (plotImage && drawn === plotDrawn) return;
  plotDrawn = drawn;
  const ctx = canvas.getContext("2d");
  const w = canvas.width;
  const h = canvas.height;
  const duration = Math.max(state.info.timeline.duration_s, 1e-9);
  const x = (t) => 40 + ((w - 50) * t) / duration;
  if (!plotImage) {
    drawChart(ctx, w, h, x);
    plotImage = ctx.getImageData(0, 0, w, h);
  } else {
    ctx.putImageData(plotImage, 0, 0);
  }
  ctx.strokeStyle = "#000";
  ctx.lineWidth = 1;
  ctx.beginPath();
  ctx.moveTo(x(state.t), 0);
  ctx.lineTo(x(state.t), h);
  ctx.stroke();
}

function drawChart(ctx, w, h, x) {
  const y = (v) => h / 2 - ((h / 2 - 14) * v) / 100;
  ctx.clearRect(0, 0, w, h);
  ctx.font = "11px system-ui, sans-serif";
  ctx.strokeStyle = "#ddd";
  ctx.fillStyle = "#888";
  for (const v of [-100, -50, 0, 50, 100]) {
    ctx.beginPath();
    ctx.moveTo(40, y(v));
    ctx.lineTo(w - 10, y(v));
    ctx.stroke();
    ctx.fillText(String(v), 4, y(v) + 4);
  }
  const series = [["LipAperture", curves.LipAperture, "#c23b22"]];
  const chosen = [...$("plot-channels").selectedOptions].map((o) => o.value);
  chosen.forEach((name, k) => {
    const i = state.info.channels.indexOf(name);
    if (i >= 0) series.push([name, curves.channels[i], PLOT_COLOURS[k % (PLOT_COLOURS.length - 1)]]);
  });
  series.forEach(([name, values, colour], k) => {
    ctx.strokeStyle = colour;
    ctx.lineWidth = name === "LipAperture" ? 2 : 1.3;
    ctx.beginPath();
    values.forEach((v, i) => (i ? ctx.lineTo(x(curves.times[i]), y(v)) : ctx.moveTo(x(curves.times[i]), y(v))));
    ctx.stroke();
    ctx.fillStyle = colour;
    ctx.fillText(name, 46 + (k % 3) * 180, 12 + Math.floor(k / 3) * 12);
  });
}

// ---------------------------------------------------------------- timeline and audio

const scrub = $("scrub");
let audio = null; // { context, buffers: [{ start_s, buffer }] }
let playing = null; // { sources, startedAt (clock), from (t) }

async function loadVoices(timeline) {
  const Context = window.AudioContext || window.webkitAudioContext;
  if (!Context || timeline.voices.length === 0) return;
  const context = new Context();
  const buffers = [];
  for (const voice of timeline.voices) {
    try {
      const bytes = await (await fetch(voice.url)).arrayBuffer();
      buffers.push({ start_s: voice.start_s, buffer: await context.decodeAudioData(bytes) });
    } catch (e) {
      showError(`voice ${voice.url}: ${e.message || e}`);
    }
  }
  audio = { context, buffers };
}

function clockNow() {
  return audio ? audio.context.currentTime : performance.now() / 1000;
}

function startPlayback() {
  const timeline = state.info.timeline;
  if (state.t >= timeline.duration_s - 1e-6) state.t = 0;
  const sources = [];
  if (audio) {
    audio.context.resume();
    const now = audio.context.currentTime + 0.03;
    for (const { start_s, buffer } of audio.buffers) {
      const offset = state.t - start_s;
      if (offset >= buffer.duration) continue;
      const source = audio.context.createBufferSource();
      source.buffer = buffer;
      source.connect(audio.context.destination);
      source.start(now + Math.max(0, -offset), Math.max(0, offset));
      sources.push(source);
    }
    playing = { sources, startedAt: now, from: state.t };
  } else {
    playing = { sources, startedAt: clockNow(), from: state.t };
  }
  state.playing = true;
  $("play").textContent = "❚❚ Pause";
  requestAnimationFrame(tick);
}

function stopPlayback() {
  if (playing) for (const s of playing.sources) s.stop();
  playing = null;
  state.playing = false;
  $("play").textContent = "▶ Play";
}

function tick() {
  if (!playing) return;
  const timeline = state.info.timeline;
  const t = Math.max(playing.from, playing.from + clockNow() - playing.startedAt);
  state.t = Math.min(t, timeline.duration_s);
  scrub.value = String(state.t);
  update();
  if (state.t >= timeline.duration_s) {
    stopPlayback();
    return;
  }
  requestAnimationFrame(tick);
}

$("play").addEventListener("click", () => (state.playing ? stopPlayback() : startPlayback()));
scrub.addEventListener("input", () => {
  state.t = Number(scrub.value);
  if (state.playing) {
    stopPlayback();
    startPlayback();
  }
  update();
});

// ---------------------------------------------------------------- controls and start

$("style").addEventListener("change", () => {
  state.style = $("style").value;
  if (faceLoaded) render();
});
$("rule-set").addEventListener("change", () => {
  state.rules = Number($("rule-set").value);
  buildMix();
  if (state.mode === "mix") state.mode = state.info.timeline ? "timeline" : "point";
  drawPad();
  update();
  updateCurves();
});
$("track").addEventListener("change", () => {
  state.track = Number($("track").value);
  drawPad();
  if (lastAnswer) showAnswer(lastAnswer);
});
window.addEventListener("resize", () => faceLoaded && render());

function applyInfo(info) {
  const previous = state.info && state.info.rule_sets[state.rules] ? state.info.rule_sets[state.rules].label : null;
  state.info = info;
  const kept = info.rule_sets.findIndex((r) => r.label === previous);
  state.rules = kept >= 0 ? kept : 0;
  $("rule-set").replaceChildren(
    ...info.rule_sets.map((r, i) => new Option(r.error ? `${r.label} (error)` : r.label, String(i))),
  );
  $("rule-set").value = String(state.rules);
  buildMix();
  buildDampening();
  if (info.timeline) {
    $("timeline").hidden = false;
    $("plots").hidden = false;
    scrub.max = String(info.timeline.duration_s);
    scrub.step = String(1 / info.timeline.fps);
    state.t = Math.min(state.t, info.timeline.duration_s);
  } else {
    state.mode = "point";
  }
  showError(null);
}

async function start() {
  const info = await (await fetch("/api/info")).json();
  applyInfo(info);
  if (info.timeline) buildPlotChoices();
  drawPad();
  await Promise.all([loadFace(info), openLive()]);
  update();
  updateCurves();
  if (info.timeline) loadVoices(info.timeline);
  const events = new EventSource("/events");
  events.addEventListener("reload", async () => {
    const fresh = await (await fetch("/api/info")).json();
    applyInfo(fresh);
    $("status").textContent = fresh.error ? "The files changed and did not reload." : "Reloaded: a file changed.";
    drawPad();
    update();
    updateCurves();
  });
}

start().catch((e) => showError(`the studio did not start: ${e.message || e}`));
