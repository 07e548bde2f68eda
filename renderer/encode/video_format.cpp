#include <ndrender/core/ascii_lower.h>
#include <ndrender/core/error.h>
#include <ndrender/encode/video_format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>

namespace ndr {

namespace fs = std::filesystem;

namespace {

// "0.02 0.02 0.03" as ffmpeg's colour syntax, 0xRRGGBB.
std::string ffmpeg_color(const float rgb[3]) {
  char text[16];
  auto byte = [](float v) { return static_cast<int>(std::clamp(v, 0.0f, 1.0f) * 255.0f + 0.5f); };
  std::snprintf(text, sizeof text, "0x%02X%02X%02X", byte(rgb[0]), byte(rgb[1]), byte(rgb[2]));
  return text;
}

// BT.709 tags (mp4, webm): matrix, primaries, transfer, limited range.
void add_bt709_tags(std::vector<std::string>& a) {
  a.insert(a.end(), {"-colorspace", "bt709", "-color_primaries", "bt709", "-color_trc", "bt709",
                     "-color_range", "tv"});
}

// RGB → Y'CbCr with the BT.709 matrix into limited range; accurate rounding, and the chroma
// filtered from every pixel (full_chroma_int) so thin coloured lines keep their colour.
const char* kBt709Scale =
    "scale=out_color_matrix=bt709:out_range=tv:flags=bicubic+accurate_rnd+full_chroma_int";

}  // namespace

std::optional<VideoFormat> video_format_for(const fs::path& file) {
  const std::string ext = ascii_lower(file.extension().string());
  if (ext == ".mp4") return VideoFormat::kMp4;
  if (ext == ".webm") return VideoFormat::kWebm;
  if (ext == ".mov") return VideoFormat::kMov;
  if (ext == ".gif") return VideoFormat::kGif;
  return std::nullopt;
}

VideoFormat parse_video_format(const fs::path& file) {
  if (const auto format = video_format_for(file)) return *format;
  throw InputError("--video: " + printable(file.string()) +
                   " has no video extension; expected a name ending in .mp4, .webm, .mov or .gif");
}

std::string extension_of(VideoFormat format) {
  switch (format) {
    case VideoFormat::kMp4:
      return "mp4";
    case VideoFormat::kWebm:
      return "webm";
    case VideoFormat::kMov:
      return "mov";
    case VideoFormat::kGif:
      return "gif";
  }
  return "mp4";
}

EncoderPreset parse_encoder_preset(const std::string& name) {
  if (name == "fast") return EncoderPreset::kFast;
  if (name == "medium") return EncoderPreset::kMedium;
  if (name == "slow") return EncoderPreset::kSlow;
  throw InputError("--preset is " + printable(name) + "; expected fast, medium or slow");
}

int default_quality(VideoFormat format) { return format == VideoFormat::kWebm ? 30 : 16; }

void check_video_settings(const VideoSettings& s) {
  if (s.quality) {
    if (s.format == VideoFormat::kMov || s.format == VideoFormat::kGif) {
      throw InputError("--quality is a CRF for .mp4 and .webm; ." + extension_of(s.format) +
                       " has none (ProRes is near-lossless; a GIF has --gif-colors and "
                       "--gif-dither)");
    }
    const int top = s.format == VideoFormat::kMp4 ? 51 : 63;
    if (*s.quality < 0 || *s.quality > top) {
      throw InputError("--quality is " + std::to_string(*s.quality) +
                       "; expected a CRF from 0 to " + std::to_string(top) + " for ." +
                       extension_of(s.format));
    }
  }
  const GifSettings& g = s.gif;
  if (g.colors < 2 || g.colors > 256) {
    throw InputError("--gif-colors is " + std::to_string(g.colors) +
                     "; expected an integer from 2 to 256");
  }
  if (g.loops < 0 || g.loops > kMaxGifLoops) {
    throw InputError("--gif-loops is " + std::to_string(g.loops) + "; expected an integer from 0 " +
                     "(forever) to " + std::to_string(kMaxGifLoops) +
                     " (a GIF's loop count is 16 bits)");
  }
  if (g.width < 0 || g.width > kMaxGifSide) {
    throw InputError("--gif-width is " + std::to_string(g.width) +
                     "; expected an integer from 1 to " + std::to_string(kMaxGifSide));
  }
  static const char* kDithers[] = {"none", "bayer", "floyd_steinberg", "sierra2_4a"};
  if (std::find(std::begin(kDithers), std::end(kDithers), g.dither) == std::end(kDithers)) {
    throw InputError("--gif-dither is " + printable(g.dither) +
                     "; expected none, bayer, floyd_steinberg or sierra2_4a");
  }
}

int gif_height(int width, const VideoStream& stream) {
  // scale=W:-2 is av_rescale(W, ih, iw · 2) · 2: rounded to the nearest, then doubled.
  const long long doubled = 2LL * stream.width;
  const long long half = (static_cast<long long>(width) * stream.height + doubled / 2) / doubled;
  return static_cast<int>(std::min<long long>(half * 2, 1LL << 30));
}

void check_video_stream(const VideoSettings& s, const VideoStream& stream) {
  if (s.format != VideoFormat::kGif || s.gif.width <= 0 || s.gif.width == stream.width) return;
  const int height = gif_height(s.gif.width, stream);
  if (height < 1 || height > kMaxGifSide) {
    throw InputError("--gif-width " + std::to_string(s.gif.width) + " makes the " +
                     std::to_string(stream.width) + "×" + std::to_string(stream.height) +
                     " frames " + std::to_string(s.gif.width) + "×" + std::to_string(height) +
                     " (the height in ratio, even); expected a width that gives a height of 2 to " +
                     std::to_string(kMaxGifSide));
  }
}

int gif_frame_step(double fps) {
  return fps > kMaxGifFps ? static_cast<int>(std::ceil(fps / kMaxGifFps)) : 1;
}

std::string gif_rate_note(double fps, const std::string& what) {
  const int k = gif_frame_step(fps);
  const std::string nth = k == 2 ? "2nd" : k == 3 ? "3rd" : std::to_string(k) + "th";
  return what + ": " + ffmpeg_rate(fps) + " fps is above a GIF's " + ffmpeg_rate(kMaxGifFps) +
         " (its frame delays are whole 1/100 s, and players show delays under 2/100 s at 1/10 s); "
         "it keeps every " +
         nth + " frame and plays at " + ffmpeg_rate(fps / k) + " fps";
}

std::string raw_pixel_format(VideoFormat format) {
  return format == VideoFormat::kMov ? "rgba64le" : "rgb24";
}

int raw_bytes_per_pixel(VideoFormat format) { return format == VideoFormat::kMov ? 8 : 3; }

std::string ffmpeg_rate(double fps) {
  char text[32];
  std::snprintf(text, sizeof text, "%.10g", fps);
  return text;
}

namespace {

// Errors only on stderr, no questions, no progress.
std::vector<std::string> ffmpeg_common_arguments() {
  return {"-hide_banner", "-nostdin", "-nostats", "-v", "error", "-y"};
}

// The common arguments, then the input: raw frames on standard input.
std::vector<std::string> raw_input_arguments(const VideoSettings& s, const VideoStream& stream) {
  std::vector<std::string> a = ffmpeg_common_arguments();
  a.insert(a.end(), {"-f", "rawvideo", "-pix_fmt", raw_pixel_format(s.format), "-s",
                     std::to_string(stream.width) + "x" + std::to_string(stream.height),
                     "-framerate", ffmpeg_rate(stream.fps), "-i", "pipe:0"});
  return a;
}

}  // namespace

std::vector<std::string> ffmpeg_arguments(const VideoSettings& s, const VideoStream& stream,
                                          const std::string& output) {
  std::vector<std::string> a = raw_input_arguments(s, stream);
  const std::string crf = std::to_string(s.quality.value_or(default_quality(s.format)));
  switch (s.format) {
    case VideoFormat::kMp4: {
      std::string filter = kBt709Scale;
      if (stream.width % 2 != 0 || stream.height % 2 != 0) {
        // yuv420p needs even sides: pad the right column / bottom row with the background.
        filter = "pad=ceil(iw/2)*2:ceil(ih/2)*2:0:0:color=" + ffmpeg_color(stream.background) +
                 "," + filter;
      }
      static const char* kPresets[] = {"veryfast", "medium", "slow"};
      a.insert(a.end(),
               {"-vf", filter, "-c:v", "libx264", "-preset", kPresets[static_cast<int>(s.preset)],
                "-tune", "animation", "-crf", crf, "-pix_fmt", "yuv420p"});
      add_bt709_tags(a);
      a.insert(a.end(), {"-movflags", "+faststart", "-f", "mp4"});
      break;
    }
    case VideoFormat::kWebm: {
      static const char* kDeadline[] = {"realtime", "good", "good"};
      static const char* kCpuUsed[] = {"8", "4", "1"};
      const int p = static_cast<int>(s.preset);
      a.insert(a.end(),
               {"-vf", kBt709Scale, "-c:v", "libvpx-vp9", "-crf", crf, "-b:v", "0", "-deadline",
                kDeadline[p], "-cpu-used", kCpuUsed[p], "-row-mt", "1", "-pix_fmt", "yuv420p"});
      add_bt709_tags(a);
      a.insert(a.end(), {"-f", "webm"});
      break;
    }
    case VideoFormat::kMov:
      a.insert(a.end(), {"-vf", kBt709Scale, "-c:v", "prores_ks", "-profile:v", "4444", "-pix_fmt",
                         stream.alpha ? "yuva444p10le" : "yuv444p10le", "-vendor", "apl0"});
      add_bt709_tags(a);
      a.insert(a.end(), {"-f", "mov"});
      break;
    case VideoFormat::kGif:
      NDR_DCHECK(false && "GIFs take two runs: gif_palette_arguments, gif_encode_arguments");
      break;
  }
  a.push_back(output);
  return a;
}

std::vector<std::string> gif_palette_arguments(const VideoSettings& s, const VideoStream& stream,
                                               const std::string& palette,
                                               const std::string& frames) {
  NDR_DCHECK(s.format == VideoFormat::kGif);
  std::vector<std::string> a = raw_input_arguments(s, stream);
  const GifSettings& g = s.gif;
  std::string chain = "[0:v]";
  if (const int step = gif_frame_step(stream.fps); step > 1) {
    chain += "fps=fps=" + ffmpeg_rate(stream.fps / step) + ",";
  }
  if (g.width > 0 && g.width != stream.width) {
    // Height in ratio, even: (-2); Lanczos keeps thin lines crisp.
    chain += "scale=" + std::to_string(g.width) + ":-2:flags=lanczos,";
  }
  // One palette from every pixel of every frame (stats_mode=full), no slot kept for
  // transparency (the frames are opaque).
  chain += "split[a][frames];[a]palettegen=max_colors=" + std::to_string(g.colors) +
           ":stats_mode=full:reserve_transparent=0[palette]";
  a.insert(a.end(), {"-filter_complex", chain});
  // The palette: one 16 × 16 PNG, written at the end of the input.
  a.insert(a.end(), {"-map", "[palette]", "-frames:v", "1", "-update", "1", "-c:v", "png", "-f",
                     "image2", palette});
  // The frames as they go to paletteuse, lossless (FFV1 keeps rgb24 exactly).
  a.insert(a.end(), {"-map", "[frames]", "-c:v", "ffv1", "-f", "matroska", frames});
  return a;
}

std::vector<std::string> gif_encode_arguments(const VideoSettings& s, const std::string& frames,
                                              const std::string& palette,
                                              const std::string& output) {
  NDR_DCHECK(s.format == VideoFormat::kGif);
  const GifSettings& g = s.gif;
  std::vector<std::string> a = ffmpeg_common_arguments();
  a.insert(a.end(), {"-f", "matroska", "-i", frames, "-f", "png_pipe", "-i", palette});
  std::string chain = "[0:v][1:v]paletteuse=dither=" + g.dither;
  if (g.dither == "bayer") chain += ":bayer_scale=3";
  chain += "[out]";
  a.insert(a.end(), {"-filter_complex", chain, "-map", "[out]", "-loop",
                     g.loops == 0   ? "0"
                     : g.loops == 1 ? "-1"
                                    : std::to_string(g.loops - 1),
                     "-f", "gif", output});
  return a;
}

namespace {

constexpr const char* kGifIntermediates[] = {".palette.png", ".frames.mkv"};

}  // namespace

std::vector<std::filesystem::path> gif_intermediates(const std::filesystem::path& target) {
  std::vector<std::filesystem::path> out;
  for (const char* what : kGifIntermediates) {
    out.push_back(target.parent_path() / (target.filename().string() + what));
  }
  return out;
}

bool is_video_intermediate(const std::string& name) {
  for (const std::string what : kGifIntermediates) {
    if (name.size() > what.size() &&
        name.compare(name.size() - what.size(), what.size(), what) == 0) {
      const std::string video = name.substr(0, name.size() - what.size());
      const std::size_t dot = video.rfind('.');
      if (dot != std::string::npos && dot > 0 && video_format_for(video)) return true;
    }
  }
  return false;
}

}  // namespace ndr
