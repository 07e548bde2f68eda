#!/usr/bin/env python3
"""`ndrender preview` as a user runs it, over HTTP on 127.0.0.1 (no browser; the page's own
behaviour is tested in the browser tests):

  - it prints the URL and serves the viewer page at / and the state at /state;
  - any other path is a 404, "../" and "%2e%2e" included: nothing of the disk is served;
  - editing the scene file makes /state's version change within 2 s;
  - a bad edit puts the CLI's one error line into /state and on the terminal, keeps the version
    (the last good page stays), and fixing the file brings a new version;
  - SIGINT stops it at once (within 2 s), exit 0.

usage: preview_test.py NDRENDER SOURCE_DIR WORK_DIR; prints "preview: all checks passed".
"""
import json
import os
import shutil
import signal
import subprocess
import sys
import threading
import time
import urllib.error
import urllib.request

ndrender, source, work = sys.argv[1:4]
shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
scene = os.path.join(work, "cube.json")
GOOD = '{"dim": 4, "objects": [{"shape": "hypercube"}]}\n'
with open(scene, "w") as f:
    f.write(GOOD)
with open(os.path.join(work, "secret.txt"), "w") as f:
    f.write("not to be served\n")

failures = []


def check(ok, what):
    print(("ok: " if ok else "FAIL: ") + what)
    if not ok:
        failures.append(what)


server = subprocess.Popen([ndrender, "preview", scene, "--port", "0"], stdout=subprocess.PIPE,
                          stderr=subprocess.PIPE, text=True)
stdout_lines, stderr_lines = [], []


def read(stream, into):
    for line in stream:
        into.append(line)


threading.Thread(target=read, args=(server.stdout, stdout_lines), daemon=True).start()
threading.Thread(target=read, args=(server.stderr, stderr_lines), daemon=True).start()


def wait_for(predicate, seconds):
    end = time.time() + seconds
    while time.time() < end:
        value = predicate()
        if value:
            return value
        time.sleep(0.05)
    return predicate()


def url_line():
    for line in stdout_lines:
        if "http://127.0.0.1:" in line:
            return line
    return None


try:
    line = wait_for(url_line, 10)
    check(line is not None, "it prints the URL: %r" % (line,))
    base = line.split("at ")[1].split(" ")[0].rstrip("/")

    def get(path):
        try:
            with urllib.request.urlopen(base + path, timeout=5) as r:
                return r.status, r.read().decode()
        except urllib.error.HTTPError as e:
            return e.code, ""

    def state():
        return json.loads(get("/state")[1])

    status, page = get("/")
    check(status == 200 and "<html" in page.lower(), "/ serves the page (%d)" % status)
    check("/state" in page, "the page polls /state")
    first = state()
    check(first["version"] >= 1 and first["error"] == "", "/state: %r" % first)
    for path in ["/cube.json", "/secret.txt", "/../secret.txt", "/..%2fsecret.txt",
                 "/%2e%2e/secret.txt", "/../../../etc/passwd", "/%2e%2e/%2e%2e/etc/passwd",
                 "/state/../secret.txt", "/index.html"]:
        code = get(path)[0]
        check(code == 404, "%s is a 404 (%d)" % (path, code))

    # An edit: a new version within 2 s.
    t0 = time.time()
    with open(scene, "w") as f:
        f.write('{"dim": 5, "objects": [{"shape": "simplex"}]}\n')
    newer = wait_for(lambda: state()["version"] > first["version"], 2.0)
    check(bool(newer), "an edit gives a new version within 2 s (%.2f s)" % (time.time() - t0))
    version = state()["version"]

    # A bad edit: the error line, the same version; on the terminal too.
    with open(scene, "w") as f:
        f.write('{"dim": 4, "objects": [{"shape": "hypercub"}]}\n')
    bad = wait_for(lambda: state()["error"], 2.0)
    check(bool(bad) and bad.startswith("ndrender: error: ") and "hypercub" in bad,
          "a bad edit shows the error line: %r" % bad)
    check(state()["version"] == version, "the last good page stays")
    check(wait_for(lambda: any("unknown shape" in l for l in stderr_lines), 2.0),
          "the error line is on the terminal")
    with open(scene, "w") as f:
        f.write(GOOD)
    fixed = wait_for(lambda: state()["version"] > version and not state()["error"], 2.0)
    check(bool(fixed), "fixing the file brings a new version and clears the error")

    # Ctrl-C: at once, exit 0.
    t0 = time.time()
    server.send_signal(signal.SIGINT)
    try:
        code = server.wait(timeout=5)
    except subprocess.TimeoutExpired:
        code = None
    check(code == 0 and time.time() - t0 < 2.0,
          "SIGINT stops it at once (exit %r after %.2f s)" % (code, time.time() - t0))
finally:
    if server.poll() is None:
        server.kill()
        server.wait()

if failures:
    print("%d checks failed" % len(failures))
    sys.exit(1)
print("preview: all checks passed")
