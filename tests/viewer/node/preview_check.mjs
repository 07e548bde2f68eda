// preview_check.mjs NDRENDER OUT_DIR: `ndrender preview` in Debian's headless Chromium, as a user
// sees it while editing a scene:
//   - the page served at the printed URL draws the scene (ready, no page error);
//   - an edit of the scene file reloads the page within 2 s, at the frame that was shown, and the
//     picture changes (a 5-simplex in place of a 4-cube: more than 2 % of the canvas's pixels);
//   - a bad edit shows the CLI's error line in the page's message line and keeps the picture (the
//     canvas the same, byte for byte, as before the edit);
//   - fixing the file clears the line and draws the fixed scene;
//   - the page makes no request but to the preview server.
// Screenshots go to OUT_DIR (before.png, edited.png, error.png).
import { chromium } from "playwright-core";
import { spawn } from "node:child_process";
import fs from "node:fs";
import path from "node:path";
import { decodePng } from "./png.mjs";

const [, , ndrender, out] = process.argv;
let failures = 0;

function check(ok, what) {
  console.log((ok ? "ok: " : "FAIL: ") + what);
  if (!ok) failures++;
}

const sleep = (ms) => new Promise((r) => setTimeout(r, ms));

async function waitFor(predicate, ms) {
  const end = Date.now() + ms;
  for (;;) {
    const value = await predicate();
    if (value || Date.now() > end) return value;
    await sleep(50);
  }
}

// The share of pixels that differ between two decoded pictures of one size (1 if sizes differ),
// in their first `rows` rows.
function changed(a, b, rows = a.height) {
  if (a.width !== b.width || a.height !== b.height) return 1;
  let n = 0;
  for (let i = 0; i < a.width * rows; i++)
    for (let c = 0; c < 3; c++)
      if (a.rgba[4 * i + c] !== b.rgba[4 * i + c]) {
        n++;
        break;
      }
  return n / (a.width * rows);
}

fs.rmSync(out, { recursive: true, force: true });
fs.mkdirSync(out, { recursive: true });
const scene = path.join(out, "scene.json");
const cube = '{"dim": 4, "objects": [{"shape": "hypercube", "keys": [{"frame": 0}, {"frame": 23, "turn": [[0, 3, 90]]}]}]}\n';
const simplex = '{"dim": 5, "objects": [{"shape": "simplex", "keys": [{"frame": 0}, {"frame": 23, "turn": [[0, 4, 90]]}]}]}\n';
fs.writeFileSync(scene, cube);

const server = spawn(ndrender, ["preview", scene, "--port", "0"], { stdio: ["ignore", "pipe", "pipe"] });
let stdout = "", stderr = "";
server.stdout.on("data", (d) => (stdout += d));
server.stderr.on("data", (d) => (stderr += d));

const browser = await chromium.launch({
  executablePath: "/usr/bin/chromium",
  headless: true,
  args: ["--headless=new", "--use-angle=swiftshader", "--enable-unsafe-swiftshader", "--disable-background-networking", "--disable-component-update", "--disable-sync", "--no-first-run"],
});
try {
  const url = await waitFor(() => (stdout.match(/http:\/\/127\.0\.0\.1:\d+\//) || [null])[0], 10000);
  check(url !== null, `the preview prints its URL (${url})`);
  if (url === null) throw new Error("no URL; stderr: " + stderr);
  const origin = new URL(url).origin;

  const page = await browser.newPage({ viewport: { width: 1200, height: 900 }, deviceScaleFactor: 1 });
  const foreign = [];
  page.on("request", (r) => {
    if (!r.url().startsWith(origin + "/")) foreign.push(r.url());
  });
  page.on("pageerror", (e) => check(false, "page error: " + e.message));
  const ready = () => page.evaluate(() => window.ndrenderViewer && window.ndrenderViewer.ready);
  const shot = async (name) => decodePng(await page.locator("#stage").screenshot({ path: path.join(out, name) }));
  const message = () => page.evaluate(() => {
    const m = document.getElementById("msg");
    return m && !m.hidden ? m.textContent : "";
  });

  await page.goto(url + "#frame=12&ui=0");
  check(await ready(), "the page draws the scene");
  const before = await shot("before.png");

  // An edit: the page reloads at frame 12 and draws the 5-simplex.
  const reloaded = page.waitForEvent("load", { timeout: 2000 }).then(() => true, () => false);
  const t0 = Date.now();
  fs.writeFileSync(scene, simplex);
  check(await reloaded, `an edit reloads the page (${Date.now() - t0} ms)`);
  await ready();
  check((await page.evaluate(() => window.ndrenderViewer.frame)) === 12, "the reload keeps frame 12");
  const edited = await shot("edited.png");
  const share = changed(before, edited);
  check(share > 0.02, `the picture changes (${(100 * share).toFixed(1)} % of the pixels)`);

  // A bad edit: the CLI's line in the page, the picture kept.
  fs.writeFileSync(scene, '{"dim": 4, "objects": [{"shape": "hypercub"}]}\n');
  const line = await waitFor(message, 3000);
  check(line.startsWith("ndrender: error: ") && line.includes("hypercub"), `the error line shows: ${JSON.stringify(line)}`);
  const kept = await shot("error.png");
  // The rows above the message line (which covers the stage's bottom).
  const above = await page.evaluate(() => document.getElementById("msg").offsetTop);
  check(above > kept.height / 2 && changed(kept, edited, above) === 0,
        `the last good picture stays above the error line (rows 0-${above - 1} the same)`);

  // Fixed: the line goes, the scene is drawn again.
  const again = page.waitForEvent("load", { timeout: 3000 }).then(() => true, () => false);
  fs.writeFileSync(scene, cube);
  check(await again, "fixing the file reloads the page");
  await ready();
  check((await message()) === "", "and clears the error line");
  const fixed = await shot("fixed.png");
  check(changed(fixed, before) < 0.001, `the fixed scene draws as before the edits (${(100 * changed(fixed, before)).toFixed(2)} % differ)`);
  check(foreign.length === 0, `no request but to the preview server (${foreign.join(", ")})`);
} catch (e) {
  check(false, String(e && e.stack ? e.stack : e));
} finally {
  await browser.close();
  server.kill("SIGINT");
}
if (failures) {
  console.log(`${failures} checks failed`);
  process.exit(1);
}
console.log("preview browser: passed");
