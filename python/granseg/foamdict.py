"""Reading and setting entries of OpenFOAM dictionaries.

OpenFOAM's own ``foamDictionary`` does the work: ``read`` parses what
``foamDictionary -expand`` prints (the dictionary as OpenFOAM reads it:
``#include``/``#includeIfPresent`` and ``$macros`` expanded, later entries
replacing earlier ones), ``set_entry``/``remove_entry`` edit a file in place
with ``-disableFunctionEntries`` (directives and macros are kept as
written). Numbers are written with 17 significant digits, so every value
reads back as the same double; comments of an edited file are lost (edit
copies, not the repository's cases).

Without an OpenFOAM environment (no ``foamDictionary`` on PATH: a report
made from results copied to another machine) ``read`` parses the file's
own text instead, following ``#include``/``#includeIfPresent`` of files next
to it; macros are then left as written. Keys of nested entries are
written with slashes: ``segregation/layers/halfWidth``.
"""

import os
import re
import shutil
import subprocess

PRECISION = "17"   # digits: every double round-trips


class DictionaryError(RuntimeError):
    """A dictionary that cannot be read or an entry that is not there."""


def _read_text(path):
    with open(path) as f:
        return f.read()


def have_foam_dictionary():
    return shutil.which("foamDictionary") is not None \
        and bool(os.environ.get("WM_PROJECT_DIR"))


def _foam_dictionary(args, path):
    """foamDictionary ARGS PATH in the file's case (system/, constant/ or a
    time folder's parent, where <constant>/ and $FOAM_CASE of its
    directives point): (exit status, stdout, stdout and stderr)."""
    path = os.path.abspath(path)
    case = os.path.dirname(os.path.dirname(path))
    # PWD as the cwd: OpenFOAM warns (on stderr) when they differ
    r = subprocess.run(["foamDictionary", "-case", case] + args + [path], cwd=case,
                       env=dict(os.environ, PWD=case), stdout=subprocess.PIPE,
                       stderr=subprocess.PIPE, universal_newlines=True)
    return r.returncode, r.stdout, r.stdout + r.stderr


# ------------------------------------------------------------------- parsing

def _tokens(text):
    """Words, strings and { } ( ) ; of dictionary text; a word keeps the
    brackets it opens (div(phi,U), List<scalar>)."""
    out, i, n = [], 0, len(text)
    while i < n:
        c = text[i]
        if c.isspace():
            i += 1
        elif c == '"':
            j = i + 1
            while j < n and text[j] != '"':
                j += 2 if text[j] == "\\" else 1
            out.append(text[i:j + 1])
            i = j + 1
        elif c in "{}();":
            out.append(c)
            i += 1
        else:
            j, depth = i, 0
            while j < n and not (text[j].isspace() or text[j] in '{};"'
                                 or (text[j] == ")" and depth == 0)):
                depth += {"(": 1, ")": -1}.get(text[j], 0)
                j += 1
            out.append(text[i:j])
            i = j
    return out


def _strip_comments(text):
    text = re.sub(r"/\*.*?\*/", " ", text, flags=re.S)
    return re.sub(r"//[^\n]*", " ", text)


def _inline_includes(text, folder, depth=0):
    """The fallback's #include / #includeIfPresent of a file next to this one."""
    def include(m):
        name = m.group(2).strip('"')
        case = os.path.dirname(folder)
        for prefix, root in (("<constant>/", os.path.join(case, "constant")),
                             ("<system>/", os.path.join(case, "system")),
                             ("$FOAM_CASE/", case)):
            if name.startswith(prefix):
                name = os.path.join(root, name[len(prefix):])
        path = os.path.join(folder, name)
        if not os.path.isfile(path):
            if m.group(1) == "includeIfPresent":
                return " "
            raise DictionaryError("%s: #include %s not found" % (folder, m.group(2)))
        if depth > 8:
            raise DictionaryError("%s: #include nested too deeply" % path)
        text = re.sub(r"FoamFile\s*\{[^}]*\}", " ", _strip_comments(_read_text(path)))
        return _inline_includes(text, os.path.dirname(path), depth + 1)
    return re.sub(r'#(include|includeIfPresent|sinclude)\s+("[^"]*"|\S+)', include, text)


def _value(tokens):
    if len(tokens) == 1:
        word = tokens[0]
        try:
            return float(word)
        except ValueError:
            return word.strip('"') if word.startswith('"') else word
    return " ".join(tokens).replace("( ", "(").replace(" )", ")")


def _parse(tokens, pos, path):
    """Entries from tokens[pos] to the closing '}' (or the end): (dict, pos)."""
    out = {}
    while pos < len(tokens):
        key = tokens[pos]
        if key == "}":
            return out, pos + 1
        if key.startswith("#"):     # a directive the fallback does not follow
            pos += 2
            continue
        pos += 1
        if pos < len(tokens) and tokens[pos] == "{":
            out[key], pos = _parse(tokens, pos + 1, path)
            continue
        value, depth = [], 0
        while pos < len(tokens) and not (tokens[pos] == ";" and depth == 0):
            depth += {"(": 1, ")": -1}.get(tokens[pos], 0)
            value.append(tokens[pos])
            pos += 1
        if pos == len(tokens):
            raise DictionaryError("%s: entry '%s' has no ';'" % (path, key))
        out[key] = _value(value)
        pos += 1
    return out, pos


def parse_text(text, path="<text>", folder=None):
    """Entries of dictionary text: {key: float | str | dict}; FoamFile dropped."""
    text = _strip_comments(text)
    if folder is not None:
        text = _inline_includes(text, folder)
    entries, _ = _parse(_tokens(text), 0, path)
    entries.pop("FoamFile", None)
    return entries


# ---------------------------------------------------------------------- API

def read(path):
    """The dictionary file as OpenFOAM reads it: {key: float | str | dict}."""
    if not os.path.isfile(path):
        raise DictionaryError("%s: no such dictionary file" % path)
    if have_foam_dictionary():
        rc, text, log = _foam_dictionary(["-expand", "-precision", PRECISION], path)
        if rc != 0:
            raise DictionaryError("%s: foamDictionary -expand failed:\n%s" % (path, log[-2000:]))
        return parse_text(text, path)
    return parse_text(_read_text(path), path, os.path.dirname(os.path.abspath(path)))


def lookup(entries, key, path="<dictionary>"):
    """The value of a slash-scoped key in read()'s result."""
    value = entries
    for part in key.split("/"):
        if not isinstance(value, dict) or part not in value:
            raise DictionaryError("%s: no entry '%s'" % (path, key))
        value = value[part]
    return value


def get(path, key):
    return lookup(read(path), key, path)


def require(entries, keys, path):
    """entries holds every key of keys, or DictionaryError names the first missing."""
    for key in keys:
        lookup(entries, key, path)
    return entries


def _need_foam_dictionary(what):
    if not have_foam_dictionary():
        raise DictionaryError("%s needs OpenFOAM's foamDictionary: source scripts/foam-env.sh"
                              % what)


def set_entry(path, key, value, add=False):
    """Set key (slash-scoped) to value (OpenFOAM syntax, e.g. '("a" "b")').
    The entry must exist unless add is true."""
    _need_foam_dictionary("set_entry")
    if not add:
        rc, _, _ = _foam_dictionary(["-disableFunctionEntries", "-entry", key], path)
        if rc != 0:
            raise DictionaryError("%s: no entry '%s' to set" % (path, key))
    rc, _, log = _foam_dictionary(["-disableFunctionEntries", "-precision", PRECISION,
                                   "-entry", key, "-set", str(value)], path)
    if rc != 0:
        raise DictionaryError("%s: setting '%s' to '%s' failed:\n%s"
                              % (path, key, value, log[-2000:]))


def remove_entry(path, key):
    _need_foam_dictionary("remove_entry")
    rc, _, _ = _foam_dictionary(["-disableFunctionEntries", "-entry", key], path)
    if rc != 0:
        raise DictionaryError("%s: no entry '%s' to remove" % (path, key))
    rc, _, log = _foam_dictionary(["-disableFunctionEntries", "-precision", PRECISION,
                                   "-entry", key, "-remove"], path)
    if rc != 0:
        raise DictionaryError("%s: removing '%s' failed:\n%s" % (path, key, log[-2000:]))
