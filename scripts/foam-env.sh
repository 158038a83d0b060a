# shellcheck shell=bash
# Source this file (bash): sets up the OpenFOAM environment used to build
# and run the library.
#  - An OpenFOAM environment already sourced by the user (WM_PROJECT_DIR set
#    and wmake on PATH) is used as it is, after a version check (ESI v1912
#    or later required).
#  - Otherwise the headers and wmake prepared by scripts/prepare-openfoam.sh
#    in .cache/openfoam are used with Debian's binaries in /usr/bin.
# In both cases FOAM_USER_LIBBIN points at the repository's build/lib, where
# libgranularSegregation.so is built and from where cases load it.
SEG_TOP=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
export SEG_TOP
# shellcheck source=scripts/functions.sh
. "$SEG_TOP/scripts/functions.sh"
seg_foam_check_version() {
    # ESI versions are vYYMM (v1912, v2006 ...); Foundation ones are plain
    # integers (8, 9, 10 ...), which this library does not support.
    case "${WM_PROJECT_VERSION:-}" in
        v[0-9][0-9][0-9][0-9]*)
            local n=${WM_PROJECT_VERSION#v}; n=${n:0:4}
            if [ "$n" -lt 1912 ]; then
                echo "error: OpenFOAM $WM_PROJECT_VERSION found in $WM_PROJECT_DIR; ESI OpenFOAM v1912 or later is required" >&2
                return 1
            fi ;;
        *)
            echo "error: OpenFOAM '${WM_PROJECT_VERSION:-unknown version}' found in $WM_PROJECT_DIR is not ESI OpenFOAM (v1912 or later required)" >&2
            return 1 ;;
    esac
}
if seg_user_foam "$SEG_TOP"; then
    seg_foam_check_version || return 1
    SEG_FOAM_SOURCE="user environment $WM_PROJECT_DIR"
else
    seg_tree="$SEG_TOP/.cache/openfoam/OpenFOAM-v1912"
    if [ ! -f "$seg_tree/.prepared" ]; then
        echo "error: OpenFOAM headers not prepared in $seg_tree; run ./Allwmake first" >&2
        return 1
    fi
    set +u
    # shellcheck disable=SC1091
    . "$seg_tree/etc/bashrc" >/dev/null 2>&1
    SEG_FOAM_SOURCE="Debian binaries with headers from $seg_tree"
fi
export SEG_FOAM_SOURCE
export FOAM_USER_LIBBIN="$SEG_TOP/build/lib"
export WM_PROJECT_USER_DIR="$SEG_TOP/build/foam-user"
export FOAM_SIGFPE=true
# The project's Python package (python/granseg) for the case scripts,
# reports, studies, benchmarks and case tests
case ":${PYTHONPATH:-}:" in
    *":$SEG_TOP/python:"*) ;;
    *) export PYTHONPATH="$SEG_TOP/python${PYTHONPATH:+:$PYTHONPATH}" ;;
esac
# mpirun as root (containers, CI)
if [ "$(id -u)" -eq 0 ]; then
    export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
fi
mkdir -p "$FOAM_USER_LIBBIN"
