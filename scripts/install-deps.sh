#!/usr/bin/env bash
# Install the Debian packages the project needs; skip what is installed.
# Idempotent, non-interactive; uses sudo when not root.
#
# Usage: scripts/install-deps.sh [--list]
#   --list   print the packages that are missing (nothing when all are
#            installed) and install nothing
# SEG_SKIP_OPENFOAM_PKG=1: an OpenFOAM environment of the user's own is
# used: Debian's openfoam (and the source-package tools for its headers)
# are not needed.
set -euo pipefail
# build, physics core, tests, figures; style checks (shellcheck, pycodestyle)
packages="libgsl-dev catch2 cmake g++ make pkg-config python3-numpy python3-matplotlib bzip2 xz-utils shellcheck pycodestyle"
[ -n "${SEG_SKIP_OPENFOAM_PKG:-}" ] || packages="openfoam $packages dpkg-dev"
missing=""
for p in $packages; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing="$missing $p"
done
case "${1:-}" in
    --list) echo "${missing# }"; exit 0 ;;
    "") ;;
    *) echo "install-deps.sh: unknown option '$1' (expected --list or nothing)" >&2; exit 2 ;;
esac
if [ -z "$missing" ]; then
    echo "install: all Debian packages present"
    exit 0
fi
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
echo "install: installing Debian packages:$missing"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
# shellcheck disable=SC2086  # one word per package
$SUDO apt-get install -y -qq --no-install-recommends $missing
