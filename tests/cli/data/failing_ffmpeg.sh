#!/bin/sh
# A stand-in for ffmpeg that fails the way a real one does: it reads a little, prints its cause
# first and the noise after it, and exits 1 (ndrender must report the first line, exit 3, and leave
# no file). Used through NDRENDER_FFMPEG by tests/cli/video.cmake.
head -c 1000 >/dev/null
echo "[libx264 @ 0x55] width not divisible by 2 (161x121)" >&2
echo "Error initializing output stream 0:0 -- Error while opening encoder" >&2
echo "Conversion failed!" >&2
exit 1
