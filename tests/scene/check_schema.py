#!/usr/bin/env python3
"""check_schema.py SCHEMA DIR [--reject FILE...]: every DIR/*.json scene passes the JSON Schema, and
every --reject file fails it (so that the test proves the schema is not vacuous).

Scenes are JSON with comments; the comments are stripped here the way nlohmann's ignore_comments
reads them (// to the end of the line, /* ... */), leaving strings untouched.
Needs Debian's python3-jsonschema (renderer/tools/setup.sh --tests installs it)."""
import json
import pathlib
import sys

import jsonschema


def strip_comments(text):
    out, i, n = [], 0, len(text)
    while i < n:
        c = text[i]
        if c == '"':
            j = i + 1
            while j < n and text[j] != '"':
                j += 2 if text[j] == "\\" else 1
            out.append(text[i:j + 1])
            i = j + 1
        elif text.startswith("//", i):
            while i < n and text[i] != "\n":
                i += 1
        elif text.startswith("/*", i):
            end = text.find("*/", i + 2)
            i = n if end < 0 else end + 2
            out.append(" ")
        else:
            out.append(c)
            i += 1
    return "".join(out)


def main(argv):
    schema_path, scene_dir = pathlib.Path(argv[1]), pathlib.Path(argv[2])
    reject = [pathlib.Path(p) for p in argv[argv.index("--reject") + 1:]] if "--reject" in argv else []
    schema = json.loads(schema_path.read_text())
    jsonschema.Draft202012Validator.check_schema(schema)
    validator = jsonschema.Draft202012Validator(schema)
    failures = 0
    scenes = sorted(p for p in scene_dir.glob("*.json") if not p.name.endswith(".schema.json"))
    if not scenes:
        print(f"no scenes in {scene_dir}")
        return 1
    for path in scenes:
        errors = list(validator.iter_errors(json.loads(strip_comments(path.read_text()))))
        for e in errors:
            print(f"{path}: /{'/'.join(map(str, e.absolute_path))}: {e.message}")
        failures += bool(errors)
    for path in reject:
        try:
            document = json.loads(strip_comments(path.read_text()))
        except json.JSONDecodeError:
            continue  # a syntax error is rejected before any schema
        if validator.is_valid(document):
            print(f"{path}: the schema accepts this bad scene; expected it to reject it")
            failures += 1
    print(f"{len(scenes)} scenes checked, {len(reject)} bad scenes expected to fail, {failures} problems")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
