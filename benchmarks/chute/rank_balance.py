#!/usr/bin/python3
"""Where the chute's 2-rank parallel efficiency goes: the ranks' balance and
each core's speed (a benchmark: it asserts nothing).

The two ranks have the same cells (decomposePar: 7500 each, 30 shared
faces), yet a rank can spend a third of its time waiting for the other.
This separates the causes that are in the case or the code (unequal work,
communication) from a core that is slower than the other while both are
busy, which no decomposition fixes:
  - 1 rank pinned to each core alone, and one pinned to each core at once
    (two independent copies): what each core does alone and under load;
  - 2 ranks with rank r on core r, and swapped (rank r on the other core),
    under Linux perf: the share of each rank's samples in Open MPI's
    libraries (waiting for the other rank: the vader shared-memory
    transport spins). Unequal work follows the rank; a slow core follows
    the core.
All runs are the shipped set-up (transportInterval auto), restarted from a
written time of cases/chute for --steps fixed steps, --repeat times,
interleaved. Every run is under perf (sampling at --frequency Hz) so that
the wall times compare like with like; perf makes them slower than the
benchmark's. Writes OUT/result.csv and OUT/result.md.
Exit status 77 (ctest: skipped) when there is no run to restart from,
when perf is missing (Debian: linux-perf) or the machine has one core.

Usage (OpenFOAM environment of scripts/foam-env.sh):
  benchmarks/chute/rank_balance.py [--from CASE] [--time T] [--steps N]
                                   [--repeat N] [--frequency HZ] [--out DIR]
"""

import argparse
import os
import re
import statistics
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
TOP = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, os.path.join(TOP, "python"))
sys.path.insert(0, HERE)
import benchmark as chute  # noqa: E402  (prepare, cost, clear_later_times)
from granseg import bench, runcase  # noqa: E402

# Open MPI's libraries: a rank's samples there are time spent in MPI calls,
# on two ranks of a 15000-cell mesh almost all of it waiting
MPI_DSO = re.compile(r"^(libmpi|libopen-(pal|rte)|mca_|libpmix|libucp|libuct|libucs)")


def mpi_share(perf_data):
    """Percent of a perf.data file's samples in Open MPI's libraries."""
    out = subprocess.run(["perf", "report", "-i", perf_data, "--sort", "dso", "--stdio",
                          "-g", "none"], stdout=subprocess.PIPE, stderr=subprocess.DEVNULL,
                         universal_newlines=True, check=True).stdout
    share = 0.0
    for line in out.splitlines():
        m = re.match(r"\s*([0-9.]+)%\s+(\S+)", line)
        if m and MPI_DSO.match(m.group(2)):
            share += float(m.group(1))
    return share


def remove_perf_data(case):
    """The previous run's perf.data files (perf keeps one as .old)."""
    for name in os.listdir(case):
        if name.startswith("perf.") and ".data" in name:
            os.remove(os.path.join(case, name))


def cpu_times(cpus):
    """{cpu: (busy, steal) jiffies} from /proc/stat (steal: time the host
    ran something else while this core had work, as far as it tells)."""
    times = {}
    with open("/proc/stat") as f:
        for line in f:
            m = re.match(r"cpu(\d+)\s+(.*)", line)
            if m and int(m.group(1)) in cpus:
                v = [int(x) for x in m.group(2).split()]
                # user nice system idle iowait irq softirq steal
                times[int(m.group(1))] = (v[0] + v[1] + v[2] + v[5] + v[6], v[7])
    return times


def perf_works():
    try:
        return subprocess.run(["perf", "record", "-q", "-o", os.devnull, "true"],
                              stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL).returncode == 0
    except OSError:
        return False


def perf(cpu, data, frequency, command):
    """command pinned to cpu under perf record."""
    return ["taskset", "-c", str(cpu), "perf", "record", "-q", "-F", str(frequency),
            "-o", data] + command


def run_serial(cases, cpus, frequency, steps):
    """cases[i] run on cpus[i], all at once; their wall s/step."""
    procs = []
    for case, cpu in zip(cases, cpus):
        remove_perf_data(case)
        log = open(os.path.join(case, "log.interFoam"), "w")
        procs.append((subprocess.Popen(perf(cpu, "perf.data", frequency, ["interFoam"]),
                                       cwd=case, stdout=log, stderr=subprocess.STDOUT), log))
    for p, log in procs:
        p.wait()
        log.close()
        if p.returncode:
            raise runcase.RunError("interFoam in %s failed (exit %d)" % (p.args, p.returncode))
    return [chute.cost(case, steps)[0] for case in cases]


def run_parallel(case, cpus, frequency, steps):
    """2 ranks, rank r pinned to cpus[r]; (wall s/step, [MPI share of rank r])."""
    remove_perf_data(case)
    # each rank pins itself and writes its own perf data and log
    script = ('r=${OMPI_COMM_WORLD_RANK:-0}; set -- %s; shift $r; cpu=$1; '
              'exec taskset -c $cpu perf record -q -F %d -o perf.rank$r.data '
              'interFoam -parallel > log.interFoam.rank$r 2>&1 < /dev/null'
              % (" ".join(str(c) for c in cpus), frequency))
    run = subprocess.run(["mpirun", "--bind-to", "none", "-np", str(len(cpus)), "sh", "-c",
                          script], cwd=case, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                         universal_newlines=True)
    if run.returncode:
        raise runcase.RunError("2-rank interFoam in %s failed (exit %d): %s"
                               % (case, run.returncode, run.stdout.strip()[-400:]))
    os.replace(os.path.join(case, "log.interFoam.rank0"), os.path.join(case, "log.interFoam"))
    shares = [mpi_share(os.path.join(case, "perf.rank%d.data" % r)) for r in range(len(cpus))]
    return chute.cost(case, steps)[0], shares


def span(values, fmt="%.1f"):
    return (fmt + " (" + fmt + "-" + fmt + ")") % (statistics.median(values), min(values),
                                                   max(values))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--from", dest="src", default=os.path.join(TOP, "cases", "chute"),
                    help="a cases/chute run (default: %(default)s)")
    ap.add_argument("--time", default="3", help="its written time to restart from (default 3)")
    ap.add_argument("--work", default=os.path.join(TOP, "build", "benchmarks", "chute_balance"))
    ap.add_argument("--steps", type=int, default=300)
    ap.add_argument("--dt", type=float, default=1e-3)
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--frequency", type=int, default=250,
                    help="perf's samples per second (default %(default)s)")
    ap.add_argument("--out", default=os.path.join(HERE, "balance"),
                    help="result.csv, result.md (default: %(default)s)")
    args = ap.parse_args()
    if args.steps < 2 or args.repeat < 1 or args.frequency < 1:
        ap.error("--steps needs at least 2, --repeat and --frequency at least 1")
    src = os.path.abspath(args.src)
    if not os.path.isdir(os.path.join(src, args.time)):
        print("rank_balance: %s has no time folder %s: run ./Allrun (or cases/chute/Allrun) "
              "first" % (src, args.time), file=sys.stderr)
        return 77
    if not perf_works():
        print("rank_balance: perf cannot record here (Debian: linux-perf; "
              "kernel.perf_event_paranoid)", file=sys.stderr)
        return 77
    cpus = sorted(os.sched_getaffinity(0))
    if len(cpus) < 2:
        print("rank_balance: needs 2 cores, this process may use %d" % len(cpus), file=sys.stderr)
        return 77
    a, b = cpus[0], cpus[1]
    os.makedirs(args.work, exist_ok=True)
    # the shipped configuration of benchmark.py, twice on 1 rank (two
    # copies at once) and once on 2 ranks
    edits = {"transportInterval": "auto"}
    serial = [chute.prepare(src, args.time, args.work, "1 rank copy %d" % i, 1, edits, True,
                            args.steps, args.dt) for i in (1, 2)]
    parallel = chute.prepare(src, args.time, args.work, "2 ranks", 2, edits, True,
                             args.steps, args.dt)
    t_start = float(args.time)
    load0, t0 = os.getloadavg()[0], time.time()
    times0 = cpu_times((a, b))
    kinds = [("1 rank on core %d alone" % a, "serial", [a]),
             ("1 rank on core %d alone" % b, "serial", [b]),
             ("1 rank on each core at once (two copies)", "serial", [a, b]),
             ("2 ranks, rank 0 on core %d, rank 1 on core %d" % (a, b), "parallel", [a, b]),
             ("2 ranks, rank 0 on core %d, rank 1 on core %d" % (b, a), "parallel", [b, a])]
    walls = {k[0]: [] for k in kinds}
    waits = {k[0]: {a: [], b: []} for k in kinds}
    for rep in range(args.repeat):
        for name, kind, where in kinds:
            if kind == "serial":
                for case in serial:
                    chute.clear_later_times(case, t_start)
                w = run_serial(serial[:len(where)], where, args.frequency, args.steps)
                walls[name] += w
            else:
                chute.clear_later_times(parallel, t_start)
                w, shares = run_parallel(parallel, where, args.frequency, args.steps)
                walls[name].append(w)
                for rank, cpu in enumerate(where):
                    waits[name][cpu].append(shares[rank])
            print("repeat %d/%d: %s: %s ms/step" % (rep + 1, args.repeat, name,
                  ", ".join("%.1f" % (1e3 * x) for x in walls[name][-len(where)
                            if kind == "serial" else -1:])), flush=True)
    times1 = cpu_times((a, b))
    steal = "; ".join("core %d %.1f %%" % (c, 100 * (times1[c][1] - times0[c][1])
                                           / max(1, times1[c][0] - times0[c][0]))
                      for c in (a, b) if c in times0 and c in times1)
    # each repeat's 2-rank runs against the same repeat's 1-rank runs alone
    # on the faster and on the slower core: with cores of unequal speed the
    # second is what an equal split of the cells can reach
    # and against the two copies at once: what the two cores give a serial
    # run when both are busy, as they are in a 2-rank run
    alone = list(zip(walls[kinds[0][0]], walls[kinds[1][0]]))
    both = walls[kinds[2][0]]
    busy = [(both[2 * i] + both[2 * i + 1]) / 2 for i in range(len(both) // 2)]
    efficiency = {}
    for name, kind, where in kinds[3:]:
        efficiency[name] = ([100 * min(t) / (2 * t2) for t, t2 in zip(alone, walls[name])],
                            [100 * max(t) / (2 * t2) for t, t2 in zip(alone, walls[name])],
                            [100 * t / (2 * t2) for t, t2 in zip(busy, walls[name])])
    header = ["run", "wall ms/step, median (range)",
              "core %d: rank's samples in MPI, %% median (range)" % a,
              "core %d: rank's samples in MPI, %% median (range)" % b,
              "2-rank efficiency against the faster core alone, %",
              "against the slower core alone, %",
              "against 1 rank with the other core busy (mean of the two copies), %"]
    rows, csv_rows = [], []
    for name, kind, where in kinds:
        ms = [1e3 * x for x in walls[name]]
        cells = [span(waits[name][c]) if waits[name][c] else "-" for c in (a, b)]
        eff = [span(e, "%.0f") for e in efficiency[name]] if name in efficiency \
            else ["-"] * 3
        rows.append([name, span(ms)] + cells + eff)
        csv_rows.append([name, "%.4g" % statistics.median(ms), "%.4g" % min(ms),
                         "%.4g" % max(ms)]
                        + ["%.4g" % statistics.median(waits[name][c]) if waits[name][c] else ""
                           for c in (a, b)]
                        + (["%.4g" % statistics.median(e) for e in efficiency[name]]
                           if name in efficiency else [""] * 3))
    notes = ["Restart of %s at t = %s s, %d fixed steps of %g s, transportInterval auto (the "
             "shipped set-up); every run under perf record -F %d; %d repeats, interleaved. "
             "A 1-rank wall time is each copy's; MPI share: Open MPI's libraries' share of "
             "the rank's perf samples (time waiting for the other rank). Efficiency: each "
             "repeat's 2-rank run against the same repeat's 1-rank runs, T1 / (2 T2)."
             % (os.path.relpath(src, TOP) if src.startswith(TOP) else src, args.time,
                args.steps, args.dt, args.frequency, args.repeat),
             "Steal time the machine reports over the benchmark (/proc/stat, of each core's "
             "busy time): %s." % (steal or "not reported")]
    text = bench.write_result(
        args.out, "The paper's chute: the two ranks' balance and the cores' speed", header, rows,
        csv_rows=csv_rows,
        csv_header=["run", "wall_ms_per_step", "wall_min", "wall_max",
                    "mpi_share_core%d_pct" % a, "mpi_share_core%d_pct" % b,
                    "efficiency_vs_faster_core_pct", "efficiency_vs_slower_core_pct",
                    "efficiency_vs_both_cores_busy_pct"],
        notes=notes, load_before=load0, wall=time.time() - t0)
    print(text)
    return 0


if __name__ == "__main__":
    bench.run_main(main)
