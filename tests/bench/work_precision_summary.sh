#!/usr/bin/env bash
# Summary of a work-precision CSV (build/tests/sixdof_work_precision, README "Performance"):
# for each problem, target final-state error and method, the cheapest run of the sweep whose
# error is at or below the target: its right-hand-side evaluations and its wall time. A method
# whose sweep never reaches the target prints "-".
#   tests/bench/work_precision_summary.sh results/work_precision/work_precision.csv [1e-8 1e-10]
set -euo pipefail
csv=$1
shift
targets=${*:-1e-6 1e-8 1e-10}
printf "%-14s %-8s %-12s %12s %12s %10s\n" problem target method rhs_evals wall_ms error
awk -F, -v targets="$targets" '
  NR == 1 { next }
  $7 == "nan" || $7 == "" { next }
  {
    key = $1 SUBSEP $2
    if (!(key in seen)) { seen[key] = 1; order[++n] = key }
    count[key]++
    rhs[key, count[key]] = $4; wall[key, count[key]] = $6; err[key, count[key]] = $7
  }
  END {
    split(targets, t, " ")
    for (k = 1; k in t; ++k) {
      for (i = 1; i <= n; ++i) {
        split(order[i], pm, SUBSEP)
        best = -1
        for (j = 1; j <= count[order[i]]; ++j) {
          if (err[order[i], j] + 0 <= t[k] + 0 && (best < 0 || rhs[order[i], j] + 0 < rhs[order[i], best] + 0)) best = j
        }
        if (best < 0) {
          printf "%-14s %-8s %-12s %12s %12s %10s\n", pm[1], t[k], pm[2], "-", "-", "-"
        } else {
          printf "%-14s %-8s %-12s %12d %12.3f %10.2e\n", pm[1], t[k], pm[2], rhs[order[i], best],
                 1e3 * wall[order[i], best], err[order[i], best]
        }
      }
    }
  }' "$csv" | sort -s -k1,1 -k2,2g
