#!/usr/bin/env bash
# The long acceptance runs of the walking controller (minutes of simulated walking each), checked
# from each run's log.csv by scripts/check_run.py, not from what the controller reports.
# Usage: scripts/acceptance.sh [OUT_DIR]   (builds first; about 15-25 minutes on one core)
# LIPWALK_WALK_ARGS: extra arguments for every walk, e.g. "--set estimator=truth".
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
out=${1:-$here/out/acceptance}
"$here/scripts/build.sh"
bin=${LIPWALK_BUILD_DIR:-$here/build}/lipwalk
status=0
run() {  # name, config, checks...
  local name=$1 config=$2; shift 2
  echo "== $name"
  # shellcheck disable=SC2086  # the extra arguments are split on purpose
  "$bin" walk --config "$here/configs/$config" --out "$out/$name" --quiet ${LIPWALK_WALK_ARGS:-} \
    >/dev/null || true
  python3 "$here/scripts/check_run.py" "$out/$name" "$@" || status=1
}
run paper-velocity paper-velocity.yaml --segment-vx 0.05
run lateral lateral.yaml --segment-vy 0.05
run in-place in-place.yaml --max-drift 0.3
run long-walk long-walk.yaml --no-fall
run turn turn.yaml --segment-yaw 0.1
run heading-hold heading-hold.yaml --max-heading-error 0.1 --segment-vx 0.05
run envelope-ramp envelope-ramp.yaml --segment-vx 0.05 --segment-vy 0.05 --segment-yaw 0.1 \
  --max-heading-error 0.1
exit $status
