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
  UETA at main: clone of pareto-admit, 200k PPO steps         ~20 min
  confirmation: the same groups on days 10-29, no hindsight ~7 min main
  routing at main (OR-Tools every epoch), days 0-9 and 10-29 ~60 min
  live small: the leg overhead on planning days, then 10-29   ~10 min
  ETA at main: 27 training days, 14 calibration, two unlike-days
  variants (5 days each), then planning on it on 0-9, 10-29   ~25 min
PLAN

step() { printf '\n== %s  (%s)\n' "$1" "$(date -u +%H:%M:%S)"; }
keep() {  # keep RUN: copy a finished run's raw files (not its plots) to docs/results/raw/
  local dest="docs/results/raw/$(basename "$1")"
  rm -rf "$dest" && mkdir -p "$dest"
  cp -r "$1/episodes" "$1"/episodes.csv "$1"/summary.csv "$1"/stats.csv "$1"/tables.md "$1"/manifest.json "$dest/"
}

bound() {  # the hindsight reference solves a whole day at once; not run at large (not timed there: main took 35 min)
  if [ "$1" != large ]; then echo --with-bound; fi
}
rl() {  # the UETA column: at main, the model trained below (the one recipe that earned its place)
  if [ "$1" = main ]; then echo --rl-model runs/ueta_main; fi
}
if [[ " $SCALES " == *" main "* ]]; then
  step "UETA at main: Pareto-admit cloned, then MaskablePPO on days 2000-2011 (validation 2100-2101), lambda_eta 0"
  "$UETA" train-rl --scale main --teacher pareto-admit --eta-lambda 0 --out runs/ueta_main --jobs "$JOBS" | tail -n 1
fi
for scale in $SCALES; do
  step "Table I at $scale: final and admission groups (with the hindsight reference but at large), days 0-9"
  "$UETA" evaluate --experiment final,admission --scales "$scale" $(bound "$scale") --out "runs/table1_$scale" \
    --jobs "$JOBS" $(rl "$scale") | tail -n 1
  keep "runs/table1_$scale"
  cp "runs/table1_$scale/plots/final.png" "docs/results/table1_$scale.png"
done
for scale in $SCALES; do
  [ "$scale" = small ] && continue  # small is the calm check world; its claims are not headline claims
  step "Confirmation at $scale: the same groups on days 10-29 (each headline claim once), no hindsight"
  "$UETA" evaluate --experiment final,admission --scales "$scale" --seeds 10-29 --out "runs/confirm_$scale" \
    --jobs "$JOBS" $(rl "$scale") | tail -n 1
  keep "runs/confirm_$scale"
done
if [[ " $SCALES " == *" main "* ]]; then
  step "Routing at main: Pareto, reopt and OR-Tools every epoch, both fleets on days 0-9 and 10-29"
  for run in "routing_main table1_main 0-9 final,tight" "routing_confirm_main confirm_main 10-29 final,tight"; do
    set -- $run  # the heuristics' episodes are copied from Table I's run of the same days: only OR-Tools runs
    mkdir -p "runs/$1/episodes" && cp -n "runs/$2/episodes/"*.json "runs/$1/episodes/"
    "$UETA" evaluate --experiment routing --settings "$4" --scales main --seeds "$3" --out "runs/$1" \
      --jobs "$JOBS" | tail -n 1
    keep "runs/$1"
  done
fi
if [[ " $SCALES " == *" small "* ]]; then
  step "Live at small: the leg overhead learned on planning days 1010-1014, then days 10-29 without and with it"
  "$UETA" evaluate --world sumo --experiment final --settings final --scales small --seeds 1010-1014 \
    --out runs/live_small_planning --jobs "$JOBS" | tail -n 1
  overhead=$("$PY" scripts/studies/leg_overhead.py runs/live_small_planning | sed -n 's/^--leg-overhead \([0-9.]*\).*/\1/p')
  "$UETA" evaluate --world sumo --experiment final --settings final --scales small --seeds 10-29 \
    --out runs/live_small_confirm --jobs "$JOBS" | tail -n 1
  "$UETA" evaluate --world sumo --experiment final --settings final --scales small --seeds 10-29 \
    --leg-overhead "$overhead" --out runs/live_small_overhead_confirm --jobs "$JOBS" | tail -n 1
  for run in live_small_planning live_small_confirm live_small_overhead_confirm; do keep "runs/$run"; done
fi
if [[ " $SCALES " == *" main "* ]]; then
  step "The GNN at main: 27 training days, intervals by regime; days unlike them; then planning on it, 0-9 and 10-29"
  ETA_TRAIN=1000-1009,1012,1013,1015-1019,1021,1022,1024-1031  # 1000-1031 but the validation days (and 1023, left out by mistake)
  "$UETA" train-eta --scale main --train-seeds "$ETA_TRAIN" --out runs/eta_main --jobs "$JOBS" | tail -n 1
  mkdir -p docs/results/eta_regimes_main/test
  cp -r runs/eta_main/eta_report.md runs/eta_main/eta_metrics.csv runs/eta_main/plots docs/results/eta_regimes_main/test/
  for v in main_late_rush main_stormy; do
    "$UETA" simulate --scale "configs/variants/$v.toml" --network networks/main.net.xml --seeds 0-4 \
      --out "runs/days/$v" --jobs "$JOBS" | tail -n 1
    "$UETA" eval-eta --model runs/eta_main --days "runs/days/$v" --out "docs/results/eta_regimes_main/$v" | tail -n 1
  done
  "$PY" scripts/eta_coverage_plot.py docs/results/eta_regimes_main --out docs/results/eta_coverage_main.png
  "$PY" scripts/studies/eta_cell_oracle.py --scale main --train-seeds "$ETA_TRAIN" --seeds 0-9 \
    --out docs/results/eta_cell_oracle_main.md | tail -n 1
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
  step "MDRP: the slower ortools on the 26 instances the issue names (the 10 o100t100s1p100 seeds, the 16 seed-0 o50/r50)"
  some=$(for s in 0 1 2 3 4 5 6 7 8 9; do echo "$MDRPLIB/public_instances/${s}o100t100s1p100"; done
         ls -d "$MDRPLIB"/public_instances/0o50* "$MDRPLIB"/public_instances/0r50*)
  # shellcheck disable=SC2086  # one folder a word
  "$UETA" mdrp $some --methods ortools --out runs/mdrp \
    --evaluator "$MDRPLIB/MDRP_code/compute_performance_summary.py" | tail -n 1
  mkdir -p docs/results/raw/mdrp && cp runs/mdrp/results.csv docs/results/raw/mdrp/
  "$PY" scripts/mdrp_table.py | tail -n 1
fi
step "docs/results.md and the README's results block"
"$PY" scripts/results_tables.py
