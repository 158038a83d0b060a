#!/usr/bin/python3
"""docs.troubleshooting: every fatal message the code can print has an
entry in docs/troubleshooting.md, and every entry's key still matches a
message.

The messages: every FatalErrorInFunction / FatalIOErrorInFunction of lib/
(up to its exit(...)) and every InputError(...) thrown in core/ and
reduced1d/ (seg::InputError; a message built in an ostringstream first
is read from the lines since that stream was declared). A message's text
is its string literals in order, '…' standing for each value put in
between ("--theta …: expected atan(mu_s) < theta < atan(mu_2)").

The keys: in docs/troubleshooting.md, every line of the form
    - key: `a phrase of the message`
A key covers each message whose text starts with it (exact characters,
after collapsing white space; a leading value has no '…'): the whole
message, or a stable beginning that a family of messages with one cause
shares ('PSD file …:'). A key must be at least 10 characters long and hold
a space, so that no key is a mere word. The test fails

  - for a message no key covers (the new or reworded message, named with
    its file and line: add its entry, or a key to the entry it belongs to),
  - for a key that covers no message (a message reworded or removed:
    update or drop the key).

Usage: troubleshooting_test.py --top REPO [--list]
  --list  print every message with its file:line and the keys covering it
Exit status 0 when the document and the sources agree, 1 otherwise.
"""

import argparse
import glob
import os
import re
import sys

MIN_KEY = 10
_literal = re.compile(r'"((?:[^"\\\n]|\\.)*)"')
_exit = re.compile(r"\b(?:exit|abort)\s*\(\s*(?:Foam::)?Fatal(?:IO)?Error")
_key = re.compile(r"^\s*- key: `([^`]+)`\s*$")


def unescape(s):
    return s.replace('\\"', '"').replace("\\n", " ").replace("\\t", " ").replace("\\\\", "\\")


def squash(s):
    return " ".join(s.split())


def literal_text(code):
    """The message text of a piece of C++: its string literals in order,
    adjacent ones joined, '…' for whatever stands between two."""
    parts, last = [], None
    for m in _literal.finditer(code):
        between = code[last:m.start()] if last is not None else ""
        if parts and between.strip():
            parts.append("…")
        parts.append(unescape(m.group(1)))
        last = m.end()
    return squash("".join(parts))


def strip_comments(code):
    """Comments blanked (line structure kept), string literals left alone."""
    out, k, n = [], 0, len(code)
    while k < n:
        c = code[k]
        if c == '"':
            m = _literal.match(code, k)
            end = m.end() if m else k + 1
            out.append(code[k:end])
            k = end
        elif code.startswith("//", k):
            end = code.find("\n", k)
            end = n if end < 0 else end
            out.append(" " * (end - k))
            k = end
        elif code.startswith("/*", k):
            end = code.find("*/", k + 2)
            end = n if end < 0 else end + 2
            out.append(re.sub(r"[^\n]", " ", code[k:end]))
            k = end
        elif c == "'" and code[k:k + 3] in ("'\"'",):
            out.append("' '")
            k += 3
        else:
            out.append(c)
            k += 1
    return "".join(out)


def call_end(code, start):
    """Index after the ')' matching the '(' at start (strings skipped)."""
    depth, k = 0, start
    while k < len(code):
        c = code[k]
        if c == '"':
            m = _literal.match(code, k)
            k = m.end() if m else k + 1
            continue
        if c == "(":
            depth += 1
        elif c == ")":
            depth -= 1
            if depth == 0:
                return k + 1
        k += 1
    return len(code)


def messages(top):
    """[(file:line, text)] of every fatal message in the sources."""
    found = []
    lib = sorted(glob.glob(os.path.join(top, "lib", "**", "*.[CH]"), recursive=True))
    for path in lib:
        code = strip_comments(open(path, encoding="utf-8").read())
        for m in re.finditer(r"\bFatal(?:IO)?ErrorInFunction\b", code):
            end = _exit.search(code, m.end())
            if end is None:
                continue
            body = code[m.end():end.start()]
            text = literal_text(body)
            if not text:
                text = built_text(code, m.start())
            found.append(("%s:%d" % (os.path.relpath(path, top),
                                     code.count("\n", 0, m.start()) + 1), text))
    sources = []
    for part in ("core", "reduced1d"):
        for ext in ("cpp", "hpp"):
            sources += glob.glob(os.path.join(top, part, "**", "*." + ext), recursive=True)
    for path in sorted(sources):
        code = strip_comments(open(path, encoding="utf-8").read())
        for m in re.finditer(r"\bthrow\s+(?:seg::)?InputError\s*\(", code):
            body = code[m.end() - 1:call_end(code, m.end() - 1)]
            text = literal_text(body)
            if not text or text == "…":
                named = re.match(r"\(\s*(\w+)\.str\(\)\s*\)$", body)
                text = built_text(code, m.start(), named.group(1) if named else None)
            found.append(("%s:%d" % (os.path.relpath(path, top),
                                     code.count("\n", 0, m.start()) + 1), text))
    return found


def built_text(code, at, stream=None):
    """The text of a message assembled in an ostringstream (named stream,
    or the nearest) before the statement at 'at': the literals of the
    statements 'stream << ...' since the stream's declaration."""
    decl = list(re.finditer(r"std::ostringstream\s+(%s)\b" % (stream or r"\w+"), code[:at]))
    if not decl or code.count("\n", decl[-1].start(), at) > 40:
        return ""
    name = decl[-1].group(1)
    pattern = re.compile(r"(?<![\w.])%s\s*<<" % name)
    statements = []
    for st in split_statements(code[decl[-1].start():at]):
        m = pattern.search(st)
        if m:
            statements.append(st[m.start():])
    return literal_text(";".join(statements))


def split_statements(code):
    """code split at the semicolons outside string literals."""
    out, begin, k = [], 0, 0
    while k < len(code):
        if code[k] == '"':
            m = _literal.match(code, k)
            k = m.end() if m else k + 1
            continue
        if code[k] == ";":
            out.append(code[begin:k])
            begin = k + 1
        k += 1
    out.append(code[begin:])
    return out


def keys(doc):
    return [(n + 1, squash(m.group(1))) for n, line in enumerate(open(doc, encoding="utf-8"))
            for m in [_key.match(line)] if m]


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--top", required=True)
    ap.add_argument("--doc", help="default TOP/docs/troubleshooting.md")
    ap.add_argument("--list", action="store_true")
    args = ap.parse_args()
    doc = args.doc or os.path.join(args.top, "docs", "troubleshooting.md")
    msgs = messages(args.top)
    ks = keys(doc)
    failures = []
    for line, k in ks:
        if len(k) < MIN_KEY or " " not in k:
            failures.append("%s:%d: key `%s`: too short (at least %d characters with a space)"
                            % (os.path.relpath(doc, args.top), line, k, MIN_KEY))
    covered = {k: 0 for _, k in ks}
    relayed = 0
    for where, text in msgs:
        if text and len(text.replace("\u2026", "").replace(":", "").strip()) == 0 \
                or text in ("\u2026 mm:",):
            # values and another message only ("FLAG VALUE: " + why, where
            # why is a message of its own, e.g. core/src/ranges.cpp's
            # rangeViolation): its own text is the relayed message's
            relayed += 1
            continue
        by = [k for _, k in ks if text.startswith(k)]
        for k in by:
            covered[k] += 1
        if args.list:
            print("%s: %s\n    keys: %s" % (where, text, ", ".join(by) or "NONE"))
        if not text:
            failures.append("%s: a fatal message without text the test can read "
                            "(tests/docs/troubleshooting_test.py)" % where)
        elif not by:
            failures.append("%s: no entry in docs/troubleshooting.md for: %s" % (where, text))
    for line, k in ks:
        if not covered[k]:
            failures.append("%s:%d: key `%s` matches no message in the sources"
                            % (os.path.relpath(doc, args.top), line, k))
    for f in failures:
        print("FAIL " + f)
    print("docs.troubleshooting: %d messages (%d relaying another), %d keys: %s"
          % (len(msgs), relayed, len(ks), "PASS" if not failures else "FAIL (%d)" % len(failures)))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
