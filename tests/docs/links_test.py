#!/usr/bin/python3
"""docs.links: every relative link of README.md, CHANGELOG.md and
docs/**/*.md points to a file or folder of the repository, and every
#anchor to a heading of the linked Markdown file.

Checked: inline links and images, [text](target) and ![alt](target), and
reference definitions, [label]: target, outside fenced code blocks and
inline code. Links with a scheme (https:, mailto:) are not followed. A
target is resolved from the linking file's folder and must be a file the
repository holds (tracked, or new and not ignored by git: a link to a
generated file such as report/... is broken in a fresh clone) or a folder
holding such files. An anchor must be the GitHub slug of one of the
file's headings (lower case, punctuation other than '-' and '_' dropped,
spaces to '-', a repeated heading gets -1, -2, ...).

Usage: links_test.py --top REPO [FILE.md ...]
Exit status 0 when every link resolves, 1 otherwise (file:line, the link
and what is wrong, one line each).
"""

import argparse
import glob
import os
import re
import subprocess
import sys

_fence = re.compile(r"^\s*(`{3,}|~{3,})")
_inline = re.compile(r"!?\[(?:[^\[\]]|\[[^\]]*\])*\]\(\s*(<[^>]*>|[^)\s]+)(?:\s+\"[^\"]*\")?\s*\)")
_definition = re.compile(r"^\s{0,3}\[[^\]]+\]:\s*(<[^>]*>|\S+)")
_code_span = re.compile(r"(`+)(?:(?!\1).)+?\1")
_heading = re.compile(r"^\s{0,3}(#{1,6})\s+(.*?)\s*#*\s*$")
_scheme = re.compile(r"^[A-Za-z][A-Za-z0-9+.-]*:")


def prose_lines(path):
    """(line number, text) of the lines outside fenced code blocks, inline
    code removed."""
    fence = None
    for n, line in enumerate(open(path, encoding="utf-8"), 1):
        m = _fence.match(line)
        if fence is None:
            if m:
                fence = m.group(1)
                continue
            yield n, _code_span.sub("", line.rstrip("\n"))
        elif m and m.group(1)[0] == fence[0] and len(m.group(1)) >= len(fence) \
                and not line.strip()[len(m.group(1)):].strip():
            fence = None


def slug(text):
    """GitHub's anchor of a heading's text."""
    text = re.sub(r"!?\[([^\]]*)\]\([^)]*\)", r"\1", text)   # links: their text
    text = text.replace("`", "").strip().lower()
    text = re.sub(r"[^\w\- ]", "", text)
    return text.replace(" ", "-")


def anchors(path, cache={}):
    if path not in cache:
        seen, found = {}, set()
        for _, line in prose_lines(path):
            m = _heading.match(line)
            if not m:
                continue
            s = slug(m.group(2))
            k = seen.get(s, 0)
            seen[s] = k + 1
            found.add(s if k == 0 else "%s-%d" % (s, k))
        for _, line in prose_lines(path):
            for a in re.findall(r"<a\s+(?:name|id)=\"([^\"]+)\"", line):
                found.add(a)
        cache[path] = found
    return cache[path]


def repository_files(top):
    """Relative paths the repository holds, or None without git."""
    try:
        out = subprocess.run(["git", "-C", top, "ls-files", "--cached", "--others",
                              "--exclude-standard", "-z"], stdout=subprocess.PIPE,
                             stderr=subprocess.DEVNULL, check=True).stdout
    except (OSError, subprocess.CalledProcessError):
        return None
    files = set(f for f in out.decode("utf-8").split("\0") if f)
    # a deleted but still tracked file is not held
    return set(f for f in files if os.path.lexists(os.path.join(top, f)))


def check_link(top, held, path, target):
    """None when target (a link of the file path) resolves, else why not."""
    if target.startswith("<") and target.endswith(">"):
        target = target[1:-1]
    if _scheme.match(target) or target.startswith("//"):
        return None
    where, _, anchor = target.partition("#")
    where = re.sub(r"%20", " ", where)
    if where.startswith("/"):
        return "an absolute path (a forge resolves it from its own root, not the repository's)"
    resolved = os.path.normpath(os.path.join(os.path.dirname(path), where)) if where else path
    rel = os.path.relpath(resolved, top)
    if rel == ".." or rel.startswith(".." + os.sep):
        return "points outside the repository (%s)" % rel
    if where:
        if held is not None:
            is_file = rel in held
            is_dir = any(f.startswith(rel.rstrip("/") + "/") for f in held) or rel == "."
        else:
            is_file, is_dir = os.path.isfile(resolved), os.path.isdir(resolved)
        if not is_file and not is_dir:
            if os.path.exists(resolved):
                return ("%s exists here but is not a file of the repository"
                        " (generated or ignored)" % rel)
            return "no file or folder %s" % rel
        if is_dir and anchor:
            return "an anchor on a folder (%s)" % rel
    if anchor and resolved.endswith(".md"):
        if anchor not in anchors(resolved):
            return "no heading with the anchor #%s in %s" % (anchor, rel)
    return None


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--top", required=True)
    ap.add_argument("files", nargs="*")
    args = ap.parse_args()
    top = os.path.abspath(args.top)
    files = [os.path.abspath(f) for f in args.files] or (
        [os.path.join(top, "README.md"), os.path.join(top, "CHANGELOG.md")]
        + sorted(glob.glob(os.path.join(top, "docs", "**", "*.md"), recursive=True)))
    held = repository_files(top)
    links = broken = 0
    for path in files:
        if not os.path.isfile(path):
            print("FAIL  %s: no such document" % os.path.relpath(path, top))
            broken += 1
            continue
        for n, line in prose_lines(path):
            targets = [m.group(1) for m in _inline.finditer(line)]
            m = _definition.match(line)
            if m:
                targets.append(m.group(1))
            for t in targets:
                links += 1
                why = check_link(top, held, path, t)
                if why:
                    broken += 1
                    print("FAIL  %s:%d: (%s): %s" % (os.path.relpath(path, top), n, t, why))
    print("docs.links: %d links in %d documents: %s"
          % (links, len(files), "PASS" if not broken else "FAIL (%d broken)" % broken))
    return 1 if broken or not links else 0


if __name__ == "__main__":
    sys.exit(main())
