#!/bin/sh
# A robust `sixdof optimize` serially, on 2 threads and on `mpirun -np 2` (1 and 2 threads per
# rank) reaches the same optimum bit for bit (issue #12): problems/optimize/finner_robust shortened
# to 0.3 s of flight (the resonance passage), 16 samples, 32 validation samples. Compared: the
# iteration history, the optimum, the validation flights and the resolved inputs.
#   sh tests/mpi/robust_mpi_check.sh SIXDOF MPIRUN
set -eu
sixdof=$1
mpirun=$2
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
run() {  # folder, threads, launcher words...
  dir=$1
  threads=$2
  shift 2
  "$@" "$sixdof" optimize problems/optimize/finner_robust/optimize.toml --samples 16 \
    --validation-samples 32 --threads "$threads" --set termination.time_s=0.3 --quiet --out "$out/$dir"
}
run serial 1 env
run threads 2 env
run mpi1 1 "$mpirun" --allow-run-as-root --oversubscribe -np 2
run mpi2 2 "$mpirun" --allow-run-as-root --oversubscribe -np 2
status=0
for dir in threads mpi1 mpi2; do
  for f in optimization.csv optimum.toml validation.csv trajectory.csv optimization.resolved.toml dispersion.resolved.toml; do
    if ! cmp -s "$out/serial/$f" "$out/$dir/$f"; then
      echo "$dir: $f differs from the serial run"
      status=1
    fi
  done
done
[ "$(wc -l < "$out/serial/validation.csv")" -eq 65 ] || { echo "expected 2 x 32 validation rows"; status=1; }
[ $status -eq 0 ] && echo "serial = 2 threads = mpirun -np 2 (1 and 2 threads per rank): the same optimum, same bytes"
exit $status
