// VideoFormat: the extension picks the format, and ffmpeg's command line holds what each format
// needs (H.264 yuv420p +faststart with BT.709, VP9, ProRes 4444 with alpha, one GIF palette).
#include <gtest/gtest.h>
#include <ndrender/core/error.h>
#include <ndrender/encode/video_format.h>

#include <algorithm>
#include <string>
#include <vector>

namespace ndr {
namespace {

std::string joined(const std::vector<std::string>& args) {
  std::string s;
  for (const auto& a : args) s += a + " ";
  return s;
}

// `flag value` appears in the arguments, in that order.
bool has(const std::vector<std::string>& args, const std::string& flag, const std::string& value) {
  for (std::size_t i = 0; i + 1 < args.size(); ++i) {
    if (args[i] == flag && args[i + 1] == value) return true;
  }
  return false;
}

VideoStream stream(int width, int height, bool alpha = false) {
  VideoStream s;
  s.width = width;
  s.height = height;
  s.fps = 30;
  s.alpha = alpha;
  s.background[0] = s.background[1] = s.background[2] = 1.0f;
  return s;
}

TEST(VideoFormat, ChosenByExtension) {
  EXPECT_EQ(parse_video_format("a/b.mp4"), VideoFormat::kMp4);
  EXPECT_EQ(parse_video_format("clip.WebM"), VideoFormat::kWebm);
  EXPECT_EQ(parse_video_format("x.mov"), VideoFormat::kMov);
  EXPECT_EQ(parse_video_format("x.gif"), VideoFormat::kGif);
  EXPECT_THROW(parse_video_format("x.avi"), InputError);
  EXPECT_THROW(parse_video_format("mp4"), InputError);
}

TEST(VideoFormat, Mp4IsH264Yuv420FaststartBt709) {
  const auto a = ffmpeg_arguments({}, stream(160, 120), "out");
  EXPECT_TRUE(has(a, "-c:v", "libx264"));
  EXPECT_TRUE(has(a, "-pix_fmt", "yuv420p"));
  EXPECT_TRUE(has(a, "-movflags", "+faststart"));
  EXPECT_TRUE(has(a, "-colorspace", "bt709") && has(a, "-color_primaries", "bt709") &&
              has(a, "-color_trc", "bt709") && has(a, "-color_range", "tv"));
  EXPECT_TRUE(has(a, "-crf", "16"));  // default_quality
  EXPECT_TRUE(has(a, "-v", "error"));
  EXPECT_TRUE(has(a, "-f", "mp4"));
  EXPECT_NE(joined(a).find("out_color_matrix=bt709"), std::string::npos);
  EXPECT_EQ(joined(a).find("pad="), std::string::npos);  // even size: no pad
  EXPECT_EQ(a.back(), "out");
}

TEST(VideoFormat, OddMp4IsPaddedWithTheBackground) {
  const auto a = ffmpeg_arguments({}, stream(161, 121), "out");
  EXPECT_NE(joined(a).find("pad=ceil(iw/2)*2:ceil(ih/2)*2:0:0:color=0xFFFFFF"), std::string::npos);
}

TEST(VideoFormat, WebmIsVp9ConstantQuality) {
  VideoSettings s;
  s.format = VideoFormat::kWebm;
  s.quality = 20;
  s.preset = EncoderPreset::kFast;
  const auto a = ffmpeg_arguments(s, stream(160, 120), "out");
  EXPECT_TRUE(has(a, "-c:v", "libvpx-vp9") && has(a, "-crf", "20") && has(a, "-b:v", "0"));
  EXPECT_TRUE(has(a, "-deadline", "realtime"));
  EXPECT_TRUE(has(a, "-colorspace", "bt709"));
}

TEST(VideoFormat, MovKeepsAlphaOnlyWhenTransparent) {
  VideoSettings s;
  s.format = VideoFormat::kMov;
  EXPECT_TRUE(has(ffmpeg_arguments(s, stream(160, 120, true), "o"), "-pix_fmt", "yuva444p10le"));
  EXPECT_TRUE(has(ffmpeg_arguments(s, stream(160, 120, false), "o"), "-pix_fmt", "yuv444p10le"));
  EXPECT_TRUE(has(ffmpeg_arguments(s, stream(160, 120), "o"), "-profile:v", "4444"));
  EXPECT_EQ(raw_pixel_format(VideoFormat::kMov), "rgba64le");
}

TEST(VideoFormat, GifHasOnePaletteAndLoops) {
  VideoSettings s;
  s.format = VideoFormat::kGif;
  s.gif.colors = 64;
  s.gif.loops = 3;
  const auto palette = gif_palette_arguments(s, stream(160, 120), "p", "f");
  const std::string text = joined(palette);
  EXPECT_NE(text.find("palettegen=max_colors=64:stats_mode=full"), std::string::npos);
  EXPECT_EQ(text.find("paletteuse"), std::string::npos);  // the second run's
  EXPECT_EQ(text.find("scale="), std::string::npos);      // full size by default
  EXPECT_TRUE(has(palette, "-f", "image2"));
  EXPECT_TRUE(has(palette, "-c:v", "ffv1"));  // the frames kept exactly for the second run
  const auto gif = gif_encode_arguments(s, "f", "p", "o");
  EXPECT_NE(joined(gif).find("paletteuse=dither=sierra2_4a"), std::string::npos);
  EXPECT_TRUE(has(gif, "-loop", "2"));  // plays 3 times: 2 repeats
  EXPECT_EQ(gif.back(), "o");
  s.gif.loops = 0;
  s.gif.width = 80;
  const std::string scaled = joined(gif_palette_arguments(s, stream(160, 120), "p", "f"));
  EXPECT_NE(scaled.find("scale=80:-2"), std::string::npos);
  EXPECT_TRUE(has(gif_encode_arguments(s, "f", "p", "o"), "-loop", "0"));
}

TEST(VideoFormat, SettingsAreChecked) {
  VideoSettings s;
  s.quality = 52;  // above H.264's 51
  EXPECT_THROW(check_video_settings(s), InputError);
  s.format = VideoFormat::kWebm;  // VP9 goes to 63
  EXPECT_NO_THROW(check_video_settings(s));
  s.format = VideoFormat::kGif;  // no CRF
  EXPECT_THROW(check_video_settings(s), InputError);
  s.quality.reset();
  s.gif.colors = 1;
  EXPECT_THROW(check_video_settings(s), InputError);
}

TEST(VideoFormat, RateIsExactForIntegers) {
  EXPECT_EQ(ffmpeg_rate(30), "30");
  EXPECT_EQ(ffmpeg_rate(29.97), "29.97");
  EXPECT_EQ(ffmpeg_rate(24), "24");
}

}  // namespace
}  // namespace ndr
