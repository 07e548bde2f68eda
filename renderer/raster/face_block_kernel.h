#pragma once
// The kernel of FaceKBuffer (face_k_buffer.h): one block of at most 8 × 8 pixels, its faces
// handed over far to near by their depth at the block's centre, every row's eight pixels in the
// lanes of one vector, each lane a pixel's k-buffer of kSlots fragments and the composite of the
// fragments folded so far. Per lane, in registers, for the whole list of the block's faces:
//
//   F: the folded fragments' composite, P (premultiplied RGBA, "over" far to near) and
//      T = Π(1 − α), and the keys of its nearest and farthest, f_near ≤ f_far (empty: +∞, −∞);
//   K: the kSlots nearest fragments not yet folded, sorted near to far, every one nearer than
//      f_near (empty slots: key +∞, colour and α 0).
//
// A new fragment x of key d (a face's depth at the pixel):
//   d > f_far (F not empty)    → folded in behind:       P ← P + T·x, T ← T·(1 − α);
//   f_near ≤ d ≤ f_far         → out of order: the lane is marked (the A-buffer draws the pixel);
//   d < f_near                 → inserted into K by a compare-and-swap chain; the farthest of
//                                K ∪ {x}, nearer than f_near, is folded in front:
//                                P ← x' + (1 − α')·P, T ← (1 − α')·T.
// An equal key in K marks the lane as well (the A-buffer orders ties by the faces' order). So F
// is always its fragments composited in depth order, every fragment of K is nearer than all of
// F, and at the end of the list K folded in front (far to near) gives an unmarked pixel exactly
// the A-buffer's order: its colour P + C₀·T (C₀ the pixel before). A fragment displaced by at
// most kSlots places from the faces' order costs nothing; so do any fragments farther than all
// before them. The strokes' fragments at a pixel (edges and dots among the faces, with their
// A-buffer keys: depth less a bias) go in first, by the same rule; the depth plane gets the
// nearest depth of all.
//
// Each fragment is the A-buffer's (face_sample: the same α, colour, shade and depth, from the
// same expressions), its coverage the product of the sides' factors (face_rasterizer.h), or 1 for
// a face that covers the whole block by more than ½ px on every side. Float error against the
// A-buffer, per channel, n fragments at a pixel, u = 2⁻²⁴, first order: each fold rounds 1 − α,
// two products and sums per channel (4u, damped by the factors after it), the A-buffer's "over"
// three times a fragment, and the last composite twice: within (7n + 2)·u together.
//
// The kernel is written once over GCC's vector extensions; raster_kernels.cpp compiles it for the
// baseline (two SSE2 halves a vector) and raster_kernels_avx2.cpp for AVX2, the same operations
// in the same order without FMA: both tables give the same bits. `Isa` is a type local to each
// file, so the two instantiations never share a symbol.

#include <ndrender/raster/face_rasterizer.h>
#include <ndrender/raster/fragment_buffer.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>

namespace ndr {

// One block for the kernel.
struct FaceBlock {
  const PreparedFace* faces;
  const FaceSide* sides;
  const std::uint32_t* entries;  // face index and flags (below), far to near at the centre
  std::size_t count;
  int x0, y0, width, height;  // the block's pixels; width and height ≤ 8
  float* pixels;              // the framebuffer at (x0, y0)
  std::size_t pixel_stride;   // floats from one row to the next
  float* depth;               // the depth plane at (x0, y0), or null
  std::size_t depth_stride;
  std::uint8_t* marks;  // at (x0, y0): nonzero pixels are the A-buffer's (the kernel adds its own)
  std::size_t mark_stride;
  // The strokes' fragments, per pixel from (x0, y0): those of pixel (x0 + i, y0 + r) are
  // strokes[stroke_start[r·stroke_stride + i] … stroke_start[r·stroke_stride + i + 1]); null:
  // none.
  const Fragment* strokes;
  const std::uint32_t* stroke_start;
  std::size_t stroke_stride;
};

// The slots of each pixel's k-buffer: more where strokes take some of them (an edge lies where
// the faces beside it meet, at nearly one depth, and they arrive in either order there) or where
// the faces are many (deep crossing faces, as the 8-cube's, are displaced from the block's order
// by more places the more they are; every slot costs in every lane, but less than the A-buffer
// for the pixels it keeps).
inline constexpr int kFaceBlockSlots = 2, kFaceBlockDeepSlots = 4;
inline constexpr int kFaceBlockDeeperSlots = 8, kFaceBlockDeepestSlots = 16;
// Faces in a block beyond which it takes 4, 8, 16 slots.
inline constexpr std::size_t kFaceBlockDeep = 24, kFaceBlockDeeper = 48, kFaceBlockDeepest = 96;

// An entry is a face's index and three flags: its face covers every pixel of the block by more
// than ½ px on every side (coverage 1); its colour and shade are constant (no fading or hue depth
// cue, no shade plane); and its depth is, at every pixel of the block, less than the depth of
// every face before it in the list (its keys are nearer than every key the faces' fragments
// before it, and of every stroke's fragment in the block, can have there, rounding included), so
// that each of its fragments enters K in front with no comparison: the insertion's result when
// every compare is known, bit for bit.
inline constexpr std::uint32_t kFaceBlockInterior = 0x80000000u;
inline constexpr std::uint32_t kFaceBlockConstant = 0x40000000u;
inline constexpr std::uint32_t kFaceBlockNearest = 0x20000000u;
inline constexpr std::uint32_t kFaceBlockIndex = 0x1fffffffu;

namespace face_block {

// The vectors never cross a call (every function here is inlined into the kernel): GCC's note that
// passing them by value would differ between the baseline and AVX ABIs does not apply.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wpsabi"

typedef float Floats __attribute__((vector_size(32)));
typedef std::int32_t Ints __attribute__((vector_size(32)));

struct Slot {
  Floats key, r, g, b, a;
};

template <class Isa>
[[gnu::always_inline]] inline Floats clamp01(Floats v) {
  const Floats zero = {}, one = zero + 1.0f;
  v = v > zero ? v : zero;
  return v < one ? v : one;
}

template <class Isa>
[[gnu::always_inline]] inline Floats select(Ints mask, Floats a, Floats b) {
  return mask ? a : b;
}

// Swaps x into the slot where x is nearer (the nearer stays in the slot).
template <class Isa>
[[gnu::always_inline]] inline void exchange(Slot& slot, Slot& x, Ints& marked) {
  const Floats inf = Floats{} + std::numeric_limits<float>::infinity();
  marked |= (x.key == slot.key) & (x.key < inf);
  const Ints nearer = x.key < slot.key;
  const Slot old = slot;
  slot.key = select<Isa>(nearer, x.key, old.key);
  slot.r = select<Isa>(nearer, x.r, old.r);
  slot.g = select<Isa>(nearer, x.g, old.g);
  slot.b = select<Isa>(nearer, x.b, old.b);
  slot.a = select<Isa>(nearer, x.a, old.a);
  x.key = select<Isa>(nearer, old.key, x.key);
  x.r = select<Isa>(nearer, old.r, x.r);
  x.g = select<Isa>(nearer, old.g, x.g);
  x.b = select<Isa>(nearer, old.b, x.b);
  x.a = select<Isa>(nearer, old.a, x.a);
}

// The faces' colours, for one entry: face_sample's expressions lane by lane, or for a face whose
// colour and shade are constant (kFaceBlockConstant) the same values with the constant terms
// folded: cn + t·0 = cn and clamp(s₀ + 0·x + 0·y) = clamp(s₀), bit for bit.
template <class Isa>
[[gnu::always_inline]] inline void face_colour(const PreparedFace& f, std::uint32_t entry,
                                               Floats cx, float cy, Floats coverage, Slot& x) {
  const Rgba& cn = f.near_color;
  if (entry & kFaceBlockConstant) {
    const float shade = std::min(std::max(f.s0, 0.0f), 1.0f);
    x.r = cn.r * coverage * shade;
    x.g = cn.g * coverage * shade;
    x.b = cn.b * coverage * shade;
    x.a = cn.a * coverage;
    return;
  }
  const Rgba& cf = f.far_color;
  const Floats tf = clamp01<Isa>(f.f0 + f.fdx * cx + f.fdy * cy);
  const Floats shade = clamp01<Isa>(f.s0 + f.sdx * cx + f.sdy * cy);
  x.r = (cn.r + tf * (cf.r - cn.r)) * coverage * shade;
  x.g = (cn.g + tf * (cf.g - cn.g)) * coverage * shade;
  x.b = (cn.b + tf * (cf.b - cn.b)) * coverage * shade;
  x.a = (cn.a + tf * (cf.a - cn.a)) * coverage;
}

// Whether any lane of the mask is set.
template <class Isa>
[[gnu::always_inline]] inline bool any(Ints mask) {
  std::uint64_t w[4];
  __builtin_memcpy(w, &mask, sizeof w);
  return (w[0] | w[1] | w[2] | w[3]) != 0;
}

// Whether every lane of the mask is set.
template <class Isa>
[[gnu::always_inline]] inline bool all(Ints mask) {
  std::uint64_t w[4];
  __builtin_memcpy(w, &mask, sizeof w);
  return (w[0] & w[1] & w[2] & w[3]) == ~std::uint64_t{0};
}

// One row's k-buffers and folded composites, eight pixels.
template <int kSlots>
struct RowState {
  Floats pr, pg, pb, t;  // P's colour and T; P's alpha is 1 − T (as "over" gives it, in rounding)
  Floats f_near, f_far, nearest;  // `nearest`: the nearest depth (not key) of every fragment
  Ints marked;
  Slot kept[kSlots];
};

// One fragment per lane (`valid` lanes), as the header says.
template <class Isa, int kSlots>
[[gnu::always_inline]] inline void insert(RowState<kSlots>& st, Slot x, Ints valid, Floats depth) {
  const Floats zero = {}, one = zero + 1.0f;
  const Floats infs = zero + std::numeric_limits<float>::infinity();
  x.key = select<Isa>(valid, x.key, infs);
  st.nearest = (valid & (depth < st.nearest)) ? depth : st.nearest;
  // Behind every folded fragment: folded in behind; inside their range: marked.
  st.marked |= valid & (x.key >= st.f_near) & (x.key <= st.f_far);
  const Ints behind = valid & (x.key > st.f_far) & (x.key > st.f_near);
  if (any<Isa>(behind)) {
    const Floats back = select<Isa>(behind, st.t, zero);
    st.pr += back * x.r;
    st.pg += back * x.g;
    st.pb += back * x.b;
    st.t *= select<Isa>(behind, one - x.a, one);
    st.f_far = select<Isa>(behind, x.key, st.f_far);
  }
  // Nearer than every folded fragment: into K, and the farthest of K and x folded in front.
  const Ints into = x.key < st.f_near;
  x.key = select<Isa>(into, x.key, infs);
  x.r = select<Isa>(into, x.r, zero);
  x.g = select<Isa>(into, x.g, zero);
  x.b = select<Isa>(into, x.b, zero);
  x.a = select<Isa>(into, x.a, zero);
  for (Slot& s : st.kept) exchange<Isa>(s, x, st.marked);
  const Floats keep = one - x.a;  // 1 for an empty x: the fold leaves P and T as they were
  st.pr = x.r + keep * st.pr;
  st.pg = x.g + keep * st.pg;
  st.pb = x.b + keep * st.pb;
  st.t = keep * st.t;
  st.f_far = select<Isa>((x.key < infs) & (st.f_far == -infs), x.key, st.f_far);
  st.f_near = x.key < st.f_near ? x.key : st.f_near;
}

// One fragment per lane (`valid` lanes) nearer than every fragment of the lane so far (an entry
// flagged kFaceBlockNearest): what insert() does when every comparison is known. x goes in front
// of K, K's farthest is folded in front of F; no mark is possible (no key is equal to x's).
template <class Isa, int kSlots>
[[gnu::always_inline]] inline void insert_nearest(RowState<kSlots>& st, const Slot& x, Ints valid,
                                                  Floats depth) {
  const Floats zero = {}, one = zero + 1.0f;
  const Floats infs = zero + std::numeric_limits<float>::infinity();
  st.nearest = (valid & (depth < st.nearest)) ? depth : st.nearest;
  Slot out = st.kept[kSlots - 1];
  if (all<Isa>(valid)) {
    for (int s = kSlots - 1; s > 0; --s) st.kept[s] = st.kept[s - 1];
    st.kept[0] = x;
  } else {
    out.key = select<Isa>(valid, out.key, infs);
    out.r = select<Isa>(valid, out.r, zero);
    out.g = select<Isa>(valid, out.g, zero);
    out.b = select<Isa>(valid, out.b, zero);
    out.a = select<Isa>(valid, out.a, zero);
    for (int s = kSlots - 1; s >= 0; --s) {
      const Slot& from = s > 0 ? st.kept[s - 1] : x;
      Slot& to = st.kept[s];
      to.key = select<Isa>(valid, from.key, to.key);
      to.r = select<Isa>(valid, from.r, to.r);
      to.g = select<Isa>(valid, from.g, to.g);
      to.b = select<Isa>(valid, from.b, to.b);
      to.a = select<Isa>(valid, from.a, to.a);
    }
  }
  const Floats keep = one - out.a;  // 1 for an empty slot: P and T stay as they were
  st.pr = out.r + keep * st.pr;
  st.pg = out.g + keep * st.pg;
  st.pb = out.b + keep * st.pb;
  st.t = keep * st.t;
  st.f_far = select<Isa>((out.key < infs) & (st.f_far == -infs), out.key, st.f_far);
  st.f_near = out.key < st.f_near ? out.key : st.f_near;
}

// The strokes' fragments of the row's pixels (the A-buffer's: colour × coverage, key, depth),
// one lane at a time, before the faces.
template <class Isa, int kSlots>
[[gnu::always_inline]] inline void insert_strokes(const FaceBlock& b, int row,
                                                  RowState<kSlots>& st) {
  const std::uint32_t* start = b.stroke_start + static_cast<std::size_t>(row) * b.stroke_stride;
  const Floats zero = {};
  for (int i = 0; i < b.width; ++i) {
    for (std::uint32_t k = start[i]; k < start[i + 1]; ++k) {
      const Fragment& f = b.strokes[k];
      Ints lane = {};
      lane[i] = -1;
      Slot x{zero + f.key, zero + f.r, zero + f.g, zero + f.b, zero + f.a};
      insert<Isa, kSlots>(st, x, lane, zero + f.depth);
    }
  }
}

// One row of the block: returns the lanes marked (nonzero), the pixels of the others written.
template <class Isa, int kSlots>
[[gnu::always_inline]] inline Ints block_row(const FaceBlock& b, int row, Ints marked) {
  const float inf = std::numeric_limits<float>::infinity();
  const Floats zero = {}, one = zero + 1.0f, infs = zero + inf;
  const Floats cx = Floats{0.5f, 1.5f, 2.5f, 3.5f, 4.5f, 5.5f, 6.5f, 7.5f} + float(b.x0);
  const int j = b.y0 + row;
  const float cy = static_cast<float>(j) + 0.5f;
  RowState<kSlots> st{zero, zero, zero, one, infs, -infs, infs, marked, {}};
  for (Slot& s : st.kept) s = {infs, zero, zero, zero, zero};
  if (b.strokes) insert_strokes<Isa, kSlots>(b, row, st);
  for (std::size_t e = 0; e < b.count; ++e) {
    const std::uint32_t entry = b.entries[e];
    const PreparedFace& f = b.faces[entry & kFaceBlockIndex];
    // The rows scan_face visits: centres in [y0, y1].
    if (j < static_cast<int>(std::ceil(f.y0 - 0.5f)) ||
        j > static_cast<int>(std::floor(f.y1 - 0.5f)))
      continue;
    Floats coverage = one;
    Ints valid = cx == cx;
    if (!(entry & kFaceBlockInterior)) {
      // The columns scan_face visits (the box widened by a pixel), and the sides' factors.
      valid = (cx >= f.x0 - 1.0f) & (cx <= f.x1 + 1.0f);
      const FaceSide* side = b.sides + f.first_side;
      for (std::uint32_t k = 0; k < f.side_count; ++k) {
        const float rest = side[k].ny * cy + side[k].c + 0.5f;
        coverage *= clamp01<Isa>(side[k].nx * cx + rest);
      }
      valid &= coverage > zero;
      if (!any<Isa>(valid)) continue;  // the face misses this row of the block
    }
    Slot x;
    face_colour<Isa>(f, entry, cx, cy, coverage, x);
    x.key = f.d0 + f.ddx * cx + f.ddy * cy;
    valid &= x.a > zero;  // as FragmentBuffer::add drops it
    if (entry & kFaceBlockNearest)
      insert_nearest<Isa, kSlots>(st, x, valid, x.key);
    else
      insert<Isa, kSlots>(st, x, valid, x.key);
  }
  for (int s = kSlots - 1; s >= 0; --s) {
    const Floats keep = one - st.kept[s].a;
    st.pr = st.kept[s].r + keep * st.pr;
    st.pg = st.kept[s].g + keep * st.pg;
    st.pb = st.kept[s].b + keep * st.pb;
    st.t = keep * st.t;
  }
  float* pixel = b.pixels + static_cast<std::size_t>(row) * b.pixel_stride;
  float* depth = b.depth ? b.depth + static_cast<std::size_t>(row) * b.depth_stride : nullptr;
  for (int i = 0; i < b.width; ++i, pixel += 4) {
    if (st.marked[i] || !(st.nearest[i] < inf)) continue;  // the A-buffer's, or no fragment
    const float t = st.t[i];
    pixel[0] = st.pr[i] + pixel[0] * t;
    pixel[1] = st.pg[i] + pixel[1] * t;
    pixel[2] = st.pb[i] + pixel[2] * t;
    pixel[3] = (1.0f - t) + pixel[3] * t;
    if (depth) depth[i] = std::min(depth[i], st.nearest[i]);
  }
  return st.marked;
}

template <class Isa, int kSlots>
[[gnu::always_inline]] inline std::size_t composite_rows(const FaceBlock& b) {
  std::size_t count = 0;
  for (int row = 0; row < b.height; ++row) {
    std::uint8_t* marks = b.marks + static_cast<std::size_t>(row) * b.mark_stride;
    Ints before = {};
    for (int i = 0; i < 8; ++i) before[i] = i < b.width && !marks[i] ? 0 : -1;
    const Ints marked = block_row<Isa, kSlots>(b, row, before);
    for (int i = 0; i < b.width; ++i) {
      if (marked[i] && !before[i]) marks[i] = 1, ++count;
    }
  }
  return count;
}

// The whole block; returns how many pixels it marked (besides those marked before).
template <class Isa>
[[gnu::always_inline]] inline std::size_t composite_block(const FaceBlock& b) {
  if (b.count > kFaceBlockDeepest) return composite_rows<Isa, kFaceBlockDeepestSlots>(b);
  if (b.count > kFaceBlockDeeper) return composite_rows<Isa, kFaceBlockDeeperSlots>(b);
  if (b.strokes || b.count > kFaceBlockDeep) return composite_rows<Isa, kFaceBlockDeepSlots>(b);
  return composite_rows<Isa, kFaceBlockSlots>(b);
}

#pragma GCC diagnostic pop

}  // namespace face_block
}  // namespace ndr
