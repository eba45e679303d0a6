# Exercise 10: wall time against error, every run, the Pareto front joined.
if (term eq 'svg') { set terminal svg size 850,550 enhanced font 'DejaVu Sans,12' background rgb 'white' } else { set terminal pngcairo size 850,550 enhanced font 'DejaVu Sans,11' }
set output out
set title "Exercise 10: error of the arrival time against wall time"
set xlabel "wall time [s]"
set ylabel "arrival error at x = 5 m [%]"
set logscale xy
set grid
set key top right
set arrow from graph 0, first 1 to graph 1, first 1 nohead dt 2 lc rgb 'black'
set label "1% budget" at graph 0.02, first 1.15
plot data using ($1 == 0 ? $2 : 1/0):3 with points pt 7 ps 1.4 lc rgb '#1f5fa8' title "Euler", \
     data using ($1 == 1 ? $2 : 1/0):3 with points pt 5 ps 1.4 lc rgb '#c0392b' title "BDF2", \
     data using ($4 == 1 ? $2 : 1/0):3 with points pt 6 ps 2.6 lw 2 lc rgb 'black' title "on the Pareto front"
