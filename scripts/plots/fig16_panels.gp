# Fig. 16 in panels: for each concrete, the normalised areas A~ against the normalised width d~
# (Eq. 31-33) with the fitted Weibull masses; for an ensemble, each sample's points in grey behind
# the averaged ones (the paper averages the ten samples' A~ before fitting, Sec. 4.4).
#   gnuplot -e "in='plain/stats.csv ens1/stats.csv'; out='fig16.png'; titles='plain 1%FRC'; samples2='ens1/s1/stats.csv ens1/s2/stats.csv'" fig16_panels.gp
# in: cdem-stats CSVs, one per panel; samplesJ: the CSVs of panel J's samples (optional);
# xmax (default 1).
if (!exists("in") || !exists("out")) { print "fig16_panels.gp: set in='stats.csv ...' and out='fig16.png'"; exit status 2 }
if (!exists("titles")) titles = in
if (!exists("xmax")) xmax = 1
n = words(in)
set terminal pngcairo size n*520,480 enhanced font "sans,10"
set output out
set datafile separator ","
set multiplot layout 1,n
set xlabel "normalised width d_i / d_m = i / Z"
set ylabel "normalised area A_i / A_{tot}"
set xrange [0:xmax]
set yrange [0:*]
set key top right noenhanced
set grid
do for [j=1:n] {
  set title word(titles, j) noenhanced
  s = exists(sprintf("samples%d", j)) ? value(sprintf("samples%d", j)) : ""
  m = words(s)
  if (m > 0) {
    plot for [k=1:m] word(s, k) skip 1 using 2:3 with points pt 7 ps 0.25 lc rgb "#b0b0b0" title (k == 1 ? sprintf("%d samples", m) : ""), \
         word(in, j) skip 1 using 2:3 with points pt 7 ps 0.4 lc j title "averaged", \
         word(in, j) skip 1 using 2:5 with lines lw 2 lc rgb "black" title "Weibull fit"
  } else {
    plot word(in, j) skip 1 using 2:3 with points pt 7 ps 0.4 lc j title "data", \
         word(in, j) skip 1 using 2:5 with lines lw 2 lc rgb "black" title "Weibull fit"
  }
}
unset multiplot
