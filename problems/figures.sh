#!/usr/bin/env bash
# The figures of the problem folders' READMEs (problems/*/figures/*.png), drawn by `sixdof plot`
# from the runs those READMEs give:
#   bash problems/figures.sh [path/to/sixdof]      (about 15 s on 2 cores)
# (problems/optimize/sounding_rocket_resonance/figures/total_aoa.png has its own script there.)
set -euo pipefail
cd "$(dirname "$0")/.."
sixdof=${1:-build/bin/sixdof}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# run NAME PROBLEM [--set ...]: run and plot into $work/NAME
run() {
  local name=$1 problem=$2
  shift 2
  "$sixdof" run "$problem" --resonance --quiet --out "$work/$name" "$@"
  "$sixdof" plot "$work/$name" --quiet
}

finner=problems/basic_finner/figures
run finner problems/basic_finner/problem.toml
cp "$work/finner/plots/total_aoa.png" "$finner/problem_total_aoa.png"
cp "$work/finner/plots/resonance.png" "$finner/problem_resonance.png"
for variant in spinup_fast spinup_slow; do
  run "$variant" "problems/basic_finner/$variant.toml"
  cp "$work/$variant/plots/total_aoa.png" "$finner/${variant}_total_aoa.png"
done

rocket=problems/sounding_rocket/figures
run rocket_20s problems/sounding_rocket/problem.toml --set termination.time_s=20
for f in total_aoa resonance; do cp "$work/rocket_20s/plots/$f.png" "$rocket/first20s_$f.png"; done
run rocket problems/sounding_rocket/problem.toml
cp "$work/rocket/plots/total_aoa.png" "$rocket/flight_total_aoa.png"
run two_stage_20s problems/sounding_rocket/two_stage.toml --set termination.time_s=20
for f in total_aoa resonance; do cp "$work/two_stage_20s/plots/$f.png" "$rocket/two_stage_first20s_$f.png"; done
echo "wrote the figures of $finner and $rocket"
