// drawlist.js: one frame's primitives in drawing order (raster/draw_list.h): the trail dots oldest
// first, then every edge, vertex dot and face triangle of every object far to near (ties in scene
// order), then the brushed points on top, each with a ring.
//
// The order is found by a stable radix sort (two passes of 16 bits) of each item's far-to-near
// bucket of the depth, 2^32 buckets over the frame's depth range: ties stay in scene order.

const kBucketMax = 4294967295;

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
    this.geo = scene.objects.map((o, i) => proj.projectAll(this.maps[i], o.points, o.count, this.geo && this.geo[i]));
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
      const c = o.edgeColors || s.edge_color, at = o.edgeColors ? 3 * e : 0;
      const ca = cuedColor(s, c[at], c[at + 1], c[at + 2], proj.depthFraction(az), s.opacity);
      const cb = cuedColor(s, c[at], c[at + 1], c[at + 2], proj.depthFraction(bz), s.opacity);
      this.addDepth(this.stage.count, 0.5 * (az + bz));
      this.stage.stroke(ax, ay, bx, by, ca, cb, h);
    }
  }

  dotColor(o, v, depth) {
    const s = o.style;
    const c = o.vertexColors || s.vertex_color, at = o.vertexColors ? 3 * v : 0;
    return cuedColor(s, c[at], c[at + 1], c[at + 2], this.proj.depthFraction(depth), s.opacity);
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
    this.faceGeo = this.faceGeo || [];
    const g = (this.faceGeo[i] = this.proj.projectAll(this.maps[i], F.points, F.count, this.faceGeo[i]));
    const s = o.style, T = F.triangles, proj = this.proj;
    const opacity = Math.min(1, Math.max(0, s.opacity)) * Math.min(1, Math.max(0, F.opacity));
    const colors = new Uint32Array(F.count);
    for (let p = 0; p < F.count; p++) {
      if (!g.vis[p]) continue;
      const c = F.colors || s.face_color, at = F.colors ? 3 * p : 0;
      colors[p] = cuedColor(s, c[at], c[at + 1], c[at + 2], proj.depthFraction(g.Z[p]), opacity);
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
    const scale = hi > lo ? kBucketMax / (hi - lo) : 0;
    if (!this.keys || this.keys.length < count) {
      this.keys = new Uint32Array(count);
      this.order = new Uint32Array(count);
      this.swap = new Uint32Array(count);
    }
    const keys = this.keys;
    for (let k = 0; k < count; k++) keys[k] = Math.min(kBucketMax, Math.floor((hi - depth[k]) * scale));
    const order = this.radixOrder(count);
    const src = this.stage.u;
    for (let k = 0; k < count; k++) {
      const from = order[k] * kPrimWords;
      const to = this.out.next();
      const dst = this.out.u;
      for (let w = 0; w < kPrimWords; w++) dst[to + w] = src[from + w];
    }
  }

  // The indices 0 … count−1 ordered by this.keys, stably: two counting passes of 16 bits.
  radixOrder(count) {
    const keys = this.keys;
    let order = this.order, next = this.swap;
    const hist = this.hist || (this.hist = new Uint32Array(65536));
    for (let k = 0; k < count; k++) order[k] = k;
    for (let shift = 0; shift < 32; shift += 16) {
      hist.fill(0);
      for (let k = 0; k < count; k++) hist[(keys[k] >>> shift) & 0xffff]++;
      let sum = 0;
      for (let b = 0; b < 65536; b++) {
        const c = hist[b];
        hist[b] = sum;
        sum += c;
      }
      for (let k = 0; k < count; k++) {
        const item = order[k];
        next[hist[(keys[item] >>> shift) & 0xffff]++] = item;
      }
      [order, next] = [next, order];
    }
    return order;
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
