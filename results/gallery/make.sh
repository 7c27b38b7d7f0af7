#!/usr/bin/env bash
# README's gallery: one figure of each kind that sixdof draws (gnuplot), from shipped problems.
#   bash results/gallery/make.sh [path/to/sixdof]      (about a minute on 2 cores)
set -euo pipefail
cd "$(dirname "$0")/../.."
sixdof=${1:-build/bin/sixdof}
gallery=results/gallery
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# Runs: the Basic Finner through roll resonance (its two crossings), and the sounding rocket
# through its burn to apogee.
"$sixdof" run problems/basic_finner/problem.toml --resonance --quiet --out "$work/finner"
"$sixdof" plot "$work/finner" --quiet
for f in total_aoa resonance rosette; do cp "$work/finner/plots/$f.png" "$gallery/run_$f.png"; done
"$sixdof" run problems/sounding_rocket/problem.toml --resonance --quiet --out "$work/rocket"
"$sixdof" plot "$work/rocket" --quiet
for f in trajectory speed spin; do cp "$work/rocket/plots/$f.png" "$gallery/run_$f.png"; done

# An optimization (problem (a): fin cant and launch spin) and a robust design's validation.
"$sixdof" optimize problems/optimize/finner_resonance/optimize.toml --quiet --out "$work/optimize"
for f in total_aoa convergence; do cp "$work/optimize/plots/$f.png" "$gallery/optimize_$f.png"; done
"$sixdof" optimize problems/optimize/finner_robust/optimize.toml --samples 8 --validation-samples 200 \
  --quiet --out "$work/robust"
cp "$work/robust/plots/validation.png" "$gallery/optimize_validation.png"

# A fit (the spark range) and a Monte Carlo study (the Basic Finner's dispersion).
"$sixdof" fit problems/fit/spark_range/fit.toml --quiet --out "$work/fit"
"$sixdof" plot "$work/fit" --quiet
for f in observables residuals; do cp "$work/fit/plots/fit_shot_1_$f.png" "$gallery/fit_$f.png"; done
"$sixdof" montecarlo problems/montecarlo/basic_finner_dispersion/montecarlo.toml --samples 200 \
  --quiet --out "$work/montecarlo"
for f in impact_dispersion histogram_1 running_mean_1 influence_1; do
  cp "$work/montecarlo/plots/$f.png" "$gallery/montecarlo_$f.png"
done
echo "wrote $(ls "$gallery"/*.png | wc -l) figures to $gallery"
