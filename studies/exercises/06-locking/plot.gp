# Exercise 06: tip deflection over beam theory against 1 - 2 nu (log scale).
if (term eq 'svg') { set terminal svg size 850,550 enhanced font 'DejaVu Sans,12' background rgb 'white' } else { set terminal pngcairo size 850,550 enhanced font 'DejaVu Sans,11' }
set output out
set title "Exercise 06: volumetric locking as ν → 0.5"
set xlabel "1 − 2ν"
set ylabel "tip deflection / beam theory"
set logscale x
set xrange [*:*] reverse
set yrange [0:1.2]
set grid
set key bottom left
plot data using (strcol(1) eq 'd1' ? $3 : 1/0):4 with linespoints pt 7 lw 2 lc rgb '#1f5fa8' title "displacement, coarse mesh", \
     data using (strcol(1) eq 'd4' ? $3 : 1/0):4 with linespoints pt 6 lw 2 dt 2 lc rgb '#1f5fa8' title "displacement, 4x finer", \
     data using (strcol(1) eq 'v1' ? $3 : 1/0):4 with linespoints pt 5 lw 2 lc rgb '#c0392b' title "velocity-pressure, coarse mesh", \
     data using (strcol(1) eq 'v4' ? $3 : 1/0):4 with linespoints pt 4 lw 2 dt 2 lc rgb '#c0392b' title "velocity-pressure, 4x finer", \
     1 with lines dt 3 lc rgb 'black' title "beam theory"
