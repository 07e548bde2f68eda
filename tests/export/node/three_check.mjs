// three_check.mjs FILE.glb|FILE.gltf EXPECT.json: load an export with three.js's GLTFLoader (the
// loader every three.js viewer uses) in plain Node, and check it against what the scene says:
//  - one object per expected node, each primitive with the right kind (LineSegments / Points),
//    vertex count, index count and number of morph targets;
//  - the animation clip's duration = (last exported frame − first) / fps;
//  - for each expected frame, AnimationMixer.setTime(frame / fps) gives that frame's positions
//    (and colours, when given), computed on the CPU exactly as three's shader does:
//      p = p_base + Σ_j influence_j · Δp_j   (glTF morph targets are relative);
//    for tubes and ribbons ("rings"), the mean of each ring of vertices is the end of its edge and
//    every ring vertex is the ring's radius from it (same tolerance);
//  - the file's camera (GLTFLoader's PerspectiveCamera or OrthographicCamera, aspect from the
//    file) projects the expected points onto the expected pixels of ndrender's picture, within
//    the expectation's tolerance_px.
// Tolerance: positions are float32 in the file; |error| ≤ 1e-4 · max(1, extent of the frame) is
// ~800 float32 ulps at unit scale, far below anything a viewer shows, yet a wrong key, a wrong
// target or a swapped axis moves points by a sizeable fraction of the extent.
// Exit 0 = pass, 1 = mismatch (each one printed), 2 = could not load.
import fs from 'node:fs';
import path from 'node:path';
import * as THREE from 'three';
import { GLTFLoader } from 'three/addons/loaders/GLTFLoader.js';

// three's FileLoader emits ProgressEvent, which Node 20 lacks (needed for .gltf data: URIs).
globalThis.ProgressEvent ??= class ProgressEvent extends Event {
  constructor(type, init = {}) { super(type); Object.assign(this, init); }
};

const [file, expectFile] = process.argv.slice(2);
if (!file || !expectFile) {
  console.error('usage: node three_check.mjs FILE.glb|FILE.gltf EXPECT.json');
  process.exit(2);
}
const expect = JSON.parse(fs.readFileSync(expectFile, 'utf8'));
const bytes = fs.readFileSync(file);
const arrayBuffer = bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength);

let gltf;
try {
  gltf = await new Promise((resolve, reject) =>
    new GLTFLoader().parse(arrayBuffer, path.dirname(path.resolve(file)) + '/', resolve, reject));
} catch (e) {
  console.error(`${file}: GLTFLoader failed: ${e?.message ?? e}`);
  process.exit(2);
}

const problems = [];
const fail = (msg) => problems.push(msg);

// Primitive objects of a node, in primitive order: the node itself for one primitive, else the
// children of the Group that GLTFLoader makes for a multi-primitive mesh.
function primitivesOf(node) {
  if (node.isLine || node.isPoints || node.isMesh) return [node];
  return node.children.filter((c) => c.isLine || c.isPoints || c.isMesh);
}

const nodes = new Map();
for (const en of expect.nodes) {
  // GLTFLoader names objects with PropertyBinding.sanitizeNodeName (spaces → '_', no '.:/[]').
  const obj = gltf.scene.getObjectByName(THREE.PropertyBinding.sanitizeNodeName(en.name));
  if (!obj) { fail(`node '${en.name}' not found`); continue; }
  const prims = primitivesOf(obj);
  nodes.set(en.name, prims);
  if (prims.length !== en.primitives.length) {
    fail(`node '${en.name}': ${prims.length} primitives, expected ${en.primitives.length}`);
    continue;
  }
  en.primitives.forEach((ep, k) => {
    const o = prims[k];
    const g = o.geometry;
    const where = `node '${en.name}' primitive ${k} (${ep.name})`;
    const kind = o.isLineSegments ? 'LINES' : o.isPoints ? 'POINTS' : o.isMesh ? 'TRIANGLES' : 'OTHER';
    if (kind !== ep.mode) fail(`${where}: three.js made ${kind}, expected ${ep.mode}`);
    if (g.attributes.position.count !== ep.vertices) {
      fail(`${where}: ${g.attributes.position.count} vertices, expected ${ep.vertices}`);
    }
    const indexCount = g.index ? g.index.count : 0;
    if (indexCount !== ep.indices) fail(`${where}: ${indexCount} indices, expected ${ep.indices}`);
    if (!g.attributes.color) fail(`${where}: no vertex colours (COLOR_0)`);
    const targets = g.morphAttributes.position?.length ?? 0;
    if (targets !== expect.targets) fail(`${where}: ${targets} morph targets, expected ${expect.targets}`);
    if (expect.targets > 0 && o.morphTargetInfluences?.length !== expect.targets) {
      fail(`${where}: morphTargetInfluences has ${o.morphTargetInfluences?.length} entries`);
    }
    if (!o.material.vertexColors) fail(`${where}: material does not use vertex colours`);
  });
}

let mixer = null;
if (expect.targets > 0) {
  if (gltf.animations.length !== 1) fail(`${gltf.animations.length} animation clips, expected 1`);
  const clip = gltf.animations[0];
  if (clip) {
    // float32 key times: 1e-5 s is ~100 ulps at 10 s and far below one frame (1/fps).
    if (Math.abs(clip.duration - expect.duration) > 1e-5) {
      fail(`clip duration ${clip.duration} s, expected ${expect.duration} s`);
    }
    mixer = new THREE.AnimationMixer(gltf.scene);
    const action = mixer.clipAction(clip);
    // Play once and hold the last key, so that setTime(duration) shows the last frame instead of
    // wrapping around to the first (three's default LoopRepeat).
    action.setLoop(THREE.LoopOnce, 1);
    action.clampWhenFinished = true;
    action.play();
  }
} else if (gltf.animations.length !== 0) {
  fail(`${gltf.animations.length} animation clips for a single-frame export, expected 0`);
}

function morphed(o, attribute, itemSize) {
  const g = o.geometry;
  const base = g.attributes[attribute];
  const out = new Float64Array(base.count * itemSize);
  for (let i = 0; i < base.count; ++i) {
    for (let c = 0; c < itemSize; ++c) out[i * itemSize + c] = base.array[i * itemSize + c];
  }
  const morphs = g.morphAttributes[attribute] ?? [];
  const w = o.morphTargetInfluences ?? [];
  morphs.forEach((m, j) => {
    if (!w[j]) return;
    // three keeps a VEC3 colour morph even when the base colour is VEC4; only compare what exists.
    const ms = m.itemSize;
    for (let i = 0; i < base.count; ++i) {
      for (let c = 0; c < Math.min(ms, itemSize); ++c) out[i * itemSize + c] += w[j] * m.array[i * ms + c];
    }
  });
  return out;
}

let checkedFrames = 0;
for (const ef of expect.frames ?? []) {
  if (mixer) mixer.setTime(ef.time);
  gltf.scene.updateMatrixWorld(true);
  for (const en of ef.nodes) {
    const prims = nodes.get(en.name);
    if (!prims) continue;
    en.primitives.forEach((ep, k) => {
      const o = prims[k];
      if (!o) return;
      const where = `frame ${ef.frame} (t=${ef.time} s) node '${en.name}' primitive ${k}`;
      if (!o.matrixWorld.equals(new THREE.Matrix4())) fail(`${where}: node has a transform`);
      const got = morphed(o, 'position', 3);
      if (ep.rings) {
        const { size, centres, radii } = ep.rings;
        let extent = 1;
        for (const v of centres) extent = Math.max(extent, Math.abs(v));
        const tol = 1e-4 * extent;
        let bad = 0, first = '';
        for (let r = 0; r < radii.length && (r + 1) * size * 3 <= got.length; ++r) {
          const c = [0, 0, 0];
          for (let j = 0; j < size; ++j) for (let a = 0; a < 3; ++a) c[a] += got[3 * (r * size + j) + a] / size;
          let e = 0;
          for (let a = 0; a < 3; ++a) e = Math.max(e, Math.abs(c[a] - centres[3 * r + a]));
          let re = 0;
          for (let j = 0; j < size; ++j) {
            const d = Math.hypot(...[0, 1, 2].map((a) => got[3 * (r * size + j) + a] - c[a]));
            re = Math.max(re, Math.abs(d - radii[r]));
          }
          if (e > tol || re > tol) {
            if (!bad) first = `ring ${r}: centre off by ${e.toExponential(2)}, radius by ${re.toExponential(2)} (> ${tol.toExponential(2)})`;
            ++bad;
          }
        }
        if (got.length < radii.length * size * 3) fail(`${where}: ${got.length / 3} vertices, expected ≥ ${radii.length * size}`);
        if (bad) fail(`${where}: ${bad} rings off the edges; ${first}`);
      }
      const want = ep.positions;
      if (!want) return;
      // The expectation may list only the first vertices (gltf_expect caps huge meshes).
      if (got.length < want.length) { fail(`${where}: ${got.length / 3} positions, expected ≥ ${want.length / 3}`); return; }
      let extent = 1;
      for (const v of want) extent = Math.max(extent, Math.abs(v));
      const tol = 1e-4 * extent;
      let worst = 0, worstAt = -1;
      for (let i = 0; i < want.length; ++i) {
        const e = Math.abs(got[i] - want[i]);
        if (e > worst) { worst = e; worstAt = i; }
      }
      if (worst > tol) {
        const v = Math.floor(worstAt / 3);
        fail(`${where}: vertex ${v} at (${Array.from(got.slice(3 * v, 3 * v + 3)).map((x) => x.toFixed(5))}), ` +
             `expected (${want.slice(3 * v, 3 * v + 3).map((x) => x.toFixed(5))}); |error| ${worst.toExponential(2)} > ${tol.toExponential(2)}`);
      }
      if (ep.colors) {
        const itemSize = o.geometry.attributes.color.itemSize;
        const gc = morphed(o, 'color', itemSize);
        let cworst = 0;
        for (let i = 0; i < ep.colors.length / 4; ++i) {
          for (let c = 0; c < Math.min(itemSize, 4); ++c) {
            cworst = Math.max(cworst, Math.abs(gc[i * itemSize + c] - ep.colors[4 * i + c]));
          }
        }
        // Colours: float32 deltas; 1e-4 is 1/40 of an 8-bit step.
        if (cworst > 1e-4) fail(`${where}: colour off by ${cworst.toExponential(2)} (> 1e-4)`);
      }
    });
  }
  ++checkedFrames;
}

let cameraNote = 'no camera expected';
if (expect.camera) {
  const cam = gltf.cameras[0];
  if (gltf.cameras.length !== 1 || !cam) {
    fail(`${gltf.cameras.length} cameras, expected 1`);
  } else {
    if (mixer) mixer.setTime(0);
    gltf.scene.updateMatrixWorld(true);
    cam.updateMatrixWorld(true);
    const { width, height, tolerance_px: tol, points, pixels } = expect.camera;
    if (cam.isPerspectiveCamera && Math.abs(cam.aspect - width / height) > 1e-9) {
      fail(`camera aspect ${cam.aspect}, expected ${width / height}`);
    }
    let worst = 0, worstAt = -1;
    for (let i = 0; i < points.length / 3; ++i) {
      const v = new THREE.Vector3(points[3 * i], points[3 * i + 1], points[3 * i + 2]).project(cam);
      const px = (v.x + 1) / 2 * width, py = (1 - v.y) / 2 * height;
      const e = Math.hypot(px - pixels[2 * i], py - pixels[2 * i + 1]);
      if (e > worst) { worst = e; worstAt = i; }
    }
    if (worst > tol) {
      fail(`camera: point ${worstAt} lands ${worst.toFixed(4)} px from ndrender's pixel (> ${tol} px)`);
    }
    cameraNote = `the camera puts ${points.length / 3} points within ${worst.toExponential(2)} px of ndrender's`;
  }
}

const nodeCount = expect.nodes.length;
if (problems.length) {
  for (const p of problems.slice(0, 40)) console.log(`${file}: ${p}`);
  if (problems.length > 40) console.log(`${file}: … ${problems.length - 40} more`);
  console.log(`${file}: three.js check FAILED (${problems.length} problems)`);
  process.exit(1);
}
console.log(`${file}: three.js ${THREE.REVISION} loads ${nodeCount} nodes, ${expect.targets} morph targets, ` +
            `duration ${expect.duration} s; ${checkedFrames} frames match the scene; ${cameraNote}`);
