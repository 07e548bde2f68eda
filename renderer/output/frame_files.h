#pragma once
// FrameFiles: where a render's files go, and whether a frame on disk is done. The one home of
//  - the frame path, DIR/frame_0007.png: the number has at least four digits, more when the
//    frame count needs them, so names sort in frame order (render, frames, export pov);
//  - the default output folder, out/<scene name> (render, frames; export pov adds /pov);
//  - the frame check: `render --resume` skips a frame, and `frames --check` passes it, exactly
//    when check_frame(…, FrameCheck::kFullDecode) says kComplete, so the two always agree.
//
// A complete frame is a regular file that OpenImageIO opens, whose size is the expected width ×
// height, and (kFullDecode) whose every scanline decodes: a frame cut short by a full disk or a
// killed writer keeps an intact header and fails only there. A PNG is checked whole by the
// project's own code, every chunk, CRC and row, with nothing after IEND, before libpng reads it
// (png_structure.h), and must be what the render writes: RGB or RGBA (never grey or a palette),
// with the expected bit depth and channels (ExpectedFrame); other formats are decoded scanline by
// scanline through OpenImageIO. The full check of a 1920×1080
// 8-bit PNG frame of paper_fig1 (121 KB on disk, 8 MB of rows inflated) costs a few ms of CPU
// (tests/bench/bench_frame_check.cpp), so resuming 10 000 finished 1080p frames costs well under a
// minute of one core.
// kHeaderOnly stops after the size (about 0.1 ms). An SVG or PDF frame (by its extension) is
// complete when it ends with its format's trailer (vector_frame_is_complete).

#include <ndrender/encode/frame_report.h>
#include <ndrender/scene/scene.h>

#include <filesystem>
#include <string>

namespace ndr {

// DIR/frame_<number>.<extension> ("png" and ".png" both work).
std::filesystem::path frame_path(const std::filesystem::path& dir, int frame, int frame_count,
                                 const std::string& extension);

// out/<scene name>. Throws InputError if the name is not one path component (empty, ".", "..",
// or with a '/' or NUL): the default folder never leaves out/, whatever the scene says.
std::filesystem::path default_output_folder(const std::string& scene_name);

// The folder given with -o, or else default_output_folder(scene_name) / subfolder.
std::filesystem::path output_folder_or_default(const std::string& given,
                                               const std::string& scene_name,
                                               const std::filesystem::path& subfolder = {});

// What a frame file must be: its size, and for a PNG its bits per channel (8 or 16; 0: either)
// and channels (3: RGB, 4: RGBA; 0: either of them).
struct ExpectedFrame {
  int width = 0;
  int height = 0;
  int bits = 0;
  int channels = 0;
};

// The frames a render of `scene` writes with `bits` (render --bits): its image size, RGBA when its
// background is not opaque, else RGB.
ExpectedFrame expected_frame(const Scene& scene, int bits);

FrameReport check_frame(const std::filesystem::path& path, const ExpectedFrame& expected,
                        FrameCheck check = FrameCheck::kFullDecode);

// check_frame(path, expected, FrameCheck::kFullDecode).complete(): what --resume trusts.
bool frame_is_complete(const std::filesystem::path& path, const ExpectedFrame& expected);

}  // namespace ndr
