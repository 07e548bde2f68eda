// overlay.js: the text and legends over the frame on a 2-D canvas, laid out as
// overlay/overlay_layout.h does (s the font size, m the margin; items anchored m from the edges and
// moved by their offsets; title 1.3 s, counter s, labels 0.85 s up and right of their dot with a
// halo of the background, the axis glyph, the legend's swatches 0.7 s in rows 1.35 s apart, the
// colour bar 0.8 s wide), in DejaVu Sans, the renderer's font, measured by the browser.

const kFont = '"DejaVu Sans", "Bitstream Vera Sans", Verdana, sans-serif';

class Overlay {
  constructor(canvas, scene) {
    this.ctx = canvas.getContext("2d");
    this.scene = scene;
    const ov = scene.d.overlay;
    this.ov = ov;
    this.k = ov.k || 1;
    this.s = ov.font_size;
    this.margin = ov.margin > 0 ? ov.margin * this.k : 0.75 * this.s;
    this.color = cssColor(ov.color);
    const im = scene.d.image;
    this.W = im.width;
    this.H = im.height;
    this.halo = cssColor(im.background, Math.min(1, Math.max(0, im.background_alpha)));
    this.haloAlpha = im.background_alpha;
  }

  sizeOf(p, relative) {
    return p.size > 0 ? p.size * this.k : relative * this.s;
  }

  measure(text, size) {
    const c = this.ctx;
    c.font = `${size}px ${kFont}`;
    const m = c.measureText(text);
    const ascent = m.fontBoundingBoxAscent || 0.928 * size;
    const descent = m.fontBoundingBoxDescent || 0.236 * size;
    return { width: m.width, ascent, descent, height: ascent + descent };
  }

  place(p, w, h) {
    const col = p.anchor % 3, row = Math.floor(p.anchor / 3), m = this.margin;
    const x = col === 0 ? m : col === 1 ? 0.5 * (this.W - w) : this.W - m - w;
    const y = row === 0 ? m : row === 1 ? 0.5 * (this.H - h) : this.H - m - h;
    return [x + p.dx * this.k, y + p.dy * this.k];
  }

  text(t, x, baseline, size, halo) {
    if (!t) return;
    const c = this.ctx;
    c.font = `${size}px ${kFont}`;
    if (halo && this.haloAlpha > 0) {
      c.strokeStyle = this.halo;
      c.lineWidth = 0.3 * size;
      c.lineJoin = "round";
      c.strokeText(t, x, baseline);
    }
    c.fillStyle = this.color;
    c.fillText(t, x, baseline);
  }

  anchored(t, p, relative) {
    let size = this.sizeOf(p, relative);
    let e = this.measure(t, size);
    const room = this.W - 2 * this.margin;
    if (e.width > room && room > 0) {
      size *= room / e.width;
      e = this.measure(t, size);
    }
    const [x, y] = this.place(p, e.width, e.height);
    this.text(t, x, y + e.ascent, size);
  }

  // The frame's overlay; list: the frame's draw list (vertex positions), U the user's rotation.
  draw(list, frame, proj, U) {
    const c = this.ctx, ov = this.ov;
    c.clearRect(0, 0, this.W, this.H);
    c.textBaseline = "alphabetic";
    this.labels(list);
    if (ov.axes) this.axes(ov.axes, frame, proj, U);
    if (ov.legend) this.legend(ov.legend);
    if (ov.color_bar) this.colorBar(ov.color_bar);
    if (ov.title) this.anchored(ov.title.text, ov.title.place, 1.3);
    if (ov.counter) this.anchored(this.counterText(ov.counter, frame), ov.counter.place, 1.0);
  }

  counterText(counter, frame) {
    const d = this.scene.d.frames;
    return counter.pieces.map((p) => (typeof p === "string" ? p : p === 0 ? String(frame) : p === 1 ? String(d.count) : (frame / d.fps).toFixed(2))).join("");
  }

  labels(list) {
    const size = 0.85 * this.s;
    this.scene.objects.forEach((o, i) => {
      const g = list.geo[i];
      for (const l of o.labels) {
        if (l.vertex >= o.count || !g.vis[l.vertex]) continue;
        const r = o.radii ? o.radii[l.vertex] : o.style.vertex_radius;
        const gap = 0.2 * size + 0.7 * r;
        this.text(l.text, g.X[l.vertex] + gap, g.Y[l.vertex] - gap, size, true);
      }
    });
  }

  axes(a, frame, proj, U) {
    const scene = this.scene, n = scene.n;
    if (a.object < 0 || a.object >= scene.objects.length) return;
    const pose = poseAt(scene.objects[a.object].path, frame, n);
    const cam = poseAt(scene.camera.path, frame, n);
    const rcT = transpose(cam.R, n, n);
    const rot = matMul(matMul(U, rcT, n, n, n), pose.R, n, n, n);
    const d = new Float64Array(n);
    for (let i = 0; i < n; i++) d[i] = pose.T[i] - cam.T[i];
    const origin = matMul(rcT, d, n, n, 1);
    const y = new Float64Array(n);
    y.set(origin);
    if (!proj.projectInPlace(y)) return;
    const cx0 = proj.px, cy0 = proj.py;
    const dirs = [];
    let longest = 0;
    for (let i = 0; i < n; i++) {
      for (let k = 0; k < n; k++) y[k] = origin[k] + 1e-3 * rot[k * n + i];
      if (!proj.projectInPlace(y)) {
        dirs.push([0, 0]);
        continue;
      }
      dirs.push([proj.px - cx0, proj.py - cy0]);
      longest = Math.max(longest, Math.hypot(proj.px - cx0, proj.py - cy0));
    }
    if (!(longest > 0) || !isFinite(longest)) return;
    const length = a.length > 0 ? a.length * this.k : 3 * this.s;
    const size = this.sizeOf(a.place, 0.85);
    const side = 2 * (length + 1.4 * size);
    const [x0, y0] = this.place(a.place, side, side);
    const cx = x0 + 0.5 * side, cy = y0 + 0.5 * side;
    const c = this.ctx;
    c.strokeStyle = this.color;
    c.lineWidth = Math.max(1, 0.11 * this.s);
    c.lineCap = "round";
    c.beginPath();
    for (const [dx, dy] of dirs) {
      c.moveTo(cx, cy);
      c.lineTo(cx + (dx * length) / longest, cy + (dy * length) / longest);
    }
    c.stroke();
    dirs.forEach(([dx, dy], i) => {
      const vx = (dx * length) / longest, vy = (dy * length) / longest;
      const len = Math.hypot(vx, vy);
      const ux = len > 1e-9 ? vx / len : 0, uy = len > 1e-9 ? vy / len : 1;
      const e = this.measure(a.names[i], size);
      const ax = cx + vx + ux * 0.75 * size, ay = cy + vy + uy * 0.75 * size;
      this.text(a.names[i], ax - 0.5 * e.width, ay + 0.5 * e.height - e.descent, size);
    });
  }

  legend(l) {
    const entries = l.entries;
    const size = this.sizeOf(l.place, 0.9);
    const row = 1.35 * size, swatch = 0.7 * size, gap = 0.45 * size;
    const ext = entries.map((e) => this.measure(e.text, size));
    const widest = Math.max(0, ...ext.map((e) => e.width));
    const [x0, y0] = this.place(l.place, swatch + gap + widest, row * entries.length);
    entries.forEach((e, i) => {
      const top = y0 + row * i;
      this.ctx.fillStyle = cssColor(e.color);
      this.ctx.fillRect(x0, top + 0.5 * (row - swatch), swatch, swatch);
      this.text(e.text, x0 + swatch + gap, top + 0.5 * row + 0.5 * ext[i].height - ext[i].descent, size);
    });
  }

  colorBar(b) {
    const size = this.sizeOf(b.place, 0.8);
    const barW = 0.8 * this.s;
    const length = b.length > 0 ? b.length * this.k : 0.4 * this.H;
    const gap = 0.45 * size;
    const widest = Math.max(...b.ticks.map((t) => this.measure(t, size).width));
    const label = this.measure(b.label, size);
    const labelRow = 1.5 * size;
    const w = Math.max(barW + gap + widest, label.width);
    const [x0, y0] = this.place(b.place, w, labelRow + length + 0.6 * size);
    this.text(b.label, x0, y0 + label.ascent, size);
    const top = y0 + labelRow;
    const cs = b.colors, m = cs.length;
    for (let i = 0; i < m; i++) {
      this.ctx.fillStyle = cssColor(cs[m - 1 - i]);
      this.ctx.fillRect(x0, top + (length * i) / m, barW, length / m + 0.5);
    }
    b.ticks.forEach((t, i) => {
      const e = this.measure(t, size);
      this.text(t, x0 + barW + gap, top + 0.5 * length * i + 0.5 * e.height - e.descent, size);
    });
  }
}
