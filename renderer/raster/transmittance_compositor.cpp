#include <ndrender/raster/line_rasterizer.h>
#include <ndrender/raster/transmittance_compositor.h>

#include <algorithm>

namespace ndr {

void TransmittanceCompositor::begin_frame(const TileGrid& grid, std::size_t, int workers,
                                          CompositorBuffers& buffers) const {
  const std::size_t floats = 2 * std::size_t(grid.size) * grid.size;
  if (buffers.stroke_transmittance.size() < static_cast<std::size_t>(workers))
    buffers.stroke_transmittance.resize(static_cast<std::size_t>(workers));
  for (auto& planes : buffers.stroke_transmittance)
    if (planes.size() != floats) planes.assign(floats, 1.0f);
  buffers.carried_transmittance.resize(grid.count());  // each tile's planes: when first used
  for (auto& carried : buffers.carried_transmittance) {
    if (!carried.pending) continue;  // a frame that stopped part-way (an exception)
    std::fill(carried.planes.begin(), carried.planes.end(), 1.0f);
    carried.pending = false;
  }
}

void TransmittanceCompositor::draw_tile(const TileInput& in, Framebuffer& framebuffer,
                                        CompositorBuffers& buffers) const {
  const TileJob& job = in.job;
  const std::size_t dots = job.first_pass ? in.bins.tile_dots[job.tile].size() : 0;
  const TileStrokes strokes = in.strokes();
  const bool marked = dots + strokes.count() > mark_tile_strokes(in.bins.grid);
  // In a frame of several passes, a tile that has begun a transmittance keeps it to its last
  // pass.
  CompositorBuffers::CarriedTransmittance* const carried =
      job.several_passes ? &buffers.carried_transmittance[job.tile] : nullptr;
  const bool carrying = carried && carried->pending;
  if (!carrying && !marked) {
    ordered_.draw_tile(in, framebuffer, buffers);
    return;
  }
  const bool onto_background =
      carrying ? carried->onto_background
               : job.first_pass && dots == 0 && in.bins.tile_faces[job.tile].empty();
  begin_tile(in, framebuffer, !onto_background, true, marked);
  // Strokes that would only touch pixels already opaque to float rounding are skipped
  // (OpaqueBlocks, rescanned every kOpaqueRescan strokes).
  const int tile = in.bins.grid.size;
  float* plane_floats = buffers.stroke_transmittance[static_cast<std::size_t>(job.worker)].data();
  std::optional<OpaqueBlocks> own_opaque;
  std::optional<OpaqueBlocks>* opaque_blocks = &own_opaque;
  if (carried) {
    const std::size_t floats = 2 * std::size_t(tile) * tile;
    if (carried->planes.size() != floats) carried->planes.assign(floats, 1.0f);
    if (!carried->pending) {
      carried->pending = true;
      carried->onto_background = onto_background;
      carried->opaque.reset();
    }
    plane_floats = carried->planes.data();
    opaque_blocks = &carried->opaque;
  }
  const TransmittancePlanes planes{plane_floats, plane_floats + std::size_t(tile) * tile, job.rect};
  if (!*opaque_blocks) opaque_blocks->emplace(job.rect);
  OpaqueBlocks& opaque = **opaque_blocks;
  std::size_t until_scan = kOpaqueRescan;
  strokes.for_each(in.scratch,
                   [&](std::uint32_t, const PreparedStroke& s, const CoverageProfile& profile) {
                     if (--until_scan == 0) opaque.scan(planes), until_scan = kOpaqueRescan;
                     if (opaque.covers(s)) return;
                     fill_stroke_transmittance(planes, profile, s, opaque.masks(), kernels_);
                   });
  if (!carried || job.last_pass) {
    resolve_stroke_transmittance(planes, framebuffer, color_, onto_background);
    if (carried) carried->pending = false;
  } else {
    opaque.scan(planes);  // for the next pass, from the first stroke
  }
}

void TransmittanceCompositor::end_pass(const CompositorBuffers& buffers, BinnedFrame& bins) const {
  for (const CompositorBuffers::CarriedTransmittance& carried : buffers.carried_transmittance)
    if (carried.pending && carried.opaque) bins.opaque_before.add(*carried.opaque);
}

}  // namespace ndr
