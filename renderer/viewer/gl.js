// gl.js: the primitives of drawlist.js drawn with WebGL2, as the renderer's rasteriser draws them.
//
// One draw of plain triangles (no instancing: SwiftShader runs instanced draws 10-20× slower):
// primitive k is vertices 6k … 6k+5, and the vertex shader reads its 12 words from an RGBA32UI
// texture (3 texels, 1024 primitives a row). A stroke is the capsule of raster/line_rasterizer.h:
// a quad around the segment grown by the reach, whose fragments take the distance d from the
// pixel centre to the segment and the coverage profile of raster/coverage_profile.h (quality
// 0 aliased, 1 box, 2 tent, 3 Gaussian σ = ½: c(d) = F(d + h) − F(d − h), F the filter's
// integral), the colour interpolated between the ends. A triangle is filled, not anti-aliased.
// Colours are composited premultiplied "over" in linear light into an SRGB8_ALPHA8 texture (the
// GPU blends in linear light), which a last pass encodes to sRGB for the canvas.

const kStrokeVS = `#version 300 es
precision highp float;
precision highp int;
precision highp usampler2D;
uniform usampler2D uPrims;
uniform vec2 uSize;
uniform float uReach;
flat out vec4 vSeg;
flat out vec4 vC0;
flat out vec4 vC1;
flat out vec2 vShape;
flat out int vKind;
out vec4 vColor;
vec4 color(uint c) {
  vec4 s = vec4(float(c & 255u), float((c >> 8) & 255u), float((c >> 16) & 255u), float(c >> 24)) / 255.0;
  vec3 l = mix(s.rgb / 12.92, pow((s.rgb + 0.055) / 1.055, vec3(2.4)), step(0.04045, s.rgb));
  return vec4(l * s.a, s.a);
}
void main() {
  int prim = gl_VertexID / 6;
  int corner = gl_VertexID - 6 * prim;
  ivec2 at = ivec2(3 * (prim % 1024), prim / 1024);
  uvec4 t0 = texelFetch(uPrims, at, 0);
  uvec4 t1 = texelFetch(uPrims, at + ivec2(1, 0), 0);
  uvec4 t2 = texelFetch(uPrims, at + ivec2(2, 0), 0);
  vec2 a = uintBitsToFloat(t0.xy), b = uintBitsToFloat(t0.zw);
  vKind = int(t2.z);
  vSeg = vec4(a, b);
  vColor = vec4(0.0);
  vec2 pos;
  if (vKind == 1) {
    pos = corner == 1 ? b : corner == 2 ? uintBitsToFloat(t1.xy) : a;
    vColor = color(corner == 1 ? t1.w : corner == 2 ? t2.x : t1.z);
  } else {
    float h = uintBitsToFloat(t2.y);
    float ring = uintBitsToFloat(t2.w);
    float r = (vKind == 2 ? ring + h : h) + uReach + 0.5;
    vec2 d = b - a;
    float len = length(d);
    vec2 u = len > 1e-6 ? d / len : vec2(1.0, 0.0);
    vec2 v = vec2(-u.y, u.x);
    bool far = corner == 1 || corner == 2 || corner == 4;
    float side = (corner == 2 || corner == 4 || corner == 5) ? 1.0 : -1.0;
    pos = (far ? b + r * u : a - r * u) + side * r * v;
    vC0 = color(t1.z);
    vC1 = color(t1.w);
    vShape = vec2(h, ring);
  }
  gl_Position = vec4(2.0 * pos.x / uSize.x - 1.0, 1.0 - 2.0 * pos.y / uSize.y, 0.0, 1.0);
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
  vec3 e = mix(12.92 * l, 1.055 * pow(l, vec3(1.0 / 2.4)) - 0.055, step(0.0031308, l));
  outColor = vec4(e * c.a, c.a);
}`;

const kFilterRadius = [0, 0.5, 1, 1.5];
const kPerRow = 1024;

class GlRenderer {
  constructor(canvas, image) {
    const gl = canvas.getContext("webgl2", { alpha: true, premultipliedAlpha: true, antialias: false, preserveDrawingBuffer: true });
    if (!gl) throw new Error("this browser has no WebGL2");
    this.gl = gl;
    this.W = image.width;
    this.H = image.height;
    this.quality = Math.min(3, Math.max(0, image.antialias));
    const bg = image.background, ba = Math.min(1, Math.max(0, image.background_alpha));
    this.clear = [bg[0] * ba, bg[1] * ba, bg[2] * ba, ba];
    this.strokes = this.program(kStrokeVS, kStrokeFS);
    this.resolve = this.program(kResolveVS, kResolveFS);
    this.vao = gl.createVertexArray();
    this.target = gl.createTexture();
    gl.bindTexture(gl.TEXTURE_2D, this.target);
    gl.texStorage2D(gl.TEXTURE_2D, 1, gl.SRGB8_ALPHA8, this.W, this.H);
    this.fbo = gl.createFramebuffer();
    gl.bindFramebuffer(gl.FRAMEBUFFER, this.fbo);
    gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, this.target, 0);
    if (gl.checkFramebufferStatus(gl.FRAMEBUFFER) !== gl.FRAMEBUFFER_COMPLETE) throw new Error("WebGL2: the sRGB frame buffer is incomplete");
    this.prims = gl.createTexture();
    this.rows = 0;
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

  upload(buffer) {
    const gl = this.gl;
    const rows = Math.max(1, Math.ceil(buffer.count / kPerRow));
    gl.activeTexture(gl.TEXTURE0);
    gl.bindTexture(gl.TEXTURE_2D, this.prims);
    if (rows > this.rows) {
      this.rows = Math.max(rows, 2 * this.rows);
      gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA32UI, 3 * kPerRow, this.rows, 0, gl.RGBA_INTEGER, gl.UNSIGNED_INT, null);
      gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST);
      gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.NEAREST);
    }
    const need = rows * kPerRow * kPrimWords;
    if (buffer.u.length < need) buffer.grow(rows * kPerRow);
    gl.texSubImage2D(gl.TEXTURE_2D, 0, 0, 0, 3 * kPerRow, rows, gl.RGBA_INTEGER, gl.UNSIGNED_INT, buffer.u.subarray(0, need));
  }

  draw(buffer) {
    const gl = this.gl;
    this.upload(buffer);
    gl.bindFramebuffer(gl.FRAMEBUFFER, this.fbo);
    gl.viewport(0, 0, this.W, this.H);
    gl.clearColor(...this.clear);
    gl.clear(gl.COLOR_BUFFER_BIT);
    gl.enable(gl.BLEND);
    gl.blendFunc(gl.ONE, gl.ONE_MINUS_SRC_ALPHA);
    gl.bindVertexArray(this.vao);
    const s = this.strokes;
    gl.useProgram(s.p);
    gl.uniform1i(s.u.uPrims, 0);
    gl.uniform2f(s.u.uSize, this.W, this.H);
    gl.uniform1f(s.u.uReach, kFilterRadius[this.quality]);
    gl.uniform1i(s.u.uQuality, this.quality);
    if (buffer.count > 0) gl.drawArrays(gl.TRIANGLES, 0, 6 * buffer.count);
    gl.disable(gl.BLEND);
    gl.bindFramebuffer(gl.FRAMEBUFFER, null);
    gl.viewport(0, 0, this.W, this.H);
    gl.useProgram(this.resolve.p);
    gl.activeTexture(gl.TEXTURE1);
    gl.bindTexture(gl.TEXTURE_2D, this.target);
    gl.uniform1i(this.resolve.u.uImage, 1);
    gl.drawArrays(gl.TRIANGLES, 0, 3);
    gl.activeTexture(gl.TEXTURE0);
  }

  // Waits for the GPU: a one-pixel read of the finished picture.
  sync() {
    const gl = this.gl;
    gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, this.pixel);
  }
}
