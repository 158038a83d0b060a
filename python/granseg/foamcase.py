"""OpenFOAM case folders: time folders, clean copies, internal fields.

The readers take ascii files as the cases of this project write them
(``writeFormat ascii`` in the test cases; cases/chute writes binary fields,
read only through its sampled lines and function-object files).
"""

import os
import re
import shutil

import numpy as np

# What a run adds to a case: left out of a clean copy
RUN_OUTPUTS = ("[1-9]*", "0.[0-9]*", "-[0-9]*", "processor*", "postProcessing",
               "log.*", "polyMesh", "runVariant", "dynamicCode", "__pycache__", "*.pyc")


def read_text(path):
    with open(path, errors="replace") as f:
        return f.read()


def is_time_name(name):
    try:
        float(name)
        return True
    except ValueError:
        return False


def time_dirs(folder):
    """Numeric sub-folders of folder, sorted by value: [(t, path)]; [] when
    folder does not exist."""
    if not os.path.isdir(folder):
        return []
    return sorted((float(n), os.path.join(folder, n)) for n in os.listdir(folder)
                  if is_time_name(n) and os.path.isdir(os.path.join(folder, n)))


def time_names(case):
    """The time folder names of a case in time order ('0', '0.5', '1' ...)."""
    return [os.path.basename(p) for _, p in time_dirs(case)]


def latest_time(case):
    names = time_names(case)
    if not names:
        raise FileNotFoundError("%s: no time folders" % case)
    return names[-1]


COPY_MARK = ".granseg-case-copy"


class CopyError(Exception):
    """dest of copy_case is not a copy copy_case made; str() is one line."""


def copy_case(source, dest, keep_zero=False):
    """A clean copy of a case's inputs (0.orig, constant, system, scripts)
    in dest: no time folders but 0.orig (and 0 with keep_zero), no mesh,
    processor folders, postProcessing, logs or run variants. An existing
    dest is replaced only when it is a copy made here (its COPY_MARK file:
    the copy and whatever ran in it are this tool's); any other existing
    folder raises CopyError and is left as it is."""
    patterns = RUN_OUTPUTS + (() if keep_zero else ("0",))
    if os.path.lexists(dest):
        if os.path.islink(dest) or not os.path.isfile(os.path.join(dest, COPY_MARK)):
            raise CopyError("%s: exists and is not a case copy made by granseg.foamcase "
                            "(no %s), expected a new folder (nothing replaced)" % (dest, COPY_MARK))
        shutil.rmtree(dest)
    shutil.copytree(source, dest, ignore=shutil.ignore_patterns(*(patterns + (COPY_MARK,))))
    with open(os.path.join(dest, COPY_MARK), "w") as f:
        f.write("a copy of %s made by granseg.foamcase.copy_case; replaced by its next copy\n"
                % os.path.abspath(source))
    return dest


# ---------------------------------------------------------------- fields

_NUMBER = r"[-+0-9.eEnaif]+"


def read_internal_field(path):
    """internalField of an ascii field file as a numpy array: shape (n,)
    for scalars, (n, 3) for vectors; a uniform value gives one row."""
    return read_internal_field_text(read_text(path), path)


def read_field(case, time, name):
    return read_internal_field(os.path.join(case, time, name))


def write_internal_field(path, kind, values):
    """Replace the internalField entry of an ascii field file by the
    nonuniform list of values (kind scalar or vector, 10 digits)."""
    text = read_text(path)
    if kind == "vector":
        items = "\n".join("(%.10g %.10g %.10g)" % tuple(v) for v in values)
    else:
        items = "\n".join("%.10g" % v for v in values)
    entry = "internalField   nonuniform List<%s>\n%d\n(\n%s\n);" % (kind, len(values), items)
    new, count = re.subn(r"^internalField\s[^;]*;", lambda m: entry, text, count=1, flags=re.M)
    if count != 1:
        raise ValueError("%s: no internalField entry to replace" % path)
    tmp = path + ".tmp"
    with open(tmp, "w") as f:
        f.write(new)
    os.replace(tmp, path)


def _patch_block(text, patch):
    """(start, end) of the patch's dictionary inside boundaryField, braces
    included."""
    m = re.search(r"boundaryField\s*\{", text)
    if not m:
        raise ValueError("no boundaryField")
    p = re.compile(r"\b%s\s*\{" % re.escape(patch)).search(text, m.end())
    if not p:
        raise ValueError("no patch '%s' in boundaryField" % patch)
    depth, i = 0, p.end() - 1
    while i < len(text):
        if text[i] == "{":
            depth += 1
        elif text[i] == "}":
            depth -= 1
            if depth == 0:
                return p.start(), i + 1
        i += 1
    raise ValueError("patch '%s': unbalanced braces" % patch)


def read_patch_value(path, patch):
    """The 'value' entry of a patch of an ascii field file as a numpy array
    (as read_internal_field: (n,) or (n, 3); uniform: one row)."""
    text = read_text(path)
    start, end = _patch_block(text, patch)
    block = text[start:end].replace("value", "internalField", 1)
    return read_internal_field_text(block, "%s patch %s" % (path, patch))


def read_internal_field_text(text, name):
    """read_internal_field of text instead of a file (name for errors)."""
    m = re.search(r"internalField\s+uniform\s+(\([^)]*\)|%s)\s*;" % _NUMBER, text)
    if m:
        value = m.group(1).strip()
        if value.startswith("("):
            return np.array([[float(v) for v in value.strip("()").split()]])
        return np.array([float(value)])
    m = re.search(r"internalField\s+nonuniform\s+List<(\w+)>\s*(\d+)\s*\(", text)
    if not m:
        raise ValueError("%s: no ascii internalField found" % name)
    n = int(m.group(2))
    body = text[m.end():]
    if m.group(1) == "vector":
        triples = re.findall(r"\(\s*(%s)\s+(%s)\s+(%s)\s*\)" % ((_NUMBER,) * 3), body)[:n]
        values = np.array([[float(v) for v in t] for t in triples]).reshape(-1, 3)
    else:
        values = np.array([float(v) for v in body.split(")")[0].split()[:n]])
    if len(values) != n:
        raise ValueError("%s: expected %d values, read %d" % (name, n, len(values)))
    return values


def write_patch_value(path, patch, kind, values):
    """Replace the 'value' entry of a patch of an ascii field file by the
    nonuniform list of values (kind scalar or vector, 10 digits)."""
    text = read_text(path)
    start, end = _patch_block(text, patch)
    if kind == "vector":
        items = "\n".join("(%.10g %.10g %.10g)" % tuple(v) for v in values)
    else:
        items = "\n".join("%.10g" % v for v in values)
    entry = "value           nonuniform List<%s>\n%d\n(\n%s\n);" % (kind, len(values), items)
    block, count = re.subn(r"\bvalue\s[^;]*;", lambda m: entry, text[start:end], count=1)
    if count != 1:
        raise ValueError("%s: patch %s has no value entry to replace" % (path, patch))
    tmp = path + ".tmp"
    with open(tmp, "w") as f:
        f.write(text[:start] + block + text[end:])
    os.replace(tmp, path)
