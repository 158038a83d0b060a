#!/usr/bin/env bash
# Prepare the OpenFOAM v1912 headers and wmake that Debian's binary package
# lacks: take them from Debian's source package of the installed version,
# unpack only what is needed into .cache/openfoam, build wmake's helpers and
# the lnInclude folders. A second run with a complete cache does nothing.
#
# Prints the path of the prepared tree on its last line.
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
cache="$top/.cache/openfoam"
tree="$cache/OpenFOAM-v1912"
stamp="$tree/.prepared"
srcdirs="OpenFOAM OSspecific/POSIX finiteVolume meshTools transportModels TurbulenceModels fileFormats surfMesh functionObjects sampling fvOptions dynamicMesh lagrangian/basic"
if [ -f "$stamp" ] && [ "$(cat "$stamp")" = "$srcdirs" ]; then
    echo "openfoam: using cached headers in $tree"
    echo "$tree"
    exit 0
fi
mkdir -p "$cache"
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
version=$(dpkg-query -W -f='${Version}' openfoam)   # e.g. 1912.200626-1+b1
upstream=${version%%-*}                              # 1912.200626
cached_tarball() {
    local f
    for f in "$cache"/openfoam_"$upstream".orig.tar.*; do
        [ -f "$f" ] && { echo "$f"; return 0; }
    done
    return 0
}
tarball=$(cached_tarball)
if [ -z "$tarball" ]; then
    if ! apt-get source --download-only --print-uris openfoam 2>/dev/null | grep -q orig; then
        echo "openfoam: enabling Debian source packages (deb-src)"
        src=/etc/apt/sources.list.d/debian.sources
        if [ -f "$src" ]; then
            sed 's/^Types: deb$/Types: deb-src/' "$src" | $SUDO tee /etc/apt/sources.list.d/debian-src.sources >/dev/null
        else
            grep '^deb ' /etc/apt/sources.list | sed 's/^deb /deb-src /' | $SUDO tee /etc/apt/sources.list.d/debian-src.list >/dev/null
        fi
        $SUDO apt-get update -qq
    fi
    echo "openfoam: downloading Debian source package openfoam=$version"
    (
        cd "$cache"
        if ! apt-get source --download-only "openfoam=$version" >/dev/null 2>&1; then
            apt-get source --download-only openfoam >/dev/null
        fi
    )
    tarball=$(cached_tarball)
    [ -n "$tarball" ] || { echo "openfoam: no source tarball in $cache after apt-get source" >&2; exit 1; }
fi
echo "openfoam: unpacking headers and wmake from $(basename "$tarball")"
rm -rf "$tree.tmp"; mkdir -p "$tree.tmp"
members="wmake etc bin META-INFO"
for d in $srcdirs; do members="$members src/$d"; done
top_in_tar=$(set +o pipefail; tar -tf "$tarball" | head -n1 | cut -d/ -f1)
list=()
for m in $members; do list+=("$top_in_tar/$m"); done
tar -xf "$tarball" -C "$tree.tmp" --strip-components=1 "${list[@]}"
rm -rf "$tree"; mv "$tree.tmp" "$tree"
echo "openfoam: building wmake helpers and lnInclude folders"
(
    set +eu
    export WM_PROJECT_DIR="$tree" FOAM_INST_DIR="$cache"
    # shellcheck disable=SC1091
    . "$tree/etc/bashrc" >/dev/null 2>&1
    set -e
    cd "$tree/wmake/src" && ./Allmake >/dev/null
    cd "$tree/src"
    # shellcheck disable=SC2086  # one word per source folder
    "$tree/wmake/wmakeLnIncludeAll" $srcdirs >/dev/null
)
echo "$srcdirs" > "$stamp"
echo "$tree"
