#!/usr/bin/env bash
# The convention study of docs/paper.md, "Conventions": the monodisperse
# reference at theta 0.3 / 0.45 / 0.6, seeds 1-3, 20 s spin-up + 10 s of
# averages, one core per run, each convention switched alone. Writes
# runs/conventions/<run>/ (two runs at a time); then
#   /usr/bin/python3 validation/conventions/table.py runs/conventions > validation/conventions/results.csv
# About 40 runs of 3-5 minutes on a quiet core.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
bedload="${BEDLOAD:-$root/build/bin/bedload}"
out="${1:-$root/runs/conventions}"
mkdir -p "$out"
jobs() {
  for seed in 1 2 3; do
    for theta in 0.3 0.45 0.6; do
      echo "theta${theta}_s${seed}_measured_top theta=$theta seed=$seed water_depth_from=measured_top"
      echo "theta${theta}_s${seed}_nominal_top theta=$theta seed=$seed water_depth_from=nominal_top"
    done
    echo "theta0.45_s${seed}_continuous theta=0.45 seed=$seed contacts.damping_calibration=continuous"
    echo "theta0.45_s${seed}_dt0.1 theta=0.45 seed=$seed time_step_fraction=0.1"
    echo "theta0.45_s${seed}_cells500 theta=0.45 seed=$seed n_cells=500"
    echo "theta0.45_s${seed}_cells800 theta=0.45 seed=$seed n_cells=800"
    echo "theta0.45_s${seed}_damped theta=0.45 seed=$seed bed.settle_damping=0.2"
    echo "theta0.45_s${seed}_damped_nominal theta=0.45 seed=$seed bed.settle_damping=0.2 water_depth_from=nominal_top"
  done
}
one() {
  local name=$1; shift
  local sets=(); for s in "$@"; do sets+=(--set "$s"); done
  "$bedload" run "$root/workflows/monodisperse_reference.yaml" "${sets[@]}" --set average_time=10 \
    --set snapshot_interval=100 --threads 1 --out "$out/$name" --resume > "$out/$name.log" 2>&1
}
export -f one; export bedload root out
jobs | xargs -P 2 -L 1 bash -c 'one "$@"' _
