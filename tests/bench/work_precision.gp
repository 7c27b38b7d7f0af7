# Work-precision diagram (README "Performance"): final-state error against right-hand-side
# evaluations (top row) and wall time (bottom row), one column per problem.
#   gnuplot -c tests/bench/work_precision.gp results/work_precision/work_precision.csv results/work_precision/work_precision
# ARG1: the CSV of build/tests/sixdof_work_precision; ARG2: output stem (.svg is added).
data = ARG1
set terminal svg size 1600,800 dynamic font "sans,11"
set output ARG2.".svg"
set datafile separator ","
set logscale xy
set format x "10^{%T}"
set format y "10^{%T}"
set grid
set key bottom left font ",9"
set multiplot layout 2,4
problems = "nesc02 nesc09 basic_finner sierra_308"
titles = "'NESC case 2 (tumbling brick, 30 s)' 'NESC case 9 (cannonball, 30 s)' 'Basic Finner resonance (5 s)' '.308 spinner (2.5 s)'"
methods = "rk4 dopri5 dop853 fnol3 cvode_adams cvode_bdf"
select(p, m) = sprintf("< awk -F, '$1==\"%s\" && $2==\"%s\" && $7!=\"nan\" && $7>0' %s", p, m, data)
do for [col in "4 6"] {
  do for [i = 1:4] {
    p = word(problems, i)
    set title word(titles, i)
    set xlabel (col eq "4" ? "right-hand-side evaluations" : "wall time (s)")
    set ylabel "final-state error"
    plot for [m in methods] select(p, m) using (column(int(col))):7 with linespoints title m noenhanced
  }
}
unset multiplot
