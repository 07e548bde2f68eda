// viewer_bench.mjs NDRENDER [OUT_DIR]: the HTML viewer's speed and size (README, Performance).
//
//   node tests/bench/viewer_bench.mjs build/renderer/ndrender
//
// Measures, each against its target:
//   - `ndrender export html` of the 12-cube (scenes/hypercube_12d.json): best of 5 wall times;
//   - the page's size for the default scene, the 8-cube and 100 000 points in 8-D (a point file
//     of seeded normal clusters written here);
//   - frames per second in headless Chromium (SwiftShader: a CPU renderer, so a floor): the page's
//     benchmark(k) draws k frames back to back, each ended by a one-pixel readPixels, so that no
//     draw is queued (requestAnimationFrame is capped at 60 Hz headless). Two figures: frames per
//     second of wall time (on a loaded machine SwiftShader gets a share of the cores), and frames
//     per second of CPU time, the frames over the CPU seconds (user + system) that every process of
//     the browser spent meanwhile. On a quiet machine a frame's wall time is at most the CPU time
//     it takes (the page's thread and SwiftShader's run in turn or at once, never idle but for the
//     one-pixel read that waits on them), so the CPU figure is a floor for the quiet wall figure
//     that load hardly changes.
// Run from the repository's root, with tests/viewer/node's packages installed (setup.sh --tests).
import { execFileSync } from "node:child_process";
import fs from "node:fs";
import os from "node:os";
import path from "node:path";
import { createRequire } from "node:module";

const require = createRequire(path.resolve("tests/viewer/node/package.json"));
const { chromium } = require("playwright-core");
const [, , ndrender, outArg] = process.argv;
const out = outArg || fs.mkdtempSync(path.join(os.tmpdir(), "ndrender-viewer-bench-"));
fs.mkdirSync(out, { recursive: true });

function line(what, value, target, ok) {
  console.log(`${what.padEnd(46)} ${value.padStart(14)}   target ${target.padEnd(10)} ${ok ? "met" : "MISSED"}`);
}

function exportHtml(scene, name) {
  const html = path.join(out, name + ".html");
  const t0 = process.hrtime.bigint();
  execFileSync(ndrender, ["export", "html", scene, "-o", html], { stdio: "ignore" });
  return { html, seconds: Number(process.hrtime.bigint() - t0) / 1e9, bytes: fs.statSync(html).size };
}

// 100 000 points in 8-D: four normal clusters (a seeded generator, the same file every run).
function pointsScene() {
  let s = 12345;
  const uniform = () => ((s = (s * 1103515245 + 12345) % 2147483648) + 0.5) / 2147483648;
  const normal = () => Math.sqrt(-2 * Math.log(uniform())) * Math.cos(2 * Math.PI * uniform());
  const rows = ["x0,x1,x2,x3,x4,x5,x6,x7,cluster"];
  for (let i = 0; i < 100000; i++) {
    const c = i % 4;
    const p = Array.from({ length: 8 }, (_, k) => (0.25 * normal() + (k === c ? 0.6 : 0)).toFixed(4));
    rows.push(p.join(",") + ",c" + c);
  }
  fs.writeFileSync(path.join(out, "points_8d.csv"), rows.join("\n") + "\n");
  const scene = {
    dim: 8,
    animation: { frames: 60 },
    image: { width: 1280, height: 720 },
    objects: [{ shape: { type: "points", file: "points_8d.csv", color_by: "cluster" }, style: { vertex_radius: 1.5 },
      keys: [{ frame: 0 }, { frame: 59, rotations: [[0, 7, 60], [1, 6, 40], [2, 5, 30]] }] }],
  };
  const file = path.join(out, "points_8d.json");
  fs.writeFileSync(file, JSON.stringify(scene));
  return file;
}

// CPU seconds (user + system) of this process's descendants (the browser's processes) so far.
function browserCpuSeconds() {
  const parent = new Map(), ticks = new Map();
  for (const pid of fs.readdirSync("/proc").filter((d) => /^[0-9]+$/.test(d))) {
    let stat;
    try {
      stat = fs.readFileSync(`/proc/${pid}/stat`, "utf8");
    } catch {
      continue;  // ended meanwhile
    }
    const f = stat.slice(stat.lastIndexOf(")") + 2).split(" ");  // fields from the 3rd (state) on
    parent.set(+pid, +f[1]);
    ticks.set(+pid, +f[11] + +f[12]);  // utime, stime: fields 14 and 15
  }
  let sum = 0;
  for (const [pid, t] of ticks) {
    for (let p = parent.get(pid); p; p = parent.get(p)) {
      if (p === process.pid) {
        sum += t;
        break;
      }
    }
  }
  return sum / 100;  // USER_HZ: 100 on Linux (getconf CLK_TCK)
}

const best = (k, f) => Math.min(...Array.from({ length: k }, f));
const t12 = best(5, () => exportHtml("scenes/hypercube_12d.json", "cube12").seconds);
line("export html, the 12-cube (best of 5)", `${t12.toFixed(3)} s`, "≤ 0.5 s", t12 <= 0.5);
const fig1 = exportHtml("scenes/paper_fig1.json", "paper_fig1");
line("page size, the default scene (paper_fig1)", `${(fig1.bytes / 1024).toFixed(1)} KB`, "< 200 KB", fig1.bytes < 200 * 1024);
const cube8 = exportHtml("scenes/hypercube_8d.json", "cube8");
line("page size, the 8-cube (hypercube_8d)", `${(cube8.bytes / 1024).toFixed(1)} KB`, "≤ 60 KB", cube8.bytes <= 60 * 1024);
const points = exportHtml(pointsScene(), "points_8d");
line("page size, 100 000 points in 8-D", `${(points.bytes / 1048576).toFixed(2)} MB`, "≤ 3 MB", points.bytes <= 3 * 1048576);
line("export html, 100 000 points in 8-D", `${points.seconds.toFixed(3)} s`, "-", true);

const browser = await chromium.launch({
  executablePath: "/usr/bin/chromium",
  headless: true,
  args: ["--headless=new", "--use-angle=swiftshader", "--enable-unsafe-swiftshader", "--disable-background-networking", "--disable-component-update", "--disable-sync", "--no-first-run", "--disable-quic"],
});
// The baseline, in the same run: 1 024 one-pixel line quads as plain triangles into a 1920×1080
// canvas (the tools note's case: 671 fps on this machine when it was quiet), each draw ended by a
// one-pixel readPixels. On a loaded machine SwiftShader gets a share of the 2 cores: the ratio to
// it says what the page would do on a quiet one.
async function baselineFps() {
  const p = await browser.newPage();
  await p.setContent("<canvas id=c width=1920 height=1080></canvas>");
  const fps = await p.evaluate(() => {
    const gl = document.getElementById("c").getContext("webgl2", { antialias: false });
    const prog = gl.createProgram();
    const vs = "#version 300 es\nin vec2 p; void main() { gl_Position = vec4(p, 0, 1); }";
    const fs = "#version 300 es\nprecision highp float; out vec4 o; void main() { o = vec4(0.8); }";
    for (const [t, src] of [[gl.VERTEX_SHADER, vs], [gl.FRAGMENT_SHADER, fs]]) {
      const sh = gl.createShader(t);
      gl.shaderSource(sh, src);
      gl.compileShader(sh);
      gl.attachShader(prog, sh);
    }
    gl.linkProgram(prog);
    gl.useProgram(prog);
    const data = new Float32Array(1024 * 12);
    for (let k = 0; k < 1024; k++) {
      const a = (2 * Math.PI * k) / 1024, x0 = 0.1 * Math.cos(a), y0 = 0.1 * Math.sin(a), x1 = 0.9 * Math.cos(a), y1 = 0.9 * Math.sin(a);
      const nx = (-Math.sin(a) * 1) / 1920, ny = (Math.cos(a) * 1) / 1080;
      data.set([x0 - nx, y0 - ny, x1 - nx, y1 - ny, x1 + nx, y1 + ny, x0 - nx, y0 - ny, x1 + nx, y1 + ny, x0 + nx, y0 + ny], 12 * k);
    }
    gl.bindBuffer(gl.ARRAY_BUFFER, gl.createBuffer());
    gl.bufferData(gl.ARRAY_BUFFER, data, gl.STATIC_DRAW);
    gl.enableVertexAttribArray(0);
    gl.vertexAttribPointer(0, 2, gl.FLOAT, false, 0, 0);
    const px = new Uint8Array(4);
    const draw = () => {
      gl.clear(gl.COLOR_BUFFER_BIT);
      gl.drawArrays(gl.TRIANGLES, 0, 6 * 1024);
      gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, px);
    };
    for (let i = 0; i < 5; i++) draw();
    const t0 = performance.now();
    for (let i = 0; i < 60; i++) draw();
    return 60000 / (performance.now() - t0);
  });
  await p.close();
  return fps;
}

try {
  const base = await baselineFps();
  line("baseline: 1 024 line quads at 1080p (quiet: 671)", `${base.toFixed(1)} fps`, "-", true);
  for (const [name, page, frames, target] of [["the 8-cube", cube8.html, 60, 30], ["100 000 points in 8-D", points.html, 10, 5]]) {
    const p = await browser.newPage({ viewport: { width: 1400, height: 900 } });
    await p.goto("file://" + page + "#ui=0&frame=0");
    await p.evaluate(() => window.ndrenderViewer.ready);
    await p.evaluate(() => window.ndrenderViewer.benchmark(3));
    const cpu0 = browserCpuSeconds();
    const r = await p.evaluate((k) => window.ndrenderViewer.benchmark(k), frames);
    const cpu = browserCpuSeconds() - cpu0;
    line(`fps in headless Chromium, ${name}`, `${r.fps.toFixed(1)} fps`, `≥ ${target} fps`, r.fps >= target);
    const cpuFps = frames / cpu;
    line(`  frames per CPU second (${cpu.toFixed(2)} s for ${frames})`, `${cpuFps.toFixed(1)} fps`, `≥ ${target} fps`, cpuFps >= target);
    const quiet = (r.fps * 671) / base;
    line(`  scaled to the quiet baseline (× ${(671 / base).toFixed(1)})`, `${quiet.toFixed(1)} fps`, `≥ ${target} fps`, quiet >= target);
    await p.close();
  }
} finally {
  await browser.close();
}
console.log(`load average ${fs.readFileSync("/proc/loadavg", "utf8").split(" ").slice(0, 3).join(" ")}; files in ${out}`);
