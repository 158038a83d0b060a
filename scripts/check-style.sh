#!/usr/bin/env bash
# Style checks of the repository's own files, found by discovery (the files
# git tracks plus new ones it does not ignore; every file below the top
# outside build/ and .cache/ when this is not a git checkout):
#   shell   shellcheck -x on *.sh and every file whose first line names
#           bash or sh (Allwmake, Allrun, Alltest, the cases' Allrun ...)
#   python  pycodestyle (setup.cfg) on *.py and files whose first line
#           names python
# Exceptions live in .shellcheckrc and setup.cfg, each with its reason.
#
# Usage: scripts/check-style.sh shell|python|--list shell|python
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
cd "$top"

files() {
    if git rev-parse --is-inside-work-tree >/dev/null 2>&1; then
        git ls-files -z --cached --others --exclude-standard
    else
        find . \( -path ./build -o -path ./.cache -o -path ./.git \) -prune -o -type f -print0 \
            | sed -z 's|^\./||'
    fi
}

# select_files KIND: the files of that kind (shell or python), NUL-separated;
# the first line is read by the shell itself (no process per file)
select_files() {
    local want=$1 f kind first
    while IFS= read -r -d '' f; do
        [ -f "$f" ] || continue
        kind=
        case "${f##*/}" in
            *.sh) kind=shell ;;
            *.py) kind=python ;;
            *.*) ;;
            *)
                first=
                IFS= read -r first < "$f" 2>/dev/null || true
                case "$first" in
                    '#!'*python*) kind=python ;;
                    '#!'*bash*|'#!'*/sh|'#!'*' sh') kind=shell ;;
                esac ;;
        esac
        [ "$kind" = "$want" ] && printf '%s\0' "$f"
    done < <(files)
    return 0
}

list=false
if [ "${1:-}" = "--list" ]; then list=true; shift; fi
case "${1:-}" in
    shell) tool=(shellcheck -x) ;;
    python) tool=(pycodestyle) ;;
    *) echo "check-style.sh: expected shell or python, got '${1:-}'" >&2; exit 2 ;;
esac
mapfile -d '' selected < <(select_files "$1")
if $list; then
    printf '%s\n' "${selected[@]}"
    exit 0
fi
if [ ${#selected[@]} -eq 0 ]; then
    echo "check-style.sh: no $1 files found" >&2
    exit 1
fi
command -v "${tool[0]}" >/dev/null || {
    echo "check-style.sh: ${tool[0]} not installed (scripts/install-deps.sh installs it)" >&2
    exit 1
}
echo "check-style.sh: ${tool[*]} on ${#selected[@]} $1 files"
"${tool[@]}" "${selected[@]}"
echo "check-style.sh: $1: no findings"
