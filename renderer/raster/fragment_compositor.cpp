#include <ndrender/raster/face_rasterizer.h>
#include <ndrender/raster/fragment_compositor.h>
#include <ndrender/raster/line_rasterizer.h>

#include <algorithm>
#include <limits>

namespace ndr {

void FragmentCompositor::begin_frame(const TileGrid& grid, std::size_t passes, int workers,
                                     CompositorBuffers& buffers) const {
  const std::size_t count = static_cast<std::size_t>(workers);
  if (buffers.fragments.size() < count) buffers.fragments.resize(count);
  if (face_color_ && buffers.transmittance.size() < count) buffers.transmittance.resize(count);
  if (buffers.k_buffers.size() < count) buffers.k_buffers.resize(count);
  strokes_.begin_frame(grid, passes, workers, buffers);
}

void FragmentCompositor::draw_tile(const TileInput& in, Framebuffer& framebuffer,
                                   CompositorBuffers& buffers) const {
  const TileJob& job = in.job;
  if (!job.first_pass || in.bins.tile_faces[job.tile].empty()) {
    strokes_.draw_tile(in, framebuffer, buffers);
    return;
  }
  const std::size_t dots = in.bins.tile_dots[job.tile].size();
  const bool marked = dots + in.strokes().count() > mark_tile_strokes(in.bins.grid);
  // The A-buffer and the faces' transmittance write wherever a fragment lands: the whole tile may
  // be drawn.
  begin_tile(in, framebuffer, true, true, marked);
  FragmentBuffer& fragments = buffers.fragments[static_cast<std::size_t>(job.worker)];
  const std::size_t worker = static_cast<std::size_t>(job.worker);
  FaceTransmittance* transmittance = face_color_ ? &buffers.transmittance[worker] : nullptr;
  const PixelRect& rect = job.rect;
  int band_height = rect.y1 - rect.y0;
  if (!transmittance && !exact_only_) {
    FaceKBuffer& k_buffer = buffers.k_buffers[worker];
    for (int y = rect.y0; y < rect.y1;) {
      const PixelRect band{rect.x0, y, rect.x1, std::min(rect.y1, y + band_height)};
      if (!draw_band_k_buffer(in, band, framebuffer, fragments, k_buffer) && band_height > 1) {
        band_height = std::max(1, band_height / 2);  // too many strokes' fragments
        continue;
      }
      y = band.y1;
    }
    return;
  }
  for (int y = rect.y0; y < rect.y1;) {
    const PixelRect band{rect.x0, y, rect.x1, std::min(rect.y1, y + band_height)};
    const bool filled =
        transmittance ? fill_band_transmittance(in, band, framebuffer, fragments, *transmittance)
                      : fill_band(in, band, framebuffer, fragments);
    if (!filled && band_height > 1) {
      band_height = std::max(1, band_height / 2);  // too many fragments: a thinner band
      continue;
    }
    // They touch disjoint pixels: the fragments those with a stroke, the transmittance the
    // others.
    fragments.resolve(framebuffer);
    if (transmittance) transmittance->resolve(framebuffer, *face_color_);
    y = band.y1;
  }
}

bool FragmentCompositor::draw_band_k_buffer(const TileInput& in, const PixelRect& band,
                                            Framebuffer& framebuffer, FragmentBuffer& fragments,
                                            FaceKBuffer& k_buffer) const {
  fragments.begin(band);
  k_buffer.begin(band);
  if (!add_band_strokes(in, band, framebuffer, fragments)) return false;
  k_buffer.set_strokes(fragments);
  if (k_buffer.draw(in.list, in.bins.tile_faces[in.job.tile], kernels_, framebuffer, fragments)) {
    fragments.resolve(framebuffer);  // the strokes' pixels, and the pixels out of order
    return true;
  }
  // Too many fragments at the marked pixels for one band: the A-buffer in thinner ones.
  resolve_marked(in, {band.x0, band.y0, band.x1, band.y0 + (band.y1 - band.y0) / 2}, framebuffer,
                 fragments, k_buffer);
  resolve_marked(in, {band.x0, band.y0 + (band.y1 - band.y0) / 2, band.x1, band.y1}, framebuffer,
                 fragments, k_buffer);
  return true;
}

void FragmentCompositor::resolve_marked(const TileInput& in, const PixelRect& rect,
                                        Framebuffer& framebuffer, FragmentBuffer& fragments,
                                        const FaceKBuffer& k_buffer) const {
  const bool single_row = rect.y1 - rect.y0 == 1;
  fragments.begin(rect);
  bool within_limit = add_band_strokes(in, rect, framebuffer, fragments);
  // The strokes' fragments at unmarked pixels are drawn already.
  const int width = rect.x1 - rect.x0;
  fragments.retain([&](const Fragment& f) {
    return k_buffer.marked(rect.x0 + static_cast<int>(f.pixel % width),
                           rect.y0 + static_cast<int>(f.pixel / width));
  });
  for (const std::uint32_t f : in.bins.tile_faces[in.job.tile]) {
    if (!within_limit) break;
    fragments.set_source(in.list.face_order[f], 0.0f);
    k_buffer.collect_marked(in.list.faces[f], in.list.face_sides.data(), rect, fragments);
    within_limit = single_row || fragments.size() <= FragmentBuffer::kMaxBandFragments;
  }
  if (within_limit) {
    fragments.resolve(framebuffer);
    return;
  }
  const int middle = rect.y0 + (rect.y1 - rect.y0) / 2;
  resolve_marked(in, {rect.x0, rect.y0, rect.x1, middle}, framebuffer, fragments, k_buffer);
  resolve_marked(in, {rect.x0, middle, rect.x1, rect.y1}, framebuffer, fragments, k_buffer);
}

bool FragmentCompositor::fill_band_transmittance(const TileInput& in, const PixelRect& band,
                                                 Framebuffer& framebuffer,
                                                 FragmentBuffer& fragments,
                                                 FaceTransmittance& transmittance) const {
  const bool single_row = band.y1 - band.y0 == 1;
  fragments.begin(band);
  transmittance.begin(band, framebuffer.has_depth());
  if (!add_band_strokes(in, band, framebuffer, fragments)) return false;
  transmittance.mark_strokes(fragments);
  for (const std::uint32_t f : in.bins.tile_faces[in.job.tile]) {
    fragments.set_source(in.list.face_order[f], 0.0f);
    transmittance.fill_face(in.list.faces[f], in.list.face_sides.data(), fragments);
    if (!single_row && fragments.size() > FragmentBuffer::kMaxBandFragments) return false;
  }
  return true;
}

bool FragmentCompositor::fill_band(const TileInput& in, const PixelRect& band,
                                   Framebuffer& framebuffer, FragmentBuffer& fragments) const {
  const bool single_row = band.y1 - band.y0 == 1;
  fragments.begin(band);
  for (const std::uint32_t f : in.bins.tile_faces[in.job.tile]) {
    fragments.set_source(in.list.face_order[f], 0.0f);
    fill_face(in.list.faces[f], in.list.face_sides.data(), band, fragments);
    if (!single_row && fragments.size() > FragmentBuffer::kMaxBandFragments) return false;
  }
  return add_band_strokes(in, band, framebuffer, fragments);
}

bool FragmentCompositor::add_band_strokes(const TileInput& in, const PixelRect& band,
                                          Framebuffer& framebuffer,
                                          FragmentBuffer& fragments) const {
  const bool single_row = band.y1 - band.y0 == 1;
  const Framing& framing = in.list.items->framing();
  const float bias =
      static_cast<float>(kStrokeDepthBias * (framing.depth_far - framing.depth_near));
  bool within_limit = true;
  in.strokes().for_each(
      in.scratch, [&](std::uint32_t pos, const PreparedStroke& s, const CoverageProfile& profile) {
        if (!within_limit) return;
        // After every face at equal keys: strokes are drawn over the faces they lie on. A hidden
        // edge's dashes are drawn over every face (their key is −∞).
        const EdgePiece* piece = in.list.piece_at(pos);
        const bool on_top = piece && piece->hidden;
        fragments.set_source(0x80000000u + pos, on_top ? std::numeric_limits<float>::infinity()
                                                       : std::max(0.0f, bias));
        collect_stroke(framebuffer, profile, s, band, fragments);
        if (!single_row && fragments.size() > FragmentBuffer::kMaxBandFragments)
          within_limit = false;
      });
  return within_limit;
}

}  // namespace ndr
