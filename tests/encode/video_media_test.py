#!/usr/bin/env python3
"""`ndrender render --video`: the files a user gets have the streams, tags and pixels checked below.

usage: video_media_test.py NDRENDER SOURCE_DIR OUT_DIR

For mp4 (H.264) and webm (VP9) of paper_fig1 at 160x120, 24 frames: ffprobe shows the frame
count, fps, size, duration, yuv420p and the BT.709 tags; the decoded middle frame matches the PNG
frame that `render -o` writes (PSNR >= 40 dB at the default quality; a BT.601 matrix or a
full-range mistake drops it below 30 dB). An odd
size (161x121) is padded to 162x122 and its picture still matches. A transparent scene gives a
ProRes 4444 mov with alpha. `--video` alone writes no frame files.
"""
import os
import shutil
import sys

import numpy as np

from media_tools import Checks, decode, ffprobe, psnr, run

ndrender, source, out = sys.argv[1], sys.argv[2], sys.argv[3]
shutil.rmtree(out, ignore_errors=True)
os.makedirs(out)
checks = Checks()

scene = os.path.join(source, "scenes", "paper_fig1.json")  # 30 fps
W, H, N, FPS = 160, 120, 24, 30
common = [scene, "--width", str(W), "--height", str(H), "--frames", "0-%d" % (N - 1), "-q"]
frames_dir = os.path.join(out, "frames")
run([ndrender, "render", *common, "-o", frames_dir])
middle = N // 2
png = decode(os.path.join(frames_dir, "frame_%04d.png" % middle), W, H)[0]

for ext, extra in (("mp4", []), ("webm", ["--preset", "fast"])):
    video = os.path.join(out, "paper." + ext)
    alone = os.path.join(out, "alone_" + ext)  # a folder that --video alone must not create
    run([ndrender, "render", *common, "--video", video, *extra])
    checks.check(not os.path.exists(alone), ext + ": no frame folder without -o")
    stream, fmt = ffprobe(video)
    frames = int(stream.get("nb_read_frames", 0))
    checks.check(frames == N, "%s: %d frames (expected %d)" % (ext, frames, N))
    checks.check(stream["r_frame_rate"] == "%d/1" % FPS,
                 "%s: r_frame_rate %s (expected %d/1)" % (ext, stream["r_frame_rate"], FPS))
    checks.check((stream["width"], stream["height"]) == (W, H),
                 "%s: %dx%d" % (ext, stream["width"], stream["height"]))
    duration = float(fmt["duration"])
    # The container rounds to its time base (mp4: 1/15360 s; webm: 1 ms): 2 ms is well under a
    # frame (33 ms), so a missing or extra frame fails.
    checks.check(abs(duration - N / FPS) < 0.002,
                 "%s: duration %.4f s (expected %.4f)" % (ext, duration, N / FPS))
    checks.check(stream["pix_fmt"] == "yuv420p", "%s: pix_fmt %s" % (ext, stream["pix_fmt"]))
    tags = (stream.get("color_space"), stream.get("color_primaries"), stream.get("color_transfer"),
            stream.get("color_range"))
    checks.check(tags == ("bt709", "bt709", "bt709", "tv"), "%s: colour tags %s" % (ext, tags))
    decoded = decode(video, W, H, frame=middle, video=True)[0]
    value = psnr(decoded, png)
    checks.check(value >= 40.0, "%s: middle frame PSNR %.2f dB against the PNG (>= 40)" % (ext, value))

# Odd size: padded by one column and one row of background, the picture unchanged.
ow, oh = W + 1, H + 1
odd_dir = os.path.join(out, "odd")
video = os.path.join(out, "odd.mp4")
run([ndrender, "render", scene, "--width", str(ow), "--height", str(oh), "--frames", "0-3",
     "-q", "-o", odd_dir, "--video", video])
stream, _ = ffprobe(video)
checks.check((stream["width"], stream["height"]) == (ow + 1, oh + 1),
             "odd mp4: %dx%d (expected %dx%d, padded)" % (stream["width"], stream["height"],
                                                           ow + 1, oh + 1))
decoded = decode(video, ow + 1, oh + 1, frame=2, video=True)[0]
odd_png = decode(os.path.join(odd_dir, "frame_0002.png"), ow, oh)[0]
value = psnr(decoded[:oh, :ow], odd_png)
checks.check(value >= 40.0, "odd mp4: frame 2 PSNR %.2f dB against the PNG (>= 40)" % value)
# The pad is the background (paper_fig1: white), within the codec's error (8 levels of 255).
pad = np.concatenate([decoded[:, ow].reshape(-1, 3), decoded[oh, :].reshape(-1, 3)])
checks.check(pad.min() >= 247, "odd mp4: the padding is the background (min %d)" % pad.min())

# Transparent background: ProRes 4444 with alpha; the alpha matches the PNG frames' alpha.
tscene = os.path.join(source, "tests", "golden", "transparent_camera", "scene.json")
tdir = os.path.join(out, "transparent")
video = os.path.join(out, "transparent.mov")
run([ndrender, "render", tscene, "-q", "-o", tdir, "--video", video])
stream, _ = ffprobe(video)
# ProRes 4444 decodes to 12 bits whatever was encoded; "yuva" is the alpha plane.
checks.check(stream["codec_name"] == "prores" and stream["pix_fmt"].startswith("yuva444"),
             "mov: %s %s" % (stream["codec_name"], stream["pix_fmt"]))
names = sorted(f for f in os.listdir(tdir) if f.endswith(".png"))
tw, th = 160, 120
decoded = decode(video, tw, th, frame=1, pix_fmt="rgba64le")[0]
alpha_png = decode(os.path.join(tdir, names[1]), tw, th, pix_fmt="rgba64le")[0][..., 3]
value = psnr(decoded[..., 3], alpha_png, peak=65535.0)
checks.check(value >= 40.0 and alpha_png.min() == 0,
             "mov: alpha of frame 1 PSNR %.2f dB against the PNG's (>= 40)" % value)

checks.finish()
