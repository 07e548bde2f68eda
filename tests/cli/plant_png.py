#!/usr/bin/env python3
"""plant_png.py FILE KIND: replace a PNG frame with one of the same size that is not what the render
writes: KIND "grey" (an 8-bit greyscale PNG), "palette" (an 8-bit palette PNG), or "trailing" (the
frame itself with 4 bytes after IEND). Used by the frames/resume CLI tests."""
import struct
import sys
import zlib

path, kind = sys.argv[1], sys.argv[2]
data = open(path, "rb").read()
if kind == "trailing":
    open(path, "wb").write(data + b"junk")
    sys.exit(0)
width, height = struct.unpack(">II", data[16:24])


def chunk(kind_, body):
    return struct.pack(">I", len(body)) + kind_ + body + struct.pack(">I", zlib.crc32(kind_ + body))


colour_type = {"grey": 0, "palette": 3}[kind]
rows = b"".join(b"\0" + bytes(width) for _ in range(height))
png = b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, colour_type, 0, 0, 0))
if colour_type == 3:
    png += chunk(b"PLTE", bytes(3))
png += chunk(b"IDAT", zlib.compress(rows)) + chunk(b"IEND", b"")
open(path, "wb").write(png)
