# The compliant conduit figures.  Variables (gnuplot -e): what (speed|xt|pipespeed|pipext|added|region|signals), data, out,
# term (png|svg|pdf); for xt and pipext also t0 [ms], x0 [m] and slope [ms/m] of the long-wave path.
if (term eq "png") { set terminal pngcairo size 1000,600 font ",11" } else { if (term eq "svg") { set terminal svg size 1000,600 } else { set terminal pdfcairo size 6in,3.6in } }
set output out
set termoption noenhanced
set datafile separator ","
set grid
if (what eq "speed") {
    set title "Pulse in water between elastic walls: speed against the wall's compliance" noenhanced
    set xlabel "wall compliance K_f e / (a M)"
    set ylabel "c / c_water"
    set logscale x
    set xrange [5e-4:20]
    set yrange [0:1.1]
    set key inside left bottom
    plot 1/sqrt(1+x) with lines lw 2 lc 1 title "long-wave formula 1/sqrt(1 + K_f e/(a M))", \
         data using 1:2 skip 1 with points pt 7 ps 1.2 lc 2 title "computed (peak speed between x = 0.4 and 1.0 m)"
} else { if (what eq "pipespeed") {
    set title "Water hammer in a thin elastic pipe (D/e = 40): speed against the wall's compliance" noenhanced
    set xlabel "K_f D / (E e)"
    set ylabel "c / c_rigid"
    set logscale x
    set xrange [5e-4:20]
    set yrange [0:1.1]
    set key inside left bottom
    plot 1/sqrt(1+x) with lines lw 2 lc 1 title "Korteweg 1/sqrt(1 + K_f D/(E e))", \
         data using 1:2 skip 1 with points pt 7 ps 1.2 lc 2 title "computed (peak speed on the axis between z = 0.4 and 1.0 m)"
} else { if (what eq "pipext") {
    set title "Pressure on the pipe's axis p(z, t), the surge three times slower" noenhanced
    set xlabel "z [m]"
    set ylabel "time t [ms]"
    set cblabel "p [kPa]"
    set palette defined (-20 "blue", 0 "white", 50 "orange", 100 "red")
    set cbrange [-20:100]
    set key inside right bottom opaque
    set xrange [0:1.5]
    set yrange [0:*]
    path(x) = x < x0 ? NaN : t0 + slope * (x - x0)
    plot data using 2:1:3 skip 1 with image notitle, \
         path(x) with lines lw 2 lc rgb "black" title "Korteweg's slope through the peak's start"
} else { if (what eq "xt") {
    set title "Centreline pressure p(x, t), walls three times slower" noenhanced
    set xlabel "x [m]"
    set ylabel "time t [ms]"
    set cblabel "p [kPa]"
    set palette defined (-20 "blue", 0 "white", 50 "orange", 100 "red")
    set cbrange [-20:100]  # (the palette's own: zero white)
    set key inside right bottom opaque
    set xrange [0:1.5]
    set yrange [0:*]
    path(x) = x < x0 ? NaN : t0 + slope * (x - x0)
    plot data using 2:1:3 skip 1 with image notitle, \
         path(x) with lines lw 2 lc rgb "black" title "the peak at the long-wave speed"
} else { if (what eq "region") {
    # Each strategy's marks side by side around its setting (x scaled by 1.5^(k - 2.5)); filled: converged in
    # every step, open: not; the label the cost per step [ms] of the converged ones.
    if (term eq "png") { set terminal pngcairo size 1200,900 font ",11" } else { if (term eq "svg") { set terminal svg size 1200,900 } else { set terminal pdfcairo size 7in,5.2in } }
    set output out
    set multiplot layout 2,2 title "Added-mass test: where each strategy converges (filled) or fails (open), and its cost per step" noenhanced
    set logscale xy
    set xrange [0.004:250]
    set yrange [3e-7:3e-4]
    set format y "%.0e"
    set xlabel "density ratio rho_f / rho_s"
    set ylabel "time step [s]"
    set key outside bottom center horizontal
    xs(k) = column(2) * 1.6**(k - 2.5)
    is(l, k, ok) = (strcol(1) eq l && column(4) == k && column(5) == ok) ? 1 : NaN
    names = "partitioned-fixed partitioned-Aitken segregated-PISO coupled"
    do for [l in "incompressible water"] {
        set title sprintf("%s: converged (filled) or not (open)", l) noenhanced
        plot for [k=1:4] data using (xs(k)):(column(3) * is(l, k, 1)) skip 1 with points pt (4 + 2*(k-1) + 1) ps 1.6 lc k title word(names, k), \
             for [k=1:4] data using (xs(k)):(column(3) * is(l, k, 0)) skip 1 with points pt (4 + 2*(k-1)) ps 1.6 lc k notitle
    }
    set yrange [*:*]
    set format y "%g"
    set ylabel "wall time per step [ms] (converged runs)"
    do for [l in "incompressible water"] {
        set title sprintf("%s: cost per step", l) noenhanced
        plot for [k=1:4] data using (xs(k)):(column(6) * is(l, k, 1)) skip 1 with points pt (4 + 2*(k-1) + 1) ps 1.4 lc k title word(names, k)
    }
    unset multiplot
} else { if (what eq "added") {
    set title "Added-mass test: iterations per step of the partitioned coupling\n(no marker: a step did not converge, or the iteration diverged)" noenhanced
    set xlabel "density ratio rho_f / rho_s"
    set ylabel "iterations per step"
    set logscale xy
    set xrange [0.005:200]  # the ratios 0.01-100, clear of the frame
    set key outside right
    sel(l, h, v) = (strcol(1) eq l && abs(column(3)/h - 1) < 1e-6) ? v : NaN
    step(i) = 10.0**(i - 7)  # the time steps 1e-6, 1e-5, 1e-4 s
    plot for [i=1:3] data using 2:(sel("incompressible", step(i), column(4))) skip 1 with linespoints lw 2 lc i title sprintf("fixed 0.5, incompressible, dt %g s", step(i)), \
         for [i=1:3] data using 2:(sel("incompressible", step(i), column(5))) skip 1 with linespoints dt 2 lc i title sprintf("Aitken, incompressible, dt %g s", step(i)), \
         for [i=1:3] data using 2:(sel("water", step(i), column(4))) skip 1 with points pt 4 ps 1.5 lc i title sprintf("fixed 0.5, water, dt %g s", step(i)), \
         for [i=1:3] data using 2:(sel("water", step(i), column(5))) skip 1 with points pt 6 ps 1.5 lc i title sprintf("Aitken, water, dt %g s", step(i))
} else {
    set title "Pressure on the centreline: walls three times slower (K_f e/(a M) = 8) and nearly rigid" noenhanced
    set xlabel "time t [ms]"
    set ylabel "pressure p [kPa]"
    set key outside right
    plot data using 1:2 skip 1 with lines lw 2 lc 1 title "x = 0.4 m, compliant", \
         data using 1:3 skip 1 with lines lw 2 lc 2 title "x = 1.0 m, compliant", \
         data using 1:4 skip 1 with lines dt 2 lc 3 title "x = 0.4 m, near rigid", \
         data using 1:5 skip 1 with lines dt 2 lc 4 title "x = 1.0 m, near rigid"
}
}
}
}
}
}
