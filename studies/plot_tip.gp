# End (tip) displacement against time, with the analytic static deflection
# and maximum as reference lines.  Variables (gnuplot -e): data, out, term
# (png|svg|pdf), title, static_, maximum.
if (term eq "png") { set terminal pngcairo size 1000,600 font ",11" } else { if (term eq "svg") { set terminal svg size 1000,600 } else { set terminal pdfcairo size 6in,3.6in } }
set output out
set datafile separator ","
# The legend below the x label (with room for its two rows); room above the highest line (2δ would lie on the frame).
set key outside below center horizontal
set bmargin 6  # two rows of legend under the x label, not over it
set offsets 0, 0, graph 0.08, 0
set grid
set title title
set xlabel "time t [s]"
set ylabel "end displacement D_y [m]"
plot data using 1:2 skip 1 with lines lw 1.5 title "velocity-pressure (BDF2, dt = 1e-4 s)", \
     (static_ + 0) with lines dt 2 lc rgb "#555555" title "analytic static deflection (Eq. 19)", \
     (maximum + 0) with lines dt 3 lc rgb "#aa0000" title "analytic maximum 2{/Symbol d} (a load applied at once)"
