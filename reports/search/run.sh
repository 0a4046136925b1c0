#!/usr/bin/env bash
# Re-runs the searches whose best instances are kept in this folder (docs/search.md):
#   reports/search/run.sh build/olc_search [BUDGET_SECONDS [--table-only]]
# Each run writes <name>.json (the instance, olc-mdp/1) and <name>.summary.json
# (olc_search --json); table.md is the table of index.md, rebuilt from the
# summaries with jq.
set -euo pipefail
search=$(realpath "${1:?usage: run.sh OLC_SEARCH [BUDGET]}")
budget=${2:-90}
cd "$(dirname "$0")"
# name label options
runs=(
  "thm_bcvbias thm:bcvbias --states 3 --actions 2 --h 2"
  "corollary_vb corollary:vb --states 3 --actions 2 --h 2"
  "corollary_vb_everywhere corollary:vb --states 3 --actions 2 --h 2 --star-everywhere"
  "thm_suboptact thm:suboptact --states 3 --actions 2 --h 2 --star-everywhere"
  "thm_suboptact_open_start thm:suboptact --states 3 --actions 2 --h 2"
  "thm_suboptdqc thm:suboptdqc --states 3 --actions 2 --h 2 --star-everywhere"
  "thm_compare thm:compare --states 3 --actions 2 --h 2 --star-everywhere"
  "thm_compare_open_start thm:compare --states 3 --actions 2 --h 2"
  "thm_optvar thm:optvar --states 3 --actions 2 --h 2"
  "thm_ssf_bound thm:ssf-bound --states 3 --actions 2 --h 2"
  "thm_ddyn_con thm:ddyn-con --states 3 --actions 2 --h 3"
)
[ "${3:-}" = "--table-only" ] || for run in "${runs[@]}"; do
  read -r name label options <<<"$run"
  status=0
  # shellcheck disable=SC2086
  "$search" "$label" $options --budget "$budget" --seed 1 --quiet --json -o "$name.json" >"$name.summary.json" || status=$?
  [ "$status" -eq 0 ] || [ "$status" -eq 3 ] || { echo "run.sh: $name: olc_search exit $status" >&2; exit 1; }
done
{
  echo "| run | result | sizes searched | D* start | instances (in scope) | best exact ratio | verdict | instance |"
  echo "|---|---|---|---|---|---|---|---|"
  for run in "${runs[@]}"; do
    read -r name label options <<<"$run"
    jq -r --arg name "$name" '"| \($name) | \(.label) | \(.states) states, \(.actions) actions, h = n = \(.h), gamma " +
      (if .gamma_searched then "searched (best \(.gamma))" else .gamma end) + ", resolution 1/\(.resolution) | " +
      (if (.label == "thm:bcvbias" or .label == "thm:ddyn-con") then "no D*"
       elif (.star_everywhere or .label == "thm:optvar") then "every state" else "searched" end) +
      " | \(.evaluations) (\(.in_scope)) | \(.ratio) (\(.ratio_decimal)) | \(.verdict) | [\($name).json](\($name).json) |"' \
      "$name.summary.json"
  done
} >table.md
