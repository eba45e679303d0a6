# Exercise 08: the solid's pressure over the gas pressure against h/r_i.
if (term eq 'svg') { set terminal svg size 850,550 enhanced font 'DejaVu Sans,12' background rgb 'white' } else { set terminal pngcairo size 850,550 enhanced font 'DejaVu Sans,11' }
set output out
set title "Exercise 08: the solid pressure at a pressurised tube, p_s / p_{fi}"
set xlabel "wall thickness over inner radius, h / r_i"
set ylabel "p_s / p_{fi}"
set logscale x
set grid
set key bottom right
nu = 0.3
exact(x) = -(2.0/3) * (1 + nu) / ((1 + x)**2 - 1)
set samples 400
set xrange [0.008:2.5]
plot exact(x) with lines lw 2 lc rgb 'black' title "Lamé (exact, ν = 0.3)", \
     data using (strcol(1) eq 'd' ? $2 : 1/0):4 with points pt 7 ps 1.6 lc rgb '#1f5fa8' title "displacement formulation", \
     data using (strcol(1) eq 'v' ? $2 : 1/0):4 with points pt 6 ps 2.2 lw 2 lc rgb '#c0392b' title "velocity-pressure (traction balance)"
