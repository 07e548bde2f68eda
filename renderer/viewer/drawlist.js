// drawlist.js: one frame's primitives in drawing order (raster/draw_list.h): the trail dots oldest
// first, then every edge, vertex dot and face triangle of every object far to near (ties in scene
// order), then the brushed points on top, each with a ring.
//
// The order is found by one numeric sort of doubles: key = (far-to-near bucket of the depth, 2^26
// buckets over the frame's depth range) · 2^26 + the item's index in scene order.

const kBuckets = 1 << 26;

class DrawList {
  constructor(scene, proj) {
    this.scene = scene;
    this.proj = proj;
    this.out = new PrimBuffer();
    this.stage = new PrimBuffer();
    this.depth = new Float64Array(1024);
    this.a = new Float64Array(scene.n);
    this.b = new Float64Array(scene.n);
  }

  addDepth(index, depth) {
    if (index >= this.depth.length) {
      const d = new Float64Array(2 * this.depth.length);
      d.set(this.depth);
      this.depth = d;
    }
    this.depth[index] = depth;
  }

  build(frame, U, brushed) {
    const scene = this.scene, proj = this.proj;
    this.maps = viewMaps(scene, frame, U);
    this.geo = scene.objects.map((o, i) => proj.projectAll(this.maps[i], o.points, o.count));
    this.out.count = 0;
    this.stage.count = 0;
    this.trails(frame, U);
    scene.objects.forEach((o, i) => {
      this.edges(o, i);
      this.dots(o, i);
      this.faces(o, i);
    });
    this.sorted();
    this.highlights(brushed);
    return this.out;
  }

  trails(frame, U) {
    const scene = this.scene, proj = this.proj;
    const maps = new Map();
    const mapAt = (k) => {
      if (!maps.has(k)) maps.set(k, viewMaps(scene, k, U));
      return maps.get(k);
    };
    const frames = scene.d.frames.count;
    scene.objects.forEach((o, i) => {
      for (const tr of o.trails) {
        if (!(tr.radius > 0)) continue;
        const c = tr.color;
        const color = packColor(c[0], c[1], c[2], Math.min(1, Math.max(0, o.style.opacity)));
        for (const v of tr.vertices) {
          for (let k = oldestShown(tr, frame); k <= frame && k < frames; k += tr.every) {
            if (!proj.projectInPlace(proj.view(mapAt(k)[i], o.points, v, proj.y))) continue;
            this.out.stroke(proj.px, proj.py, proj.px, proj.py, color, color, tr.radius);
          }
        }
      }
    });
  }

  edges(o, i) {
    const g = this.geo[i], s = o.style, proj = this.proj, E = o.edges;
    const h = 0.5 * s.edge_width;
    for (let e = 0; e < o.edgeCount; e++) {
      const va = E[2 * e], vb = E[2 * e + 1];
      let ax, ay, az, bx, by, bz;
      if (g.vis[va] && g.vis[vb]) {
        ax = g.X[va]; ay = g.Y[va]; az = g.Z[va];
        bx = g.X[vb]; by = g.Y[vb]; bz = g.Z[vb];
      } else {
        const m = this.maps[i];
        const seg = proj.clipSegment(proj.view(m, o.points, va, this.a), proj.view(m, o.points, vb, this.b));
        if (!seg) continue;
        [ax, ay, az, bx, by, bz] = seg;
      }
      const c = o.edgeColors ? o.edgeColors.subarray(3 * e, 3 * e + 3) : s.edge_color;
      const ca = cuedColor(s, c[0], c[1], c[2], proj.depthFraction(az), s.opacity);
      const cb = cuedColor(s, c[0], c[1], c[2], proj.depthFraction(bz), s.opacity);
      this.addDepth(this.stage.count, 0.5 * (az + bz));
      this.stage.stroke(ax, ay, bx, by, ca, cb, h);
    }
  }

  dotColor(o, v, depth) {
    const s = o.style;
    const c = o.vertexColors ? o.vertexColors.subarray(3 * v, 3 * v + 3) : s.vertex_color;
    return cuedColor(s, c[0], c[1], c[2], this.proj.depthFraction(depth), s.opacity);
  }

  dots(o, i) {
    if (!o.style.dots) return;
    const g = this.geo[i];
    for (let v = 0; v < o.count; v++) {
      if (!g.vis[v]) continue;
      const r = o.radii ? o.radii[v] : o.style.vertex_radius;
      this.addDepth(this.stage.count, g.Z[v]);
      const c = this.dotColor(o, v, g.Z[v]);
      this.stage.stroke(g.X[v], g.Y[v], g.X[v], g.Y[v], c, c, r);
    }
  }

  faces(o, i) {
    const F = o.faces;
    if (!F) return;
    const g = this.proj.projectAll(this.maps[i], F.points, F.count);
    const s = o.style, T = F.triangles, proj = this.proj;
    const opacity = Math.min(1, Math.max(0, s.opacity)) * Math.min(1, Math.max(0, F.opacity));
    const colors = new Uint32Array(F.count);
    for (let p = 0; p < F.count; p++) {
      if (!g.vis[p]) continue;
      const c = F.colors ? F.colors.subarray(3 * p, 3 * p + 3) : s.face_color;
      colors[p] = cuedColor(s, c[0], c[1], c[2], proj.depthFraction(g.Z[p]), opacity);
    }
    for (let t = 0; t < T.length; t += 3) {
      const p0 = T[t], p1 = T[t + 1], p2 = T[t + 2];
      if (!(g.vis[p0] && g.vis[p1] && g.vis[p2])) continue;
      this.addDepth(this.stage.count, (g.Z[p0] + g.Z[p1] + g.Z[p2]) / 3);
      this.stage.triangle(g.X[p0], g.Y[p0], g.X[p1], g.Y[p1], g.X[p2], g.Y[p2], colors[p0], colors[p1], colors[p2]);
    }
  }

  sorted() {
    const count = this.stage.count;
    if (count === 0) return;
    const depth = this.depth;
    let lo = Infinity, hi = -Infinity;
    for (let k = 0; k < count; k++) {
      lo = Math.min(lo, depth[k]);
      hi = Math.max(hi, depth[k]);
    }
    const scale = hi > lo ? (kBuckets - 1) / (hi - lo) : 0;
    const keys = new Float64Array(count);
    for (let k = 0; k < count; k++) keys[k] = Math.floor((hi - depth[k]) * scale) * kBuckets + k;
    keys.sort();
    const src = this.stage.u;
    for (let k = 0; k < count; k++) {
      const from = (keys[k] % kBuckets) * kPrimWords;
      const to = this.out.next();
      const dst = this.out.u;
      for (let w = 0; w < kPrimWords; w++) dst[to + w] = src[from + w];
    }
  }

  highlights(brushed) {
    if (!brushed) return;
    brushed.forEach((set, i) => {
      if (!set || set.size === 0) return;
      const o = this.scene.objects[i], g = this.geo[i];
      const ring = packColor(1, 1, 1, 1);
      for (const v of set) {
        if (!g.vis[v]) continue;
        const r = o.radii ? o.radii[v] : o.style.vertex_radius;
        this.out.ring(g.X[v], g.Y[v], r + 2.2, 0.75, ring);
        const c = this.dotColor(o, v, g.Z[v]);
        this.out.stroke(g.X[v], g.Y[v], g.X[v], g.Y[v], c, c, r + 1);
      }
    });
  }
}
