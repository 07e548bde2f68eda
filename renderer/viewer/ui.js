// ui.js: the page: the timeline, the mouse, the fragment and window.ndrenderViewer.
//
// Drag: turn in a plane of the view's n axes by kDegreesPerPixel (canvas pixels): by default a
// horizontal move turns the plane (0, k) and a vertical one (1, k), k = n − 1 or the axis picked in
// the menu; the menu can also fix one plane (i, j) for every drag direction; Alt-drag turns (0, 1).
// Each turn multiplies the user's rotation U from the left (scenes/README.md's R_ij: e_i towards
// e_j). Shift-drag: a box that brushes the vertex dots inside it (kept while the view turns).
// Wheel: zoom about the picture's centre. #frame=N&ui=0: frame N, paused, no controls, the canvas
// at the scene's size at the top left.

const kDegreesPerPixel = 0.5;

class Viewer {
  constructor(data) {
    this.scene = loadScene(data);
    const d = data, n = this.scene.n;
    this.n = n;
    this.first = d.frames.first;
    this.last = d.frames.last;
    this.frame = this.first;
    this.U = identity(n);
    this.brushed = this.scene.objects.map(() => new Set());
    this.playing = false;
    this.glCanvas = document.getElementById("gl");
    this.ovCanvas = document.getElementById("ov");
    for (const c of [this.glCanvas, this.ovCanvas]) {
      c.width = d.image.width;
      c.height = d.image.height;
    }
    this.proj = new Projector(this.scene);
    this.list = new DrawList(this.scene, this.proj);
    this.gl = new GlRenderer(this.glCanvas, d.image);
    this.overlay = new Overlay(this.ovCanvas, this.scene);
    this.pending = false;
  }

  // Draws the current frame now.
  render() {
    const buffer = this.list.build(this.frame, this.U, this.brushed);
    this.gl.draw(buffer);
    this.overlay.draw(this.list, this.frame, this.proj, this.U);
    this.onDraw && this.onDraw();
  }

  // One draw at the next animation frame (never more than one queued).
  requestDraw() {
    if (this.pending) return;
    this.pending = true;
    requestAnimationFrame(() => {
      this.pending = false;
      this.render();
    });
  }

  setFrame(f) {
    this.frame = Math.min(this.last, Math.max(this.first, Math.round(f)));
    this.requestDraw();
  }

  rotate(i, j, degrees) {
    const n = this.n;
    if (!(i >= 0 && j >= 0 && i < n && j < n && i !== j)) throw new Error(`rotate: axes ${i}, ${j}: expected two different axes 0 … ${n - 1}`);
    this.U = matMul(planeRotation(n, i, j, (degrees * Math.PI) / 180), this.U, n, n, n);
    this.requestDraw();
  }

  // Object o's rotation at the current frame, as displayed: R_c·U·R_cᵀ·R.
  pose(o = 0, t = this.frame) {
    const n = this.n;
    const cam = poseAt(this.scene.camera.path, t, n);
    const R = poseAt(this.scene.objects[o].path, t, n).R;
    const m = matMul(matMul(matMul(cam.R, this.U, n, n, n), transpose(cam.R, n, n), n, n, n), R, n, n, n);
    return rows(m, n);
  }

  // The pose as scene keys for each object (scenes/README.md, Keys: "matrix").
  copyText() {
    const n = this.n, f = this.frame;
    const lines = [`// ndrender viewer, frame ${f}: replace the object's "keys" (and drop "spin" or "tour") with`];
    const fr = this.scene.camera.framing;
    lines.push(`// this; "camera": {"scale": ${+(fr.scale * this.proj.zoom).toPrecision(8)}} keeps this picture's size (centred on the origin)`);
    this.scene.objects.forEach((o, i) => {
      const T = poseAt(o.path, f, n).T;
      const key = { frame: f, matrix: this.pose(i) };
      if (T.some((v) => v !== 0)) key.translation = Array.from(T);
      const matrix = key.matrix.map((r) => "[" + r.join(", ") + "]").join(", ");
      let text = `{"frame": ${f}, "matrix": [${matrix}]`;
      if (key.translation) text += `, "translation": [${key.translation.join(", ")}]`;
      if (this.scene.objects.length > 1) lines.push(`// object ${i}: ${o.name}`);
      lines.push(`"keys": [${text}}]`);
    });
    return lines.join("\n");
  }

  // Brushes the visible vertex dots inside the box (canvas pixels), replacing the brushed set.
  brush(x0, y0, x1, y1) {
    const [xa, xb] = [Math.min(x0, x1), Math.max(x0, x1)];
    const [ya, yb] = [Math.min(y0, y1), Math.max(y0, y1)];
    this.scene.objects.forEach((o, i) => {
      const set = new Set();
      const g = this.list.geo[i];
      if (o.style.dots) {
        for (let v = 0; v < o.count; v++) {
          if (g.vis[v] && g.X[v] >= xa && g.X[v] <= xb && g.Y[v] >= ya && g.Y[v] <= yb) set.add(v);
        }
      }
      this.brushed[i] = set;
    });
    this.requestDraw();
  }
}

function rows(m, n) {
  const out = [];
  for (let i = 0; i < n; i++) out.push(Array.from(m.subarray(i * n, (i + 1) * n)));
  return out;
}

function parseFragment() {
  const out = {};
  for (const part of location.hash.replace(/^#/, "").split("&")) {
    const [k, v] = part.split("=");
    if (k) out[k] = v;
  }
  return out;
}
