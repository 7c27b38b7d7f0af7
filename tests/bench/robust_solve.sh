#!/bin/sh
# The robust design's solve time (issue #12: N = 64 samples, 2 cores, target < 2 minutes):
# problems/optimize/finner_robust without the validation, on 2 threads and on `mpirun -np 2`
# (1 thread per rank); prints the solver's wall time (optimization.json wall_time_s), the
# command's, the evaluations and whether both runs reached the same optimum bit for bit.
#   sh tests/bench/robust_solve.sh [build/bin/sixdof] [samples]
set -eu
sixdof=${1:-build/bin/sixdof}
samples=${2:-64}
file=problems/optimize/finner_robust/optimize.toml
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
seconds() {  # command... -> wall seconds
  start=$(date +%s.%N); "$@" >/dev/null; end=$(date +%s.%N)
  awk -v a="$start" -v b="$end" 'BEGIN { print b - a }'
}
solver() { sed -n 's/^ *"wall_time_s": \([0-9.e+-]*\),*$/\1/p' "$1/optimization.json"; }
t2=$(seconds "$sixdof" optimize $file --samples "$samples" --validation-samples 0 --threads 2 --quiet --out "$out/threads")
tm=$(seconds mpirun --oversubscribe -np 2 "$sixdof" optimize $file --samples "$samples" --validation-samples 0 \
  --threads 1 --quiet --out "$out/mpi")
same=yes
for f in optimization.csv optimum.toml; do cmp -s "$out/threads/$f" "$out/mpi/$f" || same=no; done
echo "N = $samples samples: 2 threads: solver $(solver "$out/threads") s, command $t2 s;" \
  "mpirun -np 2: solver $(solver "$out/mpi") s, command $tm s;" \
  "$(($(wc -l < "$out/threads/optimization.csv") - 1)) iteration rows; same optimum: $same"
