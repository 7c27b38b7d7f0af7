#!/usr/bin/env bash
# ThreadSanitizer over the threaded parts (issue #15): the study layer's executor and batch
# evaluation (threads = serial bit for bit) and a fit with Ceres threads (--threads 2). Not in
# .ci/run (a third full build); run it when the executor, the evaluator or the fit change.
# Usage: tests/tsan/run_tsan.sh [BUILD_DIR]   (from the repository root; default build-tsan)
# The counting allocator of rhs_allocation_test.cc replaces operator new/delete, which the
# TSan runtime also defines: the unit tests are linked with --allow-multiple-definition.
set -euo pipefail
build=${1:-build-tsan}
CC=clang CXX=clang++ cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DSIXDOF_BUILD_BENCHMARKS=OFF "-DCMAKE_CXX_FLAGS_RELEASE=-O1 -DNDEBUG" \
  "-DCMAKE_CXX_FLAGS=-fsanitize=thread -fno-omit-frame-pointer -gline-tables-only" \
  "-DCMAKE_EXE_LINKER_FLAGS=-fsanitize=thread -Wl,--allow-multiple-definition"
cmake --build "$build" -j2 --target sixdof_unit_tests sixdof_cli
export TSAN_OPTIONS=halt_on_error=1
"$build/tests/sixdof_unit_tests" --gtest_filter='Evaluator.*:Executor.*'
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
"$build/bin/sixdof" fit problems/fit/spark_range/fit.toml --threads 2 --quiet --out "$out/fit"
echo "tsan: no data race reported"
