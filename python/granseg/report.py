"""Markdown reports with PNG figures (cases/chute/makeReport.py).

A Report collects lines, tables and figures and writes OUT/README.md at
the end, through a temporary name: an interrupted report leaves the last
complete one in place.
"""

import math
import os


def fmt(v, spec="%.4g"):
    """v formatted with spec; '-' for None and non-finite numbers."""
    try:
        if v is None or (isinstance(v, float) and not math.isfinite(v)):
            return "-"
        return spec % v
    except TypeError:
        return str(v)


class Report(object):
    def __init__(self, out):
        self.out = out
        self.lines = []

    def add(self, text=""):
        self.lines.append(text)

    def paragraph(self, text):
        self.add(text)
        self.add()

    def table(self, header, rows):
        self.add("| " + " | ".join(header) + " |")
        self.add("|" + "---|" * len(header))
        for r in rows:
            self.add("| " + " | ".join(r) + " |")
        self.add()

    def figure(self, fig, name, caption):
        """Save a matplotlib figure as OUT/name and close it."""
        import matplotlib.pyplot as plt
        fig.savefig(os.path.join(self.out, name), dpi=110, bbox_inches="tight")
        plt.close(fig)
        self.add("![%s](%s)" % (caption, name))
        self.add()
        self.add("*%s*" % caption)
        self.add()

    def write(self, name="README.md"):
        path = os.path.join(self.out, name)
        with open(path + ".tmp", "w") as f:
            f.write("\n".join(self.lines) + "\n")
        os.replace(path + ".tmp", path)
        return path
