# The fluid-solid interface figures.  Variables (gnuplot -e): what (wave|profile|suction|shear|cylinder),
# data, out, term (png|svg|pdf).
if (term eq "png") { set terminal pngcairo size 1000,600 font ",11" } else { if (term eq "svg") { set terminal svg size 1000,600 } else { set terminal pdfcairo size 6in,3.6in } }
set output out
set termoption noenhanced
set datafile separator ","
set grid
set key outside right
if (what eq "wave") {
    # The legend below the data (six curves); the one-cell water probe as
    # points, so that the cell-average line it follows stays visible.
    set title "Plane pulse, water on steel (finest mesh)\nwater at 0.25 m, steel at 0.75 m, both sides of the interface" noenhanced
    set key outside below center horizontal maxcols 2
    set bmargin 7  # the legend's three rows under the x label, not over it
    set xlabel "time t [ms]"
    set ylabel "pressure p or stress -σ_xx [kPa]"
    plot data using ($1*1e3):($7/1e3) skip 1 every 12 with points pt 6 ps 0.6 lc 8 title "p, one water cell at 0.25 m (odd-even wave)", \
         data using ($1*1e3):($2/1e3) skip 1 with lines lw 2 lc 1 title "p, water at 0.25 m", \
         data using ($1*1e3):(-$4/1e3) skip 1 with lines lw 2 lc 2 title "-σ_xx, steel at 0.75 m", \
         data using ($1*1e3):($3/1e3) skip 1 with lines lw 1.5 dt 4 lc 3 title "p = -tr(σ)/3, steel at 0.75 m", \
         data using ($1*1e3):($5/1e3) skip 1 with lines dt 2 lc 4 title "p, last water cell", \
         data using ($1*1e3):($6/1e3) skip 1 with lines dt 2 lc 7 title "p, first steel cell"
} else { if (what eq "profile") {
    set title "Pulse at the water-steel interface (x = 0.5 m): p jumps, σ_xx does not" noenhanced
    set xlabel "x [m]"
    set ylabel "pressure p or stress -σ_xx [kPa]"
    set key outside below center horizontal
    set arrow from 0.5, graph 0 to 0.5, graph 1 nohead dt 3
    plot data using 1:($2/1e3) skip 1 with lines lw 2 lc 1 title "p (water: the fluid's; steel: -tr(σ)/3)", \
         data using 1:(-$3/1e3) skip 1 with lines lw 2 dt 2 lc 2 title "-σ_xx"
} else { if (what eq "suction") {
    set title "Couette flow with suction (Re = 10): steady u across the gap, finest mesh" noenhanced
    set xlabel "velocity u [m/s]"
    set ylabel "y [m]"
    set key inside right bottom
    plot data using 2:1 skip 1 with lines lw 2 lc 1 title "exact", \
         data using 3:1 skip 1 every 8 with points pt 6 ps 0.8 lc 2 title "convection, linear", \
         data using 4:1 skip 1 with lines dt 2 lc 3 title "convection, upwind", \
         data using 5:1 skip 1 with lines lw 2 dt 3 lc 4 title "no convection (linear Couette)"
} else { if (what eq "shear") {
    set title "Oscillating shear: gel (y < 10 mm) and fluid, four phases of the last period" noenhanced
    set xlabel "velocity u [mm/s]"
    set ylabel "y [mm]"
    set arrow from graph 0, first 10 to graph 1, first 10 nohead dt 3
    sel(ph, v) = ($2 == ph) ? v : NaN
    plot for [i=0:3] data using (sel(90*i, $4*1e3)):($1*1e3) skip 1 with lines lw 2 lc i+1 title sprintf("exact, %d deg", 90*i), \
         for [i=0:3] data using (sel(90*i, $3*1e3)):($1*1e3) skip 1 every 4 with points pt 6 ps 0.8 lc i+1 title sprintf("computed, %d deg", 90*i)
} else {
    set title "Lame cylinder with the gas inside (h/r_i = 1): pressure along the first ray, finest mesh" noenhanced
    set xlabel "radius r [m]"
    set ylabel "pressure p [Pa]"
    set arrow from 1, graph 0 to 1, graph 1 nohead dt 3
    plot data using 1:3 skip 1 with lines lw 2 lc 1 title "exact (gas: p_in; wall: Lame)", \
         data using 1:2 skip 1 with points pt 7 ps 0.6 lc 2 title "computed"
}
}
}
}
