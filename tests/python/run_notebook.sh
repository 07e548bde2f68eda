#!/usr/bin/env bash
# run_notebook.sh NOTEBOOK OUT_DIR: executes NOTEBOOK headless (no server, no browser) with
# jupyter-nbconvert and the python3 kernel, writes the executed copy into OUT_DIR, and checks that
# it has no error output and that the scene came out inline (the HTML viewer in an iframe).
# Exit 77 (ctest's skip) with a message when jupyter-nbconvert or ipykernel is missing.
set -euo pipefail
notebook=$1
out=$2
if ! command -v jupyter-nbconvert >/dev/null 2>&1; then
  echo "skipped: jupyter-nbconvert is missing (Debian: apt-get install jupyter-nbconvert)"; exit 77
fi
if ! /usr/bin/python3 -c 'import ipykernel' >/dev/null 2>&1; then
  echo "skipped: the python3 kernel is missing (Debian: apt-get install python3-ipykernel)"; exit 77
fi
mkdir -p "$out"
name=$(basename "$notebook" .ipynb)
# A private Jupyter runtime folder: nothing is left in ~/.local/share/jupyter.
export JUPYTER_RUNTIME_DIR="$out/runtime"
# ipykernel 6 warns about frozen modules and its debugger on stderr; neither matters here.
export PYDEVD_DISABLE_FILE_VALIDATION=1
jupyter-nbconvert --to notebook --execute "$notebook" --output-dir "$out" --output "$name" \
  --ExecutePreprocessor.timeout=600 --ExecutePreprocessor.kernel_name=python3
executed=$out/$name.ipynb
/usr/bin/python3 - "$executed" <<'PY'
import json, sys
nb = json.load(open(sys.argv[1]))
outputs = [o for c in nb["cells"] if c["cell_type"] == "code" for o in c.get("outputs", [])]
errors = [o for o in outputs if o.get("output_type") == "error"]
assert not errors, errors
html = [o["data"]["text/html"] for o in outputs if "text/html" in o.get("data", {})]
html = ["".join(h) if isinstance(h, list) else h for h in html]
assert any('<iframe srcdoc="' in h and 'ndrenderViewer' in h for h in html), "no inline viewer in the output"
print(f"{sys.argv[1]}: {len(nb['cells'])} cells executed, the viewer is inline")
PY
