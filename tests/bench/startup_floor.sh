#!/usr/bin/env bash
# Start-up of the CLI (README "Performance"): an empty main() linked against every shared
# library the sixdof binary loads (ldd's list, --no-as-needed) against the same empty main()
# linked against nothing, then the binary's own `--version` and `run problems/nesc/atmos_09.toml`
# (with its files, into a temporary folder); each timed by `perf stat -r RUNS` (task-clock: the
# CPU time of the process, which load on the machine barely changes; elapsed: wall time). What
# the first costs beyond the second is loading libraries, before any sixdof code runs.
#   tests/bench/startup_floor.sh build/bin/sixdof [RUNS]   (from the repository root)
set -euo pipefail
sixdof=$(realpath "$1")
runs=${2:-20}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
echo 'int main() { return 0; }' >"$work/empty.cc"
mapfile -t libs < <(ldd "$sixdof" | awk '/=> \// {print $3}' |
                    grep -v -E '/(libc|libm|libstdc\+\+|libgcc_s)\.so')
g++ -O2 "$work/empty.cc" -o "$work/empty_plain"
g++ -O2 "$work/empty.cc" -o "$work/empty_linked" -Wl,--no-as-needed "${libs[@]}"
echo "shared libraries of $sixdof: $(ldd "$sixdof" | grep -c '=> /')"
for exe in "$work/empty_plain" "$work/empty_linked" "$sixdof --version" \
           "$sixdof run problems/nesc/atmos_09.toml --quiet --out $work/run"; do
  label="$(basename "${exe%% *}")${exe#"${exe%% *}"}"
  printf '%-28s ' "${label%% --quiet*}"
  # shellcheck disable=SC2086
  perf stat -r "$runs" $exe 2>&1 >/dev/null | awk '/task-clock/ {printf "%s ms task-clock, ", $1}
                                                  /time elapsed/ {printf "%s s elapsed\n", $1}'
done
