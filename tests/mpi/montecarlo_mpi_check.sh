#!/bin/sh
# `sixdof montecarlo` serially, on 2 threads and on `mpirun -np 2` (1 and 2 threads per rank)
# writes the same bytes (issue #11's reproducibility check): the Basic Finner study shortened to
# 0.6 s of flight, 60 samples in blocks of 4.
#   sh tests/mpi/montecarlo_mpi_check.sh SIXDOF MPIRUN
set -eu
sixdof=$1
mpirun=$2
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
run() {  # folder, threads, launcher words...
  dir=$1
  threads=$2
  shift 2
  "$@" "$sixdof" montecarlo problems/montecarlo/basic_finner_dispersion/montecarlo.toml \
    --samples 60 --block 4 --threads "$threads" --set termination.time_s=0.6 --no-plots --quiet \
    --out "$out/$dir"
}
run serial 1 env
run threads 2 env
run mpi1 1 "$mpirun" --allow-run-as-root --oversubscribe -np 2
run mpi2 2 "$mpirun" --allow-run-as-root --oversubscribe -np 2
status=0
for dir in threads mpi1 mpi2; do
  for f in samples.csv statistics.json summary.csv running_mean.csv ellipses.csv point.csv montecarlo.resolved.toml; do
    # The provenance's command line names the run (--threads, --out): not compared.
    if ! cmp -s "$out/serial/$f" "$out/$dir/$f" &&
      ! { [ "${f##*.}" = json ] && [ "$(grep -v '"command_line"' "$out/serial/$f")" = "$(grep -v '"command_line"' "$out/$dir/$f")" ]; }; then
      echo "$dir: $f differs from the serial run"
      status=1
    fi
  done
done
[ "$(wc -l < "$out/serial/samples.csv")" -eq 61 ] || { echo "expected 60 rows"; status=1; }
[ $status -eq 0 ] && echo "serial = 2 threads = mpirun -np 2 (1 and 2 threads per rank): same bytes"
exit $status
