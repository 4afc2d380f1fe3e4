# The projectile's resisting stress along a run beside Forrestal's S f_c + N* rho V^2
# (cdem-resistance CSV): against depth (left) and against the speed squared (right).
#   gnuplot -e "in='resistance.csv'; out='resistance.png'; titles='plain-1080'; d=0.010" resistance.gp
# d: the shank diameter, m (the tunnel region begins at 2 d).
if (!exists("in") || !exists("out")) { print "resistance.gp: set in='resistance.csv' and out='resistance.png'"; exit status 2 }
if (!exists("titles")) titles = in
set terminal pngcairo size 1300,560 enhanced font "sans,11"
set output out
set datafile separator ","
set multiplot layout 1,2 title sprintf("%s: resisting stress on the shank area, model (m a / A) and Forrestal (S f_c + N* {/Symbol r} V^2)", titles)
set grid
set key top right
set xlabel "penetration depth (mm)"
set ylabel "resisting stress (MPa)"
if (exists("d")) { set arrow 1 from 2e3*d, graph 0 to 2e3*d, graph 1 nohead dt 3 lc rgb "gray40"; set label 1 "2d" at 2e3*d, graph 0.95 offset 0.5,0 }
plot in skip 1 using ($2*1e3):($4*1e-6) with lines lw 1.5 lc rgb "#1f77b4" title "model", \
     in skip 1 using ($2*1e3):($5*1e-6) with lines lw 2 dt 2 lc rgb "black" title "Forrestal"
unset arrow 1
unset label 1
set xlabel "V^2 (10^4 m^2/s^2)"
set key top left
plot in skip 1 using ($3 > 0 ? $3*$3*1e-4 : 1/0):($4*1e-6) with points pt 7 ps 0.3 lc rgb "#1f77b4" title "model", \
     in skip 1 using ($3 > 0 ? $3*$3*1e-4 : 1/0):($5*1e-6) with lines lw 2 dt 2 lc rgb "black" title "Forrestal"
unset multiplot
