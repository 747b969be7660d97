#!/usr/bin/env bash
# The main job on a fresh Debian 12 machine: install dependencies, build, walk the demo profile.
# Outputs go to ${1:-out/demo}: log.csv, summary.json, config.yaml.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
"$here/scripts/install-deps.sh"
"$here/scripts/build.sh"
out_dir=${1:-$here/out/demo}
"${LIPWALK_BUILD_DIR:-$here/build}/lipwalk" walk --out "$out_dir"
