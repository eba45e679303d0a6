# The Lame cylinder figures.  Variables (gnuplot -e): what (profiles|interface),
# data, out, term (png|svg|pdf).
if (term eq "png") { set terminal pngcairo size 1000,600 font ",11" } else { if (term eq "svg") { set terminal svg size 1000,600 } else { set terminal pdfcairo size 6in,3.6in } }
set output out
set termoption noenhanced
set datafile separator ","
set grid
set key outside right
if (what eq "profiles") {
    set title "Lame cylinder (r_i = h = 1 m): stresses along 45 degrees, finest orthogonal mesh" noenhanced
    set xlabel "radius r [m]"
    set ylabel "stress [Pa]"
    sel(f, v) = (strcol(1) eq f) ? v : NaN
    plot data using 2:(sel("displacement", $3)) skip 1 with points pt 6 lc 1 title "s_rr displacement", \
         data using 2:(sel("vp-traction-balance", $3)) skip 1 with points pt 2 lc 1 title "s_rr VP t-b", \
         data using 2:(sel("displacement", $7)) skip 1 with lines lc 1 title "s_rr exact", \
         data using 2:(sel("displacement", $4)) skip 1 with points pt 6 lc 2 title "s_tt displacement", \
         data using 2:(sel("vp-traction-balance", $4)) skip 1 with points pt 2 lc 2 title "s_tt VP t-b", \
         data using 2:(sel("displacement", $8)) skip 1 with lines lc 2 title "s_tt exact", \
         data using 2:(sel("displacement", $5)) skip 1 with points pt 6 lc 3 title "s_zz displacement", \
         data using 2:(sel("vp-traction-balance", $5)) skip 1 with points pt 2 lc 3 title "s_zz VP t-b", \
         data using 2:(sel("displacement", $9)) skip 1 with lines lc 3 title "s_zz exact", \
         data using 2:(sel("displacement", $6)) skip 1 with points pt 6 lc 4 title "p displacement", \
         data using 2:(sel("vp-traction-balance", $6)) skip 1 with points pt 2 lc 4 title "p VP t-b", \
         data using 2:(sel("vp-normal-momentum", $6)) skip 1 with points pt 4 lc 4 title "p VP n-m", \
         data using 2:(sel("displacement", $10)) skip 1 with lines lc 4 title "p exact"
} else {
    set title "Interface: solid pressure and hoop stress over the gas pressure" noenhanced
    set logscale xy
    set xlabel "h / r_i"
    set ylabel "ratio (magnitude)"
    plot data using 1:(abs($2)) skip 1 with lines lc 1 title "|p_si/p_fi| exact", \
         data using 1:(abs($3)) skip 1 with points pt 2 lc 1 title "VP traction-balance", \
         data using 1:(abs($4)) skip 1 with points pt 4 lc 1 title "VP normal-momentum", \
         data using 1:(abs($5)) skip 1 with points pt 6 lc 1 title "displacement", \
         data using 1:6 skip 1 with lines lc 2 title "s_tt(r_i)/p_fi exact", \
         data using 1:7 skip 1 with points pt 2 lc 2 title "VP traction-balance", \
         data using 1:8 skip 1 with points pt 4 lc 2 title "VP normal-momentum", \
         data using 1:9 skip 1 with points pt 6 lc 2 title "displacement"
}
