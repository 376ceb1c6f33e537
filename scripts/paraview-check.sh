#!/usr/bin/env bash
# Opens result folders with real ParaView (pvpython) and checks what it reads and renders:
# tests/io/paraview_check.py, documented in docs/results.md ("Checked with ParaView").
#
# Usage: scripts/paraview-check.sh [options] [RUN_DIR ...]
#   RUN_DIR            result folders to check; none: run wilbeck_117_coarse (with frames) and
#                      plate_154_coarse with --softimpact into --work and check those
#   --softimpact BIN   the CLI for those runs (default: the newest build/*/cli/softimpact)
#   --work DIR         where those runs go (default: ${TMPDIR:-/tmp}/softimpact-paraview-check)
#   --images DIR       where the screenshots go (default: RUN_DIR/images)
#   --docs-image FILE  also save the damage image (800x600 PNG) there
#   --no-install       never download ParaView: exit 77 (ctest's skip code) when none is found
#   --install-only     download and unpack ParaView, then stop
# Environment:
#   SI_PVPYTHON          a pvpython to use as it is
#   SI_PARAVIEW_PREFIX   private prefix ParaView is unpacked into (default
#                        ~/.cache/softimpact/paraview-5.11)
# Exit status: 0 all checks pass, 1 a check failed, 2 set-up error, 77 no ParaView (--no-install).
#
# Why a private prefix: Debian 12's paraview / python3-paraview conflict with python3-vtk9, and
# installing them removes libvtk9-dev, which the build needs. Their .debs are fetched with
# `apt-get download` and unpacked with `dpkg -x` (nothing is installed); every other library they
# need is already there with the build dependencies (scripts/install-deps.sh).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
prefix=${SI_PARAVIEW_PREFIX:-$HOME/.cache/softimpact/paraview-5.11}
softimpact="" work=${TMPDIR:-/tmp}/softimpact-paraview-check images="" docs_image=""
install=1 install_only=0 runs=()
while (($#)); do
  case $1 in
  --softimpact) softimpact=$2 && shift ;;
  --work) work=$2 && shift ;;
  --images) images=$2 && shift ;;
  --docs-image) docs_image=$2 && shift ;;
  --no-install) install=0 ;;
  --install-only) install_only=1 ;;
  -h | --help) sed -n '2,20p' "$0" | sed 's/^# \{0,1\}//' && exit 0 ;;
  -*) echo "paraview-check: unknown option $1" >&2 && exit 2 ;;
  *) runs+=("$1") ;;
  esac
  shift
done

# ParaView's own libraries, the Qt 5 libraries only it needs, and numpy for the check script.
packages=(paraview python3-paraview libqt5help5 libqt5opengl5 libqt5sql5 python3-numpy)

unpack_paraview() {
  command -v apt-get >/dev/null && command -v dpkg >/dev/null ||
    { echo "paraview-check: needs apt-get and dpkg (Debian 12) to fetch ParaView" >&2 && exit 2; }
  mkdir -p "$prefix/debs"
  echo "paraview-check: downloading ${packages[*]} into $prefix/debs (not installed)"
  (cd "$prefix/debs" && apt-get download "${packages[@]}") ||
    { echo "paraview-check: apt-get download failed (try: sudo apt-get update)" >&2 && exit 2; }
  for deb in "$prefix"/debs/*.deb; do dpkg -x "$deb" "$prefix"; done
  touch "$prefix/.unpacked"
}

pvpython=${SI_PVPYTHON:-}
if [[ -z $pvpython ]]; then
  if [[ ! -f $prefix/.unpacked ]] && ! command -v pvpython >/dev/null; then
    if ((install)); then
      unpack_paraview
    else
      echo "paraview-check: no pvpython (set SI_PVPYTHON or SI_PARAVIEW_PREFIX, or run" \
        "scripts/paraview-check.sh --install-only): skipped"
      exit 77
    fi
  fi
  if [[ -f $prefix/.unpacked ]]; then
    pvpython=$prefix/usr/bin/pvpython
    export LD_LIBRARY_PATH=$prefix/usr/lib/x86_64-linux-gnu${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}
    export PYTHONPATH=$prefix/usr/lib/python3/dist-packages${PYTHONPATH:+:$PYTHONPATH}
  else
    pvpython=$(command -v pvpython)
  fi
fi
((install_only)) && echo "paraview-check: $pvpython" && exit 0

if ((${#runs[@]} == 0)); then
  if [[ -z $softimpact ]]; then
    softimpact=$(ls -t "$root"/build/*/cli/softimpact 2>/dev/null | head -n 1 || true)
  fi
  [[ -x $softimpact ]] ||
    { echo "paraview-check: no softimpact binary (build it, or use --softimpact)" >&2 && exit 2; }
  mkdir -p "$work"
  # The coarse rigid-plate case writes no frames by default; this copy does.
  sed 's/^frames = false/frames = true/' "$root/resources/cases/wilbeck_117_coarse.toml" \
    >"$work/wilbeck_117_coarse.toml"
  grep -q '^frames = true' "$work/wilbeck_117_coarse.toml" ||
    { echo "paraview-check: could not switch frames on in wilbeck_117_coarse.toml" >&2 && exit 2; }
  for c in "$work/wilbeck_117_coarse.toml" "$root/resources/cases/plate_154_coarse.toml"; do
    name=$(basename "$c" .toml)
    echo "paraview-check: softimpact run $name"
    "$softimpact" run "$c" -o "$work/$name" >"$work/$name.log" 2>&1 ||
      { cat "$work/$name.log" >&2 && echo "paraview-check: the $name run failed" >&2 && exit 2; }
    runs+=("$work/$name")
  done
fi

args=()
[[ -n $images ]] && args+=(--images "$images")
[[ -n $docs_image ]] && args+=(--docs-image "$docs_image")
cmd=("$pvpython" --force-offscreen-rendering "$root/tests/io/paraview_check.py" "${args[@]}")
cmd+=("${runs[@]}")
if [[ -z ${DISPLAY:-} ]]; then
  # Debian's ParaView renders through X only (it crashes in XSync without a display).
  command -v xvfb-run >/dev/null ||
    { echo "paraview-check: no DISPLAY: install the Debian package 'xvfb'" >&2 && exit 2; }
  cmd=(xvfb-run -a -s "-screen 0 1600x1200x24 -noreset" "${cmd[@]}")
fi
"${cmd[@]}"
