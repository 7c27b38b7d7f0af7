#!/bin/sh
# Parallel efficiency of `sixdof montecarlo` on problem (a) (README "Monte Carlo"): wall time
# of N samples serially, on 2 threads and on `mpirun -np 2` (1 thread per rank), and
# efficiency = T_serial / (2 T_parallel). Also checks that the three give the same bytes (but
# for the command line recorded in statistics.json's provenance).
#   sh tests/bench/montecarlo_scaling.sh [build/bin/sixdof] [samples]
set -eu
sixdof=${1:-build/bin/sixdof}
samples=${2:-400}
study=problems/montecarlo/basic_finner_dispersion/montecarlo.toml
out=$(mktemp -d)
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
seconds() {  # command... -> wall seconds
  start=$(date +%s.%N); "$@" >/dev/null; end=$(date +%s.%N)
  awk -v a="$start" -v b="$end" 'BEGIN { print b - a }'
}
t1=$(seconds "$sixdof" montecarlo $study --samples "$samples" --threads 1 --no-plots --quiet --out "$out/serial")
t2=$(seconds "$sixdof" montecarlo $study --samples "$samples" --threads 2 --no-plots --quiet --out "$out/threads")
tm=$(seconds mpirun --oversubscribe -np 2 "$sixdof" montecarlo $study --samples "$samples" --threads 1 --no-plots --quiet --out "$out/mpi")
# The same bytes but for the provenance's command line (it names --threads and --out).
same() {  # file file
  grep -v '"command_line":' "$1" >"$out/a"; grep -v '"command_line":' "$2" >"$out/b"
  cmp -s "$out/a" "$out/b"
}
for f in samples.csv statistics.json; do
  same "$out/serial/$f" "$out/threads/$f" || { echo "threads: $f differs"; exit 1; }
  same "$out/serial/$f" "$out/mpi/$f" || { echo "mpirun: $f differs"; exit 1; }
done
awk -v n="$samples" -v t1="$t1" -v t2="$t2" -v tm="$tm" 'BEGIN {
  printf "samples %d: serial %.2f s (%.0f samples/s), 2 threads %.2f s (efficiency %.0f %%), mpirun -np 2 %.2f s (efficiency %.0f %%); same bytes\n",
    n, t1, n / t1, t2, 100 * t1 / (2 * t2), tm, 100 * t1 / (2 * tm) }'
rm -rf "$out"
