#!/usr/bin/env bash
# Remake every table and plot that the README reports, then rewrite the README's results block.
#
#   scripts/reproduce.sh            # from the repository root, after `make install`
#
# Each step resumes: finished days, episodes, models and benchmark files are kept, so an
# interrupted run (Ctrl-C is safe) goes on where it stopped when started again. Results go to
# runs/ (git-ignored); the README's figures and the PNGs in docs/results/ are rewritten from them
# by scripts/readme_results.py at the end.
set -euo pipefail
cd "$(dirname "$0")/.."
UETA=${UETA:-.venv/bin/ueta}
PY=${PY:-.venv/bin/python}
JOBS=${JOBS:-2}

cat <<'PLAN'
Expected wall time on a 2-core machine: about 13 h in all (the live main run, 4-6 h more, is not here) —
  days (small, main, large; evaluated 0-9, planning 1000-1011)   ~75 min (main: 47 s a varied day)
  experiment groups A-E at every scale (660 episodes)             ~55 min
  group F (Pareto, reopt, OR-Tools) at small and main             ~20 min
  group G (Pareto, pareto-admit) at small and main                ~3 min
  Table I with the hindsight reference, main and small            ~25 min (60 s a main day)
  live world at small, replay vs live                             ~10 min
  UETA training at main (clone Pareto, 200k PPO steps)            ~20 min
  UETA in every group at main, and the final group at large       ~45 min
  UETA: the λ_η = 0 ablation, seeds 1-2 of each, where it differs ~90 min
  UETA cloned from pareto-admit, both λ_η arms, evaluated          ~100 min
  UETA from one-step deviations (12 and 36 days, a second step)   ~4 h
  GNN ETA ensemble at main (train on varied days, score)          ~15 min
  dispatch on varied days: history vs GNN planner, β sweep       ~25 min
  benchmarks (kernel, paths, environment, CRN, reopt, Ray, live)  ~35 min
PLAN

step() { printf '\n== %s  (%s)\n' "$1" "$(date -u +%H:%M:%S)"; }
eval_ueta_main() {  # eval_ueta_main OUT MODEL: the final and admission groups at main, UETA among the methods
  "$UETA" evaluate --experiment final,admission --scales main --out "$1" --rl-model "$2" --jobs "$JOBS" | tail -n 1
}
copy_play() {  # copy_play RUN DEST: give another training seed (DEST) a copy of RUN's teacher's play, made with
  mkdir -p "$2"  # the same settings, so it clones from it (where there is one to copy, and none there yet)
  for f in demos.npz demos.json; do
    if [[ -e "$1/$f" && ! -e "$2/$f" ]]; then cp "$1/$f" "$2/"; fi
  done
}
bench() {  # bench NAME ARGS...: run a benchmark unless its JSON is there
  local out="runs/bench/$1.json"; shift
  if [[ -s "$out" ]]; then echo "kept $out"; else "$PY" "$@" --out "$out" | tail -n 3; fi
}

step "experiment groups A-E, small, main, large (reopt included)"
"$UETA" evaluate --experiment final,runtime,noise,ablation,random --scales small,main,large --out runs/eval_all \
  --jobs "$JOBS" | tail -n 1
step "group F: Pareto, reopt and the OR-Tools baseline, small and main (ortools at large: ~1 h more)"
"$UETA" evaluate --experiment routing --scales small,main --out runs/eval_routing --jobs "$JOBS" | tail -n 1
step "group G: Pareto against pareto-admit (the yardstick's refusal rule), small, main and large"
"$UETA" evaluate --experiment admission --scales small --out runs/admission_small --jobs "$JOBS" | tail -n 1
"$UETA" evaluate --experiment admission --scales main --out runs/admission_main --jobs "$JOBS" | tail -n 1
"$UETA" evaluate --experiment admission --scales large --out runs/admission_large --jobs "$JOBS" | tail -n 1
step "issue 13: Table I at main with the hindsight reference (gap column)"
"$UETA" evaluate --experiment final,routing --scales main --with-bound --out runs/table1_main --jobs "$JOBS" \
  | tail -n 1
"$UETA" evaluate --experiment final,routing --scales small --with-bound --time-limit 10 --out runs/table1_small \
  --jobs "$JOBS" | tail -n 1
step "UETA: train at main"
"$UETA" train-rl --scale main --out runs/ueta_main --jobs "$JOBS" | tail -n 1
step "UETA: every group at main"
"$UETA" evaluate --experiment all --scales main --out runs/eval_ueta --rl-model runs/ueta_main --jobs "$JOBS" | tail -n 1
step "UETA: train at large (one seed: ~1 h here) and the final group at large"
"$UETA" train-rl --scale large --out runs/ueta_large --seeds 0 --jobs "$JOBS" | tail -n 1
"$UETA" evaluate --experiment final --scales large --out runs/eval_ueta_large --rl-model runs/ueta_large \
  --jobs "$JOBS" | tail -n 1
step "UETA: the λ_η = 0 ablation and training seeds 1-2 of each arm at main (final group); where UETA differs"
"$UETA" train-rl --scale main --out runs/ueta_main_eta0 --eta-lambda 0 --jobs "$JOBS" | tail -n 1
"$UETA" train-rl --scale main --out runs/ueta_seeds --seeds 1-2 --jobs "$JOBS" | tail -n 1
"$UETA" train-rl --scale main --out runs/ueta_seeds_eta0 --seeds 1-2 --eta-lambda 0 --jobs "$JOBS" | tail -n 1
for pair in ueta_main_eta0:eval_ueta_eta0 ueta_seeds/seed_1:eval_ueta_s1 ueta_seeds/seed_2:eval_ueta_s2 \
    ueta_seeds_eta0/seed_1:eval_ueta_eta0_s1 ueta_seeds_eta0/seed_2:eval_ueta_eta0_s2; do
  "$UETA" evaluate --experiment final --scales main --out "runs/${pair#*:}" --rl-model "runs/${pair%%:*}" \
    --jobs "$JOBS" | tail -n 1
done
"$PY" scripts/breakdown.py --scale main --methods ueta,pareto --rl-model runs/ueta_main --out runs/breakdown_main \
  | tail -n 1
"$PY" scripts/learning_curves.py runs/ueta_main runs/ueta_seeds/seed_{1,2} runs/ueta_main_eta0 \
  runs/ueta_seeds_eta0/seed_{1,2} --out docs/results/ueta_learning_curves_main.png
step "UETA cloned from pareto-admit at main (λ_η = 0.1 and 0), in the final and admission groups"
"$UETA" train-rl --scale main --teacher pareto-admit --out runs/ueta_admit --jobs "$JOBS" | tail -n 1
"$UETA" train-rl --scale main --teacher pareto-admit --eta-lambda 0 --out runs/ueta_admit_eta0 --jobs "$JOBS" \
  | tail -n 1
for arm in ueta_admit ueta_admit_eta0; do
  "$UETA" evaluate --experiment final,admission --scales main --out "runs/eval_$arm" --rl-model "runs/$arm" \
    --jobs "$JOBS" | tail -n 1
done
"$PY" scripts/learning_curves.py runs/ueta_admit runs/ueta_admit_eta0 \
  --out docs/results/ueta_learning_curves_admit_main.png
step "the teacher anchor at main (--anchor 1, 300k steps in one go; the README's run stopped at 100k and trained on)"
"$UETA" train-rl --scale main --teacher pareto-admit --eta-lambda 0 --anchor 1 --timesteps 300000 \
  --out runs/ueta_admit_anchor --jobs "$JOBS" | tail -n 1
step "a second training seed of the pareto-admit clone at main (λ_η = 0), final and admission groups"
"$UETA" train-rl --scale main --teacher pareto-admit --eta-lambda 0 --seeds 1 --out runs/ueta_admit_eta0_seeds \
  --jobs "$JOBS" | tail -n 1
eval_ueta_main runs/eval_ueta_admit_eta0_s1 runs/ueta_admit_eta0_seeds
"$PY" scripts/learning_curves.py runs/ueta_admit_eta0 runs/ueta_admit_eta0_seeds/seed_1 runs/ueta_admit_anchor \
  --out docs/results/ueta_learning_curves_anchor_main.png
step "UETA cloned from pareto-admit at large (6 training days, 60k steps), final and admission groups"
"$UETA" train-rl --scale large --teacher pareto-admit --train-days 6 --timesteps 60000 \
  --out runs/ueta_admit_large --jobs "$JOBS" | tail -n 1
"$UETA" evaluate --experiment final,admission --scales large --out runs/eval_ueta_admit_large \
  --rl-model runs/ueta_admit_large --jobs "$JOBS" | tail -n 1
"$PY" scripts/learning_curves.py runs/ueta_admit_large --out docs/results/ueta_learning_curve_admit_large.png
step "the teacher anchor at large (the same clone, --anchor 1), final and admission groups"
"$UETA" train-rl --scale large --teacher pareto-admit --train-days 6 --timesteps 60000 --anchor 1 \
  --out runs/ueta_admit_anchor_large --jobs "$JOBS" | tail -n 1
"$UETA" evaluate --experiment final,admission --scales large --out runs/eval_ueta_anchor_large \
  --rl-model runs/ueta_admit_anchor_large --jobs "$JOBS" | tail -n 1
step "UETA on the contested decisions only (main, λ_η = 0, 100k steps), final and admission groups"
"$UETA" train-rl --scale main --teacher pareto-admit --contested-only --eta-lambda 0 --timesteps 100000 \
  --out runs/ueta_contested_main --jobs "$JOBS" | tail -n 1
eval_ueta_main runs/eval_ueta_contested_main runs/ueta_contested_main
step "a second training seed of the pareto-admit clone at large (the same recipe), final and admission groups"
"$UETA" train-rl --scale large --teacher pareto-admit --train-days 6 --timesteps 60000 --seeds 1 \
  --out runs/ueta_admit_large_seeds --jobs "$JOBS" | tail -n 1
"$UETA" evaluate --experiment final,admission --scales large --out runs/eval_ueta_admit_large_s1 \
  --rl-model runs/ueta_admit_large_seeds --jobs "$JOBS" | tail -n 1
"$PY" scripts/learning_curves.py runs/ueta_admit_large runs/ueta_admit_large_seeds/seed_1 runs/ueta_admit_anchor_large \
  --out docs/results/ueta_learning_curves_anchor_large.png
"$PY" scripts/deviation_probe.py --scale main --seeds 2100-2101 --out runs/deviation_main | tail -n 8
step "UETA cloned from the rollout teacher (pareto-admit + one step of rollout), contested decisions, anchor 1"
"$UETA" train-rl --scale main --teacher pareto-admit-rollout --contested-only --eta-lambda 0 --anchor 1 \
  --train-days 6 --timesteps 40000 --out runs/ueta_rollout_main --jobs "$JOBS" | tail -n 1
eval_ueta_main runs/eval_ueta_rollout_main runs/ueta_rollout_main
"$PY" scripts/learning_curves.py runs/ueta_admit_eta0 runs/ueta_admit_anchor runs/ueta_contested_main \
  runs/ueta_rollout_main --out docs/results/ueta_learning_curves_contested_main.png
step "UETA cloned from one-step deviations of pareto-admit, weighted by their gain; 20 validation days, paired selection"
"$UETA" simulate --scale main --seeds 2100-2119 --out runs/days/main --jobs "$JOBS" | tail -n 1
"$UETA" train-rl --scale main --teacher pareto-admit-deviation --contested-only --eta-lambda 0 --anchor 1 \
  --val-days 20 --selection paired --timesteps 40000 --out runs/ueta_deviation_main --jobs "$JOBS" | tail -n 1
eval_ueta_main runs/eval_ueta_deviation_main runs/ueta_deviation_main
for seed in 1 2; do  # two more training seeds of the same recipe, each given a copy of the teacher's play
  copy_play runs/ueta_deviation_main "runs/ueta_deviation_main_seeds/seed_$seed"
done
"$UETA" train-rl --scale main --teacher pareto-admit-deviation --contested-only --eta-lambda 0 --anchor 1 \
  --val-days 20 --selection paired --timesteps 40000 --seeds 1-2 --out runs/ueta_deviation_main_seeds \
  --jobs "$JOBS" | tail -n 1
for seed in 1 2; do
  "$UETA" evaluate --experiment final,admission --scales main --out "runs/eval_ueta_deviation_s${seed}_main" \
    --rl-model "runs/ueta_deviation_main_seeds/seed_$seed" --jobs "$JOBS" | tail -n 1
done
# the clones of seeds 0 and 1, to check the paired rule on the evaluated days (here seed 2 kept its clone)
"$PY" scripts/export_checkpoint.py runs/ueta_deviation_main --steps 2 --out runs/ueta_deviation_main_clone
"$PY" scripts/export_checkpoint.py runs/ueta_deviation_main_seeds/seed_1 --steps 2 --out runs/ueta_deviation_main_s1_clone
eval_ueta_main runs/eval_ueta_deviation_clone_main runs/ueta_deviation_main_clone
eval_ueta_main runs/eval_ueta_deviation_s1_clone_main runs/ueta_deviation_main_s1_clone
"$PY" scripts/learning_curves.py runs/ueta_deviation_main runs/ueta_deviation_main_seeds/seed_{1,2} \
  --out docs/results/ueta_learning_curves_deviation_main.png
step "the same recipe on 36 training days (the first 12 were lighter than the validation days); where UETA loses"
"$UETA" simulate --scale main --seeds 2012-2035 --out runs/days/main --jobs "$JOBS" | tail -n 1
"$UETA" train-rl --scale main --teacher pareto-admit-deviation --contested-only --eta-lambda 0 --anchor 1 \
  --val-days 20 --selection paired --timesteps 40000 --train-days 36 --out runs/ueta_deviation36_main --jobs "$JOBS" | tail -n 1
copy_play runs/ueta_deviation36_main runs/ueta_deviation36_main_seeds/seed_1
"$UETA" train-rl --scale main --teacher pareto-admit-deviation --contested-only --eta-lambda 0 --anchor 1 \
  --val-days 20 --selection paired --timesteps 40000 --train-days 36 --seeds 1 --out runs/ueta_deviation36_main_seeds \
  --jobs "$JOBS" | tail -n 1
eval_ueta_main runs/eval_ueta_deviation36_main runs/ueta_deviation36_main
eval_ueta_main runs/eval_ueta_deviation36_s1_main runs/ueta_deviation36_main_seeds/seed_1
"$PY" scripts/learning_curves.py runs/ueta_deviation_main runs/ueta_deviation36_main runs/ueta_deviation36_main_seeds/seed_1 \
  --out docs/results/ueta_learning_curves_deviation36_main.png
"$PY" scripts/breakdown.py --scale main --methods ueta,pareto --rl-model runs/ueta_admit_eta0 \
  --out runs/breakdown_admit_main | tail -n 1
"$PY" scripts/preference_vs_gain.py --deviations runs/deviation_main/deviations.csv \
  --rl-model kept=runs/ueta_deviation_main --rl-model clone=runs/ueta_deviation_main_clone \
  --rl-model s36=runs/ueta_deviation36_main | tail -n 5
step "a second step of policy iteration: one-step deviations along the 36-day model's own play"
"$UETA" train-rl --scale main --teacher ueta-deviation --teacher-model runs/ueta_deviation36_main --contested-only \
  --eta-lambda 0 --anchor 1 --val-days 20 --selection paired --timesteps 40000 --train-days 36 --out runs/ueta_pi2_main \
  --jobs "$JOBS" | tail -n 1
copy_play runs/ueta_pi2_main runs/ueta_pi2_main_seeds/seed_1
"$UETA" train-rl --scale main --teacher ueta-deviation --teacher-model runs/ueta_deviation36_main --contested-only \
  --eta-lambda 0 --anchor 1 --val-days 20 --selection paired --timesteps 40000 --train-days 36 --seeds 1 \
  --out runs/ueta_pi2_main_seeds --jobs "$JOBS" | tail -n 1
eval_ueta_main runs/eval_ueta_pi2_main runs/ueta_pi2_main
eval_ueta_main runs/eval_ueta_pi2_s1_main runs/ueta_pi2_main_seeds/seed_1
"$PY" scripts/learning_curves.py runs/ueta_deviation36_main runs/ueta_pi2_main runs/ueta_pi2_main_seeds/seed_1 \
  --out docs/results/ueta_learning_curves_pi2_main.png
step "GNN ETA ensemble at main (varied days: train 1000-1009, validate 1010-1011, test 0-9)"
"$UETA" simulate --scale main --seeds 0-9,1000-1011 --out runs/days/main --jobs "$JOBS" | tail -n 3
if [[ -s runs/eta_main/eta_report.md ]]; then echo "kept runs/eta_main"; else
  "$UETA" train-eta --scale main --out runs/eta_main --jobs "$JOBS" | tail -n 3; fi
"$UETA" simulate --scale configs/variants/main_calm.toml --seeds 0-2 --out runs/days_main_calm --jobs "$JOBS" | tail -n 1
"$UETA" eval-eta --model runs/eta_main --days runs/days_main_calm | sed -n 5,16p   # conditions it never saw
step "dispatch on varied days: planning on the history against planning on the GNN, and a β sweep"
"$UETA" evaluate --experiment final --scales main --out runs/cond_ha --train-days 10 --jobs "$JOBS" | tail -n 1
"$UETA" evaluate --experiment final --scales main --out runs/cond_gnn --train-days 10 --eta-model runs/eta_main \
  --jobs "$JOBS" | tail -n 1
"$PY" scripts/compare_planners.py --history runs/cond_ha --learned runs/cond_gnn --days runs/days/main \
  --out runs/cond_planners.md | tail -n 3
"$PY" scripts/beta_sweep.py --scale main --eta-model runs/eta_main --out runs/beta_main --jobs "$JOBS" | tail -n 12
step "the live world: riders in SUMO, next to SUMO's own dispatchers (small), and the gap to the replay"
"$UETA" evaluate --world sumo --experiment final,runtime --scales small --out runs/live_small --jobs "$JOBS" | tail -n 1
"$UETA" evaluate --experiment final,runtime --scales small --out runs/replay_small --jobs "$JOBS" | tail -n 1
"$PY" scripts/compare_worlds.py --replay runs/replay_small --live runs/live_small \
  --out docs/results/worlds_small.md | tail -n 12
step "benchmarks"
for scale in small main large; do bench "kernel_$scale" scripts/benchmarks/kernel.py --scale "$scale"; done
bench paths_main scripts/benchmarks/paths.py --scale main --days runs/days/main
bench env_main scripts/benchmarks/env.py --scale main --days runs/days --rl-model runs/ueta_main
bench crn_main scripts/benchmarks/crn.py --scale main --days runs/days
bench live_main scripts/benchmarks/live.py --scale main --days runs/days
bench ray_main scripts/benchmarks/ray_scaling.py --scale main --days runs/days --seeds 0-4 \
  --methods greedy,pareto,ablation,random
for scale in small main; do bench "reopt_$scale" scripts/benchmarks/reopt.py --scale "$scale" --days runs/days; done
bench reopt_large scripts/benchmarks/reopt.py --scale large --days runs/days --no-ortools
step "README results block and docs/results/"
"$PY" scripts/readme_results.py
