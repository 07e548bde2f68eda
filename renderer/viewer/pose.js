// pose.js: poses at any time t, as math/pose_path.h evaluates them (export/viewer_motion.h).
//
// Matrices are Float64Array, row-major. A keyed path is the paper's eq. 13 per segment in the
// low-rank form of math/rotation_power.h: R(x) = R_a + D(x)·C with C = Bᵀ·R_a and
// D(x) = B·(R′(xθ) − I), the planes' basis B (n × 2p) and angles θ the C++ side computed; a spin
// multiplies from the left by exp((t/P)·S) in the same form. A per-frame path holds the nearest
// frame.

function identity(n) {
  const m = new Float64Array(n * n);
  for (let i = 0; i < n; i++) m[i * n + i] = 1;
  return m;
}

// a (r × k) · b (k × c).
function matMul(a, b, r, k, c) {
  const out = new Float64Array(r * c);
  for (let i = 0; i < r; i++) {
    for (let l = 0; l < k; l++) {
      const v = a[i * k + l];
      if (v === 0) continue;
      for (let j = 0; j < c; j++) out[i * c + j] += v * b[l * c + j];
    }
  }
  return out;
}

function transpose(a, r, c) {
  const out = new Float64Array(r * c);
  for (let i = 0; i < r; i++) for (let j = 0; j < c; j++) out[j * r + i] = a[i * c + j];
  return out;
}

// The rotation R_ij(θ) of scenes/README.md: R e_i = cos θ e_i + sin θ e_j.
function planeRotation(n, i, j, radians) {
  const m = identity(n);
  const c = Math.cos(radians), s = Math.sin(radians);
  m[i * n + i] = c;
  m[j * n + j] = c;
  m[j * n + i] = s;
  m[i * n + j] = -s;
  return m;
}

// Easing (math/easing.h): linear, smooth, or a CSS cubic Bézier solved to 1e-14 in x.
function bezier(s, p1, p2) {
  const r = 1 - s;
  return 3 * r * r * s * p1 + 3 * r * s * s * p2 + s * s * s;
}
function bezierSlope(s, p1, p2) {
  const r = 1 - s;
  return 3 * r * r * p1 + 6 * r * s * (p2 - p1) + 3 * s * s * (1 - p2);
}
function makeEase(e) {
  if (e === "linear") return null;
  if (e === "smooth") return (x) => {
    x = Math.min(1, Math.max(0, x));
    return x * x * x * (x * (6 * x - 15) + 10);
  };
  const [x1, y1, x2, y2] = e;
  return (x) => {
    x = Math.min(1, Math.max(0, x));
    let lo = 0, hi = 1, s = x;
    for (let i = 0; i < 100; i++) {
      const fx = bezier(s, x1, x2) - x;
      if (Math.abs(fx) <= 1e-14) break;
      if (fx < 0) lo = s;
      else hi = s;
      const slope = bezierSlope(s, x1, x2);
      const next = slope > 0 ? s - fx / slope : -1;
      s = next > lo && next < hi ? next : 0.5 * (lo + hi);
    }
    return bezier(s, y1, y2);
  };
}

// Planes {B, BT, angles, p}: B is n × 2p.
function makePlanes(j, n) {
  const p = j.angles.length;
  const B = p > 0 ? f64(j.B) : new Float64Array(0);
  return { B, BT: transpose(B, n, 2 * p), angles: j.angles, p };
}

// D(x) = B·(R′(xθ) − I), n × 2p; cos φ − 1 = −2 sin²(φ/2) as in rotation_power.cpp.
function planesDelta(pl, x, n) {
  const w = 2 * pl.p;
  const out = new Float64Array(n * w);
  for (let j = 0; j < pl.p; j++) {
    const phi = x * pl.angles[j];
    const h = Math.sin(0.5 * phi);
    const cm1 = -2 * h * h;
    const s = Math.sin(phi);
    for (let i = 0; i < n; i++) {
      const b0 = pl.B[i * w + 2 * j], b1 = pl.B[i * w + 2 * j + 1];
      out[i * w + 2 * j] = cm1 * b0 + s * b1;
      out[i * w + 2 * j + 1] = -s * b0 + cm1 * b1;
    }
  }
  return out;
}

// R + D(x)·(Bᵀ·R): the low-rank update of a rotation by the planes' power x.
function turned(pl, x, R, n, C) {
  if (pl.p === 0) return Float64Array.from(R);
  const c = C || matMul(pl.BT, R, 2 * pl.p, n, n);
  const out = matMul(planesDelta(pl, x, n), c, n, 2 * pl.p, n);
  for (let i = 0; i < n * n; i++) out[i] += R[i];
  return out;
}

function makePath(j, n) {
  if (!j) return null;
  if (j.keys) {
    const keys = j.keys.map((k) => ({ t: k.t, R: f64(k.R), T: Float64Array.from(k.T), ease: makeEase(k.ease) }));
    const segments = j.segments.map((s, i) => {
      const pl = makePlanes(s, n);
      return { pl, C: matMul(pl.BT, keys[i].R, 2 * pl.p, n, n) };
    });
    const spin = j.spin ? { pl: makePlanes(j.spin, n), period: j.spin.period } : null;
    return { keys, segments, spin };
  }
  return { first: j.first, count: j.count, R: f64(j.R), T: f64(j.T) };
}

function keyedAt(path, t, n) {
  const k = path.keys;
  if (k.length === 0) return { R: identity(n), T: new Float64Array(n) };
  if (!(t > k[0].t)) return { R: k[0].R, T: k[0].T };
  const last = k[k.length - 1];
  if (!(t < last.t)) return { R: last.R, T: last.T };
  let lo = 0, hi = k.length - 1;
  while (hi - lo > 1) {
    const mid = (lo + hi) >> 1;
    if (k[mid].t <= t) lo = mid;
    else hi = mid;
  }
  const a = k[lo], b = k[lo + 1];
  const raw = (t - a.t) / (b.t - a.t);
  const x = b.ease ? b.ease(raw) : raw;
  const seg = path.segments[lo];
  const T = new Float64Array(n);
  for (let i = 0; i < n; i++) T[i] = (1 - x) * a.T[i] + x * b.T[i];
  return { R: turned(seg.pl, x, a.R, n, seg.C), T };
}

// The pose {R, T} of `path` at time t (frames); null path: the identity.
function poseAt(path, t, n) {
  if (!path) return { R: identity(n), T: new Float64Array(n) };
  if (path.keys) {
    const pose = keyedAt(path, t, n);
    if (path.spin && path.spin.pl.p > 0) return { R: turned(path.spin.pl, t / path.spin.period, pose.R, n), T: pose.T };
    return pose;
  }
  const f = Math.min(path.count - 1, Math.max(0, Math.round(t) - path.first));
  return { R: path.R.subarray(f * n * n, (f + 1) * n * n), T: path.T.subarray(f * n, (f + 1) * n) };
}
