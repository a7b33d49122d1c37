#!/usr/bin/env bash
# The main job on the embedded defaults: validate a shipped kitchen plan (shows the tool's verdict and trace format).
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir=${1:-build}
t2r="$build_dir/t2r"
"$t2r" validate tasks/domains/kitchen.t2r tasks/kitchen/wash_lettuce.task tasks/kitchen/wash_lettuce.plan
