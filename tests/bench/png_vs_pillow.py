#!/usr/bin/python3
"""PNG file sizes against Pillow: the four frames of bench_png's size table rendered by
`ndrender render` with each --png-compression, and the same pixels saved by Pillow's default
`Image.save("x.png")` (Debian's python3-pil). Prints each size as a ratio to Pillow's, and the
geometric mean; checks that the pixels are the same.

usage: tests/bench/png_vs_pillow.py [NDRENDER]   (default build/renderer/ndrender)
"""
import math
import os
import subprocess
import sys
import tempfile

from PIL import Image

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
NDRENDER = sys.argv[1] if len(sys.argv) > 1 else os.path.join(ROOT, "build/renderer/ndrender")
FRAMES = [  # name, scene, frame, extra arguments
    ("paper_fig1", "scenes/paper_fig1.json", 0, []),
    ("cell120_cells", "scenes/cell120_cells.json", 10, ["--width", "1920", "--height", "1080"]),
    ("cube12_1920", "tests/bench/cube12_1920.json", 9, []),
    ("points_6d_clusters", "scenes/points_6d_clusters.json", 10, []),
]
MODES = ["fast", "small"]

logs = {m: [] for m in MODES}
with tempfile.TemporaryDirectory() as tmp:
    print("%-20s %10s %8s %8s" % ("frame", "Pillow B", "fast", "small"))
    for name, scene, frame, extra in FRAMES:
        files = {}
        for mode in MODES:
            files[mode] = os.path.join(tmp, "%s_%s.png" % (name, mode))
            subprocess.run([NDRENDER, "render", os.path.join(ROOT, scene), "--frame", str(frame),
                            "--png-compression", mode, "-q", "-o", files[mode]] + extra, check=True)
        image = Image.open(files["fast"]).convert("RGB")
        pillow = os.path.join(tmp, name + "_pillow.png")
        image.save(pillow)
        if Image.open(files["small"]).convert("RGB").tobytes() != image.tobytes():
            sys.exit("%s: the small encoder's pixels differ" % name)
        base = os.path.getsize(pillow)
        ratios = [os.path.getsize(files[m]) / base for m in MODES]
        for m, r in zip(MODES, ratios):
            logs[m].append(math.log(r))
        print("%-20s %10d %7.3fx %7.3fx" % (name, base, *ratios))
print("%-20s %10s %7.3fx %7.3fx" % ("geometric mean", "",
                                    *(math.exp(sum(v) / len(v)) for v in logs.values())))
