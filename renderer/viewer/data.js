// data.js: the page's data (export/viewer_data.h, viewer_blob.h) decoded into typed arrays, and
// colours.
//
// The data is base64 of a zlib stream: u32 JSON length, the JSON, padding to 8 bytes, then the
// binary section, which the JSON's {"at", "n"} references view in place as typed arrays (little
// endian). Colours are linear light, as in the renderer; the GPU gets them as sRGB bytes
// (srgbByte) and decodes them.

let blob = null, blobStart = 0;

function bytesOf(text) {
  const bin = atob(text);
  const out = new Uint8Array(bin.length);
  for (let i = 0; i < bin.length; i++) out[i] = bin.charCodeAt(i);
  return out;
}

async function readData(text) {
  const stream = new Blob([bytesOf(text.trim())]).stream().pipeThrough(new DecompressionStream("deflate"));
  blob = await new Response(stream).arrayBuffer();
  const length = new DataView(blob).getUint32(0, true);
  blobStart = Math.ceil((4 + length) / 8) * 8;
  return JSON.parse(new TextDecoder().decode(new Uint8Array(blob, 4, length)));
}

const view = (T) => (ref) => new T(blob, blobStart + ref.at, ref.n);
const f64 = view(Float64Array), f32 = view(Float32Array), u32 = view(Uint32Array), u16 = view(Uint16Array), u8 = view(Uint8Array);

// n-D points as a Float64Array, point after point (n values each).
function decodePoints(j, n) {
  if (j.f32) return Float64Array.from(f32(j.f32));
  const q = u16(j.u16);
  const out = new Float64Array(q.length);
  for (let i = 0; i < q.length; i++) {
    const k = i % n;
    out[i] = j.low[k] + q[i] * j.step[k];
  }
  return out;
}

function decodeIndices(j) {
  return j.u16 ? u16(j.u16) : u32(j.u32);
}

// sRGB (IEC 61966-2-1), as core/srgb.h.
function srgbDecode(c) {
  return c <= 0.04045 ? c / 12.92 : Math.pow((c + 0.055) / 1.055, 2.4);
}
function srgbEncode(l) {
  l = Math.min(1, Math.max(0, l));
  return l <= 0.0031308 ? 12.92 * l : 1.055 * Math.pow(l, 1 / 2.4) - 0.055;
}
// Linear light → sRGB byte through a table over [0, 1] fine enough for 8 bits (slope ≤ 12.92).
const kEncodeSteps = 1 << 16;
const encodeTable = new Uint8Array(kEncodeSteps + 1);
for (let i = 0; i <= kEncodeSteps; i++) encodeTable[i] = Math.round(255 * srgbEncode(i / kEncodeSteps));
function srgbByte(l) {
  const i = (l <= 0 ? 0 : l >= 1 ? 1 : l) * kEncodeSteps;
  return encodeTable[(i + 0.5) | 0];
}
const decodeTable = new Float32Array(256);
for (let i = 0; i < 256; i++) decodeTable[i] = srgbDecode(i / 255);

// Per-element linear colours (Float32Array, 3 a colour) or null.
function decodeColors(j, count) {
  if (!j) return null;
  const out = new Float32Array(3 * count);
  if (j.palette) {
    const index = u8(j.index);
    for (let i = 0; i < count; i++) {
      const c = j.palette[index[i]];
      out[3 * i] = c[0];
      out[3 * i + 1] = c[1];
      out[3 * i + 2] = c[2];
    }
  } else {
    const b = u8(j.srgb);
    for (let i = 0; i < 3 * count; i++) out[i] = decodeTable[b[i]];
  }
  return out;
}

function cssColor(c, alpha) {
  const b = (v) => Math.round(255 * srgbEncode(v));
  return `rgba(${b(c[0])},${b(c[1])},${b(c[2])},${alpha === undefined ? 1 : alpha})`;
}

// The scene: every array decoded once.
function loadScene(d) {
  const n = d.dim;
  const scene = { d, n, objects: [] };
  scene.camera = { ...d.camera, path: makePath(d.camera.motion, n) };
  for (const o of d.objects) {
    const count = o.vertices.count;
    const obj = {
      d: o,
      name: o.name,
      style: o.style,
      count,
      points: decodePoints(o.vertices, n),
      edges: decodeIndices(o.edges),
      edgeCount: o.edge_count,
      vertexColors: decodeColors(o.vertex_colors, count),
      edgeColors: decodeColors(o.edge_colors, o.edge_count),
      radii: null,
      trails: o.trails,
      labels: o.labels,
      path: makePath(o.motion, n),
      gaussian: o.gaussian ? { first: o.gaussian.first, count: o.gaussian.count, maps: f64(o.gaussian.maps) } : null,
      faces: null,
    };
    if (o.vertex_radii) {
      const steps = u16(o.vertex_radii.u16);
      obj.radii = Float32Array.from(steps, (s) => s * o.vertex_radii.step);
    }
    if (o.faces) {
      const pc = o.faces.points.count;
      obj.faces = {
        count: pc,
        points: decodePoints(o.faces.points, n),
        colors: decodeColors(o.faces.colors, pc),
        triangles: decodeIndices(o.faces.triangles),
        opacity: o.faces.opacity,
      };
    }
    scene.objects.push(obj);
  }
  return scene;
}
