// frame.js: one frame on the CPU, as projection/ and raster/draw_list.h compute it: the view map
// of each object (camera ∘ pose ∘ Gaussian, view_transform.h), the chain n-D → 2-D (eqs. 14-15,
// projection_chain.h: per step y'_k = f·y_k / (y_i + d), or f·y_k orthographic, behind the eye
// when y_i + d ≤ near; depth = Σ (y_i + d)), the framing (framing.h), the depth cue
// (raster/depth_cue.h), and the draw list: trail dots oldest first, then edges, vertex dots and
// face triangles far to near by depth (an edge at the mean of its ends, a triangle at the mean of
// its corners; ties in scene order).
//
// The user's rotation U turns the view: view = U·R_cᵀ·R·p + R_cᵀ·(T − T_c), i.e. the object's
// pose becomes R_c·U·R_cᵀ·R about its own origin.
//
// Primitives go to the GPU as 12 uint32 each (gl.js): p0.xy p1.xy (float bits), p2.xy, colours
// c0 c1 c2 (sRGB bytes r g b and alpha, straight), the half-width (float bits), the kind
// (0 capsule stroke a–b, 1 triangle, 2 ring) and the ring's radius (float bits).

const kPrimWords = 12;

class PrimBuffer {
  constructor() {
    this.grow(1024);
    this.count = 0;
  }
  grow(capacity) {
    const old = this.u;
    this.u = new Uint32Array(capacity * kPrimWords);
    this.f = new Float32Array(this.u.buffer);
    if (old) this.u.set(old.subarray(0, this.count * kPrimWords));
    this.capacity = capacity;
  }
  next() {
    if (this.count === this.capacity) this.grow(2 * this.capacity);
    return this.count++ * kPrimWords;
  }
  stroke(ax, ay, bx, by, c0, c1, h) {
    const o = this.next();
    const f = this.f, u = this.u;
    f[o] = ax; f[o + 1] = ay; f[o + 2] = bx; f[o + 3] = by;
    u[o + 6] = c0; u[o + 7] = c1;
    f[o + 9] = h; u[o + 10] = 0;
  }
  triangle(x0, y0, x1, y1, x2, y2, c0, c1, c2) {
    const o = this.next();
    const f = this.f, u = this.u;
    f[o] = x0; f[o + 1] = y0; f[o + 2] = x1; f[o + 3] = y1; f[o + 4] = x2; f[o + 5] = y2;
    u[o + 6] = c0; u[o + 7] = c1; u[o + 8] = c2;
    u[o + 10] = 1;
  }
  ring(x, y, radius, h, c) {
    const o = this.next();
    const f = this.f, u = this.u;
    f[o] = x; f[o + 1] = y; f[o + 2] = x; f[o + 3] = y;
    u[o + 6] = c; u[o + 7] = c;
    f[o + 9] = h; u[o + 10] = 2; f[o + 11] = radius;
  }
}

function packColor(r, g, b, a) {
  const alpha = Math.round(255 * Math.min(1, Math.max(0, a)));
  return (srgbByte(r) | (srgbByte(g) << 8) | (srgbByte(b) << 16) | (alpha << 24)) >>> 0;
}

// raster/depth_cue.h, as a packed straight colour.
function cuedColor(style, r, g, b, frac, opacity) {
  const k = Math.min(1, Math.max(0, style.depth_cue_strength)) * Math.min(1, Math.max(0, frac));
  const alpha = Math.min(1, Math.max(0, opacity));
  if (style.depth_cue === "fade") return packColor(r, g, b, alpha * (1 - k));
  if (style.depth_cue === "hue") {
    const d = style.depth_color;
    return packColor(r + k * (d[0] - r), g + k * (d[1] - g), b + k * (d[2] - b), alpha);
  }
  return packColor(r, g, b, alpha);
}

// The view maps {L, off} of every object at time t under the user's rotation U (view axes).
function viewMaps(scene, t, U) {
  const n = scene.n;
  const cam = poseAt(scene.camera.path, t, n);
  const rcT = transpose(cam.R, n, n);
  const urc = matMul(U, rcT, n, n, n);
  return scene.objects.map((o) => {
    const pose = poseAt(o.path, t, n);
    let L = matMul(urc, pose.R, n, n, n);
    const d = new Float64Array(n);
    for (let i = 0; i < n; i++) d[i] = pose.T[i] - cam.T[i];
    const off = matMul(rcT, d, n, n, 1);
    if (o.gaussian) {
      const g = o.gaussian;
      const f = Math.min(g.count - 1, Math.max(0, Math.round(t) - g.first));
      const m = g.maps.subarray(f * (n * n + n), (f + 1) * (n * n + n));
      const mu = matMul(L, m.subarray(n * n), n, n, 1);
      for (let i = 0; i < n; i++) off[i] += mu[i];
      L = matMul(L, m.subarray(0, n * n), n, n, n);
    }
    return { L, off };
  });
}

class Projector {
  constructor(scene) {
    const c = scene.camera;
    this.n = scene.n;
    this.perspective = c.projection === "perspective";
    this.steps = c.steps;
    this.fr = c.framing;
    this.W = scene.d.image.width;
    this.H = scene.d.image.height;
    this.zoom = 1;
    this.y = new Float64Array(this.n);
  }
  // Projects view point y (overwritten) into this.px, this.py, this.depth; false when behind.
  projectInPlace(y) {
    const n = this.n;
    let depth = 0;
    for (let s = 0; s < this.steps.length; s++) {
      const [f, d, near] = this.steps[s];
      const i = n - 1 - s;
      const w = y[i] + d;
      if (this.perspective && w <= near) return false;
      const scale = this.perspective ? f / w : f;
      for (let k = 0; k < i; k++) y[k] *= scale;
      depth += w;
    }
    this.toPixels(y[0], y[1]);
    this.depth = depth;
    return true;
  }
  toPixels(x, y) {
    const s = this.fr.scale * this.zoom;
    this.px = 0.5 * this.W + s * (x - this.fr.centre[0]);
    this.py = 0.5 * this.H - s * (y - this.fr.centre[1]);
  }
  depthFraction(depth) {
    const fr = this.fr;
    if (!(fr.depth_far > fr.depth_near)) return 0;
    return Math.min(1, Math.max(0, (depth - fr.depth_near) / (fr.depth_far - fr.depth_near)));
  }
  // view = L·p + off for point v of pts, into out.
  view(map, pts, v, out) {
    const n = this.n, L = map.L;
    for (let i = 0; i < n; i++) {
      let s = map.off[i];
      for (let k = 0; k < n; k++) s += L[i * n + k] * pts[v * n + k];
      out[i] = s;
    }
    return out;
  }
  // Every point of pts through map: {X, Y, Z, vis}, into `into`'s arrays when they fit. One loop
  // without calls or allocation: view = L·p + off, then the chain and the pixel map.
  projectAll(map, pts, count, into) {
    const g = into && into.X.length === count ? into : { X: new Float32Array(count), Y: new Float32Array(count), Z: new Float64Array(count), vis: new Uint8Array(count) };
    const { X, Y, Z, vis } = g;
    const n = this.n, L = map.L, off = map.off, y = this.y, steps = this.steps, perspective = this.perspective;
    const fs = new Float64Array(steps.length), ds = new Float64Array(steps.length), nears = new Float64Array(steps.length);
    steps.forEach(([f, d, near], s) => ((fs[s] = f), (ds[s] = d), (nears[s] = near)));
    const scale = this.fr.scale * this.zoom, hx = 0.5 * this.W, hy = 0.5 * this.H;
    const cx = this.fr.centre[0], cy = this.fr.centre[1];
    for (let v = 0, base = 0; v < count; v++, base += n) {
      for (let i = 0, row = 0; i < n; i++, row += n) {
        let acc = off[i];
        for (let k = 0; k < n; k++) acc += L[row + k] * pts[base + k];
        y[i] = acc;
      }
      let depth = 0, front = 1;
      for (let s = 0; s < fs.length; s++) {
        const i = n - 1 - s, w = y[i] + ds[s];
        if (perspective && w <= nears[s]) {
          front = 0;
          break;
        }
        const k = perspective ? fs[s] / w : fs[s];
        for (let j = 0; j < i; j++) y[j] *= k;
        depth += w;
      }
      vis[v] = front;
      if (!front) continue;
      X[v] = hx + scale * (y[0] - cx);
      Y[v] = hy - scale * (y[1] - cy);
      Z[v] = depth;
    }
    return g;
  }
  // The part of view segment a–b in front of every eye (project_segment), or null.
  clipSegment(a, b) {
    const n = this.n;
    let da = 0, db = 0;
    for (let s = 0; s < this.steps.length; s++) {
      const [f, d, near] = this.steps[s];
      const i = n - 1 - s;
      let wa = a[i] + d, wb = b[i] + d;
      if (this.perspective) {
        if (wa <= near && wb <= near) return null;
        if (wa <= near || wb <= near) {
          const aBehind = wa <= near;
          const behind = aBehind ? a : b, front = aBehind ? b : a;
          const wBehind = aBehind ? wa : wb, wFront = aBehind ? wb : wa;
          const t = (near - wBehind) / (wFront - wBehind);
          for (let k = 0; k < i; k++) behind[k] += t * (front[k] - behind[k]);
          if (aBehind) wa = near;
          else wb = near;
        }
      }
      const sa = this.perspective ? f / wa : f, sb = this.perspective ? f / wb : f;
      for (let k = 0; k < i; k++) {
        a[k] *= sa;
        b[k] *= sb;
      }
      da += wa;
      db += wb;
    }
    this.toPixels(a[0], a[1]);
    const ax = this.px, ay = this.py;
    this.toPixels(b[0], b[1]);
    return [ax, ay, da, this.px, this.py, db];
  }
}

// The first trail frame a frame f shows (Trail::oldest_shown, scene.h).
function oldestShown(trail, f) {
  const first = trail.length > 0 ? Math.max(0, f - trail.length) : 0;
  return Math.ceil(first / trail.every) * trail.every;
}
