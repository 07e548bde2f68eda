"""Helpers for the media tests: run ndrender, ffprobe a file, decode frames through ffmpeg.

Every image is read through ffmpeg into numpy (rgb24 or rgba64le), so PNG frames, GIFs and
videos go through one decoder; videos are converted back to RGB with the BT.709 matrix and
limited range that ndrender writes and tags.
"""
import json
import subprocess
import sys

import numpy as np


def run(args, **kwargs):
    """Runs a command; on failure prints its output and exits 1."""
    result = subprocess.run(args, capture_output=True, text=True, **kwargs)
    if result.returncode != 0:
        print("FAILED (exit %d): %s\n%s%s" % (result.returncode, " ".join(map(str, args)),
                                               result.stdout, result.stderr))
        sys.exit(1)
    return result


def ffprobe(path):
    """The first video stream and the format of `path`, as ffprobe reports them."""
    out = run(["ffprobe", "-v", "error", "-count_frames", "-select_streams", "v:0",
               "-show_streams", "-show_format", "-of", "json", str(path)]).stdout
    info = json.loads(out)
    return info["streams"][0], info["format"]


def decode(path, width, height, frame=None, pix_fmt="rgb24", video=False):
    """Frames of `path` as uint8 (rgb24) or uint16 (rgba64le) arrays [n, h, w, c].

    frame: only that frame (0-based); video: convert from Y'CbCr with BT.709, limited range."""
    filters = []
    if frame is not None:
        filters.append("select=eq(n\\,%d)" % frame)
    if video:
        filters.append("scale=in_color_matrix=bt709:in_range=tv:flags=bicubic+accurate_rnd+full_chroma_int")
    cmd = ["ffmpeg", "-v", "error", "-nostdin", "-i", str(path)]
    if filters:
        cmd += ["-vf", ",".join(filters)]
    if frame is not None:
        cmd += ["-vsync", "0", "-frames:v", "1"]
    cmd += ["-f", "rawvideo", "-pix_fmt", pix_fmt, "-"]
    raw = subprocess.run(cmd, capture_output=True, check=True).stdout
    channels = 3 if pix_fmt == "rgb24" else 4
    dtype = np.uint8 if pix_fmt == "rgb24" else "<u2"
    data = np.frombuffer(raw, dtype=dtype)
    per_frame = width * height * channels
    if data.size == 0 or data.size % per_frame != 0:
        print("FAILED: %s decoded to %d values, not frames of %dx%dx%d" %
              (path, data.size, width, height, channels))
        sys.exit(1)
    return data.reshape(-1, height, width, channels)


def psnr(a, b, peak=255.0):
    """Peak signal-to-noise ratio over every channel of every pixel, in dB."""
    mse = np.mean((a.astype(np.float64) - b.astype(np.float64)) ** 2)
    return float("inf") if mse == 0 else 10.0 * np.log10(peak * peak / mse)


class Checks:
    """Collects pass/fail lines; exit status 1 if any failed."""

    def __init__(self):
        self.failed = 0

    def check(self, ok, text):
        print(("ok   " if ok else "FAIL ") + text)
        if not ok:
            self.failed += 1

    def finish(self):
        if self.failed:
            print("%d check(s) failed" % self.failed)
            sys.exit(1)
        print("all checks passed")
