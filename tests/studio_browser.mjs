// Drives `mien studio` in headless Chromium through playwright-core (run by
// tests/studio_browser.rs): the face renders, dragging the point, moving the scrub bar
// and the dampening sliders change the face and the EU table, the page asks nothing of
// any host but the studio's, and path traversal is refused.
//
// usage: node tests/studio_browser.mjs URL   (MIEN_PLAYWRIGHT: the playwright-core folder,
// MIEN_CHROMIUM: the browser, MIEN_STUDIO_SHOTS: a folder for screenshots, optional)

import { createRequire } from "node:module";
import { mkdtempSync, rmSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";
import net from "node:net";

const require = createRequire(import.meta.url);
const { chromium } = require(process.env.MIEN_PLAYWRIGHT);
const url = new URL(process.argv[2]);
const origin = url.origin;
const failures = [];
const check = (ok, what) => {
  console.log(`${ok ? "ok" : "FAILED"}: ${what}`);
  if (!ok) failures.push(what);
};

/** Sends one raw request line (no URL normalisation) and returns the status and body. */
function raw(target) {
  return new Promise((resolve, reject) => {
    const socket = net.connect(Number(url.port), url.hostname, () => {
      socket.write(`GET ${target} HTTP/1.1\r\nHost: ${url.host}\r\nConnection: close\r\n\r\n`);
    });
    let data = "";
    socket.on("data", (d) => (data += d.toString("latin1")));
    socket.on("end", () => resolve({ status: Number(data.split(" ")[1]), body: data }));
    socket.on("error", reject);
    socket.setTimeout(5000, () => reject(new Error(`timeout on ${target}`)));
  });
}

const profile = mkdtempSync(join(tmpdir(), "mien-studio-chromium-"));
// A fresh profile each run (playwright passes it as --user-data-dir).
const browser = await chromium.launchPersistentContext(profile, {
  viewport: { width: 1400, height: 1000 },
  executablePath: process.env.MIEN_CHROMIUM || "/usr/bin/chromium",
  args: [
    "--headless",
    "--no-sandbox",
    "--disable-gpu",
    "--disable-quic",
    "--no-first-run",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    "--autoplay-policy=no-user-gesture-required",
  ],
});
try {
  const page = await browser.newPage();
  const outside = [];
  page.on("request", (r) => {
    const u = r.url();
    if (!u.startsWith(`${origin}/`) && !u.startsWith("data:") && !u.startsWith("blob:")) outside.push(u);
  });
  const sockets = [];
  page.on("websocket", (ws) => sockets.push(ws.url()));
  const errors = [];
  page.on("pageerror", (e) => {
    errors.push(e.message);
    console.log(`page error: ${e.message}`);
  });
  // An error on the console (a shader that does not compile, in the page or its
  // worker) fails the test like an exception does.
  page.on("console", (m) => {
    if (m.type() !== "error") return;
    errors.push(m.text());
    console.log(`console: ${m.text()}`);
  });
  await page.goto(url.href);
  await page.waitForFunction(() => document.body.dataset.ready === "true", null, { timeout: 60000 });
  check(true, "the page is ready (the face is drawn)");

  // The face view's pixels: a fingerprint and how many differ from the corner (background).
  const pixels = () =>
    page.evaluate(() => {
      const src = document.querySelector('[data-testid="face-view"] canvas');
      const c = document.createElement("canvas");
      c.width = 128;
      c.height = 128;
      const ctx = c.getContext("2d");
      ctx.drawImage(src, 0, 0, 128, 128);
      const d = ctx.getImageData(0, 0, 128, 128).data;
      let differ = 0;
      for (let i = 0; i < d.length; i += 4) {
        if (Math.abs(d[i] - d[0]) + Math.abs(d[i + 1] - d[1]) + Math.abs(d[i + 2] - d[2]) > 24) differ++;
      }
      return { data: Array.from(d), differ: differ / (128 * 128) };
    });
  const changed = (a, b) => {
    let n = 0;
    for (let i = 0; i < a.data.length; i += 4) {
      if (Math.abs(a.data[i] - b.data[i]) + Math.abs(a.data[i + 1] - b.data[i + 1]) + Math.abs(a.data[i + 2] - b.data[i + 2]) > 6) n++;
    }
    return n;
  };
  const table = () => page.locator('[data-testid="eu-table"]').innerText();
  const shown = () => page.evaluate(() => window.studioStats.shown);
  // Waits until the page has the answer to the state it has now (no request out or due).
  const settled = async () => {
    await page.waitForFunction(() => window.studioStats.idle(), null, { timeout: 10000 });
  };

  const first = await pixels();
  check(first.differ > 0.2, `the face covers the view (${(first.differ * 100).toFixed(1)} % of the pixels are not background)`);

  // The face is still while nothing moves.
  await page.waitForTimeout(600);
  check(changed(first, await pixels()) === 0, "the face is still when paused and untouched");

  // Dragging the point: the face and the table follow, fast.
  const pad = await page.locator('[data-testid="emotion-point"]').boundingBox();
  const tableBefore = await table();
  const before = await pixels();
  const at = (valence, arousal) => [pad.x + ((valence + 110) / 220) * pad.width, pad.y + ((110 - arousal) / 220) * pad.height];
  await page.mouse.move(...at(-40, 70));
  await page.mouse.down();
  for (let i = 0; i <= 20; i++) {
    const k = i / 20;
    await page.mouse.move(...at(-40 + 110 * k, 70 - 120 * k));
  }
  await page.mouse.up();
  await settled();
  // The update rate: a drag at 60 pointer moves a second for two seconds, sent inside
  // the page (the test's own mouse events come slower on a busy machine).
  const dragRate = () => page.evaluate(async () => {
    const pad = document.querySelector('[data-testid="emotion-point"]');
    const r = pad.getBoundingClientRect();
    const at = (k) => ({
      clientX: r.left + r.width * (0.2 + 0.6 * k),
      clientY: r.top + r.height * (0.3 + 0.5 * Math.sin(k * 6.28) * 0.5),
      pointerId: 7,
      bubbles: true,
    });
    const s = window.studioStats;
    pad.dispatchEvent(new PointerEvent("pointerdown", at(0)));
    const drawn = s.renders;
    const started = performance.now();
    await new Promise((done) => {
      let i = 0;
      const timer = setInterval(() => {
        i++;
        pad.dispatchEvent(new PointerEvent("pointermove", at(i / 120)));
        if (i >= 120) {
          clearInterval(timer);
          done();
        }
      }, 1000 / 60);
    });
    const seconds = (performance.now() - started) / 1000;
    // Faces drawn (the worker's frames), not answers received.
    const rate = (s.renders - drawn) / seconds;
    pad.dispatchEvent(new PointerEvent("pointerup", at(1)));
    return { rate, seconds };
  });
  const { rate, seconds } = await dragRate();
  await settled();
  console.log(`dragging: ${rate.toFixed(1)} face updates a second over ${seconds.toFixed(2)} s`);
  // The rate is reported, not asserted: speed belongs in measurements, not in a test
  // whose machine may be busy. That the face answers the drag at all is checked.
  check(rate > 0, `the face answers a drag (${rate.toFixed(1)} updates a second)`);
  const afterDrag = await pixels();
  check(changed(before, afterDrag) > 100, `dragging the point changes the face (${changed(before, afterDrag)} pixels)`);
  check((await table()) !== tableBefore, "dragging the point changes the EU table");
  if (process.env.MIEN_STUDIO_SHOTS) {
    await page.screenshot({ path: join(process.env.MIEN_STUDIO_SHOTS, "studio-point.png") });
  }

  // Back to the timeline; the scrub bar seeks.
  const follow = page.locator('[data-testid="follow-timeline"]');
  if (await follow.isVisible()) await follow.click();
  await settled();
  const scrub = page.locator('[data-testid="timeline-scrub"]');
  const seek = async (t) => {
    await scrub.evaluate((el, t) => {
      el.value = String(t);
      el.dispatchEvent(new Event("input", { bubbles: true }));
    }, t);
    await settled();
  };
  await seek(0.1);
  const early = await pixels();
  const earlyTable = await table();
  // The time where the mouth is widest, from the server's own curves.
  const widest = await page.evaluate(async () => {
    const r = await fetch("/api/curves", { method: "POST", body: JSON.stringify({ rules: 0 }) });
    const c = await r.json();
    let best = 0;
    c.LipAperture.forEach((v, i) => (v > c.LipAperture[best] ? (best = i) : 0));
    return c.times[best];
  });
  await seek(widest);
  const open = await pixels();
  check(changed(early, open) > 100, `moving the scrub bar changes the face (${changed(early, open)} pixels)`);
  check((await table()) !== earlyTable, "moving the scrub bar changes the EU table");
  const lip = () => page.evaluate(() => window.studioStats.last.LipAperture);
  const openLip = await lip();
  if (process.env.MIEN_STUDIO_SHOTS) {
    await page.screenshot({ path: join(process.env.MIEN_STUDIO_SHOTS, "studio-timeline.png") });
  }

  // Dampening the speech layer's mouth closes the mouth.
  for (const region of ["jaw", "lips", "mouth_corners"]) {
    await page.locator(`[data-testid="dampen-speech-${region}"]`).evaluate((el) => {
      el.value = "0.2";
      el.dispatchEvent(new Event("input", { bubbles: true }));
      el.dispatchEvent(new Event("change", { bubbles: true }));
    });
  }
  await settled();
  const dampLip = await lip();
  const damped = await pixels();
  check(dampLip < openLip - 1, `dampening the speech layer narrows the lips' opening (LipAperture ${openLip.toFixed(2)} → ${dampLip.toFixed(2)})`);
  check(changed(open, damped) > 50, `dampening changes the face (${changed(open, damped)} pixels)`);
  const ron = await page.locator('[data-testid="dampening-ron"]').innerText();
  check(ron.includes('(layer: speech, regions: ["jaw"], keys: [(time_s: 0.0, gain: 0.2)])'), "the dampening is shown as timeline RON");

  // Play runs the timeline with its voice on the audio clock.
  await page.waitForFunction(() => window.studioStats.audio() && window.studioStats.audio().voices === 1, null, { timeout: 20000 });
  await seek(0.2);
  await page.locator('[data-testid="play"]').click();
  await page.waitForTimeout(1000);
  const audio = await page.evaluate(() => window.studioStats.audio());
  const played = Number(await scrub.inputValue());
  await page.locator('[data-testid="play"]').click();
  await seek(widest);
  check(played > 0.5 && audio.state === "running" && audio.playing === 1, `Play moves the scrub bar with the voice playing (at ${played.toFixed(2)} s; audio ${JSON.stringify(audio)})`);

  // Mix sliders place the point by Equation 1.
  const mix = page.locator('[data-testid="mix-sadness"]');
  await mix.evaluate((el) => {
    el.value = "100";
    el.dispatchEvent(new Event("input", { bubbles: true }));
  });
  await settled();
  check(changed(damped, await pixels()) > 50, "a mix slider changes the face");

  // The drawing style draws something else.
  const realistic = await pixels();
  await page.locator('[data-testid="style"]').selectOption("drawing");
  await settled();
  check(changed(realistic, await pixels()) > 500, "the drawing style differs from the realistic one");
  if (process.env.MIEN_STUDIO_SHOTS) {
    await page.screenshot({ path: join(process.env.MIEN_STUDIO_SHOTS, "studio-drawing.png") });
  }

  // The drawing inks the creases an expression makes, as mien render does: disgust's
  // wrinkled nose between the eyes, where a face at rest has no line.
  const setMix = async (emotion, value) => {
    await page.locator(`[data-testid="mix-${emotion}"]`).evaluate((el, v) => {
      el.value = v;
      el.dispatchEvent(new Event("input", { bubbles: true }));
    }, String(value));
    await settled();
  };
  // Ink (pixels darker than the drawing's shadow tone) on the bridge of the nose,
  // below the brows, in the face view's own pixels.
  const inkBetweenEyes = () =>
    page.evaluate(() => {
      const src = document.querySelector('[data-testid="face-view"] canvas');
      const c = document.createElement("canvas");
      c.width = src.width;
      c.height = src.height;
      const ctx = c.getContext("2d");
      ctx.drawImage(src, 0, 0);
      const [x, y, w, h] = [0.46, 0.4, 0.08, 0.07].map((f, i) => Math.round(f * (i % 2 ? c.height : c.width)));
      const d = ctx.getImageData(x, y, w, h).data;
      let ink = 0;
      for (let i = 0; i < d.length; i += 4) if (0.2126 * d[i] + 0.7152 * d[i + 1] + 0.0722 * d[i + 2] < 115) ink++;
      return ink;
    });
  await setMix("sadness", 0);
  const atRest = await inkBetweenEyes();
  await setMix("disgust", 100);
  const disgusted = await inkBetweenEyes();
  if (process.env.MIEN_STUDIO_SHOTS) {
    await page.locator('[data-testid="face-view"] canvas').screenshot({ path: join(process.env.MIEN_STUDIO_SHOTS, "studio-disgust.png") });
  }
  console.log(`ink between the eyes: ${atRest} at rest, ${disgusted} in disgust`);
  // 0 → 72 pixels when this was written; 0 → 0 without the crease lines.
  check(disgusted - atRest > 30, `disgust's wrinkled nose is inked (${atRest} → ${disgusted} pixels)`);
  const drawingDrag = await dragRate();
  await settled();
  console.log(`dragging in the drawing style: ${drawingDrag.rate.toFixed(1)} face updates a second over ${drawingDrag.seconds.toFixed(2)} s`);

  check(errors.length === 0, `no script errors (${errors.join("; ")})`);
  check(outside.length === 0, `no request outside ${origin} (${outside.join(", ")})`);
  const live = `${origin.replace(/^http/, "ws")}/api/live`;
  check(sockets.length > 0 && sockets.every((u) => u === live), `frames come over the studio's live channel (${sockets.join(", ")})`);
} finally {
  await browser.close();
  rmSync(profile, { recursive: true, force: true });
}

for (const target of [
  "/../../etc/passwd",
  "/%2e%2e/%2e%2e/etc/passwd",
  "/%2E%2E%2F%2E%2E%2Fetc%2Fpasswd",
  "/..%2f..%2fetc%2fpasswd",
  "/voice/../../etc/passwd",
  "/voice/%2e%2e%2f%2e%2e%2fetc%2fpasswd",
  "/face/../../etc/passwd",
]) {
  const r = await raw(target);
  check(r.status === 404 && !r.body.includes("root:"), `GET ${target} is refused (${r.status})`);
}

console.log(failures.length ? `${failures.length} checks failed` : "every check passed");
process.exit(failures.length ? 1 : 0);
