// libFuzzer: the render manifest reader (output/render_manifest.h, DIR/ndrender.json, read by
// render --resume/--clean, frames --check and Python's render_to) on any bytes.
//
// What it reads must be what the render writes: frames 0 ≤ first ≤ last < count ≤ kMaxFrames,
// positive sizes, bits 8, 16 or 32, a frame format, a pixel scale and dpi in range (or missing);
// and written back (manifest_text) it must read as the same manifest.
#include <ndrender/core/image_limits.h>
#include <ndrender/output/render_manifest.h>
#include <ndrender/scene/scene_limits.h>

#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  ndr::fuzz::accept_input_errors([&] {
    const ndr::RenderManifest m =
        ndr::parse_manifest(ndr::fuzz::bytes_of(data, size), "fuzz/ndrender.json");
    ndr::fuzz::require(0 <= m.first && m.first <= m.last && m.last < m.count &&
                       m.count <= ndr::kMaxFrames);
    ndr::fuzz::require(m.width >= 1 && m.height >= 1);
    ndr::fuzz::require(m.bits == 8 || m.bits == 16 || m.bits == 32);
    ndr::fuzz::require(!m.format.empty());
    if (m.pixel_scale) {
      ndr::fuzz::require(*m.pixel_scale >= ndr::kMinPixelScale &&
                         *m.pixel_scale <= ndr::kMaxPixelScale);
    }
    if (m.dpi) {
      ndr::fuzz::require(*m.dpi == 0 || (*m.dpi >= ndr::kMinDpi && *m.dpi <= ndr::kMaxDpi));
    }
    // Written back, it reads as the same manifest (the text may differ: key order, spacing).
    const std::string text = ndr::manifest_text(m);
    ndr::fuzz::require(ndr::parse_manifest(text, "fuzz/rewritten.json") == m);
  });
  return 0;
}
