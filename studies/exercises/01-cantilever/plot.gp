# Exercise 01: the tip deflection's error (against the Richardson value) against the cell size.
# gnuplot -e "data='...'; out='...'; term='png'" plot.gp
if (term eq 'svg') { set terminal svg size 800,550 enhanced font 'DejaVu Sans,12' background rgb 'white' } else { set terminal pngcairo size 800,550 enhanced font 'DejaVu Sans,11' }
set output out
set title "Exercise 01: error of the tip deflection against the cell size"
set xlabel "cell size dx [m]"
set ylabel "|deflection - Richardson| [m]"
set logscale xy
set grid
set key top left
# The slope-2 line through the finest mesh's point (the smallest dx and error).
stats data using 1:2 nooutput
c = STATS_min_y / STATS_min_x**2
f(x) = c * x**2
plot data using 1:2 with linespoints pt 7 lw 2 title "computed", \
     f(x) with lines dt 2 lw 1.5 title "slope 2 (second order)"
