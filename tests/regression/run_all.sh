#!/usr/bin/env bash
# Runs every shipped problem (problems/**) through the CLI into OUT_DIR, one folder per job:
#   run/<path>          sixdof run --resonance on every problem file
#   deck/<deck>         sixdof deck on every card deck, and deck_toml/<deck> with --to-toml
#   optimize/<name>     sixdof optimize on every optimization file
#   fit/<name>          sixdof fit on every fit file
#   montecarlo/<name>   sixdof montecarlo on every Monte Carlo file (16 samples, with --linear)
#   plot/<job>          sixdof plot of a run with resonance.csv and of a fit
# Exit codes are recorded in OUT_DIR/exit_codes.txt. Used by compare.sh to prove that a
# refactoring changed no result (issue #10, item 5).
# Usage: tests/regression/run_all.sh SIXDOF_BINARY OUT_DIR   (from the repository root)
set -uo pipefail
sixdof=$(realpath "$1")
out=$2
rm -rf "$out"
mkdir -p "$out"
codes="$out/exit_codes.txt"
job() {  # job NAME COMMAND...
  local name=$1
  shift
  "$@" >"$out/$name.log" 2>&1
  echo "$name $?" >>"$codes"
}
for problem in $(find problems -name '*.toml' ! -name optimize.toml ! -name fit.toml ! -name montecarlo.toml | sort); do
  name=run/${problem#problems/}
  name=${name%.toml}
  mkdir -p "$out/$(dirname "$name")"
  job "${name//\//_}" "$sixdof" run "$problem" --resonance --quiet --out "$out/$name"
done
for deck in $(find problems -name '*.dat' | sort); do
  stem=$(basename "$deck" .dat)
  job "deck_$stem" "$sixdof" deck "$deck" --quiet --out "$out/deck/$stem"
  job "deck_toml_$stem" "$sixdof" deck "$deck" --to-toml --quiet --out "$out/deck_toml/$stem"
done
for file in $(find problems -name optimize.toml | sort); do
  name=$(basename "$(dirname "$file")")
  job "optimize_$name" "$sixdof" optimize "$file" --no-plots --quiet --out "$out/optimize/$name"
done
for file in $(find problems -name montecarlo.toml | sort); do
  name=$(basename "$(dirname "$file")")
  job "montecarlo_$name" "$sixdof" montecarlo "$file" --samples 16 --linear --no-plots --quiet \
    --out "$out/montecarlo/$name"
done
for file in $(find problems -name fit.toml | sort); do
  name=$(basename "$(dirname "$file")")
  job "fit_$name" "$sixdof" fit "$file" --quiet --out "$out/fit/$name"
done
if command -v gnuplot >/dev/null; then
  job plot_basic_finner "$sixdof" plot "$out/run/basic_finner/problem" --quiet --out "$out/plot/basic_finner"
  job plot_fit_spark_range "$sixdof" plot "$out/fit/spark_range" --quiet --out "$out/plot/fit_spark_range"
fi
exit 0
