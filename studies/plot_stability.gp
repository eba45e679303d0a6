# Stability map from map.csv (row,label,courant,state,growth_per_period): one
# line per formulation / scheme / solution setting, one square per Courant
# number -- green: stable (bounded, no growth), red: a growing mode, grey:
# refused.  Variables (gnuplot -e): data, out, term (png|svg).
if (term eq "png") { set terminal pngcairo size 1100,800 font ",11" } else { set terminal svg size 1100,800 }
set output out
set datafile separator ","
set logscale x
# Half a decade of room either side: the squares at the ends are not cut by the frame.
set xrange [3e-5:3e3]
set format x "10^{%L}"
set xlabel "Courant number c dt / dx"
# A row of room below the last setting too (its squares clear of the frame).
stats data using 1 skip 1 nooutput
set yrange [STATS_max + 1:-1]  # the first setting on top
set grid x
set key outside top center horizontal noenhanced
set title "Stability of each setting by Courant number (coupled: the step map's spectral radius; segregated: time runs)" noenhanced font ",10"
set linetype 11 lc rgb "#999999"
set linetype 12 lc rgb "#c0392b"
set linetype 13 lc rgb "#27ae60"
plot data using 3:1:($4 + 12) skip 1 with points pt 5 ps 3 lc variable notitle, \
     data using (1e-4):1:ytic(2) skip 1 with points ps 0 notitle, \
     keyentry with points pt 5 ps 2 lc rgb "#27ae60" title "stable (bounded)", \
     keyentry with points pt 5 ps 2 lc rgb "#c0392b" title "a growing mode", \
     keyentry with points pt 5 ps 2 lc rgb "#999999" title "refused"
