# Exercise 03: the first frequency over Euler-Bernoulli's against slenderness.
if (term eq 'svg') { set terminal svg size 850,550 enhanced font 'DejaVu Sans,12' background rgb 'white' } else { set terminal pngcairo size 850,550 enhanced font 'DejaVu Sans,11' }
set output out
set title "Exercise 03: the first bending frequency over Euler-Bernoulli's"
set xlabel "slenderness L/h"
set ylabel "f / f_{Euler-Bernoulli}"
set logscale x
set grid
set key bottom right
set yrange [0.4:1.1]
plot data using 1:4 with linespoints lw 2 pt 6 lc rgb '#27864a' title "Timoshenko beam", \
     data using 1:2 with points pt 7 ps 1.6 lc rgb '#1f5fa8' title "2D, eigen-solve", \
     data using 1:3 with points pt 2 ps 2 lw 2 lc rgb '#c0392b' title "2D, free vibration", \
     1 with lines dt 2 lc rgb 'black' title "Euler-Bernoulli"
