#!/usr/bin/python3
"""Print the progress of a LIGGGHTS run of in.demChute or in.demDrum from its log.

Every --interval seconds while --pid lives: the phase (settling or flow), the
simulated time reached (flow time counts from the tilt of the chute, or the
start of the drum's rotation: the deck's TILT or ROTATE line), the wall time
and the time left estimated from the flow's mean rate so far.
"""
import argparse
import os
import time


def parse(log_path, dt):
    """(phase, time reached [s], kinetic-energy measure) from the log so far."""
    phase, step, ke = "starting", None, None
    try:
        with open(log_path, errors="replace") as f:
            for line in f:
                if line.startswith(("TILT", "ROTATE")):
                    phase, step = "flow", 0
                elif line.startswith("FINISHED"):
                    phase = "finished"
                parts = line.split()
                if len(parts) >= 6 and parts[0].isdigit() and parts[1].isdigit():
                    if phase == "starting":
                        phase = "settling"
                    step = int(parts[0])
                    try:
                        ke = float(parts[5])
                    except ValueError:
                        pass
    except OSError:
        pass
    return phase, None if step is None else step * dt, ke


def pid_alive(pid):
    try:
        os.kill(pid, 0)
        return True
    except OSError:
        return False


def main():
    p = argparse.ArgumentParser(description=__doc__)
    p.add_argument("log")
    p.add_argument("--end", type=float, required=True, help="flow time [s]")
    p.add_argument("--dt", type=float, required=True, help="time step [s]")
    p.add_argument("--pid", type=int, required=True, help="LIGGGHTS process to follow")
    p.add_argument("--interval", type=float, default=15.0)
    a = p.parse_args()
    t0 = time.time()
    flow_start = None
    while pid_alive(a.pid):
        time.sleep(a.interval)
        phase, t, ke = parse(a.log, a.dt)
        wall = time.time() - t0
        if phase == "settling" and t is not None:
            print("    settling  t = %7.3f s   KE/(N m g d) = %-10.3g wall %5.0f s"
                  % (t, ke if ke is not None else float("nan"), wall), flush=True)
        elif phase == "flow" and t is not None:
            if flow_start is None:
                flow_start = (time.time(), t)
            eta = "?"
            tw, ts = flow_start
            if t > ts and time.time() > tw:
                eta = "%.0f s" % ((a.end - t) * (time.time() - tw) / (t - ts))
            print("    flow      t = %7.3f of %g s   wall %5.0f s   left ~%s"
                  % (t, a.end, wall, eta), flush=True)


if __name__ == "__main__":
    main()
