# The figure total_aoa.png of README.md (gnuplot 5):
#   gnuplot -e "opt='results/sounding_rocket_resonance'; res='results/sounding_rocket_resonance_optimum'; out='total_aoa.png'" \
#     problems/optimize/sounding_rocket_resonance/figures/total_aoa.gp
# opt: the folder of sixdof optimize; res: sixdof run of the optimum (README "Result").
set terminal pngcairo size 1100,650 font ",11"
set output out
set datafile separator ","
set multiplot layout 2,1 title "sounding\\_rocket\\_resonance: initial design vs optimum"
set ylabel "total angle of attack (deg)"
set grid
set key top right
set xrange [0:15]
set arrow from 4.3, graph 0 to 4.3, graph 1 nohead dt 2 lc rgb "gray"
plot opt."/trajectory_initial.csv" using "time_s":"total_aoa_deg" with lines lw 2 lc rgb "#b2182b" title "initial: 0.29 deg cant, no launch spin", \
     opt."/trajectory.csv" using "time_s":"total_aoa_deg" with lines lw 2 lc rgb "#2166ac" title "optimum: 0.354 deg cant, 20 rad/s launch spin"
set ylabel "spin p (rad/s)"
set xlabel "time (s)   (dashed: burnout)"
plot opt."/trajectory_initial.csv" using "time_s":"p_radps" with lines lw 2 lc rgb "#b2182b" notitle, \
     opt."/trajectory.csv" using "time_s":"p_radps" with lines lw 2 lc rgb "#2166ac" notitle, \
     res."/resonance.csv" using "time_s":"resonant_spin_radps" with lines dt 3 lw 2 lc rgb "black" title "resonant spin p_r (the same for both)"
unset multiplot
