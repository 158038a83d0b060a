#!/usr/bin/python3
"""The output folders of every tool: nothing is deleted or replaced but
what the tool itself wrote.

Each case sets up a folder as a user might have it (a new or empty folder,
an earlier result, the user's own files, the run's inputs inside, a link, a
stale staging folder of a run that died, a run killed in the middle), runs
the tool and asserts:
- the exit status;
- the one-line message names the folder and what is wrong;
- every file that was there before and is not the tool's is byte-identical
  afterwards, and no staging folder is left.
The tools: reduced1d --out, reduced1d-calibrate --out, and granseg.outdir
(the Python tools' protocol: compareCFD.py, both makeReport.py,
postProcess.py, saveResults), granseg.foamcase.copy_case, granseg.dem_psd.

Usage: test_output_folders.py --reduced1d EXE --calibrate EXE [unittest options]
(the package granseg on PYTHONPATH: scripts/foam-env.sh sets it)
"""

import os
import signal
import subprocess
import sys
import tempfile
import time
import unittest

from granseg import dem_psd, foamcase, outdir

HERE = os.path.dirname(os.path.abspath(__file__))
TOP = os.path.dirname(os.path.dirname(HERE))
PSD = os.path.join(TOP, "data", "seed_psd_10class.csv")
LAYERS = os.path.join(TOP, "tests", "reduced1d", "data", "layers_paper_60cells.csv")
EXE = {}
QUICK = ["--cells", "30", "--t-end", "0.1", "--no-plots"]
FIT = ["--cells", "60", "--dt", "0.02", "--depth", "0.015", "--fit", "c", "--no-plots"]


def snapshot(top):
    """{relative path: bytes or 'dir' or 'link -> target'} of a tree."""
    tree = {}
    for root, dirs, files in os.walk(top):
        for n in dirs + files:
            p = os.path.join(root, n)
            rel = os.path.relpath(p, top)
            if os.path.islink(p):
                tree[rel] = "link -> " + os.readlink(p)
            elif os.path.isdir(p):
                tree[rel] = "dir"
            else:
                with open(p, "rb") as f:
                    tree[rel] = f.read()
    return tree


def read(path):
    with open(path) as f:
        return f.read()


def write(path, text="the user's\n"):
    os.makedirs(os.path.dirname(path) or ".", exist_ok=True)
    with open(path, "w") as f:
        f.write(text)


class Base(unittest.TestCase):
    def setUp(self):
        self.work = tempfile.mkdtemp(prefix="outdir-test-")
        self.addCleanup(subprocess.call, ["rm", "-rf", self.work])

    def p(self, *parts):
        return os.path.join(self.work, *parts)

    def run_tool(self, tool, args):
        r = subprocess.run([EXE[tool]] + args, cwd=self.work, stdout=subprocess.PIPE,
                           stderr=subprocess.PIPE, universal_newlines=True)
        return r.returncode, r.stdout, r.stderr

    def assert_kept(self, before, exclude=()):
        """Everything of before is still there, unchanged (but exclude)."""
        after = snapshot(self.work)
        for rel, content in before.items():
            if any(rel == e or rel.startswith(e + os.sep) for e in exclude):
                continue
            self.assertIn(rel, after, "%s was deleted" % rel)
            self.assertEqual(after[rel], content, "%s was changed" % rel)

    def assert_no_staging(self, names=None):
        left = [n for n in os.listdir(self.work) if ".tmp-" in n]
        self.assertEqual(left, names or [], "staging folders left: %s" % left)

    def assert_refused(self, rc, err, *words):
        self.assertNotEqual(rc, 0)
        self.assertEqual(err.count("\n"), 1, "expected one line on stderr: %r" % err)
        for w in words:
            self.assertIn(w, err)


class Reduced1dOut(Base):
    """reduced1d --out (the same StagedOutput as reduced1d-calibrate)."""

    def test_new_folder_gets_a_manifest_listing_every_file(self):
        rc, out, err = self.run_tool("reduced1d", QUICK + ["--out", "run"])
        self.assertEqual(rc, 0, err)
        m = outdir.read_manifest(self.p("run"))
        self.assertEqual(m[0], "reduced1d")
        self.assertEqual(m[1], "result")
        self.assertEqual(sorted(m[2]), sorted(n for n in os.listdir(self.p("run"))
                                              if n != outdir.MANIFEST))
        self.assertEqual(sorted(m[2]), ["case.csv", "input_psd.csv", "layers.csv",
                                        "profile.csv"])
        self.assert_no_staging()

    def test_earlier_result_replaced_whole(self):
        self.assertEqual(self.run_tool("reduced1d", QUICK + ["--out", "run"])[0], 0)
        rc, _, err = self.run_tool("reduced1d", ["--cells", "20", "--t-end", "0.2",
                                                 "--no-plots", "--out", "run"])
        self.assertEqual(rc, 0, err)
        with open(self.p("run", "profile.csv")) as f:
            self.assertEqual(len(f.read().splitlines()), 21)   # header + 20 cells
        self.assert_no_staging()

    def test_inputs_inside_the_folder_refused(self):
        write(self.p("mydata", "my_psd.csv"), read(PSD))
        before = snapshot(self.work)
        rc, _, err = self.run_tool("reduced1d", QUICK + ["--psd", "mydata/my_psd.csv",
                                                         "--out", "mydata"])
        self.assert_refused(rc, err, "--out mydata", "mydata/my_psd.csv (--psd)",
                            "nothing written")
        self.assert_kept(before)
        self.assert_no_staging()

    def test_input_inside_an_earlier_result_refused(self):
        # the earlier result's own input_psd.csv given back as the PSD
        self.assertEqual(self.run_tool("reduced1d", QUICK + ["--out", "run"])[0], 0)
        before = snapshot(self.work)
        rc, _, err = self.run_tool("reduced1d", QUICK + ["--psd", "run/input_psd.csv",
                                                         "--out", "run"])
        self.assert_refused(rc, err, "run/input_psd.csv (--psd)")
        self.assert_kept(before)

    def test_kinematics_inside_refused(self):
        write(self.p("mydata", "velocity.csv"),
              "t_s,z_m,u_m_s\n0,0,0\n0,0.015,0.5\n1,0,0\n1,0.015,0.5\n")
        before = snapshot(self.work)
        rc, _, err = self.run_tool("reduced1d", QUICK + ["--kinematics", "mydata/velocity.csv",
                                                         "--out", "mydata/"])
        self.assert_refused(rc, err, "mydata/velocity.csv (--kinematics)")
        self.assert_kept(before)

    def test_foreign_files_refused_whatever_their_extension(self):
        write(self.p("foreign", "keep.csv"))
        write(self.p("foreign", "pic.png"))
        write(self.p("foreign", "layers.csv"))   # the name of one of ours, but no manifest
        before = snapshot(self.work)
        rc, _, err = self.run_tool("reduced1d", QUICK + ["--out", "foreign"])
        self.assert_refused(rc, err, "--out foreign", "keep.csv", "pic.png",
                            "which reduced1d did not write", "no .granseg-output manifest",
                            "nothing replaced")
        self.assert_kept(before)
        self.assert_no_staging()

    def test_a_user_file_added_to_an_earlier_result_refused(self):
        self.assertEqual(self.run_tool("reduced1d", QUICK + ["--out", "run"])[0], 0)
        write(self.p("run", "my_notes.txt"))
        before = snapshot(self.work)
        rc, _, err = self.run_tool("reduced1d", QUICK + ["--out", "run"])
        self.assert_refused(rc, err, "run: holds my_notes.txt, which reduced1d did not write")
        self.assert_kept(before)

    def test_a_listed_file_replaced_by_a_folder_refused(self):
        self.assertEqual(self.run_tool("reduced1d", QUICK + ["--out", "run"])[0], 0)
        os.remove(self.p("run", "profile.csv"))
        write(self.p("run", "profile.csv", "notes.txt"))
        before = snapshot(self.work)
        rc, _, err = self.run_tool("reduced1d", QUICK + ["--out", "run"])
        self.assert_refused(rc, err, "run/profile.csv is a folder")
        self.assert_kept(before)

    def test_a_result_of_the_other_tool_refused(self):
        rc, _, err = self.run_tool("reduced1d-calibrate", FIT + ["--data", LAYERS, "--out", "fit"])
        self.assertEqual(rc, 0, err)
        before = snapshot(self.work)
        rc, _, err = self.run_tool("reduced1d", QUICK + ["--out", "fit"])
        self.assert_refused(rc, err, "holds a result of reduced1d-calibrate")
        self.assert_kept(before)

    def test_symbolic_link_followed_and_kept(self):
        os.mkdir(self.p("real"))
        os.symlink("real", self.p("link"))
        for _ in range(2):   # new, then replacing the earlier result
            rc, _, err = self.run_tool("reduced1d", QUICK + ["--out", "link"])
            self.assertEqual(rc, 0, err)
            self.assertTrue(os.path.islink(self.p("link")))
            self.assertTrue(os.path.isfile(self.p("real", "layers.csv")))
        self.assert_no_staging()

    def test_dangling_link_refused(self):
        os.symlink("nowhere", self.p("link"))
        rc, _, err = self.run_tool("reduced1d", QUICK + ["--out", "link"])
        self.assert_refused(rc, err, "--out link: a symbolic link to a missing path")
        self.assertTrue(os.path.islink(self.p("link")))

    def test_a_file_refused(self):
        write(self.p("run"))
        before = snapshot(self.work)
        rc, _, err = self.run_tool("reduced1d", QUICK + ["--out", "run"])
        self.assert_refused(rc, err, "--out run: exists and is not a folder")
        self.assert_kept(before)

    def test_missing_parent_refused(self):
        rc, _, err = self.run_tool("reduced1d", QUICK + ["--out", "no/such/run"])
        self.assert_refused(rc, err, "parent folder no/such does not exist")

    def test_empty_folder_filled_and_kept(self):
        os.mkdir(self.p("empty"))
        inode = os.stat(self.p("empty")).st_ino
        rc, _, err = self.run_tool("reduced1d", QUICK + ["--out", "empty"])
        self.assertEqual(rc, 0, err)
        self.assertEqual(os.stat(self.p("empty")).st_ino, inode)
        self.assertEqual(outdir.read_manifest(self.p("empty"))[0], "reduced1d")
        self.assert_no_staging()

    def test_failed_run_keeps_the_earlier_result(self):
        self.assertEqual(self.run_tool("reduced1d", QUICK + ["--out", "run"])[0], 0)
        before = snapshot(self.work)
        rc, _, err = self.run_tool("reduced1d", ["--c", "1e-300", "--t-end", "0.1",
                                                 "--out", "run"])
        self.assert_refused(rc, err, "--c")
        self.assert_kept(before)
        self.assert_no_staging()

    def test_stale_staging_folder_of_a_dead_run_removed(self):
        dead = self.p("run.tmp-%d-1" % dead_pid())
        write(os.path.join(dead, outdir.MANIFEST), outdir.manifest_text("reduced1d", "staging", []))
        write(os.path.join(dead, "profile.csv"), "x" * 100000)
        rc, out, err = self.run_tool("reduced1d", QUICK + ["--out", "run"])
        self.assertEqual(rc, 0, err)
        self.assertIn("removed ./run.tmp-", out)
        self.assert_no_staging()

    def test_stale_folder_without_manifest_left_with_a_note(self):
        other = self.p("run.tmp-%d" % dead_pid())
        write(os.path.join(other, "layers.csv"))
        before = snapshot(self.work)
        rc, out, err = self.run_tool("reduced1d", QUICK + ["--out", "run"])
        self.assertEqual(rc, 0, err)
        self.assertIn("with no reduced1d staging manifest (not removed)", out)
        self.assert_kept(before)

    def test_killed_run_leaves_nothing_the_next_run_keeps(self):
        self.assertEqual(self.run_tool("reduced1d", QUICK + ["--out", "run"])[0], 0)
        before = snapshot(self.work)
        proc = subprocess.Popen([EXE["reduced1d"], "--cells", "200", "--dt", "1e-5", "--t-end",
                                 "6", "--time-scheme", "bdf2", "--no-plots", "--out", "run"],
                                cwd=self.work, stdout=subprocess.DEVNULL,
                                stderr=subprocess.DEVNULL)
        deadline = time.time() + 20
        while time.time() < deadline and not any(".tmp-" in n for n in os.listdir(self.work)):
            time.sleep(0.01)
        proc.send_signal(signal.SIGKILL)
        proc.wait()
        self.assertTrue(any(".tmp-" in n for n in os.listdir(self.work)),
                        "the killed run had no staging folder (it finished?)")
        self.assert_kept(before)            # the earlier result untouched
        rc, out, err = self.run_tool("reduced1d", QUICK + ["--out", "run"])
        self.assertEqual(rc, 0, err)
        self.assertIn("the staging folder of a run that died", out)
        self.assert_no_staging()


class CalibrateOut(Base):
    def test_data_inside_the_folder_refused(self):
        write(self.p("dir", "layers.csv"), read(LAYERS))
        before = snapshot(self.work)
        rc, _, err = self.run_tool("reduced1d-calibrate", FIT + ["--data", "dir/layers.csv",
                                                                 "--out", "dir"])
        self.assert_refused(rc, err, "--out dir", "dir/layers.csv (--data)")
        self.assert_kept(before)
        self.assert_no_staging()

    def test_foreign_files_refused_and_earlier_fit_replaced(self):
        rc, _, err = self.run_tool("reduced1d-calibrate", FIT + ["--data", LAYERS, "--out", "fit"])
        self.assertEqual(rc, 0, err)
        self.assertEqual(outdir.read_manifest(self.p("fit"))[0], "reduced1d-calibrate")
        rc, _, err = self.run_tool("reduced1d-calibrate", FIT + ["--data", LAYERS, "--out", "fit"])
        self.assertEqual(rc, 0, err)
        write(self.p("fit", "keep.csv"))
        before = snapshot(self.work)
        rc, _, err = self.run_tool("reduced1d-calibrate", FIT + ["--data", LAYERS, "--out", "fit"])
        self.assert_refused(rc, err, "holds keep.csv")
        self.assert_kept(before)


def dead_pid():
    """A process id that is certainly not running (a child that ended)."""
    p = subprocess.Popen(["true"])
    p.wait()
    return p.pid


class PythonOwnedFolder(Base):
    """granseg.outdir: the protocol of the Python tools."""

    def make(self, name, tool="t.py", files=("a.csv",)):
        with outdir.OwnedFolder(self.p(name), tool) as tmp:
            for f in files:
                write(os.path.join(tmp, f), f)

    def test_new_replace_and_manifest(self):
        self.make("out", files=("a.csv", "b.png"))
        self.assertEqual(outdir.read_manifest(self.p("out"))[2], ["a.csv", "b.png"])
        self.make("out", files=("c.csv",))
        self.assertEqual(sorted(os.listdir(self.p("out"))), [outdir.MANIFEST, "c.csv"])
        self.assert_no_staging()

    def test_foreign_refused_nothing_touched(self):
        write(self.p("out", "keep.csv"))
        before = snapshot(self.work)
        with self.assertRaises(outdir.OutputError) as e:
            self.make("out")
        self.assertIn("holds keep.csv, which t.py did not write", str(e.exception))
        self.assert_kept(before)
        self.assert_no_staging()

    def test_other_tool_refused(self):
        self.make("out", tool="one.py")
        with self.assertRaises(outdir.OutputError) as e:
            self.make("out", tool="two.py")
        self.assertIn("holds a result of one.py", str(e.exception))

    def test_input_inside_refused(self):
        write(self.p("out", "data.csv"))
        with self.assertRaises(outdir.OutputError) as e:
            outdir.OwnedFolder(self.p("out"), "t.py", inputs=[self.p("out", "data.csv")])
        self.assertIn("holds this run's input", str(e.exception))

    def test_failure_inside_keeps_the_earlier_result(self):
        self.make("out", files=("a.csv",))
        before = snapshot(self.work)
        with self.assertRaises(RuntimeError):
            with outdir.OwnedFolder(self.p("out"), "t.py") as tmp:
                write(os.path.join(tmp, "half.csv"))
                raise RuntimeError("the tool failed")
        self.assert_kept(before)
        self.assertEqual(sorted(snapshot(self.work)), sorted(before))
        self.assert_no_staging()

    def test_link_followed_empty_folder_filled(self):
        os.mkdir(self.p("real"))
        os.symlink("real", self.p("link"))
        self.make("link")
        self.make("link")
        self.assertTrue(os.path.islink(self.p("link")))
        self.assertTrue(os.path.isfile(self.p("real", "a.csv")))

    def test_subfolder_results_are_owned_through_their_own_manifest(self):
        # a report holding reduced1d results (cases/chute/makeReport.py)
        with outdir.OwnedFolder(self.p("rep"), "report.py") as tmp:
            write(os.path.join(tmp, "README.md"))
            with outdir.OwnedFolder(os.path.join(tmp, "r1d"), "reduced1d") as sub:
                write(os.path.join(sub, "layers.csv"))
        self.assertIn("r1d", outdir.read_manifest(self.p("rep"))[2])
        write(self.p("rep", "r1d", "mine.txt"))
        with self.assertRaises(outdir.OutputError) as e:
            self.make("rep", tool="report.py")
        self.assertIn("r1d/mine.txt", str(e.exception))
        os.remove(self.p("rep", "r1d", "mine.txt"))
        self.make("rep", tool="report.py", files=("README.md",))
        self.assertFalse(os.path.exists(self.p("rep", "r1d")))

    def test_stale_staging_removed_and_moved_aside_result_restored(self):
        pid = dead_pid()
        stale = self.p("out.tmp-%d-1" % pid)
        write(os.path.join(stale, outdir.MANIFEST), outdir.manifest_text("t.py", "staging", []))
        write(os.path.join(stale, "big.csv"))
        aside = self.p("out.tmp-%d-2-old" % pid)   # died between its two renames
        write(os.path.join(aside, outdir.MANIFEST),
              outdir.manifest_text("t.py", "result", ["a.csv"]))
        write(os.path.join(aside, "a.csv"), "the earlier result")
        folder = outdir.OwnedFolder(self.p("out"), "t.py", stage=False)
        self.assertEqual(folder.notes, [])           # a check only: nothing done
        self.assertTrue(os.path.isdir(stale))
        folder = outdir.OwnedFolder(self.p("out"), "t.py")
        self.assertFalse(os.path.exists(stale))
        with open(self.p("out", "a.csv")) as f:
            self.assertEqual(f.read(), "the earlier result")
        self.assertTrue(any("restored" in n for n in folder.notes), folder.notes)
        with folder as tmp:
            write(os.path.join(tmp, "a.csv"), "new")
        self.assert_no_staging()

    def test_copy_case_replaces_only_its_own_copies(self):
        src = self.p("case")
        write(os.path.join(src, "system", "controlDict"), "x")
        write(self.p("mine", "results.txt"))
        before = snapshot(self.work)
        with self.assertRaises(foamcase.CopyError) as e:
            foamcase.copy_case(src, self.p("mine"))
        self.assertIn("is not a case copy made by granseg.foamcase", str(e.exception))
        self.assert_kept(before)
        foamcase.copy_case(src, self.p("copy"))
        write(self.p("copy", "log.interFoam"))
        foamcase.copy_case(src, self.p("copy"))
        self.assertFalse(os.path.exists(self.p("copy", "log.interFoam")))

    def test_dem_psd_refuses_to_overwrite_its_input(self):
        write(self.p("psd.csv"), read(PSD))
        before = snapshot(self.work)
        self.assertEqual(dem_psd.main([self.p("psd.csv"), self.p("psd.csv")]), 1)
        self.assert_kept(before)


if __name__ == "__main__":
    args = sys.argv[1:]
    for flag, key in (("--reduced1d", "reduced1d"), ("--calibrate", "reduced1d-calibrate")):
        if flag in args:
            k = args.index(flag)
            EXE[key] = os.path.abspath(args[k + 1])
            del args[k:k + 2]
    if len(EXE) != 2:
        sys.exit("usage: test_output_folders.py --reduced1d EXE --calibrate EXE")
    unittest.main(argv=[sys.argv[0]] + args, verbosity=2)
