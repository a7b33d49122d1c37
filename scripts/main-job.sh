#!/usr/bin/env bash
# The main job on the embedded defaults: validate a shipped kitchen plan, then run the alfred20 benchmark offline
# (oracle backend, shipped suite) with Text2Reaction, its online-less variant and the STRIPS baseline, and show where
# the report is.
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir=${1:-build}
t2r="$build_dir/t2r"
[ -x "$t2r" ] || t2r="$build_dir/tools/t2r"
"$t2r" validate tasks/domains/kitchen.t2r tasks/kitchen/wash_lettuce.task tasks/kitchen/wash_lettuce.plan
echo
"$t2r" bench --suite alfred20 --methods text2reaction,ours-no-online,strips --llm oracle --jobs 2 \
  --out results/alfred20 --force
echo "open results/alfred20/report.md (charts in results/alfred20/charts/, one page per episode in results/alfred20/episodes/)"
