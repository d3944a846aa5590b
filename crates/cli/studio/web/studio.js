// mien studio: the page draws and sends its controls' state; every number (channels,
// morph weights, the Expression Units and the fired rules) comes from the server, which
// computes it with mien's own code. Nothing here models emotions.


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
  idle: () => inFlight === 0 && !pending && !curvesDue && !showDue && !tableTimer && unshown === 0,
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
  // Nor more than that many asked and not yet drawn: answers come no faster than the
  // face can show them, and the page's thread does no work that would be thrown away.
  if (inFlight + drawsOut >= MAX_IN_FLIGHT) {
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

// Drawn by a worker (face.js) on this canvas: the page only posts the weights.
const view = $("face-view");
const faceCanvas = document.createElement("canvas");
view.appendChild(faceCanvas);
const faceWorker = new Worker("/face.js", { type: "module" });
let faceLoaded = false;
let drawsOut = 0; // draws asked for and not yet made
let unshown = 0; // draws asked for and not yet on the page's canvas
let faceLoadedNow = () => {};
faceWorker.onmessage = ({ data }) => {
  if (data.type === "loaded") {
    faceLoaded = true;
    faceLoadedNow();
  } else if (data.type === "drawn") {
    stats.renders++;
    stats.renderMs = data.ms;
    drawsOut -= data.covered;
    if (pending) update();
  } else if (data.type === "shown") {
    // On the page once it has painted a frame since: its canvas then holds it.
    requestAnimationFrame(() => {
      unshown -= data.covered;
      if (lastAnswer) document.body.dataset.ready = "true";
    });
  } else if (data.type === "error") {
    showError(data.message);
  }
};
faceWorker.onerror = (e) => showError(`the face's worker failed: ${e.message || e}`);

function loadFace(info) {
  const canvas = faceCanvas.transferControlToOffscreen();
  const loaded = new Promise((resolve) => (faceLoadedNow = resolve));
  faceWorker.postMessage(
    { type: "load", canvas, url: info.face.url, looks: info.looks, pixelRatio: Math.min(window.devicePixelRatio || 1, 2) },
    [canvas],
  );
  return loaded;
}

/** Asks the worker to draw the face with `weights` (or the last ones) in today's look. */
function drawFace(weights) {
  if (!faceLoaded) return;
  drawsOut++;
  unshown++;
  const size = Math.max(64, Math.round(view.clientWidth || 512));
  faceWorker.postMessage({ type: "draw", weights, size, style: state.style, dragging });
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
  drawFace(answer.weights);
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
    drawFace();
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
  drawFace();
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
window.addEventListener("resize", () => drawFace());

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
