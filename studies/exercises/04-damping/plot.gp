# Exercise 04: loss per period against omega dt, the theory's curves and the measured points.
if (term eq 'svg') { set terminal svg size 850,550 enhanced font 'DejaVu Sans,12' background rgb 'white' } else { set terminal pngcairo size 850,550 enhanced font 'DejaVu Sans,11' }
set output out
set title "Exercise 04: numerical damping per period of oscillation"
set xlabel "ω Δt (angular frequency × time step)"
set ylabel "loss of amplitude per period [%]"
set logscale xy
set grid
set key top left
set yrange [1e-5:*]
set format y "%g"
set format x "%g"
plot theory using 1:2 with lines lw 2 lc rgb '#1f5fa8' title "displacement, Euler (theory)", \
     theory using 1:3 with lines lw 2 lc rgb '#27864a' title "displacement, BDF2 (theory)", \
     theory using 1:4 with lines lw 2 dt 2 lc rgb '#c0392b' title "velocity-pressure, Euler (theory)", \
     theory using 1:5 with lines lw 2 dt 2 lc rgb '#d98a00' title "velocity-pressure, BDF2 (theory)", \
     measured using (strcol(1) eq 'deuler' ? $2 : 1/0):3 with points pt 7 ps 1.5 lc rgb '#1f5fa8' title "measured", \
     measured using (strcol(1) eq 'dbdf2' ? $2 : 1/0):3 with points pt 7 ps 1.5 lc rgb '#27864a' notitle, \
     measured using (strcol(1) eq 'veuler' ? $2 : 1/0):3 with points pt 5 ps 1.5 lc rgb '#c0392b' notitle, \
     measured using (strcol(1) eq 'vbdf2' ? $2 : 1/0):3 with points pt 5 ps 1.5 lc rgb '#d98a00' notitle
