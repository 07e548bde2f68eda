// viewer_check.mjs CHECK NDRENDER SOURCE_DIR OUT_DIR: the HTML viewer (ndrender export html) in
// Debian's headless Chromium, driven by playwright-core. CHECK is one of
//   match    each scene's page at #frame=N&ui=0 against `ndrender render --frame N`: ink masks
//            with a 2 px tolerance, IoU ≥ 0.9; the page against another frame M scores < 0.9
//   pose     the page's pose at 20 times t against `ndrender interp rotation --keys` (1e-12),
//            and orthogonal to 1e-12
//   tour     tours (guided, grand on the plane path, little): the page's pose(0) at frames it
//            shows and poseAt(0, t) at real t against `ndrender check --pose t`, R and t (1e-12)
//   drag     a mouse drag changes the picture; pose() is then R_0,4(θ)·pose() before (θ the
//            drag's angle); "copy pose" pasted into the scene renders the page's picture
//   brush    a box drag with Shift brushes exactly the 10 points inside it, drawn highlighted,
//            and they stay brushed and highlighted after the view turns
//   offline  the page with its controls (play, pause, drag, copy pose) makes no request but for
//            itself; its screenshot is out/offline/viewer_ui.png
// Ink: a pixel whose colour differs from the picture's corner pixel (the background) by more than
// kInk in some channel, in linear light (both renderers blend in linear light, so the threshold
// cuts anti-aliased borders at the same coverage). IoU with tolerance: a pixel of one mask counts
// as matched when the other mask has ink within 2 px (a 5×5 square); matched = the mean of both
// masks' matched counts; IoU = matched / (|A| + |B| − matched).
import { chromium } from "playwright-core";
import { execFileSync } from "node:child_process";
import fs from "node:fs";
import path from "node:path";
import { decodePng, encodePng, sideBySide } from "./png.mjs";

const [, , check, ndrender, source, out] = process.argv;
const kInk = 0.04;
const kIou = 0.9;
let failures = 0;

function fail(text) {
  console.log("FAIL: " + text);
  failures++;
}

function run(...args) {
  return execFileSync(ndrender, args, { encoding: "utf8", stdio: ["ignore", "pipe", "pipe"] });
}

async function withBrowser(fn) {
  // playwright gives every launch a new, empty --user-data-dir of its own, and adds --no-sandbox.
  const browser = await chromium.launch({
    executablePath: "/usr/bin/chromium",
    headless: true,
    args: ["--headless=new", "--use-angle=swiftshader", "--enable-unsafe-swiftshader", "--disable-background-networking", "--disable-component-update", "--disable-sync", "--no-first-run", "--disable-quic"],
  });
  try {
    return await fn(browser);
  } finally {
    await browser.close();
  }
}

async function openPage(browser, html, fragment) {
  const page = await browser.newPage({ viewport: { width: 1400, height: 1000 }, deviceScaleFactor: 1 });
  page.on("pageerror", (e) => fail(`${path.basename(html)}: page error: ${e.message}`));
  await page.goto("file://" + html + (fragment ? "#" + fragment : ""));
  await page.evaluate(() => window.ndrenderViewer.ready);
  return page;
}

async function canvasShot(page, file) {
  const png = await page.locator("#stage").screenshot({ path: file });
  return decodePng(png);
}

const linear = new Float32Array(256).map((_, i) => {
  const c = i / 255;
  return c <= 0.04045 ? c / 12.92 : Math.pow((c + 0.055) / 1.055, 2.4);
});

function inkMask(img) {
  const { width, height, rgba } = img;
  const bg = [linear[rgba[0]], linear[rgba[1]], linear[rgba[2]]];
  const m = new Uint8Array(width * height);
  for (let i = 0; i < width * height; i++) {
    let d = 0;
    for (let c = 0; c < 3; c++) d = Math.max(d, Math.abs(linear[rgba[4 * i + c]] - bg[c]));
    m[i] = d > kInk ? 1 : 0;
  }
  return { width, height, m };
}

function dilate({ width, height, m }, r) {
  const rowPass = new Uint8Array(m.length), out = new Uint8Array(m.length);
  for (let y = 0; y < height; y++)
    for (let x = 0; x < width; x++) {
      let on = 0;
      for (let k = Math.max(0, x - r); k <= Math.min(width - 1, x + r) && !on; k++) on = m[y * width + k];
      rowPass[y * width + x] = on;
    }
  for (let y = 0; y < height; y++)
    for (let x = 0; x < width; x++) {
      let on = 0;
      for (let k = Math.max(0, y - r); k <= Math.min(height - 1, y + r) && !on; k++) on = rowPass[k * width + x];
      out[y * width + x] = on;
    }
  return out;
}

function tolerantIou(a, b) {
  if (a.width !== b.width || a.height !== b.height) return 0;
  const da = dilate(a, 2), db = dilate(b, 2);
  let na = 0, nb = 0, ma = 0, mb = 0;
  for (let i = 0; i < a.m.length; i++) {
    na += a.m[i];
    nb += b.m[i];
    ma += a.m[i] & db[i];
    mb += b.m[i] & da[i];
  }
  const matched = 0.5 * (ma + mb);
  return na + nb - matched > 0 ? matched / (na + nb - matched) : 1;
}

function renderFrame(scene, frame, dir) {
  run("render", scene, "--frame", String(frame), "-o", dir, "--clean");
  return decodePng(fs.readFileSync(path.join(dir, `frame_${String(frame).padStart(4, "0")}.png`)));
}

function exportHtml(scene, name) {
  const html = path.join(out, name + ".html");
  run("export", "html", scene, "-o", html);
  return html;
}

// --- the checks ---

const kMatchScenes = [
  ["scenes/hypercube_5d.json", 40, 80],
  ["tests/viewer/scenes/points_6d_ortho.json", 20, 50],
  ["scenes/faces_4cube.json", 30, 5],
  ["scenes/labelled_4cube.json", 20, 50],
  ["scenes/easing_4d.json", 70, 25],
  ["scenes/spin_5cube.json", 33, 10],
  ["scenes/tour_6d_clusters.json", 100, 160],
];

async function match(browser) {
  for (const [rel, n, other] of kMatchScenes) {
    const scene = path.join(source, rel), name = path.basename(rel, ".json");
    const html = exportHtml(scene, name);
    const page = await openPage(browser, html, `frame=${n}&ui=0`);
    const shot = await canvasShot(page, path.join(out, `${name}_page_${n}.png`));
    await page.close();
    const ref = renderFrame(scene, n, path.join(out, name + "_render"));
    const refOther = renderFrame(scene, other, path.join(out, name + "_render_other"));
    fs.writeFileSync(path.join(out, `${name}_page_vs_render.png`), encodePng(sideBySide(shot, ref)));
    const same = tolerantIou(inkMask(shot), inkMask(ref));
    const diff = tolerantIou(inkMask(shot), inkMask(refOther));
    console.log(`${name}: page frame ${n} vs render frame ${n}: IoU ${same.toFixed(4)}; vs frame ${other}: ${diff.toFixed(4)}`);
    if (!(same >= kIou)) fail(`${name}: IoU ${same.toFixed(4)} < ${kIou}`);
    if (!(diff < kIou && diff < same)) fail(`${name}: another frame scores ${diff.toFixed(4)}, not below ${kIou} and ${same.toFixed(4)}`);
  }
}

function readMatrix(text) {
  return text.trim().split("\n").filter((l) => l.trim() && !l.startsWith("#")).map((l) => l.trim().split(/[\s,]+/).map(Number));
}

async function pose(browser) {
  const scene = path.join(source, "scenes/hypercube_5d.json");
  const page = await openPage(browser, exportHtml(scene, "pose_5cube"), "ui=0&frame=0");
  const keys = await page.evaluate(() => window.ndrenderViewer.keys(0));
  const keyFile = path.join(out, "pose_keys.json");
  fs.writeFileSync(keyFile, JSON.stringify(keys));
  let worst = 0, worstOrtho = 0;
  for (let k = 0; k < 20; k++) {
    const t = -4.5 + k * 4.93;
    const js = await page.evaluate((t) => window.ndrenderViewer.poseAt(0, t), t);
    const cpp = readMatrix(run("interp", "rotation", "--keys", keyFile, "--at", String(t)));
    const n = js.length;
    for (let i = 0; i < n; i++)
      for (let j = 0; j < n; j++) {
        worst = Math.max(worst, Math.abs(js[i][j] - cpp[i][j]));
        let dot = 0;
        for (let l = 0; l < n; l++) dot += js[i][l] * js[j][l];
        worstOrtho = Math.max(worstOrtho, Math.abs(dot - (i === j ? 1 : 0)));
      }
  }
  await page.close();
  console.log(`pose: 20 times, largest |R_js − R_cli| = ${worst.toExponential(2)}, largest |R Rᵀ − I| = ${worstOrtho.toExponential(2)}`);
  if (!(worst <= 1e-12)) fail(`pose: the page's pose differs from the CLI's by ${worst}`);
  if (!(worstOrtho <= 1e-12)) fail(`pose: the page's pose is orthogonal only to ${worstOrtho}`);
}

// R and t of `ndrender check SCENE --pose T`: the numeric lines, R's rows then t.
function checkPose(scene, t) {
  const rows = readMatrix(run("check", scene, "--pose", String(t)));
  return { R: rows.slice(0, -1), t: rows[rows.length - 1] };
}

function largestDifference(a, b) {
  let worst = a.length === b.length ? 0 : Infinity;
  for (let i = 0; i < a.length; i++)
    for (let j = 0; j < a[i].length; j++) worst = Math.max(worst, Math.abs(a[i][j] - b[i][j]));
  return worst;
}

const kTourScenes = [
  ["scenes/guided_tour_6d.json", [0, 40, 111, 223]],
  ["scenes/tour_6d_clusters.json", [0, 59, 160]],
  ["tests/golden/little_tour_5d/scene.json", [0, 4, 9]],
];

async function tour(browser) {
  for (const [rel, frames] of kTourScenes) {
    const scene = path.join(source, rel), name = "tour_" + rel.replace(/[/.]/g, "_");
    const page = await openPage(browser, exportHtml(scene, name), "ui=0&frame=0");
    let worst = 0, worstT = 0;
    for (const f of frames) {
      await page.evaluate((f) => window.ndrenderViewer.setFrame(f), f);
      const shown = await page.evaluate(() => window.ndrenderViewer.pose(0));
      worst = Math.max(worst, largestDifference(shown, checkPose(scene, f).R));
    }
    const times = [-2.5, 0.5, 3.25, 17.75, 42.1, 90.6, 150.3, 1e4];
    for (const t of times) {
      const js = await page.evaluate((t) => window.ndrenderViewer.poseAt(0, t), t);
      const cli = checkPose(scene, t);
      worst = Math.max(worst, largestDifference(js, cli.R));
      worstT = Math.max(worstT, Math.max(...cli.t.map(Math.abs)));
    }
    const keys = await page.evaluate(() => window.ndrenderViewer.keys(0).length);
    await page.close();
    console.log(`tour: ${name}: ${keys} keys, pose() at ${frames.length} frames and poseAt at ${times.length} times: largest |R_js − R_check| = ${worst.toExponential(2)}`);
    if (!(keys > 2)) fail(`tour: ${name}: the page holds ${keys} keys, not the tour's`);
    if (!(worst <= 1e-12)) fail(`tour: ${name}: the page's pose differs from check --pose by ${worst}`);
    if (worstT !== 0) fail(`tour: ${name}: a tour's translation is ${worstT}, not 0`);
  }
}

function multiply(a, b) {
  return a.map((row) => b[0].map((_, j) => row.reduce((s, v, k) => s + v * b[k][j], 0)));
}

async function drag(browser) {
  const rel = "tests/viewer/scenes/drag_5cube.json", scene = path.join(source, rel), N = 12;
  const page = await openPage(browser, exportHtml(scene, "drag_5cube"), `frame=${N}&ui=0`);
  const before = await page.evaluate(() => window.ndrenderViewer.pose(0));
  const shotBefore = await canvasShot(page, path.join(out, "drag_before.png"));
  const box = await page.locator("#gl").boundingBox();
  const x0 = box.x + 160, y0 = box.y + 240, dx = 120;
  await page.mouse.move(x0, y0);
  await page.mouse.down();
  await page.mouse.move(x0 + dx, y0, { steps: 6 });
  await page.mouse.up();
  await page.evaluate(() => window.ndrenderViewer.drawNow());
  const after = await page.evaluate(() => window.ndrenderViewer.pose(0));
  const shotAfter = await canvasShot(page, path.join(out, "drag_after.png"));
  const moved = tolerantIou(inkMask(shotBefore), inkMask(shotAfter));
  console.log(`drag: the picture before and after the drag: IoU ${moved.toFixed(4)}`);
  if (!(moved < 0.9)) fail(`drag: the picture hardly changed (IoU ${moved.toFixed(4)})`);
  const n = before.length, theta = ((0.5 * dx) * Math.PI) / 180;
  const g = before.map((_, i) => before.map((_, j) => (i === j ? 1 : 0)));
  g[0][0] = g[n - 1][n - 1] = Math.cos(theta);
  g[n - 1][0] = Math.sin(theta);
  g[0][n - 1] = -Math.sin(theta);
  const expected = multiply(g, before);
  let worst = 0;
  for (let i = 0; i < n; i++) for (let j = 0; j < n; j++) worst = Math.max(worst, Math.abs(expected[i][j] - after[i][j]));
  console.log(`drag: pose after = R_0,${n - 1}(${(0.5 * dx).toFixed(1)}°)·pose before to ${worst.toExponential(2)}`);
  if (!(worst < 1e-9)) fail(`drag: pose() after the drag is not the turned pose (off by ${worst})`);
  const copied = await page.evaluate(() => window.ndrenderViewer.copyPose());
  await page.close();
  const text = fs.readFileSync(scene, "utf8").split("\n").map((l) => (l.trim().startsWith('"keys"') ? copied.replace(/"keys": \[(.*)\]$/m, '"keys": [$1]') : l));
  const pasted = path.join(path.dirname(scene), ".drag_5cube_pasted.json");
  fs.writeFileSync(pasted, text.join("\n"));
  try {
    const ref = renderFrame(pasted, N, path.join(out, "drag_pasted_render"));
    fs.writeFileSync(path.join(out, "drag_page_vs_pasted.png"), encodePng(sideBySide(shotAfter, ref)));
    const iou = tolerantIou(inkMask(shotAfter), inkMask(ref));
    console.log(`drag: the copied pose pasted into the scene, rendered: IoU ${iou.toFixed(4)} with the page`);
    if (!(iou >= kIou)) fail(`drag: the pasted pose renders another picture (IoU ${iou.toFixed(4)})`);
  } finally {
    fs.rmSync(pasted, { force: true });
  }
}

// Whether some pixel within `reach` of (x, y) is near-white (the brush's ring).
function ringNear(img, x, y, reach) {
  for (let j = Math.floor(y - reach); j <= y + reach; j++)
    for (let i = Math.floor(x - reach); i <= x + reach; i++) {
      if (i < 0 || j < 0 || i >= img.width || j >= img.height) continue;
      const o = 4 * (j * img.width + i);
      if (img.rgba[o] > 230 && img.rgba[o + 1] > 230 && img.rgba[o + 2] > 230) return true;
    }
  return false;
}

async function brush(browser) {
  const scene = path.join(source, "tests/viewer/scenes/points_6d_ortho.json");
  const page = await openPage(browser, exportHtml(scene, "brush_points"), "frame=10&ui=0");
  const points = await page.evaluate(() => window.ndrenderViewer.project(0));
  const order = points.map((p, i) => [p, i]).filter(([p]) => p).sort((a, b) => a[0][0] - b[0][0]);
  // Ten consecutive points in x with a clear gap (> 1 px) on both sides of them.
  const x = (i) => order[i][0][0];
  let s = 0;
  while (s + 10 < order.length && !((s === 0 || x(s) - x(s - 1) > 1) && x(s + 10) - x(s + 9) > 1)) s++;
  const chosen = order.slice(s, s + 10).map(([, i]) => i).sort((a, b) => a - b);
  const left = s === 0 ? x(0) - 3 : 0.5 * (x(s - 1) + x(s)), xb = 0.5 * (x(s + 9) + x(s + 10));
  const box = await page.locator("#gl").boundingBox();
  await page.keyboard.down("Shift");
  await page.mouse.move(box.x + left, box.y + 1);
  await page.mouse.down();
  await page.mouse.move(box.x + xb, box.y + box.height - 1, { steps: 4 });
  await page.mouse.up();
  await page.keyboard.up("Shift");
  await page.evaluate(() => window.ndrenderViewer.drawNow());
  const brushed = await page.evaluate(() => window.ndrenderViewer.brushed(0));
  console.log(`brush: box x ${left.toFixed(1)} … ${xb.toFixed(1)} px: brushed ${JSON.stringify(brushed)}, expected ${JSON.stringify(chosen)}`);
  if (JSON.stringify(brushed) !== JSON.stringify(chosen)) fail("brush: the brushed set is not the 10 points in the box");
  for (const [label, turn] of [["brushed", false], ["after a turn", true]]) {
    if (turn) await page.evaluate(() => { window.ndrenderViewer.rotate(0, 5, 35); window.ndrenderViewer.drawNow(); });
    const shot = await canvasShot(page, path.join(out, `brush_${turn ? "turned" : "box"}.png`));
    const now = await page.evaluate(() => window.ndrenderViewer.project(0));
    const missing = chosen.filter((i) => now[i] && !ringNear(shot, now[i][0], now[i][1], 6));
    const kept = await page.evaluate(() => window.ndrenderViewer.brushed(0));
    if (missing.length) fail(`brush (${label}): no highlight at points ${missing}`);
    if (JSON.stringify(kept) !== JSON.stringify(chosen)) fail(`brush (${label}): the brushed set changed`);
  }
  await page.close();
}

// The page with its controls, used as a user would: play, pause, drag, copy pose; then a
// screenshot of the whole page (the README's), and the requests it made.
async function offline(browser) {
  const html = exportHtml(path.join(source, "scenes/hypercube_5d.json"), "offline_hypercube_5d");
  const url = "file://" + html;
  const context = await browser.newContext({ viewport: { width: 990, height: 720 }, deviceScaleFactor: 1 });
  const others = [];
  await context.route("**/*", (route) => {
    const u = route.request().url();
    if (u.split("#")[0] === url) return route.continue();
    others.push(u);
    return route.abort();
  });
  const page = await context.newPage();
  page.on("request", (r) => {
    if (r.url().split("#")[0] !== url && !r.url().startsWith("data:")) others.push(r.url());
  });
  page.on("pageerror", (e) => fail(`offline: page error: ${e.message}`));
  await page.goto(url);
  await page.evaluate(() => window.ndrenderViewer.ready);
  await page.waitForTimeout(400);
  await page.click("#play");
  const playedTo = await page.evaluate(() => window.ndrenderViewer.frame);
  await page.evaluate(() => window.ndrenderViewer.setFrame(30));
  const box = await page.locator("#gl").boundingBox();
  await page.mouse.move(box.x + 300, box.y + 300);
  await page.mouse.down();
  await page.mouse.move(box.x + 360, box.y + 270, { steps: 5 });
  await page.mouse.up();
  await page.click("#copy");
  await page.evaluate(() => window.ndrenderViewer.drawNow());
  const copied = await page.locator("#copied").inputValue();
  await page.screenshot({ path: path.join(out, "viewer_ui.png"), fullPage: true });
  await context.close();
  console.log(`offline: played to frame ${playedTo}; copy pose gave ${copied.split("\n").length} lines; requests other than the page: ${others.length}`);
  if (!copied.includes('"matrix"')) fail("offline: copy pose did not show the pose");
  if (others.length) fail("offline: the page requested " + others.join(", "));
}

const checks = { match, pose, tour, drag, brush, offline };
if (!checks[check]) {
  console.log(`viewer_check: unknown check '${check}' (expected ${Object.keys(checks).join(", ")})`);
  process.exit(2);
}
fs.mkdirSync(out, { recursive: true });
const t0 = Date.now();
try {
  await withBrowser(checks[check]);
} catch (e) {
  fail(`${check}: ${e.stack || e}`);
}
console.log(`${check}: ${failures ? "FAILED" : "passed"} in ${((Date.now() - t0) / 1000).toFixed(1)} s`);
process.exit(failures ? 1 : 0);
