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
//     draw is queued (requestAnimationFrame is capped at 60 Hz headless).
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
try {
  for (const [name, page, frames, target] of [["the 8-cube", cube8.html, 60, 30], ["100 000 points in 8-D", points.html, 10, 5]]) {
    const p = await browser.newPage({ viewport: { width: 1400, height: 900 } });
    await p.goto("file://" + page + "#ui=0&frame=0");
    await p.evaluate(() => window.ndrenderViewer.ready);
    await p.evaluate(() => window.ndrenderViewer.benchmark(3));
    const r = await p.evaluate((k) => window.ndrenderViewer.benchmark(k), frames);
    line(`fps in headless Chromium, ${name}`, `${r.fps.toFixed(1)} fps`, `≥ ${target} fps`, r.fps >= target);
    await p.close();
  }
} finally {
  await browser.close();
}
console.log(`load average ${fs.readFileSync("/proc/loadavg", "utf8").split(" ").slice(0, 3).join(" ")}; files in ${out}`);
