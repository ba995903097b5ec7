#!/usr/bin/env bash
# Remake the results that docs/results.md and the README report, then rewrite both from the raw files.
#
#   scripts/reproduce.sh            # from the repository root, after `make install`
#   MDRPLIB=/path/to/mdrplib scripts/reproduce.sh   # also the MDRP table (a clone of grubhub/mdrplib)
#
# Each step resumes: finished days and episodes are kept, so an interrupted run (Ctrl-C is safe) goes on
# where it stopped when started again. Results go to runs/ (git-ignored); each run's folder is then copied
# to docs/results/raw/ (its episodes and tables, not its plots) and scripts/results_tables.py writes the
# tables from there. Earlier studies have their own recipes, with the commit to check out (docs/studies/).
set -euo pipefail
cd "$(dirname "$0")/.."
UETA=${UETA:-.venv/bin/ueta}
PY=${PY:-.venv/bin/python}
JOBS=${JOBS:-2}
SCALES=${SCALES:-small main}  # large too: SCALES="small main large" (about 3 h more on 2 cores)

cat <<'PLAN'
Expected wall time on a 2-core machine, for small and main:
  days (evaluated 0-9, planning 1000-1009)                 ~2 min small, ~4 min main (21 s a day)
  Table I: the final and admission groups, both fleets,
  with the hindsight reference (100 solutions a solve)      ~12 min small, ~30 min main
  confirmation: the same groups on days 10-29, no hindsight ~7 min main
PLAN

step() { printf '\n== %s  (%s)\n' "$1" "$(date -u +%H:%M:%S)"; }
keep() {  # keep RUN: copy a finished run's raw files (not its plots) to docs/results/raw/
  local dest="docs/results/raw/$(basename "$1")"
  rm -rf "$dest" && mkdir -p "$dest"
  cp -r "$1/episodes" "$1"/episodes.csv "$1"/summary.csv "$1"/stats.csv "$1"/tables.md "$1"/manifest.json "$dest/"
}

for scale in $SCALES; do
  step "Table I at $scale: final and admission groups with the hindsight reference, days 0-9"
  "$UETA" evaluate --experiment final,admission --scales "$scale" --with-bound --out "runs/table1_$scale" \
    --jobs "$JOBS" | tail -n 1
  keep "runs/table1_$scale"
  cp "runs/table1_$scale/plots/final.png" "docs/results/table1_$scale.png"
done
for scale in $SCALES; do
  [ "$scale" = small ] && continue  # small is the calm check world; its claims are not headline claims
  step "Confirmation at $scale: the same groups on days 10-29 (each headline claim once), no hindsight"
  "$UETA" evaluate --experiment final,admission --scales "$scale" --seeds 10-29 --out "runs/confirm_$scale" \
    --jobs "$JOBS" | tail -n 1
  keep "runs/confirm_$scale"
done
if [[ " $SCALES " == *" main "* ]]; then
  step "Planning on the GNN at main: the ensemble, then the final group's normal fleet on days 0-9 and 10-29"
  "$UETA" train-eta --scale main --out runs/eta_main --jobs "$JOBS" | tail -n 1
  for run in "gnn_main 0-9 table1_main" "gnn_confirm_main 10-29 confirm_main"; do
    set -- $run
    "$UETA" evaluate --experiment final --settings final --scales main --seeds "$2" --eta-model runs/eta_main \
      --out "runs/$1" --jobs "$JOBS" | tail -n 1
    keep "runs/$1"
    "$PY" scripts/studies/compare_planners.py --history "runs/$3" --learned "runs/$1" --days runs/days/main \
      --methods greedy,pareto,ablation,reopt --out "docs/results/${1/gnn_/gnn_planner_}.md"
  done
fi
if [ -n "${MDRPLIB:-}" ]; then
  step "Grubhub's MDRP instances: greedy, pareto, reopt on all 240, checked by the official evaluator (~20 min)"
  "$UETA" mdrp "$MDRPLIB/public_instances" --methods greedy,pareto,reopt --out runs/mdrp \
    --evaluator "$MDRPLIB/MDRP_code/compute_performance_summary.py" | tail -n 1
  mkdir -p docs/results/raw/mdrp && cp runs/mdrp/results.csv docs/results/raw/mdrp/
  "$PY" scripts/mdrp_table.py | tail -n 1
fi
step "docs/results.md and the README's results block"
"$PY" scripts/results_tables.py
