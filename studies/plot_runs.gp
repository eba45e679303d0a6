# Curves from a long-format CSV (run,t,value): one curve per run named in
# `runs` (space-separated; underscores shown as spaces), optionally limited to
# t <= tmax.  Variables (gnuplot -e): data, out, term (png|svg|pdf), title,
# ylabel, runs, tmax, style (lines|linespoints), and optionally labels: one
# word per run (underscores shown as spaces), the legend's text for each.
if (term eq "png") { set terminal pngcairo size 1000,600 font ",11" } else { if (term eq "svg") { set terminal svg size 1000,600 } else { set terminal pdfcairo size 6in,3.6in } }
set output out
set datafile separator ","
# The legend beside the data, never over it.
set key at screen 0.72, graph 1 left top vertical Left reverse noenhanced font ",9"
set rmargin at screen 0.70
set grid
set title title noenhanced
set xlabel "time t [s]"
set ylabel ylabel
tm = (tmax + 0 > 0) ? tmax + 0 : 1e30
if (!exists("labels")) labels = runs
spaced(w) = system("echo '".w."' | tr _ ' '")
plot for [i = 1:words(runs)] data using 2:((strcol(1) eq word(runs, i) && $2 <= tm) ? $3 : NaN) skip 1 \
     with @style lw 1.5 title spaced(word(labels, i)) noenhanced
