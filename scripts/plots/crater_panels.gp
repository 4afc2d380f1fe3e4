# Fig. 15: the craters of several cases side by side on one colour scale: the displacement into
# the target (-u_z) of the impacted-face nodes at the last step (cdem-cracks --crater).
#   gnuplot -e "in='plain/crater.csv frc1/crater.csv frc3/crater.csv'; out='fig15.png'; titles='plain 1%FRC 3%FRC'; half=0.15" crater_panels.gp
# optional: half (half side of the face, m: the axes' range), mirror (1: the whole face, default),
# cbmax (m, default the largest depth of all the files).
if (!exists("in") || !exists("out")) { print "crater_panels.gp: set in='crater.csv ...' and out='fig15.png'"; exit status 2 }
if (!exists("titles")) titles = in
if (!exists("mirror")) mirror = 1
n = words(in)
set datafile separator ","
if (!exists("cbmax")) {
  cbmax = 0
  do for [j=1:n] {
    stats word(in, j) skip 1 using 3 nooutput
    cbmax = STATS_max > cbmax ? STATS_max : cbmax
  }
  cbmax = cbmax > 0 ? cbmax : 1e-6
}
set terminal pngcairo size n*520,520 enhanced font "sans,10"
set output out
set multiplot layout 1,n
set size ratio -1
set xlabel "x (mm)"
set ylabel "y (mm)"
set cblabel "-u_z (mm)"
set palette rgbformulae 22,13,-31
set cbrange [0:cbmax*1e3]
if (exists("half")) {
  lo = mirror ? -half*1e3 : 0
  set xrange [lo:half*1e3]
  set yrange [lo:half*1e3]
}
sx(k) = (k == 2 || k == 4) ? -1 : 1
sy(k) = (k == 3 || k == 4) ? -1 : 1
copies = mirror ? 4 : 1
do for [j=1:n] {
  set title word(titles, j) noenhanced
  plot for [k=1:copies] word(in, j) skip 1 using (sx(k)*$1*1e3):(sy(k)*$2*1e3):($3*1e3) with points pt 7 ps 0.7 lc palette notitle
}
unset multiplot
