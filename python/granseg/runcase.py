"""Running OpenFOAM applications and measuring what a run cost.

``run`` starts a command with its output in a log file (as OpenFOAM's
RunFunctions do: ``log.<application>`` in the case); ``solver_cost`` reads
interFoam's log (time steps, ClockTime, ExecutionTime, deltaT);
``profiling`` reads OpenFOAM's own profiling (``uniform/profiling`` of a
written time, switched on by ``enable_profiling``).
"""

import os
import re
import subprocess

from granseg import REPOSITORY, foamcase


class RunError(RuntimeError):
    """A command that failed: names it, its exit status and its log."""


def run(cmd, cwd, log=None, check=True, env=None):
    """Run cmd (a list) in cwd with stdout and stderr in cwd/log (default
    log.<command>); returns the exit status. With check, a non-zero status
    raises RunError naming the command and the log."""
    log = log or "log." + os.path.basename(cmd[0])
    path = os.path.join(cwd, log)
    # PWD as the cwd: OpenFOAM warns when they differ
    env = dict(env if env is not None else os.environ, PWD=os.path.abspath(cwd))
    # truncated, then appended to (O_APPEND): a command that writes the log
    # itself as well (run-parallel.sh's rank 0) adds to it, not over it
    open(path, "w").close()
    with open(path, "a") as f:
        rc = subprocess.call(cmd, cwd=cwd, stdout=f, stderr=subprocess.STDOUT, env=env)
    if rc != 0 and check:
        raise RunError("%s failed (exit %d), see %s" % (" ".join(cmd), rc, path))
    return rc


RUN_PARALLEL = os.path.join(REPOSITORY, "scripts", "run-parallel.sh")


def parallel_command(log, ranks, *command):
    """The command line that runs command (with -parallel added) on ranks
    MPI ranks with each rank writing its output itself, rank 0 to log
    (scripts/run-parallel.sh: not through mpirun's forwarding, which costs
    a core's share on a small machine)."""
    return [RUN_PARALLEL, log, str(ranks)] + list(command) + ["-parallel"]


def interfoam(case, ranks=1, check=True, log="log.interFoam"):
    """interFoam in case, on ranks MPI ranks (decomposePar first)."""
    if ranks > 1:
        run(["decomposePar", "-force"], case, "log.decomposePar")
        return run(parallel_command(log, ranks, "interFoam"), case, log, check)
    return run(["interFoam"], case, log, check)


def read_log(case, log="log.interFoam"):
    with open(os.path.join(case, log), errors="replace") as f:
        return f.read()


_FLOAT = r"([-+0-9.eE]+)"


def solver_cost(text):
    """From a solver log's text: time steps (the 'Time = ' lines), deltaT
    of each step, ExecutionTime and ClockTime of each step [s]."""
    return {
        "steps": len(re.findall(r"^Time = ", text, flags=re.M)),
        "dt": [float(v) for v in re.findall(r"^deltaT = " + _FLOAT, text, flags=re.M)],
        "cpu": [float(v) for v in re.findall(r"^ExecutionTime = " + _FLOAT + " s", text,
                                             flags=re.M)],
        "clock": [float(v) for v in re.findall(r"ClockTime = " + _FLOAT + " s", text)],
    }


def case_cost(case):
    """What a case's Allrun recorded of its cost, postProcessing/cost.dat
    (key -> text; rows 'key,value'), and, from log.interFoam when it
    exists, the time steps' sizes (dtMin_s, dtMedian_s, dtMax_s), their
    number (logSteps) and the solver's last clock (logClock_s). Returns
    (cost, the log's text or None)."""
    import numpy as np
    cost = {}
    path = os.path.join(case, "postProcessing", "cost.dat")
    if os.path.isfile(path):
        for line in open(path):
            if line.startswith("#") or line.startswith("key,"):
                continue
            k, _, v = line.strip().partition(",")
            cost[k] = v
    if not os.path.isfile(os.path.join(case, "log.interFoam")):
        return cost, None
    text = read_log(case)
    solver = solver_cost(text)
    if solver["dt"]:
        cost["dtMin_s"] = min(solver["dt"])
        cost["dtMedian_s"] = float(np.median(solver["dt"]))
        cost["dtMax_s"] = max(solver["dt"])
    cost["logSteps"] = solver["steps"]
    if solver["clock"]:
        cost["logClock_s"] = solver["clock"][-1]
    return cost, text


def population_balance_steps(text, name="segregation"):
    """Flow time steps of each population-balance step of the
    dqmomSegregation function object 'name' in a solver log's text: its
    'population-balance step of n time step(s)' lines (transportInterval
    N > 1 or auto), or 1 for each of its step lines (N = 1)."""
    prefix = r"^dqmomSegregation %s: " % re.escape(name)
    spans = [int(n) for n in re.findall(prefix + r"population-balance step of (\d+) time step",
                                        text, flags=re.M)]
    return spans or [1] * len(re.findall(prefix + "segregation Co ", text, flags=re.M))


def per_step(series, skip=0):
    """Mean increment per step of a cumulative time series (ExecutionTime
    or ClockTime), leaving out the first skip + 1 steps (start-up)."""
    if len(series) <= skip + 1:
        raise ValueError("only %d steps, %d left out" % (len(series), skip + 1))
    return (series[-1] - series[skip]) / (len(series) - 1 - skip)


PROFILING = ("\nprofiling\n{\n    active true;\n    cpuInfo false;\n"
             "    memInfo false;\n    sysInfo false;\n}\n")


def enable_profiling(control_dict):
    """Append OpenFOAM's profiling switch to a controlDict: each written
    time then holds uniform/profiling."""
    with open(control_dict, "a") as f:
        f.write(PROFILING)


def profiling(case, time=None):
    """{description: seconds per call} of the profiling of a written time
    (default the latest; the case's or, in parallel, processor0's), or None
    when there is none."""
    for root in (case, os.path.join(case, "processor0")):
        names = foamcase.time_names(root)
        if not names:
            continue
        name = names[-1]
        if time is not None and abs(float(name) - time) > 1e-9:
            continue
        path = os.path.join(root, name, "uniform", "profiling")
        if not os.path.isfile(path):
            continue
        entries = {}
        for m in re.finditer(r'description\s+"([^"]*)";\s*calls\s+(\d+);'
                             r'\s*totalTime\s+([0-9.eE+-]+);', foamcase.read_text(path)):
            entries[m.group(1)] = float(m.group(3)) / int(m.group(2))
        return entries
    return None


def time_step_loop(entries):
    """interFoam's own time-step loop [s per call] in profiling entries."""
    step = [t for name, t in entries.items() if name.startswith("time.run()")]
    return step[0] if step else None


def function_object_share(entries, name):
    """Function object name's execute() per call in % of the time-step
    loop, or None when the profiling has no entry of it."""
    loop = time_step_loop(entries)
    fo = entries.get("functionObject::%s::execute" % name)
    return 100 * fo / loop if loop and fo is not None else None
