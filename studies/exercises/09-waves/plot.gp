# Exercise 09: s_xx at x = 5 m against time, each run one data block.
if (term eq 'svg') { set terminal svg size 900,550 enhanced font 'DejaVu Sans,12' background rgb 'white' } else { set terminal pngcairo size 900,550 enhanced font 'DejaVu Sans,11' }
set output out
set title "Exercise 09: the stress front passing x = 5 m"
set xlabel "t [ms]"
set ylabel "σ_{xx} / |σ_0| at x = 5 m"
set grid
set key outside right top noenhanced
set arrow from exact, graph 0 to exact, graph 1 nohead dt 2 lc rgb 'black'
set label "exact arrival" at exact, graph 0.95 offset 0.5,0
plot for [i=0:n-1] data index i using 2:3 with lines lw 1.5 title word(titles, i+1)
