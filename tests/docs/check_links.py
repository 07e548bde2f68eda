#!/usr/bin/env python3
"""Checks the relative links of every Markdown file in the repository.

    python3 tests/docs/check_links.py [REPO_ROOT]
    python3 tests/docs/check_links.py --self-test

Every relative link or image target in every *.md (inline links, reference definitions, and the
src/href of inline HTML) must name a file or folder of the tree a clone gets: the files git tracks
plus untracked files that are not ignored (so a new file counts before its first commit, while
out/, build*/ and node_modules/ never do). A target must not leave the repository. An anchor
(`#name` in the same file, `other.md#name`) must match a heading of that file, by GitHub's rule
for heading ids, or an explicit id/name attribute. Code blocks and code spans are not read.
External links (http:, https:, mailto:, …) are not checked: the test must not need the network.

Prints one line per broken link, `file:line: target: what is wrong`, and exits 1 if there is any;
exits 0 and prints a count otherwise. Outside a git checkout, every file on disk counts.
--self-test runs the checker on a small tree with known broken links and fails unless it reports
exactly those.
"""

import os
import re
import subprocess
import sys
import tempfile
import urllib.parse

SKIPPED_DIRS = {"node_modules", ".git"}
SCHEME = re.compile(r"^[A-Za-z][A-Za-z0-9+.-]*:")
FENCE = re.compile(r"^ {0,3}(`{3,}|~{3,})")
HEADING = re.compile(r"^ {0,3}(#{1,6})\s+(.*?)\s*#*\s*$")
SETEXT_UNDERLINE = re.compile(r"^ {0,3}(=+|-+)\s*$")
REFERENCE_DEFINITION = re.compile(r"^ {0,3}\[[^\]]+\]:\s*(<[^>]*>|\S+)")
HTML_ATTRIBUTE = re.compile(r"""<(?:a|img|source)\b[^>]*?\b(?:href|src)\s*=\s*["']([^"']+)["']""",
                            re.IGNORECASE)
HTML_ANCHOR = re.compile(r"""<[a-z]+\b[^>]*?\b(?:id|name)\s*=\s*["']([^"']+)["']""",
                         re.IGNORECASE)
CODE_SPAN = re.compile(r"(`+)(.+?)\1")


def is_build_dir(name):
    return name.startswith("build")


def tree_files(root, use_git=True):
    """The repository's files as a clone has them, relative paths with '/'."""
    try:
        if not use_git:
            raise OSError("git not wanted")
        out = subprocess.run(
            ["git", "-C", root, "ls-files", "-z", "--cached", "--others", "--exclude-standard"],
            check=True, capture_output=True).stdout
        files = {f for f in out.decode("utf-8").split("\0") if f}
        # A file deleted in the working tree is not there to link to.
        return {f for f in files if os.path.isfile(os.path.join(root, f))}
    except (OSError, subprocess.CalledProcessError):
        files = set()
        for folder, dirs, names in os.walk(root):
            dirs[:] = [d for d in dirs if d not in SKIPPED_DIRS and not is_build_dir(d)]
            for name in names:
                files.add(os.path.relpath(os.path.join(folder, name), root).replace(os.sep, "/"))
        return files


def tree_dirs(files):
    dirs = {""}
    for f in files:
        parts = f.split("/")[:-1]
        for i in range(1, len(parts) + 1):
            dirs.add("/".join(parts[:i]))
    return dirs


def markdown_files(files):
    return sorted(f for f in files if f.endswith(".md") and not any(
        part in SKIPPED_DIRS or is_build_dir(part) for part in f.split("/")[:-1]))


def prose_lines(text):
    """(line number, line, line with its code spans blanked out) for the lines outside fenced and
    indented code blocks."""
    fence = None
    previous_blank = True
    in_indented_code = False
    for number, line in enumerate(text.splitlines(), start=1):
        match = FENCE.match(line)
        if fence:
            if match and match.group(1)[0] == fence[0] and len(match.group(1)) >= len(fence):
                fence = None
            continue
        if match:
            fence = match.group(1)
            continue
        blank = not line.strip()
        indented = line.startswith("    ") or line.startswith("\t")
        in_indented_code = indented and not blank and (previous_blank or in_indented_code)
        previous_blank = blank
        if in_indented_code:
            continue
        yield number, line, CODE_SPAN.sub(lambda m: " " * len(m.group(0)), line)


def inline_targets(line):
    """The targets of [text](target) and ![alt](target "title") in one line."""
    for start in [m.end() for m in re.finditer(r"\]\(", line)]:
        depth, end = 0, start
        while end < len(line):
            c = line[end]
            if c == "(":
                depth += 1
            elif c == ")":
                if depth == 0:
                    break
                depth -= 1
            end += 1
        inside = line[start:end].strip()
        if inside.startswith("<"):
            yield inside[1:inside.find(">")] if ">" in inside else inside[1:]
        elif inside:
            yield inside.split()[0]


def link_targets(text):
    for number, _, line in prose_lines(text):
        for target in inline_targets(line):
            yield number, target
        match = REFERENCE_DEFINITION.match(line)
        if match:
            yield number, match.group(1).strip("<>")
        for match in HTML_ATTRIBUTE.finditer(line):
            yield number, match.group(1)


def plain_heading_text(heading):
    text = re.sub(r"!?\[([^\]]*)\]\([^)]*\)", r"\1", heading)  # links and images: their text
    text = re.sub(r"<[^>]+>", "", text)  # inline HTML
    return text.replace("`", "")


def github_slug(heading):
    """GitHub's id for a heading: lower case, punctuation dropped (letters, digits, spaces, '-'
    and '_' kept), spaces to '-'."""
    text = plain_heading_text(heading).strip().lower()
    text = "".join(c for c in text if c.isalnum() or c in " -_")
    return text.replace(" ", "-")


def anchors(text):
    """Every anchor a link into this Markdown text may name."""
    found, seen = set(), {}

    def add(heading):
        slug = github_slug(heading)
        count = seen.get(slug, 0)
        seen[slug] = count + 1
        found.add(slug if count == 0 else f"{slug}-{count}")

    previous = ""
    for _, line, _ in prose_lines(text):
        match = HEADING.match(line)
        if match:
            add(match.group(2))
        elif SETEXT_UNDERLINE.match(line) and previous.strip() and previous[0] not in "|-*#>":
            add(previous.strip())  # "Heading" underlined with === or ---
        for m in HTML_ANCHOR.finditer(line):
            found.add(m.group(1))
        previous = line
    return found


def check_link(root, source, target, files, dirs, anchor_cache):
    """What is wrong with one link target, or None."""
    if SCHEME.match(target) or target.startswith("//"):
        return None  # external: not checked
    path_part, _, anchor = target.partition("#")
    path_part = urllib.parse.unquote(path_part)
    anchor = urllib.parse.unquote(anchor)
    if path_part.startswith("/"):
        return "an absolute path; use a path relative to " + source
    if path_part:
        joined = os.path.normpath(os.path.join(os.path.dirname(source), path_part))
        resolved = joined.replace(os.sep, "/")
        if resolved == ".":
            resolved = ""
        if resolved == ".." or resolved.startswith("../"):
            return "leaves the repository (a clone has nothing there)"
        if resolved not in files and resolved not in dirs:
            if os.path.exists(os.path.join(root, resolved)):
                return "exists here but not in a clone (ignored or a build output)"
            return "no such file or folder in the repository"
    else:
        resolved = source
    if anchor:
        if not resolved.endswith(".md") or resolved not in files:
            return None  # anchors into non-Markdown files (source lines, …) are not checked
        if resolved not in anchor_cache:
            with open(os.path.join(root, resolved), encoding="utf-8") as f:
                anchor_cache[resolved] = anchors(f.read())
        if anchor not in anchor_cache[resolved]:
            return f"no heading in {resolved} has the anchor #{anchor}"
    return None


def check_tree(root, use_git=True):
    """(problems as (source, line, target, what), links checked, Markdown files read)."""
    files = tree_files(root, use_git)
    dirs = tree_dirs(files)
    anchor_cache = {}
    problems, checked = [], 0
    documents = markdown_files(files)
    for source in documents:
        with open(os.path.join(root, source), encoding="utf-8") as f:
            text = f.read()
        for number, target in link_targets(text):
            checked += 1
            problem = check_link(root, source, target, files, dirs, anchor_cache)
            if problem:
                problems.append((source, number, target, problem))
    return problems, checked, len(documents)


# --self-test: a small tree with known good and broken links, so that the checker is shown to
# find each kind of broken link and to pass the good ones (and code, which is not read).
SELF_TEST_TREE = {
    "README.md": """# Title

## Second heading: with `code`, punctuation & a (note)

Good: [file](docs/guide.md), [folder](docs/), [anchor](#title),
[anchor with punctuation](#second-heading-with-code-punctuation--a-note),
[other file's setext heading](docs/guide.md#usage-notes), ![image](docs/pic.png "title"),
[external](https://example.com/missing.md), [in a table](docs/guide.md) | x |.
Broken: [missing](docs/missing.md), [anchor](#no-heading), [other anchor](docs/guide.md#nope),
[outside](../outside.md), [absolute](/docs/guide.md), <img src="docs/none.png" alt="">.
Not read: `[code span](docs/code-span.md)`

```
[fenced](docs/fenced.md)
```

    [indented](docs/indented.md)
""",
    "docs/guide.md": "Usage notes\n===========\n\n[back](../README.md#title) [bad](../README.md#x)\n",
    "docs/pic.png": "",
}
SELF_TEST_BROKEN = {
    ("README.md", "docs/missing.md"),
    ("README.md", "#no-heading"),
    ("README.md", "docs/guide.md#nope"),
    ("README.md", "../outside.md"),
    ("README.md", "/docs/guide.md"),
    ("README.md", "docs/none.png"),
    ("docs/guide.md", "../README.md#x"),
}


def self_test():
    with tempfile.TemporaryDirectory() as root:
        for path, text in SELF_TEST_TREE.items():
            os.makedirs(os.path.join(root, os.path.dirname(path)), exist_ok=True)
            with open(os.path.join(root, path), "w", encoding="utf-8") as f:
                f.write(text)
        problems, _, _ = check_tree(root, use_git=False)
    found = {(source, target) for source, _, target, _ in problems}
    for source, target in sorted(SELF_TEST_BROKEN - found):
        print(f"self-test: {source}: {target} is broken but was not reported")
    for source, target in sorted(found - SELF_TEST_BROKEN):
        print(f"self-test: {source}: {target} was reported but is fine")
    if found != SELF_TEST_BROKEN:
        return 1
    print(f"self-test: all {len(SELF_TEST_BROKEN)} broken links found, no good one reported")
    return 0


def main(argv):
    if argv[1:] == ["--self-test"]:
        return self_test()
    default_root = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")
    root = os.path.abspath(argv[1] if len(argv) > 1 else default_root)
    problems, checked, documents = check_tree(root)
    for source, number, target, problem in problems:
        print(f"{source}:{number}: {target}: {problem}")
    if problems:
        print(f"{len(problems)} of {checked} links in {documents} Markdown files are broken")
        return 1
    print(f"all {checked} links in {documents} Markdown files checked: every relative one resolves")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
