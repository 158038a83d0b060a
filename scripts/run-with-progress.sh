#!/usr/bin/env bash
# Run an OpenFOAM solver with its output in a log file and print its
# progress every few seconds: simulated time reached, wall time, estimated
# time left (from the mean rate so far).
#
# Usage: scripts/run-with-progress.sh LOG END_TIME [-i SECONDS] -- COMMAND...
# Exit status: the solver's.
set -uo pipefail
[ $# -ge 4 ] || { echo "usage: $0 LOG END_TIME [-i SECONDS] -- COMMAND..." >&2; exit 2; }
log=$1; tend=$2; shift 2
interval=15
if [ "$1" = "-i" ]; then interval=$2; shift 2; fi
[ "$1" = "--" ] || { echo "$0: expected -- before the command" >&2; exit 2; }
shift
# appended (O_APPEND): a command that writes LOG itself as well, such as
# scripts/run-parallel.sh's rank 0, then adds to it instead of overwriting
: > "$log"
"$@" >> "$log" 2>&1 &
pid=$!
t0=$SECONDS
tstart=""
while kill -0 "$pid" 2>/dev/null; do
    sleep 1
    [ $(( (SECONDS - t0) % interval )) -eq 0 ] || continue
    t=$(tail -c 65536 "$log" | grep -a '^Time = ' | tail -n 1 | awk '{print $3}')
    [ -n "$t" ] || continue
    [ -n "$tstart" ] || tstart=$t
    awk -v t="$t" -v te="$tend" -v ts="$tstart" -v w=$((SECONDS - t0)) 'BEGIN {
        eta = "?"
        if (t > ts && w > 0) eta = sprintf("%.0f s", (te - t) * w / (t - ts))
        printf "    t = %-10s of %s s   wall %4d s   left ~%s\n", t, te, w, eta
    }'
done
wait "$pid"
status=$?
if [ $status -ne 0 ]; then
    echo "    FAILED (exit $status): last lines of $log:" >&2
    tail -n 15 "$log" >&2
fi
exit $status
