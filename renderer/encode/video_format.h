#pragma once
// VideoFormat: what `render --video FILE` writes, chosen by FILE's extension, and the ffmpeg
// command line that writes it. The one home of the encoder settings:
//
//   .mp4   H.264 (libx264, -tune animation: flat areas and sharp lines), yuv420p, +faststart (the
//   index first, so browsers and slide software
//          play it while it loads). yuv420p needs an even width and height: an odd side is padded
//          by one pixel of the background colour on the right or at the bottom.
//   .webm  VP9 (libvpx-vp9), yuv420p, constant quality (-b:v 0).
//   .mov   ProRes 4444 (prores_ks), 10-bit 4:4:4, with an alpha channel when the scene's
//          background is not opaque (yuva444p10le), else without (yuv444p10le).
//   .gif   one palette for the whole animation (palettegen → paletteuse), see GifSettings.
//          A GIF's frame delays are whole hundredths of a second, and browsers play a delay under
//          2/100 s as 1/10 s: above 50 fps a GIF keeps every k-th frame, k = ⌈fps / 50⌉, and
//          plays at fps / k (60 fps → 30), so it runs at the animation's speed.
//
// mp4 and webm are tagged BT.709 (matrix, primaries, transfer; limited range) and converted with
// the BT.709 matrix (ffmpeg's own default would be BT.601); a transparent background is composited
// over the background colour for them (and for GIF): only ProRes 4444 keeps alpha.
//
// The pixels arrive on ffmpeg's standard input as raw frames (video_pixels.h): rgb24 (sRGB bytes,
// as in an 8-bit PNG frame) for mp4, webm and GIF, rgba64le (16-bit sRGB, straight alpha) for mov.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace ndr {

enum class VideoFormat { kMp4, kWebm, kMov, kGif };

// The format for a file name's extension (case-insensitive); nullopt for any other.
std::optional<VideoFormat> video_format_for(const std::filesystem::path& file);
// Throws InputError ("--video: … expected a name ending in .mp4, .webm, .mov or .gif").
VideoFormat parse_video_format(const std::filesystem::path& file);
std::string extension_of(VideoFormat format);  // "mp4", …

// Speed against size: x264's veryfast / medium / slow presets, VP9's realtime (cpu-used 8) /
// good (cpu-used 4) / good (cpu-used 1). ProRes and GIF ignore it.
enum class EncoderPreset { kFast, kMedium, kSlow };
EncoderPreset parse_encoder_preset(const std::string& name);  // "fast", "medium", "slow"

// A GIF's loop count is 16 bits (65 535 repeats); its sides too, and ffmpeg's scaler keeps the
// height in ratio rounded to an even number (which must not be 0).
inline constexpr int kMaxGifLoops = 65536;
inline constexpr int kMaxGifSide = 16384;
inline constexpr double kMaxGifFps = 50;

struct GifSettings {
  int width = 0;     // 0: the frames' width; else scaled to this width (height kept in ratio)
  int colors = 256;  // palette size, 2 … 256
  std::string dither = "sierra2_4a";  // ffmpeg paletteuse: none, bayer, floyd_steinberg, sierra2_4a
  int loops = 0;                      // 0: forever; N ≥ 1: plays N times
};

struct VideoSettings {
  VideoFormat format = VideoFormat::kMp4;
  std::optional<int> quality;  // CRF (mp4: 0 … 51, webm: 0 … 63; lower is better)
  EncoderPreset preset = EncoderPreset::kMedium;
  GifSettings gif;
};

// The CRF used when none is given: mp4 16 (with x264 -tune animation), webm 30: on paper_fig1 at
// 160×120 both give over 40 dB PSNR against the PNG frames, with a margin
// (tests/encode/video_media_test.py).
int default_quality(VideoFormat format);
// Throws InputError if quality is outside the format's CRF range, or given for mov/gif, or a GIF
// setting is outside its range (colours 2 … 256, loops 0 … kMaxGifLoops, width 0 or
// 1 … kMaxGifSide, a known dither).
void check_video_settings(const VideoSettings& settings);

// The raw pixel format fed to ffmpeg for this format: "rgb24" or "rgba64le".
std::string raw_pixel_format(VideoFormat format);
int raw_bytes_per_pixel(VideoFormat format);  // 3 or 8

struct VideoStream {
  int width = 0;
  int height = 0;
  double fps = 30;
  bool alpha = false;     // the background is not opaque (only mov keeps it)
  float background[3]{};  // sRGB-encoded 0…1: the pad colour for odd mp4 sizes
};

// The settings against the stream, before any frame is made: a GIF's --gif-width must leave a
// height of 1 … kMaxGifSide pixels. Throws InputError.
void check_video_stream(const VideoSettings& settings, const VideoStream& stream);

// GIF: every how many frames one is kept (1 up to kMaxGifFps), and the note saying so, for the
// option `what` that makes the GIF ("--video .gif", "--gif"): "--video .gif: 60 fps is above a
// GIF's 50; it keeps every 2nd frame and plays at 30 fps". The same rule for every GIF written.
int gif_frame_step(double fps);
std::string gif_rate_note(double fps, const std::string& what = "--video .gif");
// The GIF's height for `width` (ffmpeg's scale=W:-2: in ratio, rounded to an even number).
int gif_height(int width, const VideoStream& stream);

// ffmpeg's arguments (without the program name) for mp4, webm and mov: raw frames from standard
// input, the file to `output` (a path ffmpeg opens, e.g. /proc/self/fd/3; the format is given
// with -f, never guessed from the name), errors only on stderr (-v error).
std::vector<std::string> ffmpeg_arguments(const VideoSettings& settings, const VideoStream& stream,
                                          const std::string& output);

// A GIF is made in two ffmpeg runs, so that no run holds more than a few frames: one palette for
// the whole animation needs every frame before the first can be mapped to it, and a one-run
// filter graph (split → palettegen → paletteuse) keeps every frame in memory until the input
// ends (about 1 MB per 640 × 480 frame, 8 GB for 600 frames at 1080p).
//  1. gif_palette_arguments: raw frames from standard input → (every k-th frame, scaled) →
//     split: palettegen (stats_mode=full: every pixel of every frame counts) to `palette` (one
//     PNG), and the same frames, losslessly (FFV1 in Matroska), to `frames`, a temporary;
//  2. gif_encode_arguments: `frames` and `palette` → paletteuse → the GIF at `output`.
// The GIF is byte for byte the one-run graph's (the frames pass through FFV1 unchanged).
// The two intermediates of the GIF `target` (names it only ever has as AtomicFile temporaries:
// "<target's name>.palette.png" and "<target's name>.frames.mkv"), and whether a file name is
// one of them for some video name ("v.gif.palette.png"), for `frames --clean`.
std::vector<std::filesystem::path> gif_intermediates(const std::filesystem::path& target);
bool is_video_intermediate(const std::string& name);

std::vector<std::string> gif_palette_arguments(const VideoSettings& settings,
                                               const VideoStream& stream,
                                               const std::string& palette,
                                               const std::string& frames);
std::vector<std::string> gif_encode_arguments(const VideoSettings& settings,
                                              const std::string& frames, const std::string& palette,
                                              const std::string& output);

// "30", "29.97": the frame rate as ffmpeg reads it (exact for integers, 6 significant digits else).
std::string ffmpeg_rate(double fps);

}  // namespace ndr
