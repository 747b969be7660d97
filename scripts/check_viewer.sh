#!/usr/bin/env bash
# The documented check of the interactive viewer on a machine without a screen (CI): starts a
# virtual X display (Xvfb, through xvfb-run) unless DISPLAY is set, runs `lipwalk view` for 2 s
# of simulated walking, saves a screenshot of its window and checks that it is a 1280x720 PNG.
# Look at the image to see the robot, the command and the state overlay.
#
# Usage: scripts/check_viewer.sh [SCREENSHOT.png]     (default out/viewer/view.png)
# Env:   LIPWALK_BINARY=path/to/lipwalk to skip the build (default: scripts/build.sh, then
#        ${LIPWALK_BUILD_DIR:-build}/lipwalk). Needs the Debian packages xvfb and ffmpeg.
# The automated version of this check is tests/render/render_test.cc (ctest -R RenderCli).
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
shot=${1:-$here/out/viewer/view.png}
if [ -z "${LIPWALK_BINARY:-}" ]; then
  "$here/scripts/build.sh"
  bin=${LIPWALK_BUILD_DIR:-$here/build}/lipwalk
else
  bin=$LIPWALK_BINARY
fi
mkdir -p "$(dirname "$shot")"
rm -f "$shot"
run=("$bin" view --exit-after 2 --screenshot "$shot")
if [ -z "${DISPLAY:-}" ]; then
  command -v xvfb-run >/dev/null || { echo "check_viewer: xvfb-run not found (apt-get install xvfb)" >&2; exit 1; }
  xvfb-run -a -s "-screen 0 1280x1024x24" "${run[@]}"
else
  "${run[@]}"
fi
size=$(ffprobe -v error -show_entries stream=width,height -of csv=p=0 "$shot")
if [ "$size" != "1280,720" ]; then
  echo "check_viewer: FAIL: $shot is not a 1280x720 image (ffprobe: '$size')" >&2
  exit 1
fi
echo "check_viewer: OK: the viewer ran 2 s under $( [ -z "${DISPLAY:-}" ] && echo Xvfb || echo "DISPLAY=$DISPLAY" ); screenshot $shot (1280x720)"
