"""Output folders a tool owns: built beside the target, swapped in whole,
replacing only what the tool itself wrote.

The same protocol as reduced1d's (reduced1d/include/r1d/stagedOutput.hpp),
with the same manifest file, so a folder written by one is recognised by
all:
- every result folder holds `.granseg-output`, naming the tool and the
  files it wrote;
- a later run replaces the folder only when everything in it is listed
  there and the tool is the same; a folder holding anything else, or one
  of the run's inputs, is refused (OutputError, one line) and nothing is
  touched;
- an empty folder is filled (the folder itself kept); a symbolic link to a
  folder is followed, never replaced;
- the result is built in DEST.tmp-PID-N and exchanged with an earlier one
  at once (two renames, the earlier moved aside first); a failure inside
  the `with` block removes the staging folder and keeps the earlier result;
- staging folders of runs into DEST that died are removed at the next run
  when their manifest shows they are staging folders.

    with outdir.OwnedFolder(args.out, "compareCFD.py", inputs=[args.dem]) as tmp:
        write files into tmp
"""

import itertools
import os

MANIFEST = ".granseg-output"
FORMAT = "granseg-output-manifest 1"
_sequence = itertools.count(1)


class OutputError(Exception):
    """A refused output folder; str() is the one-line message."""


def manifest_text(tool, state, files, dirs=()):
    lines = [FORMAT,
             "# Written by %s. Its next run with this folder as its output replaces the" % tool,
             "# files listed here and nothing else; a folder holding other files is refused.",
             "tool " + tool, "state " + state]
    lines += ["file " + f for f in files]
    lines += ["dir " + d for d in dirs]
    return "\n".join(lines) + "\n"


def read_manifest(folder):
    """(tool, state, names) of folder's manifest, or None when it has none
    or an unreadable one. names: the files, and the subfolders ("dir NAME":
    result folders of their own, each with its own manifest)."""
    path = os.path.join(folder, MANIFEST)
    if not os.path.isfile(path) or os.path.islink(path):
        return None
    try:
        with open(path) as f:
            lines = f.read().splitlines()
    except (OSError, UnicodeDecodeError):
        return None
    if not lines or lines[0] != FORMAT:
        return None
    tool, state, files = "", "", []
    for line in lines[1:]:
        key, _, value = line.partition(" ")
        if key == "tool":
            tool = value
        elif key == "state":
            state = value
        elif key in ("file", "dir") and value and "/" not in value:
            files.append(value)
    if not tool or state not in ("staging", "result"):
        return None
    return tool, state, files


def _write_manifest(folder, tool, state):
    names = sorted(os.listdir(folder))
    files = [n for n in names if n != MANIFEST and os.path.isfile(os.path.join(folder, n))
             and not os.path.islink(os.path.join(folder, n))]
    # subfolders count as the tool's when they are result folders themselves
    dirs = [n for n in names if os.path.isdir(os.path.join(folder, n))
            and not os.path.islink(os.path.join(folder, n))
            and read_manifest(os.path.join(folder, n))]
    tmp = os.path.join(folder, MANIFEST + ".new")
    with open(tmp, "w") as f:
        f.write(manifest_text(tool, state, files, dirs))
    os.replace(tmp, os.path.join(folder, MANIFEST))


def remove_owned(folder, manifest):
    """Removes what the manifest shows the tool wrote (every regular file of
    a staging folder, the listed files of a result), the manifest and the
    folder; returns None or a note on what was left and why."""
    tool, state, files = manifest
    for n in os.listdir(folder):
        p = os.path.join(folder, n)
        ours = n != MANIFEST and (state == "staging" or n in files) and not os.path.islink(p)
        if ours and os.path.isfile(p):
            os.remove(p)
        elif ours and os.path.isdir(p) and read_manifest(p):
            remove_owned(p, read_manifest(p))
    try:
        os.remove(os.path.join(folder, MANIFEST))
    except FileNotFoundError:
        pass
    try:
        os.rmdir(folder)
    except OSError:
        return "left %s: it holds files %s did not write" % (folder, tool)
    return None


def foreign_names(folder, manifest):
    """Paths (relative to folder) inside the listed subfolders of a result
    that their own manifests do not list (the folder's own entries are
    checked by the caller)."""
    found = []
    for n in manifest[2]:
        p = os.path.join(folder, n)
        if os.path.isdir(p) and not os.path.islink(p):
            sub = read_manifest(p)
            if not sub:
                found.append(n + "/")
                continue
            found += [os.path.join(n, e) for e in os.listdir(p)
                      if e != MANIFEST and e not in sub[2]]
            found += [os.path.join(n, e) for e in foreign_names(p, sub)]
    return found


def _alive(pid):
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        return True
    return True


def _staging_pid(name, base):
    head = base + ".tmp-"
    if not name.startswith(head):
        return 0
    digits = name[len(head):].split("-", 1)[0]
    return int(digits) if digits.isdigit() and int(digits) > 0 else 0


class OwnedFolder:
    """A result folder dest written by tool; inputs: files the run reads,
    none of which may be inside dest. The constructor checks dest (raises
    OutputError); the with block gets the staging folder's path; a normal
    exit commits. notes: what was cleaned up, one line each. stage=False
    only checks dest (before a long run), creating and cleaning nothing."""

    def __init__(self, dest, tool, inputs=(), stage=True):
        self.named = dest.rstrip("/") or dest
        self.tool = tool
        self.notes = []
        what = "%s: " % self.named
        if not self.named:
            raise OutputError("empty output folder name, expected a folder")
        self.dir = self.named
        if os.path.islink(self.named):
            self.dir = os.path.realpath(self.named)
            if not os.path.isdir(self.dir):
                raise OutputError(what + "a symbolic link to a missing folder, expected a folder "
                                  "or a link to one")
        if os.path.lexists(self.dir) and not os.path.isdir(self.dir):
            raise OutputError(what + "exists and is not a folder, expected a folder path")
        parent = os.path.dirname(os.path.abspath(self.dir))
        if not os.path.isdir(parent):
            raise OutputError(what + "parent folder %s does not exist" % parent)
        self.fill_empty = False
        if os.path.isdir(self.dir):
            real = os.path.realpath(self.dir)
            for path in inputs:
                if path and os.path.realpath(path).startswith(real + os.sep):
                    raise OutputError(what + "holds this run's input %s, expected an output "
                                      "folder apart from the inputs (nothing written)" % path)
            names = sorted(os.listdir(self.dir))
            m = read_manifest(self.dir)
            if names and m and m[0] != tool:
                raise OutputError(what + "holds a result of %s, expected an empty folder, a new "
                                  "one or an earlier %s result (nothing replaced)" % (m[0], tool))
            foreign = [n for n in names if n != MANIFEST and not (m and n in m[2])]
            if m:
                foreign += foreign_names(self.dir, m)
            for n in names:
                p = os.path.join(self.dir, n)
                if m and n in m[2] and (os.path.islink(p) or not
                                        (os.path.isfile(p) or os.path.isdir(p))):
                    raise OutputError(what + "%s/%s is not a regular file, expected the file %s "
                                      "wrote there (nothing replaced)" % (self.named, n, tool))
            if foreign:
                shown = ", ".join(foreign[:3]) + \
                    (" and %d more" % (len(foreign) - 3) if len(foreign) > 3 else "")
                raise OutputError(what + "holds %s, which %s did not write%s, expected an empty "
                                  "folder, a new one or an earlier %s result (nothing replaced)"
                                  % (shown, tool, "" if m else " (no %s manifest)" % MANIFEST,
                                     tool))
            if names and not m:
                raise OutputError(what + "its %s manifest is unreadable, expected an earlier %s "
                                  "result (nothing replaced)" % (MANIFEST, tool))
            self.fill_empty = not names
        if not stage:
            return
        base = os.path.basename(self.dir)
        for n in os.listdir(parent):
            pid = _staging_pid(n, base)
            p = os.path.join(parent, n)
            if not pid or pid == os.getpid() or _alive(pid) or os.path.islink(p) \
                    or not os.path.isdir(p):
                continue
            m = read_manifest(p)
            if m and m[0] == tool and n.endswith("-old") and m[1] == "result" \
                    and not os.path.lexists(self.dir):
                # a run that died between moving its earlier result aside
                # and the new one in: the earlier result goes back
                os.rename(p, self.dir)
                self.notes.append("restored %s from %s, moved aside by a run that died"
                                  % (self.named, p))
                continue
            if not m or m[0] != tool:
                self.notes.append("left %s: a folder of a process that ended, with no %s staging "
                                  "manifest (not removed)" % (p, tool))
                continue
            left = remove_owned(p, m)
            self.notes.append(left or "removed %s, the staging folder of a run that died" % p)
        self.staging = "%s.tmp-%d-%d" % (self.dir, os.getpid(), next(_sequence))
        os.mkdir(self.staging)
        _write_manifest(self.staging, tool, "staging")

    def __enter__(self):
        return self.staging

    def __exit__(self, kind, value, tb):
        if kind is not None:
            remove_owned(self.staging, (self.tool, "staging", []))
            return False
        try:
            self.commit()
        except BaseException:
            if os.path.isdir(self.staging):
                remove_owned(self.staging, (self.tool, "staging", []))
            raise
        return False

    def commit(self):
        _write_manifest(self.staging, self.tool, "result")
        if not os.path.lexists(self.dir):
            os.rename(self.staging, self.dir)
            return
        if self.fill_empty:
            if os.listdir(self.dir):
                raise OutputError("%s: is no longer empty, expected the empty folder checked at "
                                  "the start (nothing written)" % self.named)
            files = [n for n in os.listdir(self.staging) if n != MANIFEST] + [MANIFEST]
            moved = []
            try:
                for n in files:
                    os.rename(os.path.join(self.staging, n), os.path.join(self.dir, n))
                    moved.append(n)
            except OSError:
                for n in moved:
                    os.rename(os.path.join(self.dir, n), os.path.join(self.staging, n))
                raise
            os.rmdir(self.staging)
            return
        old = self.staging + "-old"
        os.rename(self.dir, old)
        try:
            os.rename(self.staging, self.dir)
        except OSError:
            os.rename(old, self.dir)
            raise
        m = read_manifest(old)
        left = remove_owned(old, m) if m else "left %s: its manifest is unreadable" % old
        if left:
            self.notes.append(left)


def install(source, dest, tool):
    """Copies the regular files of source into the owned folder dest (the
    command line of shell tools: python3 -m granseg.outdir SOURCE DEST TOOL)."""
    import shutil
    folder = OwnedFolder(dest, tool)
    with folder as tmp:
        for n in sorted(os.listdir(source)):
            p = os.path.join(source, n)
            if os.path.isfile(p) and n != MANIFEST:
                shutil.copyfile(p, os.path.join(tmp, n))
    return folder.notes


if __name__ == "__main__":
    import sys
    if len(sys.argv) != 4:
        sys.stderr.write("usage: python3 -m granseg.outdir SOURCE DEST TOOL\n")
        sys.exit(2)
    try:
        for note in install(*sys.argv[1:]):
            print("note: " + note)
    except (OutputError, OSError) as e:
        sys.stderr.write("%s: error: %s\n" % (sys.argv[3], e))
        sys.exit(1)
