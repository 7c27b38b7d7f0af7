#!/usr/bin/env bash
# ctest "fuzz": a smoke run of one libFuzzer target from its seed corpus (files of problems/ and
# tests/fuzz/seeds/). Fails on any crash, leak, sanitizer report or input slower than the
# per-input timeout; the crashing input is kept in the artifact folder printed.
# Usage: run_fuzz.sh FUZZER SECONDS WORKDIR SEED...   (WORKDIR: where relative files resolve)
# With SIXDOF_FUZZ_CORPUS=DIR the corpus is kept in DIR/<fuzzer name> and grows from run to run
# (a campaign: README "Fuzzing and sanitizers"); without it, a temporary corpus of the seeds.
# With SIXDOF_FUZZ_RUNS=N the run also ends after N executions (whichever of the two comes first);
# SIXDOF_FUZZ_ARGS adds libFuzzer options (a campaign's -detect_leaks=0: the leak check after
# every input that allocates more than it frees costs 3-4x the executions; LeakSanitizer still
# checks the whole run at its end).
set -euo pipefail
fuzzer=$(realpath "$1") seconds=$2 workdir=$3
shift 3
artifacts=$(mktemp -d)
if [ -n "${SIXDOF_FUZZ_CORPUS:-}" ]; then
  corpus=$SIXDOF_FUZZ_CORPUS/$(basename "$fuzzer")
  mkdir -p "$corpus"
else
  corpus=$(mktemp -d)
  trap 'rm -rf "$corpus"' EXIT
fi
i=0
for seed in "$@"; do  # numbered: seeds of one name in several folders (problem.toml) all stay
  i=$((i + 1))
  cp "$seed" "$corpus/$i-$(basename "$seed")"
done
cd "$workdir"
log=$(mktemp)
status=0
options=()
if [ -n "${SIXDOF_FUZZ_RUNS:-}" ]; then options=(-runs="$SIXDOF_FUZZ_RUNS"); fi
# shellcheck disable=SC2206
options+=(${SIXDOF_FUZZ_ARGS:-})
"$fuzzer" -max_total_time="$seconds" "${options[@]}" -timeout=10 -rss_limit_mb=2048 -max_len=65536 \
  -print_final_stats=1 -artifact_prefix="$artifacts/" "$corpus" >"$log" 2>&1 || status=$?
tail -25 "$log"
rm -f "$log"
if [ "$status" -ne 0 ]; then echo "fuzz: $fuzzer failed ($status); artifacts in $artifacts"; exit 1; fi
rm -rf "$artifacts"
