#!/usr/bin/env python3
"""gif_timing.py FILE: "<images> images, delays <sorted distinct delays in 1/100 s>, <total> cs" of
a GIF, read block by block (used by tests/cli/video.cmake for the GIF frame-rate rule)."""
import sys

data = open(sys.argv[1], "rb").read()
assert data[:6] in (b"GIF87a", b"GIF89a"), "not a GIF"
at = 13 + (3 << ((data[10] & 7) + 1) if data[10] & 0x80 else 0)
images, delays = 0, []


def skip_sub_blocks(i):
    while data[i]:
        i += data[i] + 1
    return i + 1


while data[at] != 0x3B:
    if data[at] == 0x21:
        if data[at + 1] == 0xF9:
            delays.append(data[at + 4] | data[at + 5] << 8)
        at = skip_sub_blocks(at + 2)
    elif data[at] == 0x2C:
        flags = data[at + 9]
        at += 10 + (3 << ((flags & 7) + 1) if flags & 0x80 else 0) + 1
        at = skip_sub_blocks(at)
        images += 1
    else:
        raise SystemExit(f"unknown block {data[at]:#x} at {at}")
print(f"{images} images, delays {sorted(set(delays))}, {sum(delays)} cs")
