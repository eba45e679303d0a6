# Pareto figure from tradeoff.csv: wall time (column 10) against an error
# (column ecol), log-log, one marker per run -- shape by formulation variant,
# colour by time scheme -- and the Pareto front (front: wall_s,error,run, in
# order of wall time) as a staircase with its runs circled.  Variables
# (gnuplot -e): data, front, out, term (png|svg), ecol, ylabel, title.
if (term eq "png") { set terminal pngcairo size 1100,700 font ",11" } else { set terminal svg size 1100,700 }
set output out
set datafile separator ","
set logscale xy
set grid
set key outside right top noenhanced
set xlabel "wall time of the run [s]"
set ylabel ylabel noenhanced
if (exists("title")) { set title title noenhanced }
# The ranges the data span and a margin around them: no marker on the frame.
set autoscale xfix
set autoscale yfix
set offsets graph 0.05, graph 0.05, graph 0.06, graph 0.06
set format y "10^{%L}"
set format x "10^{%L}"
e = ecol + 0
err(v, s) = (strcol(2) eq v && strcol(5) eq s && column(e) > 0) ? column(e) : NaN
variants = "displacement vp-normal-momentum vp-traction-balance displacement-segregated vp-normal-momentum-segregated"
plot for [i=1:words(variants)] data using 10:(err(word(variants, i), "euler")) skip 1 with points pt (2*i+3) ps 1.3 lc rgb "#c0392b" title word(variants, i)." euler", \
     for [i=1:words(variants)] data using 10:(err(word(variants, i), "bdf2")) skip 1 with points pt (2*i+3) ps 1.3 lc rgb "#2471a3" title word(variants, i)." bdf2", \
     front using 1:($2 > 0 ? $2 : NaN) skip 1 with steps lw 2 lc rgb "black" title "Pareto front", \
     front using 1:($2 > 0 ? $2 : NaN) skip 1 with points pt 6 ps 2.6 lc rgb "black" notitle
