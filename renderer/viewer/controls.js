// controls.js: the toolbar, the mouse and the keyboard wired to the Viewer (ui.js), the fragment,
// and window.ndrenderViewer, the page's API for tests and embedding:
//   ready            a promise, resolved once the first frame is drawn (rejected on an error)
//   frame            the frame shown;  setFrame(n)
//   pose(o)          object o's n×n rotation at the frame shown, rows as arrays
//   poseAt(o, t)     the same at any time t (frames), without the user's turns
//   keys(o)          a keyed path's keys as the page has them: [{t, matrix}]
//   rotate(i, j, d)  turns the view by d degrees in the plane of axes i and j
//   reset()          the scene's own pose and zoom
//   copyPose()       what "copy pose" copies: the pose as scene keys
//   brush(x0, y0, x1, y1), brushed(o), clearBrush()   box brushing in canvas pixels
//   project(o)       object o's vertices in canvas pixels ([x, y] or null behind an eye)
//   benchmark(k)     k frames drawn back to back, each waited for: {ms, fps}
//   showMessage(t)   a line over the picture (empty: none), for a server's errors

function $(id) {
  return document.getElementById(id);
}

function setupControls(v) {
  const slider = $("timeline"), label = $("frame-label"), play = $("play"), plane = $("plane");
  slider.min = v.first;
  slider.max = v.last;
  const n = v.n;
  const options = [];
  for (let k = n - 1; k >= 2; k--) options.push([`auto:${k}`, `x → (0, ${k}), y → (1, ${k})`]);
  for (let i = 0; i < n; i++) for (let j = i + 1; j < n; j++) options.push([`${i},${j}`, `plane (${i}, ${j})`]);
  if (n === 2) options.push(["0,1", "plane (0, 1)"]);
  for (const [value, text] of options) {
    const o = document.createElement("option");
    o.value = value;
    o.textContent = text;
    plane.appendChild(o);
  }
  v.onDraw = () => {
    slider.value = v.frame;
    label.textContent = `${v.frame} / ${v.last}`;
  };
  play.onclick = () => (v.playing ? stop(v) : start(v));
  slider.oninput = () => {
    stop(v);
    v.setFrame(+slider.value);
  };
  $("reset").onclick = () => {
    v.U = identity(n);
    v.proj.zoom = 1;
    v.requestDraw();
  };
  $("copy").onclick = () => copyPose(v);
  $("clear").onclick = () => {
    v.brushed = v.scene.objects.map(() => new Set());
    v.requestDraw();
  };
  const shown = v.onDraw;
  v.onDraw = () => {
    shown();
    $("clear").hidden = !v.brushed.some((set) => set.size > 0);
  };
  setupMouse(v, plane);
  fitStage(v);
  window.addEventListener("resize", () => fitStage(v));
}

// With the controls, the picture shrinks (never grows) to the window's width and to the height
// left below the toolbar and above the help line, so that it shows whole in a small window or a
// notebook's iframe; without them (ui=0) it keeps the scene's size.
function fitStage(v) {
  const canvas = v.glCanvas;
  if (document.body.classList.contains("noui")) {
    canvas.style.maxHeight = "";
    return;
  }
  const help = $("help"), style = getComputedStyle(document.body);
  const below = help.offsetHeight + parseFloat(getComputedStyle(help).marginTop) + parseFloat(style.paddingBottom);
  const room = window.innerHeight - $("stage").offsetTop - below;
  canvas.style.maxHeight = `${Math.max(80, Math.floor(room))}px`;
}

function start(v) {
  v.playing = true;
  $("play").textContent = "❚❚";
  const fps = v.scene.d.frames.fps, span = v.last - v.first + 1;
  const t0 = performance.now(), f0 = v.frame - v.first;
  const step = (now) => {
    if (!v.playing) return;
    v.frame = v.first + ((f0 + Math.floor(((now - t0) / 1000) * fps)) % span);
    v.render();
    requestAnimationFrame(step);
  };
  requestAnimationFrame(step);
}

function stop(v) {
  v.playing = false;
  $("play").textContent = "▶";
}

function copyPose(v) {
  const text = v.copyText();
  const box = $("copied");
  box.value = text;
  box.hidden = false;
  box.select();
  if (navigator.clipboard && navigator.clipboard.writeText) navigator.clipboard.writeText(text).catch(() => document.execCommand("copy"));
  else document.execCommand("copy");
}

// Canvas pixels of a mouse event.
function canvasPoint(v, e) {
  const r = v.glCanvas.getBoundingClientRect();
  return [((e.clientX - r.left) * v.glCanvas.width) / r.width, ((e.clientY - r.top) * v.glCanvas.height) / r.height];
}

function setupMouse(v, plane) {
  const stage = $("stage"), box = $("box");
  let drag = null;
  stage.addEventListener("pointerdown", (e) => {
    const p = canvasPoint(v, e);
    drag = { brush: e.shiftKey, start: p, last: p, roll: e.altKey };
    stage.setPointerCapture(e.pointerId);
    e.preventDefault();
  });
  stage.addEventListener("pointermove", (e) => {
    if (!drag) return;
    const p = canvasPoint(v, e);
    if (drag.brush) {
      const r = v.glCanvas.getBoundingClientRect(), s = r.width / v.glCanvas.width;
      const [x0, y0] = drag.start;
      Object.assign(box.style, { display: "block", left: `${Math.min(x0, p[0]) * s}px`, top: `${Math.min(y0, p[1]) * s}px`, width: `${Math.abs(p[0] - x0) * s}px`, height: `${Math.abs(p[1] - y0) * s}px` });
      return;
    }
    const dx = p[0] - drag.last[0], dy = p[1] - drag.last[1];
    drag.last = p;
    turnByDrag(v, plane.value, drag.roll, dx, dy);
  });
  const end = (e) => {
    if (!drag) return;
    if (drag.brush) {
      const p = canvasPoint(v, e);
      v.brush(drag.start[0], drag.start[1], p[0], p[1]);
      box.style.display = "none";
    }
    drag = null;
  };
  stage.addEventListener("pointerup", end);
  stage.addEventListener("pointercancel", end);
  stage.addEventListener("wheel", (e) => {
    e.preventDefault();
    v.proj.zoom *= Math.exp(-0.0015 * e.deltaY);
    v.requestDraw();
  }, { passive: false });
}

function turnByDrag(v, mode, roll, dx, dy) {
  const n = v.n;
  if (n < 2 || (dx === 0 && dy === 0)) return;
  if (roll || n === 2) return v.rotate(0, 1, kDegreesPerPixel * dx);
  if (mode.startsWith("auto:")) {
    const k = +mode.slice(5);
    if (dx !== 0) v.rotate(0, k, kDegreesPerPixel * dx);
    if (dy !== 0) v.rotate(1, k, -kDegreesPerPixel * dy);
    return;
  }
  const [i, j] = mode.split(",").map(Number);
  v.rotate(i, j, kDegreesPerPixel * (dx - dy));
}

function showMessage(text) {
  const m = $("msg");
  m.textContent = text || "";
  m.hidden = !text;
}

function main() {
  const fragment = parseFragment();
  if (fragment.ui === "0") document.body.classList.add("noui");
  let viewer = null;
  const api = {
    get frame() {
      return viewer ? viewer.frame : null;
    },
    setFrame: (f) => viewer.setFrame(f),
    pose: (o = 0) => viewer.pose(o),
    poseAt: (o, t) => rows(poseAt(viewer.scene.objects[o].path, t, viewer.n).R, viewer.n),
    keys: (o = 0) => {
      const path = viewer.scene.objects[o].path;
      return path && path.keys ? path.keys.map((k) => ({ t: k.t, matrix: rows(k.R, viewer.n) })) : [];
    },
    rotate: (i, j, d) => viewer.rotate(i, j, d),
    reset: () => $("reset").onclick(),
    copyPose: () => viewer.copyText(),
    brush: (x0, y0, x1, y1) => viewer.brush(x0, y0, x1, y1),
    brushed: (o = 0) => Array.from(viewer.brushed[o]).sort((a, b) => a - b),
    clearBrush: () => $("clear").onclick(),
    project: (o = 0) => {
      const g = viewer.list.geo[o];
      return Array.from(g.vis, (on, k) => (on ? [g.X[k], g.Y[k]] : null));
    },
    benchmark: (k) => {
      const t0 = performance.now();
      for (let i = 0; i < k; i++) {
        viewer.frame = viewer.first + (i % (viewer.last - viewer.first + 1));
        viewer.render();
        viewer.gl.sync();
      }
      const ms = performance.now() - t0;
      return { ms, fps: (1000 * k) / ms };
    },
    showMessage,
    drawNow: () => {
      viewer.render();
      viewer.gl.sync();
    },
  };
  window.ndrenderViewer = api;
  api.ready = readData($("ndr-data").textContent).then((data) => {
      viewer = new Viewer(data);
      setupControls(viewer);
      const f = fragment.frame !== undefined ? +fragment.frame : viewer.first;
      viewer.frame = Math.min(viewer.last, Math.max(viewer.first, Math.round(f) || 0));
      viewer.render();
      viewer.gl.sync();
      api.viewer = viewer;
      if (fragment.ui !== "0" && fragment.frame === undefined && viewer.last > viewer.first) start(viewer);
      return true;
  }).catch((e) => {
    showMessage("ndrender viewer: " + String(e && e.message ? e.message : e));
    throw e;
  });
  window.addEventListener("hashchange", () => {
    const fr = parseFragment();
    document.body.classList.toggle("noui", fr.ui === "0");
    if (viewer) fitStage(viewer);
    if (viewer && fr.frame !== undefined) {
      stop(viewer);
      viewer.setFrame(+fr.frame);
    }
  });
}

main();
