# Penetration depth against time of several runs with the paper's reference depths as horizontal
# lines (Fig. 11: plain, 1 % and 3 % FRC; Fig. 13: frc2-970; the mesh-convergence runs).
#   gnuplot -e "in='plain/depth.csv frc1/depth.csv'; out='fig11.png'; titles='plain 1%FRC'; exp=169.03; cdem=169.24" depth_curves.gp
# in: cdem-history CSVs (t in s, depth in m); optional: exp (experimental depth, mm), cdem (the
# paper's CDEM depth, mm), tmark (s: a dotted vertical line, e.g. 5e-4 of Sec. 4.2), title.
if (!exists("in") || !exists("out")) { print "depth_curves.gp: set in='depth.csv ...' and out='depth.png'"; exit status 2 }
if (!exists("titles")) titles = in
set terminal pngcairo size 900,600 enhanced font "sans,11"
set output out
set datafile separator ","
set xlabel "time (ms)"
set ylabel "penetration depth (mm)"
set key bottom right noenhanced
set grid
set yrange [0:*]
if (exists("title")) set title title noenhanced
if (exists("tmark")) set arrow 1 from first tmark*1e3, graph 0 to first tmark*1e3, graph 1 nohead dt 3 lc rgb "gray40"
n = words(in)
ex = exists("exp") ? exp : NaN
cd = exists("cdem") ? cdem : NaN
plot for [j=1:n] word(in, j) skip 1 using ($1*1e3):($2*1e3) with lines lw 2 lc j title word(titles, j), \
     (exists("exp") ? ex : 1/0) with lines dt 2 lw 1.5 lc rgb "black" title sprintf("experiment %.2f mm", ex), \
     (exists("cdem") ? cd : 1/0) with lines dt 4 lw 1.5 lc rgb "gray30" title sprintf("paper CDEM %.2f mm", cd)
