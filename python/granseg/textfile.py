"""Bounded, checked reading of the text input files of the Python tools.

A binary file (a NUL byte, or bytes that are not UTF-8), an empty file, a
folder, an unreadable file or one larger than MAX_BYTES (an endless device
such as /dev/zero, a stream) is an error naming the file, raised as the
caller's exception class, so that every tool prints one line instead of a
traceback (the reliability issue's section 6).
"""
import json
import os

MAX_BYTES = 64 << 20     # 64 MiB: a thousand times a DEM run's velocity.csv


class InputFileError(ValueError):
    """A text input file that cannot be used."""


def read_text(path, what="file", error=InputFileError, max_bytes=MAX_BYTES):
    """The whole text of path; error(message) for anything but a UTF-8 text file."""
    where = "%s '%s'" % (what, path)
    if os.path.isdir(path):
        raise error("%s: is a folder, expected a file" % where)
    chunks, size = [], 0
    try:
        with open(path, "rb") as f:
            while True:
                # in chunks: /dev/zero is binary at its first, not after 64 MiB
                chunk = f.read(1 << 16)
                if not chunk:
                    break
                nul = chunk.find(b"\0")
                if nul >= 0:
                    raise error("%s: binary content (a NUL byte at byte %d), expected a text file"
                                % (where, size + nul))
                chunks.append(chunk)
                size += len(chunk)
                if size > max_bytes:
                    raise error("%s: more than %d MiB, expected a text file (not a device or "
                                "a stream)" % (where, max_bytes >> 20))
    except OSError as e:
        raise error("%s: cannot read it (%s)" % (where, e.strerror or e))
    data = b"".join(chunks)
    try:
        text = data.decode("utf-8-sig")
    except UnicodeDecodeError as e:
        raise error("%s: not UTF-8 text (byte %d), expected a text file" % (where, e.start))
    if not text.strip():
        raise error("%s: empty, expected a header and data" % where)
    return text


def read_json(path, what="file", error=InputFileError):
    """The JSON object of path; error(message) for a bad or empty file."""
    text = read_text(path, what, error)
    try:
        value = json.loads(text)
    except ValueError as e:
        raise error("%s '%s': not JSON (%s)" % (what, path, e))
    if not isinstance(value, dict):
        raise error("%s '%s': expected a JSON object" % (what, path))
    return value
