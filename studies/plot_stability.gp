# Stability map from map.csv (row,label,courant,state,growth_per_period): one
# line per formulation / scheme / solution setting, one square per Courant
# number -- green: stable (bounded, no growth), red: a growing mode, grey:
# refused.  Variables (gnuplot -e): data, out, term (png|svg).
if (term eq "png") { set terminal pngcairo size 1100,800 font ",11" } else { set terminal svg size 1100,800 }
set output out
set datafile separator ","
set logscale x
set xrange [1e-4:1e3]
set format x "10^{%L}"
set xlabel "Courant number c dt / dx"
set yrange [-1:*] reverse
set grid x
unset key
set title "Stability: green stable, red growing (coupled: spectral radius of the step map; segregated: time runs)" noenhanced
set linetype 11 lc rgb "#999999"
set linetype 12 lc rgb "#c0392b"
set linetype 13 lc rgb "#27ae60"
plot data using 3:1:($4 + 12) skip 1 with points pt 5 ps 3 lc variable, \
     data using (1e-4):1:ytic(2) skip 1 with points ps 0 notitle
