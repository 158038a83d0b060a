#!/usr/bin/env bash
# Run an MPI application (an OpenFOAM solver with -parallel) with each rank
# writing its output straight to a file: rank 0 appends to LOG, rank r > 0
# to LOG.rank<r> (removed when empty: only warnings or errors of that rank
# go there). Through mpirun's own output forwarding, every line OpenFOAM
# flushes (each endl) wakes mpirun, which then takes a core from a rank and
# the other rank waits for it: on the 2-core machine this cost the paper's
# chute 2-5 % of a step (84 context switches of the machine per step, 12
# this way; benchmarks/chute, rows "output through mpirun").
#
# Usage: scripts/run-parallel.sh LOG NP COMMAND [ARGS...]
#   e.g. scripts/run-parallel.sh log.interFoam 2 interFoam -parallel
# mpirun's own messages go to this script's output. Exit status: mpirun's.
set -uo pipefail
if [ $# -lt 3 ]; then
    echo "usage: $0 LOG NP COMMAND [ARGS...]" >&2
    exit 2
fi
log=$1; np=$2; shift 2
case "$np" in
    ''|*[!0-9]*|0) echo "$0: NP must be a positive integer, got '$np'" >&2; exit 2 ;;
esac
command -v mpirun > /dev/null || { echo "$0: mpirun not found (Debian: openmpi-bin)" >&2; exit 1; }
case "$log" in /*) ;; *) log="$(pwd)/$log" ;; esac

# the rank from the MPI launcher's environment (Open MPI, PMIx, MPICH)
# shellcheck disable=SC2016
mpirun -np "$np" sh -c '
    log=$1; shift
    rank=${OMPI_COMM_WORLD_RANK:-${PMIX_RANK:-${PMI_RANK:-0}}}
    if [ "$rank" = 0 ]; then
        exec "$@" >> "$log" 2>&1 < /dev/null
    else
        exec "$@" > "$log.rank$rank" 2>&1 < /dev/null
    fi' sh "$log" "$@"
status=$?
# Open MPI then prints "ORTE_ERROR_LOG: Data unpack ..." in place of its
# MPI_ABORT banner (its help text cannot come from a rank whose output is a
# file): the ranks' own messages below say what failed
for f in "$log".rank*; do
    [ -e "$f" ] || continue
    if [ -s "$f" ]; then
        [ $status -eq 0 ] || { echo "$0: $f (exit $status):"; tail -n 15 "$f"; } >&2
    else
        rm -f "$f"
    fi
done
exit $status
