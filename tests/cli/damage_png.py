#!/usr/bin/env python3
"""damage_png.py FILE: flip 8 bytes in the middle of a PNG's first IDAT chunk and rewrite its CRC,
so the file stays whole, with right CRCs, and only its image data is damaged (as a faulty disk
or tool leaves it). Used by the frames/resume CLI tests."""
import struct
import sys
import zlib

path = sys.argv[1]
data = bytearray(open(path, "rb").read())
at = data.find(b"IDAT")
length = struct.unpack(">I", data[at - 4:at])[0]
middle = at + 4 + length // 2
for i in range(middle, middle + 8):
    data[i] ^= 0x5A
data[at + 4 + length:at + 8 + length] = struct.pack(">I", zlib.crc32(bytes(data[at:at + 4 + length])))
open(path, "wb").write(data)
