#!/usr/bin/env bash
# ctest "regression": runs every shipped problem with the built CLI and compares the outputs
# with the fingerprints recorded before the engine refactoring (baseline.manifest, recorded by
# run_all.sh + `regression_fingerprint record` on commit e50cc79; re-recorded once since, for
# issue #16's geodetic height, whose round-off of ~1e-9 m moved results at round-off level).
# Re-record only when a change of results is intended, and say which and why in the commit.
# Usage: check.sh SIXDOF_BINARY FINGERPRINT_BINARY   (from the repository root)
set -euo pipefail
here=$(dirname "$0")
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
bash "$here/run_all.sh" "$1" "$out/results"
"$2" compare "$out/results" "$here/baseline.manifest"
