# Curves from a long-format CSV (run,t,value): one curve per run named in
# `runs` (space-separated; underscores shown as spaces), optionally limited to
# t <= tmax.  Variables (gnuplot -e): data, out, term (png|svg|pdf), title,
# ylabel, runs, tmax, style (lines|linespoints).
if (term eq "png") { set terminal pngcairo size 1000,600 font ",11" } else { if (term eq "svg") { set terminal svg size 1000,600 } else { set terminal pdfcairo size 6in,3.6in } }
set output out
set datafile separator ","
set key bottom left
set grid
set title title noenhanced
set xlabel "time t [s]"
set ylabel ylabel
tm = (tmax + 0 > 0) ? tmax + 0 : 1e30
label(r) = system("echo '".r."' | tr _ ' '")
plot for [r in runs] data using 2:((strcol(1) eq r && $2 <= tm) ? $3 : NaN) skip 1 with @style lw 1.5 title label(r) noenhanced
