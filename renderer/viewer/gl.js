// gl.js: the primitives of drawlist.js drawn with WebGL2, as the renderer's rasteriser draws them.
//
// Plain draws, no instancing (SwiftShader runs instanced draws 10-20× slower): a primitive is
// the quad of vertices 4k … 4k+3 (indexed, each vertex holding the primitive's words), or, for a
// dot (a stroke whose ends coincide), one GL point of side 2·(h + reach) around it: a quarter of
// the vertices and no triangle set-up, which is what 100 000 points cost SwiftShader. The draw
// list's runs of dots and of other primitives become one draw each, in order; past kMaxRuns runs
// everything is drawn as quads in one draw. A stroke is the capsule of raster/line_rasterizer.h:
// a quad around the segment grown by the reach, whose fragments take the distance d from the
// pixel centre to the segment and the coverage profile of raster/coverage_profile.h (quality
// 0 aliased, 1 box, 2 tent, 3 Gaussian σ = ½: c(d) = F(d + h) − F(d − h), F the filter's
// integral), the colour interpolated between the ends. A triangle is filled, not anti-aliased.
// Colours arrive as sRGB bytes, decoded by a cubic fit of the sRGB curve (within 0.002: a vertex
// shader runs once or four times a primitive, and pow is slow on a CPU). They are composited
// premultiplied "over" in linear light into an RGBA32F texture (SRGB8_ALPHA8 where floats cannot be
// blended: the GPU blends it in linear light too), which a last pass encodes to sRGB for the canvas (x^(1/2.4) through
// three square roots, Taylor's fit: within 0.0005, a seventh of an 8-bit step).

// The outputs the stroke and dot vertex shaders share with the fragment shader, and the sRGB →
// linear conversion (premultiplied) of their colours.
const kStrokeOutputs = `flat out vec4 vSeg;
flat out vec4 vC0;
flat out vec4 vC1;
flat out vec2 vShape;
flat out int vKind;
out vec4 vColor;
vec4 color(vec4 s) {
  vec3 c = s.rgb;
  vec3 l = c * (c * (c * 0.305306011 + 0.682171111) + 0.012522878);
  return vec4(l * s.a, s.a);
}`;

const kStrokeVS = `#version 300 es
precision highp float;
uniform vec2 uSize;
uniform float uReach;
in vec2 aA;
in vec2 aB;
in vec4 aC0;
in vec4 aC1;
in vec2 aShape;
${kStrokeOutputs}
void main() {
  int corner = gl_VertexID & 3;
  vSeg = vec4(aA, aB);
  vColor = vec4(0.0);
  vec2 pos;
  if (aShape.x < 0.0) {
    vKind = 1;
    pos = aA;
    vColor = color(aC0);
  } else {
    vKind = aShape.y > 0.0 ? 2 : 0;
    float r = aShape.x + aShape.y + uReach;
    vec2 d = aB - aA;
    float len = length(d);
    vec2 u = len > 1e-6 ? d / len : vec2(1.0, 0.0);
    vec2 v = vec2(-u.y, u.x);
    bool far = corner == 1 || corner == 2;
    float side = corner >= 2 ? 1.0 : -1.0;
    pos = (far ? aB + r * u : aA - r * u) + side * r * v;
    vC0 = color(aC0);
    vC1 = color(aC1);
    vShape = aShape;
  }
  gl_Position = vec4(2.0 * pos.x / uSize.x - 1.0, 1.0 - 2.0 * pos.y / uSize.y, 0.0, 1.0);
}`;

// A dot as one point, with the stroke shader's outputs (a = b, so the fragment shader is shared).
const kDotVS = `#version 300 es
precision highp float;
uniform vec2 uSize;
uniform float uReach;
in vec2 aA;
in vec4 aC0;
in float aH;
${kStrokeOutputs}
void main() {
  vSeg = vec4(aA, aA);
  vC0 = color(aC0);
  vC1 = vC0;
  vShape = vec2(aH, 0.0);
  vKind = 0;
  vColor = vec4(0.0);
  gl_PointSize = 2.0 * (aH + uReach);
  gl_Position = vec4(2.0 * aA.x / uSize.x - 1.0, 1.0 - 2.0 * aA.y / uSize.y, 0.0, 1.0);
}`;

const kStrokeFS = `#version 300 es
precision highp float;
uniform vec2 uSize;
uniform int uQuality;
flat in vec4 vSeg;
flat in vec4 vC0;
flat in vec4 vC1;
flat in vec2 vShape;
flat in int vKind;
in vec4 vColor;
out vec4 outColor;
float cdf(float s) {
  if (uQuality == 1) return clamp(s + 0.5, 0.0, 1.0);
  if (uQuality == 2) {
    if (s <= -1.0) return 0.0;
    if (s <= 0.0) return 0.5 * (s + 1.0) * (s + 1.0);
    if (s <= 1.0) return 1.0 - 0.5 * (1.0 - s) * (1.0 - s);
    return 1.0;
  }
  float x = s * 1.41421356;
  float t = 1.0 / (1.0 + 0.3275911 * abs(x));
  float y = 1.0 - ((((1.061405429 * t - 1.453152027) * t + 1.421413741) * t - 0.284496736) * t + 0.254829592) * t * exp(-x * x);
  return 0.5 * (1.0 + sign(x) * y);
}
float coverage(float d, float h) {
  if (uQuality == 0) return d <= max(h, 0.5) ? 1.0 : 0.0;
  if (uQuality == 3 && d >= h + 1.5) return 0.0;
  return cdf(d + h) - cdf(d - h);
}
void main() {
  if (vKind == 1) {
    outColor = vColor;
    return;
  }
  vec2 q = vec2(gl_FragCoord.x, uSize.y - gl_FragCoord.y);
  vec2 a = vSeg.xy, ab = vSeg.zw - vSeg.xy;
  float l2 = dot(ab, ab);
  float t = l2 > 0.0 ? clamp(dot(q - a, ab) / l2, 0.0, 1.0) : 0.0;
  float d = length(q - a - t * ab);
  if (vKind == 2) d = abs(d - vShape.y);
  float c = coverage(d, vShape.x);
  if (c <= 0.0) discard;
  outColor = mix(vC0, vC1, t) * c;
}`;

const kResolveVS = `#version 300 es
void main() {
  vec2 p = vec2(float((gl_VertexID & 1) * 4 - 1), float((gl_VertexID & 2) * 2 - 1));
  gl_Position = vec4(p, 0.0, 1.0);
}`;

const kResolveFS = `#version 300 es
precision highp float;
uniform sampler2D uImage;
out vec4 outColor;
void main() {
  vec4 c = texelFetch(uImage, ivec2(gl_FragCoord.xy), 0);
  vec3 l = c.a > 0.0 ? clamp(c.rgb / c.a, 0.0, 1.0) : vec3(0.0);
  vec3 s1 = sqrt(l), s2 = sqrt(s1), s3 = sqrt(s2);
  vec3 e = mix(12.92 * l, 0.585122381 * s1 + 0.783140355 * s2 - 0.368262736 * s3, step(0.0031308, l));
  outColor = vec4(e * c.a, c.a);
}`;

const kFilterRadius = [0, 0.5, 1, 1.5];
const kMaxRuns = 64;
// Indices of the quads: primitive k is vertices 4k … 4k+3 as two triangles (0 1 2, 0 2 3); a
// triangle primitive repeats its third corner as the fourth, so its second triangle is empty.

class GlRenderer {
  constructor(canvas, image) {
    const opaque = image.background_alpha >= 1;
    const gl = canvas.getContext("webgl2", { alpha: !opaque, premultipliedAlpha: true, antialias: false, preserveDrawingBuffer: false });
    if (!gl) throw new Error("this browser has no WebGL2");
    this.gl = gl;
    this.W = image.width;
    this.H = image.height;
    this.quality = Math.min(3, Math.max(0, image.antialias));
    const bg = image.background, ba = Math.min(1, Math.max(0, image.background_alpha));
    this.clear = [bg[0] * ba, bg[1] * ba, bg[2] * ba, ba];
    this.strokes = this.program(kStrokeVS, kStrokeFS);
    this.dotProgram = this.program(kDotVS, kStrokeFS);
    this.maxPoint = gl.getParameter(gl.ALIASED_POINT_SIZE_RANGE)[1];
    this.resolve = this.program(kResolveVS, kResolveFS);
    this.vao = gl.createVertexArray();
    this.vertices = gl.createBuffer();
    this.resolveVao = gl.createVertexArray();
    gl.bindVertexArray(this.vao);
    gl.bindBuffer(gl.ARRAY_BUFFER, this.vertices);
    const p = this.strokes.p;
    for (const [name, size, type, norm, offset] of [["aA", 2, gl.FLOAT, false, 0], ["aB", 2, gl.FLOAT, false, 8], ["aC0", 4, gl.UNSIGNED_BYTE, true, 16], ["aC1", 4, gl.UNSIGNED_BYTE, true, 20], ["aShape", 2, gl.FLOAT, false, 24]]) {
      const loc = gl.getAttribLocation(p, name);
      gl.enableVertexAttribArray(loc);
      gl.vertexAttribPointer(loc, size, type, norm, 32, offset);
    }
    this.dotVao = gl.createVertexArray();
    this.dotVertices = gl.createBuffer();
    gl.bindVertexArray(this.dotVao);
    gl.bindBuffer(gl.ARRAY_BUFFER, this.dotVertices);
    for (const [name, size, type, norm, offset] of [["aA", 2, gl.FLOAT, false, 0], ["aC0", 4, gl.UNSIGNED_BYTE, true, 8], ["aH", 1, gl.FLOAT, false, 12]]) {
      const loc = gl.getAttribLocation(this.dotProgram.p, name);
      gl.enableVertexAttribArray(loc);
      gl.vertexAttribPointer(loc, size, type, norm, 16, offset);
    }
    this.indices = gl.createBuffer();
    this.indexCapacity = 0;
    this.target = null;
    this.fbo = gl.createFramebuffer();
    this.targetFormat = this.linearTarget();
    this.pixel = new Uint8Array(4);
  }

  // The texture the primitives are composited into: RGBA32F (linear light at full precision, and
  // blended by SwiftShader about as fast as RGBA8, where SRGB8_ALPHA8 takes 1.6× as long) when
  // the browser can render to and blend floats, else SRGB8_ALPHA8. Returns the format's name.
  linearTarget() {
    const gl = this.gl;
    const float = gl.getExtension("EXT_color_buffer_float") && gl.getExtension("EXT_float_blend");
    for (const format of float ? ["RGBA32F", "SRGB8_ALPHA8"] : ["SRGB8_ALPHA8"]) {
      if (this.target) gl.deleteTexture(this.target);
      this.target = gl.createTexture();
      gl.bindTexture(gl.TEXTURE_2D, this.target);
      gl.texStorage2D(gl.TEXTURE_2D, 1, gl[format], this.W, this.H);
      // Floats are not filterable: a filtering texture would be incomplete, and read as black.
      gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST);
      gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.NEAREST);
      gl.bindFramebuffer(gl.FRAMEBUFFER, this.fbo);
      gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, this.target, 0);
      if (gl.checkFramebufferStatus(gl.FRAMEBUFFER) === gl.FRAMEBUFFER_COMPLETE) return format;
    }
    throw new Error("WebGL2: the linear frame buffer is incomplete");
    this.pixel = new Uint8Array(4);
  }

  program(vs, fs) {
    const gl = this.gl;
    const p = gl.createProgram();
    for (const [type, src] of [[gl.VERTEX_SHADER, vs], [gl.FRAGMENT_SHADER, fs]]) {
      const s = gl.createShader(type);
      gl.shaderSource(s, src);
      gl.compileShader(s);
      if (!gl.getShaderParameter(s, gl.COMPILE_STATUS)) throw new Error("shader: " + gl.getShaderInfoLog(s));
      gl.attachShader(p, s);
    }
    gl.linkProgram(p);
    if (!gl.getProgramParameter(p, gl.LINK_STATUS)) throw new Error("program: " + gl.getProgramInfoLog(p));
    const u = {};
    const count = gl.getProgramParameter(p, gl.ACTIVE_UNIFORMS);
    for (let i = 0; i < count; i++) {
      const name = gl.getActiveUniform(p, i).name;
      u[name] = gl.getUniformLocation(p, name);
    }
    return { p, u };
  }

  // Whether primitive o (word offset) of `buffer` is drawn as a GL point: a stroke with a = b
  // whose square fits the implementation's point sizes.
  isDot(u, f, o) {
    if (u[o + 10] !== 0 || f[o] !== f[o + 2] || f[o + 1] !== f[o + 3]) return false;
    const side = 2 * (f[o + 9] + kFilterRadius[this.quality]);
    return side >= 1 && side <= this.maxPoint;
  }

  // The draw list as runs [dots?, first, count] (first in the dots' or the quads' own numbering),
  // at most kMaxRuns of them, or one run of quads.
  runs(buffer) {
    const n = buffer.count, u = buffer.u, f = buffer.f;
    const runs = [], counts = [0, 0];
    this.dot = this.dot && this.dot.length >= n ? this.dot : new Uint8Array(Math.max(n, 1024));
    for (let k = 0; k < n; k++) {
      const d = this.isDot(u, f, k * kPrimWords) ? 1 : 0;
      this.dot[k] = d;
      const last = runs[runs.length - 1];
      if (last && last[0] === d) last[2]++;
      else runs.push([d, counts[d], 1]);
      counts[d]++;
      if (runs.length > kMaxRuns) {
        this.dot.fill(0, 0, n);
        return [[0, 0, n]];
      }
    }
    return runs;
  }

  // The quads as vertices, 4 a primitive, 8 words each (aA, aB, aC0, aC1, aShape): a stroke or
  // ring repeats its words in its 4 vertices; a triangle's vertices hold their own corner and
  // colour (aShape.x = −1), the fourth repeating the third. The dots as one vertex of 4 words
  // each (aA, aC0, aH).
  upload(buffer) {
    const gl = this.gl, n = buffer.count;
    const runs = this.runs(buffer);
    if (!this.vf || this.vf.length < 32 * n) {
      this.vu = new Uint32Array(32 * Math.max(n, 2 * (this.vf ? this.vf.length / 32 : 0), 1024));
      this.vf = new Float32Array(this.vu.buffer);
      this.du = new Uint32Array(this.vu.length / 8);
    }
    const u = buffer.u, f = buffer.f, vu = this.vu, vf = this.vf, du = this.du, dot = this.dot;
    let quads = 0, dots = 0;
    for (let k = 0; k < n; k++) {
      const o = k * kPrimWords;
      if (dot[k]) {
        const w = 4 * dots++;
        du[w] = u[o]; du[w + 1] = u[o + 1]; du[w + 2] = u[o + 6]; du[w + 3] = u[o + 9];
        continue;
      }
      const w = 32 * quads++;
      if (u[o + 10] === 1) {
        for (let c = 0; c < 4; c++) {
          const q = w + 8 * c, p = Math.min(c, 2);
          vf[q] = f[o + 2 * p];
          vf[q + 1] = f[o + 2 * p + 1];
          vu[q + 4] = u[o + 6 + p];
          vf[q + 6] = -1;
          vf[q + 7] = 0;
        }
        continue;
      }
      vu[w] = u[o]; vu[w + 1] = u[o + 1]; vu[w + 2] = u[o + 2]; vu[w + 3] = u[o + 3];
      vu[w + 4] = u[o + 6]; vu[w + 5] = u[o + 7];
      vf[w + 6] = f[o + 9];
      vf[w + 7] = u[o + 10] === 2 ? f[o + 11] : 0;
      vu.copyWithin(w + 8, w, w + 8);
      vu.copyWithin(w + 16, w, w + 16);
    }
    if (quads > 0) {
      gl.bindBuffer(gl.ARRAY_BUFFER, this.vertices);
      gl.bufferData(gl.ARRAY_BUFFER, vu.subarray(0, 32 * quads), gl.STREAM_DRAW);
      gl.bindVertexArray(this.vao);
      this.quadIndices(quads);
    }
    if (dots > 0) {
      gl.bindBuffer(gl.ARRAY_BUFFER, this.dotVertices);
      gl.bufferData(gl.ARRAY_BUFFER, du.subarray(0, 4 * dots), gl.STREAM_DRAW);
    }
    return runs;
  }

  draw(buffer) {
    const gl = this.gl;
    const runs = this.upload(buffer);
    gl.bindFramebuffer(gl.FRAMEBUFFER, this.fbo);
    gl.viewport(0, 0, this.W, this.H);
    gl.clearColor(...this.clear);
    gl.clear(gl.COLOR_BUFFER_BIT);
    gl.enable(gl.BLEND);
    gl.blendFunc(gl.ONE, gl.ONE_MINUS_SRC_ALPHA);
    for (const s of [this.strokes, this.dotProgram]) {
      gl.useProgram(s.p);
      gl.uniform2f(s.u.uSize, this.W, this.H);
      gl.uniform1f(s.u.uReach, kFilterRadius[this.quality]);
      gl.uniform1i(s.u.uQuality, this.quality);
    }
    let bound = -1;
    for (const [dots, first, count] of buffer.count > 0 ? runs : []) {
      if (dots !== bound) {
        gl.useProgram(dots ? this.dotProgram.p : this.strokes.p);
        gl.bindVertexArray(dots ? this.dotVao : this.vao);
        bound = dots;
      }
      if (dots) gl.drawArrays(gl.POINTS, first, count);
      else gl.drawElements(gl.TRIANGLES, 6 * count, gl.UNSIGNED_INT, 24 * first);
    }
    gl.disable(gl.BLEND);
    gl.bindFramebuffer(gl.FRAMEBUFFER, null);
    gl.viewport(0, 0, this.W, this.H);
    gl.bindVertexArray(this.resolveVao);
    gl.useProgram(this.resolve.p);
    gl.bindTexture(gl.TEXTURE_2D, this.target);
    gl.uniform1i(this.resolve.u.uImage, 0);
    gl.drawArrays(gl.TRIANGLES, 0, 3);
  }

  // The index buffer for at least `count` quads (bound to the vertex array).
  quadIndices(count) {
    const gl = this.gl;
    gl.bindBuffer(gl.ELEMENT_ARRAY_BUFFER, this.indices);
    if (count <= this.indexCapacity) return;
    this.indexCapacity = Math.max(count, 2 * this.indexCapacity, 1024);
    const q = new Uint32Array(6 * this.indexCapacity);
    for (let k = 0; k < this.indexCapacity; k++) q.set([4 * k, 4 * k + 1, 4 * k + 2, 4 * k, 4 * k + 2, 4 * k + 3], 6 * k);
    gl.bufferData(gl.ELEMENT_ARRAY_BUFFER, q, gl.STATIC_DRAW);
  }

  // Waits for the GPU: a one-pixel read of the finished picture.
  sync() {
    const gl = this.gl;
    gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, this.pixel);
  }
}
