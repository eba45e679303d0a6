# The compound cylinder's interface: the pressure and the hoop stress against
# the radius, computed (cells next to 45 degrees) and exact.  Variable (gnuplot
# -e): dir, the report folder (reads profiles.csv, profiles_exact.csv; writes
# fig_layered_cylinder.png and .svg).
set datafile separator ","
set termoption noenhanced
set grid
set xlabel "radius r [m]"
sel(f, v) = (strcol(1) eq f) ? v : NaN
data = dir."/profiles.csv"
exact = dir."/profiles_exact.csv"
do for [term in "png svg"] {
    if (term eq "png") { set terminal pngcairo noenhanced size 1100,500 font ",11" } else { set terminal svg noenhanced size 1100,500 }
    set output dir."/fig_layered_cylinder.".term
    set multiplot layout 1,2 title "Compound cylinder (r = 1-1.5 m: E = 4 GPa, nu = 0.3; 1.5-2 m: E = 40 GPa, nu = 0.2), internal pressure 1 MPa"
    # Stresses in kPa and MPa (not 2.5e+06 Pa); each legend in the panel's empty corner.
    set title "solid pressure p = -(σrr + σθθ + σzz)/3"
    set ylabel "p [kPa]"
    set key at graph 0.03, graph 0.8 left top Left reverse
    plot exact using 1:($2/1e3) skip 1 with lines lc 1 lw 2 title "exact (Lamé, two layers)", \
         data using 2:(sel("displacement", $3/1e3)) skip 1 with points pt 6 lc 2 title "displacement", \
         data using 2:(sel("vp-traction-balance", $3/1e3)) skip 1 with points pt 2 lc 3 title "velocity-pressure, traction balance", \
         data using 2:(sel("vp-normal-momentum", $3/1e3)) skip 1 with points pt 4 lc 4 title "velocity-pressure, normal momentum"
    set title "hoop stress σθθ"
    set ylabel "σθθ [MPa]"
    unset key  # the same series as on the left: one legend
    plot exact using 1:($3/1e6) skip 1 with lines lc 1 lw 2 title "exact (Lamé, two layers)", \
         data using 2:(sel("displacement", $4/1e6)) skip 1 with points pt 6 lc 2 title "displacement", \
         data using 2:(sel("vp-traction-balance", $4/1e6)) skip 1 with points pt 2 lc 3 title "velocity-pressure, traction balance", \
         data using 2:(sel("vp-normal-momentum", $4/1e6)) skip 1 with points pt 4 lc 4 title "velocity-pressure, normal momentum"
    unset multiplot
}
