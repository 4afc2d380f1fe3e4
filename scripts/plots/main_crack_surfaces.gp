# Fig. 14: the main-crack surfaces, each crack face a triangle coloured by its width d (Eq. 21),
# rendered without a display (pngcairo). Input: cdem-patches files (one per panel).
#   gnuplot -e "in='plain/patches.dat frc1/patches.dat'; out='fig14.png'; titles='plain 1%FRC'" main_crack_surfaces.gp
# optional: cbmax (top of the colour scale, m; default 1e-4 = d_m of Sec. 4.4: wider faces take
# the top colour), view_rot_x, view_rot_z (deg), size (panel width in pixels).
if (!exists("in") || !exists("out")) { print "main_crack_surfaces.gp: set in='patches.dat ...' and out='fig14.png'"; exit status 2 }
if (!exists("titles")) titles = in
if (!exists("cbmax")) cbmax = 1e-4
if (!exists("view_rot_x")) view_rot_x = 70
if (!exists("view_rot_z")) view_rot_z = 225
if (!exists("size")) size = 600
n = words(in)
set terminal pngcairo size n*size+80,size+60 enhanced font "sans,10"
set output out
set multiplot layout 1,n
set view view_rot_x, view_rot_z
set view equal xyz
set view ,,0.8
set xyplane at 0
set xlabel "x (mm)"
set ylabel "y (mm)"
set zlabel "z (mm)" rotate
set pm3d depthorder border lc rgb "#40000000" lw 0.3
set palette rgbformulae 33,13,10
set cbrange [0:cbmax*1e3]
set cblabel "crack width d (mm)" offset 1.5,0
set format cb "%.3f"
unset key
do for [j=1:n] {
  set title word(titles, j) noenhanced
  splot word(in, j) using ($1*1e3):($2*1e3):($3*1e3):($4*1e3 > cbmax*1e3 ? cbmax*1e3 : $4*1e3) with pm3d notitle
}
unset multiplot
