#!/usr/bin/env python3
"""`ndrender render --video FILE.gif`: one palette that keeps the scene's colours.

usage: gif_quality_test.py NDRENDER SOURCE_DIR OUT_DIR

For paper_fig1 (black on white, a black trail; 30 frames) and the hue-cued 24-cell of
scenes/cell24.json (aquamarine edges shifting to blue with depth, white vertices, on near black;
24 frames), both at 160x120: the GIF has every frame at
full size; against the PNG frames the mean CIEDE2000 per pixel is <= 3 (ciede2000.py, checked
against Sharma et al.'s data), and each style colour of the scene (edges, vertices, trails,
depth-cue end) keeps a match: where the PNG frames hold a pixel within ΔE 5 of that colour, the
GIF holds one within ΔE 5 too (the colour as drawn in the PNG frames is the reference, so a
cue end or a thin edge that never reaches the pure style colour is judged by what was drawn).
The old 52-colour preview turned coloured trails black; these checks fail on that.
"""
import os
import re
import shutil
import sys

import numpy as np

from ciede2000 import ciede2000, srgb_to_lab
from media_tools import Checks, decode, ffprobe, run

ndrender, source, out = sys.argv[1], sys.argv[2], sys.argv[3]
shutil.rmtree(out, ignore_errors=True)
os.makedirs(out)
checks = Checks()

MEAN_LIMIT = 3.0    # mean ΔE00 per pixel: hard to see, and room for the dither
COLOUR_LIMIT = 5.0  # a style colour is "kept" within this ΔE00


def hex_rgb(text):
    return np.array([int(text[i:i + 2], 16) for i in (1, 3, 5)])


def srgb8_to_linear(rgb):
    c = np.asarray(rgb, dtype=np.float64) / 255.0
    return np.where(c <= 0.04045, c / 12.92, ((c + 0.055) / 1.055) ** 2.4)


def linear_to_srgb8(lin):
    lin = np.clip(lin, 0.0, 1.0)
    c = np.where(lin <= 0.0031308, 12.92 * lin, 1.055 * lin ** (1 / 2.4) - 0.055)
    return np.round(c * 255.0)


def style_colours(scene_path):
    """The colours a one-style scene draws: "key": sRGB. Edges, vertices and trails as given;
    the depth cue's far end as raster/depth_cue.h computes it in linear light: hue, the colour
    moved by depth_cue_strength k toward depth_color; fade, toward the background."""
    text = open(scene_path, encoding="utf-8").read()

    def value(key, default=None):
        found = re.findall(r'"%s"\s*:\s*("#[0-9a-fA-F]{6}"|"[a-z]+"|[0-9.]+)' % key, text)
        return found[0].strip('"') if found else default

    colours = {}  # key → colour; a colour given twice is kept under its first key
    for key in ("edge_color", "vertex_color"):
        if value(key):
            colours[key] = hex_rgb(value(key))
    # "color" (no prefix) is a trail's key only.
    for i, hexa in enumerate(re.findall(r'"color"\s*:\s*"(#[0-9a-fA-F]{6})"', text)):
        colours["trail %d" % i] = hex_rgb(hexa)
    cue = value("depth_cue", "fade")
    k = float(value("depth_cue_strength", "0.6"))
    end = hex_rgb(value("depth_color", "#5995ff")) if cue == "hue" else hex_rgb(value("background"))
    if cue in ("hue", "fade"):
        for key in ("edge_color", "vertex_color"):
            if key in colours:
                far = (1 - k) * srgb8_to_linear(colours[key]) + k * srgb8_to_linear(end)
                colours[key + " (%s end)" % cue] = linear_to_srgb8(far)
    unique = {}
    for key, rgb in colours.items():
        if not any(np.array_equal(rgb, seen) for seen in unique.values()):
            unique[key] = rgb
    return unique


cases = [
    ("paper_fig1", os.path.join(source, "scenes", "paper_fig1.json"), ["--frames", "0-29"]),
    ("cell24", os.path.join(source, "scenes", "cell24.json"), ["--frames", "0-23"]),
]
DRAWN_PIXELS = 20  # a colour is drawn when this many pixels (a few vertex dots) are within ΔE00 2


def colour_checks(name, scene, reference, got, report):
    """The two checks (mean ΔE00, style colours kept) of a GIF's frames `got` against the PNG frames `reference`; calls
    report(ok, text) for each and returns how many failed."""
    failed = 0

    def check(ok, text):
        nonlocal failed
        failed += 0 if ok else 1
        report(ok, text)

    lab_ref = srgb_to_lab(reference)
    lab_gif = srgb_to_lab(got)
    mean = float(np.mean(ciede2000(lab_ref, lab_gif)))
    check(mean <= MEAN_LIMIT, "%s: mean ΔE00 per pixel %.3f (<= %.1f)" % (name, mean, MEAN_LIMIT))
    ref_pixels = lab_ref.reshape(-1, 3)
    gif_colours = np.unique(lab_gif.reshape(-1, 3), axis=0)
    checked = 0
    for key, rgb in style_colours(scene).items():
        target = srgb_to_lab(rgb)
        near = int(np.count_nonzero(ciede2000(ref_pixels, target) <= 2.0))
        if near < DRAWN_PIXELS:
            print("note %s: %s #%02x%02x%02x is not drawn in the PNG frames (%d pixels within "
                  "ΔE00 2); not checked" % (name, key, *rgb.astype(int), near))
            continue
        checked += 1
        d_gif = ciede2000(gif_colours, target).min()
        check(d_gif <= COLOUR_LIMIT, "%s: %s #%02x%02x%02x (%d pixels in the PNG frames) is "
              "within ΔE00 %.2f in the GIF (<= %.0f)" % (name, key, *rgb.astype(int), near, d_gif,
                                                        COLOUR_LIMIT))
    # At least the edge colour, the vertex or trail colour and a cue end: never vacuous.
    check(checked >= 3, "%s: %d style colours checked (>= 3)" % (name, checked))
    return failed


W, H = 160, 120
for name, scene, extra in cases:
    frames_dir = os.path.join(out, name)
    gif = os.path.join(out, name + ".gif")
    run([ndrender, "render", scene, "--width", str(W), "--height", str(H), *extra, "-q",
         "-o", frames_dir, "--video", gif])
    pngs = sorted(f for f in os.listdir(frames_dir) if f.endswith(".png"))
    reference = np.stack([decode(os.path.join(frames_dir, f), W, H)[0] for f in pngs])
    stream, _ = ffprobe(gif)
    checks.check((stream["width"], stream["height"]) == (W, H),
                 "%s: GIF is %dx%d (full size)" % (name, stream["width"], stream["height"]))
    got = decode(gif, W, H)
    checks.check(len(got) == len(reference),
                 "%s: %d GIF frames (expected %d)" % (name, len(got), len(reference)))
    if len(got) == len(reference):
        colour_checks(name, scene, reference, got, checks.check)
    # The control: an 8-colour palette must fail these checks, so they can fail.
    if name == "cell24":
        poor = os.path.join(out, name + "_8.gif")
        run([ndrender, "render", scene, "--width", str(W), "--height", str(H), *extra, "-q",
             "--video", poor, "--gif-colors", "8", "--gif-dither", "none"])
        lines = []
        misses = colour_checks(name + " (8 colours)", scene, reference, decode(poor, W, H),
                               lambda ok, text: lines.append(("ok   " if ok else "miss ") + text))
        print("\n".join("     control: " + line for line in lines))
        checks.check(misses > 0, "the checks fail on an 8-colour GIF (%d misses)" % misses)

# Options: --gif-width scales (height in ratio), --gif-colors limits the palette.
gif = os.path.join(out, "small.gif")
scene = cases[1][1]
run([ndrender, "render", scene, "--width", str(W), "--height", str(H), "--frames", "0-5", "-q",
     "--video", gif, "--gif-width", "80", "--gif-colors", "16",
     "--gif-dither", "none"])
stream, _ = ffprobe(gif)
checks.check((stream["width"], stream["height"]) == (80, 60),
             "--gif-width 80: %dx%d" % (stream["width"], stream["height"]))
colours = len(np.unique(decode(gif, 80, 60).reshape(-1, 3), axis=0))
checks.check(colours <= 16, "--gif-colors 16: %d colours used" % colours)

checks.finish()
