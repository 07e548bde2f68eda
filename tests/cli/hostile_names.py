#!/usr/bin/env python3
"""Every kind of line ndrender prints, with hostile names in it, reaches the terminal printable.

usage: hostile_names.py NDRENDER WORKDIR

The names (object names, the scene file's path, -o and --video paths, an unknown key) hold
control characters, ESC [2J (clear the screen), BEL, U+202E (right-to-left override), U+2028, a
newline and a byte that is not UTF-8. Each run's stdout and stderr must be well-formed UTF-8 lines
with no control character but the newline that ends each line, none of the characters that
reorder text (cli/message.h, core/error.h printable()), and every stderr line must stay under
1 000 characters. The kinds: error (a scene's, a file's, the command line's), warning, interrupted
(SIGINT), and on stdout the check summary, "wrote …" (still, glTF), "rendered … into …",
"removed …" (--clean), --list-frames, and `frames` (list, --missing, --check).
"""
import json
import os
import shutil
import signal
import subprocess
import sys
import time

NDRENDER, WORK = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
HOSTILE = "h\x1b[2J\x07\u202e\u2028\nx\x7f\u009b"  # as text, for JSON strings
HOSTILE_BYTES = HOSTILE.encode() + b"\xff"  # and a byte that is not UTF-8, for paths
FORBIDDEN = {0x7F, 0x061C, 0x200E, 0x200F, 0x2028, 0x2029} | set(range(0x202A, 0x202F)) | set(
    range(0x2066, 0x206A)) | set(range(0x80, 0xA0))
checked = []


def check_bytes(label, data, is_stderr):
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError as e:
        sys.exit(f"{label}: output is not UTF-8 ({e}): {data[:400]!r}")
    if text and not text.endswith("\n"):
        sys.exit(f"{label}: output does not end in a newline: {data[-200:]!r}")
    for line in text.split("\n")[:-1]:
        bad = [c for c in line if ord(c) < 0x20 or ord(c) in FORBIDDEN]
        if bad:
            sys.exit(f"{label}: a line holds {[hex(ord(c)) for c in bad]}: {line[:300]!r}")
        if is_stderr and len(line) >= 1000:
            sys.exit(f"{label}: a message of {len(line)} characters: {line[:200]!r}…")
        if is_stderr and line.startswith("\r"):
            line = line.lstrip("\r")
        if is_stderr and not line.startswith("ndrender") and "\r" not in line:
            sys.exit(f"{label}: a stderr line without its head: {line[:300]!r}")


def run(label, args, expect_exit, must_show=(), stdin_signal=False):
    """Runs ndrender with `args` (bytes or str); checks the exit code and both streams."""
    argv = [os.fsencode(NDRENDER)] + [a if isinstance(a, bytes) else a.encode() for a in args]
    if stdin_signal:
        p = subprocess.Popen(argv, stdout=subprocess.PIPE, stderr=subprocess.PIPE, cwd=WORK)
        time.sleep(1.5)
        p.send_signal(signal.SIGINT)
        out, err = p.communicate(timeout=120)
        code = p.returncode
    else:
        r = subprocess.run(argv, capture_output=True, cwd=WORK, timeout=300)
        out, err, code = r.stdout, r.stderr, r.returncode
    if code != expect_exit:
        sys.exit(f"{label}: exit {code}, expected {expect_exit}; stderr: {err[:600]!r}")
    check_bytes(label + " (stdout)", out, False)
    check_bytes(label + " (stderr)", err, True)
    for what in must_show:
        if what.encode() not in out + err:
            sys.exit(f"{label}: expected {what!r} in the output; stdout {out[:400]!r}, "
                     f"stderr {err[:400]!r}")
    checked.append(label)


def write_scene(path, scene):
    with open(path, "w", encoding="utf-8") as f:
        json.dump(scene, f, indent=1)


def main():
    shutil.rmtree(WORK, ignore_errors=True)
    os.makedirs(WORK)
    dir_b = os.path.join(os.fsencode(WORK), HOSTILE_BYTES)
    os.makedirs(dir_b)
    scene_b = os.path.join(dir_b, HOSTILE_BYTES + b".json")
    scene = {
        "dim": 4, "image": {"width": 48, "height": 32}, "animation": {"frames": 3},
        "objects": [
            {"name": "cube " + HOSTILE, "shape": "hypercube",
             "keys": [{"frame": 0}, {"frame": 2, "rotations": [[0, 3, 30]]}]},
            # A mesh without faces but with face_opacity: a warning that names the object.
            {"name": "mesh " + HOSTILE, "style": {"face_opacity": 0.5},
             "shape": {"type": "mesh", "vertices": [[0, 0, 0, 0], [1, 0, 0, 0]],
                       "edges": [[0, 1]]}}]}
    write_scene(scene_b, scene)
    out_dir = os.path.join(dir_b, b"frames " + HOSTILE_BYTES)
    still = os.path.join(dir_b, b"still " + HOSTILE_BYTES + b".png")

    run("check", ["check", scene_b], 0, ["Scene ", "\\x1b[2J", "\\u202E", "ndrender: warning: "])
    run("still", ["render", scene_b, "--frame", "0", "-o", still], 0, ["wrote ", "\\n"])
    run("list-frames", ["render", scene_b, "-o", out_dir, "--list-frames"], 0, ["0 "])
    run("render", ["render", scene_b, "-o", out_dir], 0, ["rendered 3 frames", "\\xff"])
    run("frames list", ["frames", scene_b, "-o", out_dir], 0, ["2 "])
    run("frames check", ["frames", scene_b, "-o", out_dir, "--check"], 0, ["OK in"])
    os.remove(os.path.join(out_dir, b"frame_0001.png"))
    run("frames missing", ["frames", scene_b, "-o", out_dir, "--check"], 1, ["missing 1 "])
    run("frames --missing", ["frames", scene_b, "-o", out_dir, "--missing"], 0, ["1 "])
    run("clean", ["render", scene_b, "-o", out_dir, "--clean"], 0, ["removed "])
    run("gltf", ["export", "gltf", scene_b, "-o", os.path.join(dir_b, HOSTILE_BYTES + b".gltf")],
        0, ["wrote "])

    # Errors: a missing file, an unknown key, a bad option value, a bad -o.
    run("missing scene", ["check", os.path.join(dir_b, b"no " + HOSTILE_BYTES + b".json")], 2,
        ["ndrender: error: "])
    bad = dict(scene)
    bad[HOSTILE * 40] = 1  # an unknown key, long and hostile
    bad_b = os.path.join(dir_b, b"bad " + HOSTILE_BYTES + b".json")
    write_scene(bad_b, bad)
    run("unknown key", ["check", bad_b], 2, ["unknown key"])
    long_key = dict(scene)
    long_key["k" * 3_000_000] = 1
    write_scene(bad_b, long_key)
    run("3 MB key", ["check", bad_b], 2, ["unknown key"])
    run("bad option", ["render", scene_b, "--frames", HOSTILE_BYTES], 2, ["ndrender: error: "])
    run("bad command", [HOSTILE_BYTES], 2, ["ndrender: error: "])

    # Interrupted: a render long enough to be stopped by SIGINT.
    slow = dict(scene)
    slow["animation"] = {"frames": 100000}
    slow["image"] = {"width": 640, "height": 480}
    slow_b = os.path.join(dir_b, b"slow " + HOSTILE_BYTES + b".json")
    write_scene(slow_b, slow)
    run("interrupted", ["render", slow_b, "-o", os.path.join(dir_b, b"slow " + HOSTILE_BYTES),
                        "--threads", "1"], 130, ["ndrender: interrupted: "], stdin_signal=True)
    print("printable in every run: " + ", ".join(checked))


main()
