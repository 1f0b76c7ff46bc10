# rcmsim heatmap: rcm_error_trocar_max_m [um], log colour scale
# Written by rcmsim; re-run with: gnuplot breathing_rcm_trocar_max.gp  (writes breathing_rcm_trocar_max.png and breathing_rcm_trocar_max.svg)
set encoding utf8
$grid << EOD
0 0 3.46965732
1 0 280.615752
2 0 368.246522
3 0 439.552059
4 0 476.558652
5 0 NaN
6 0 NaN
7 0 NaN
8 0 NaN
9 0 NaN
10 0 NaN

0 1 3.47583661
1 1 3.47400717
2 1 3.47484319
3 1 3.47044391
4 1 3.46402467
5 1 3.46164352
6 1 3.45627313
7 1 3.45224047
8 1 3.44853993
9 1 3.45080572
10 1 3.44799242

EOD
$failed << EOD
5 0
6 0
7 0
8 0
9 0
10 0
EOD
do for [fmt in "png svg"] {
  if (fmt eq "png") {
    set terminal pngcairo size 1000,800 font "DejaVu Sans,11" enhanced linewidth 1.2
    set output "breathing_rcm_trocar_max.png"
  } else {
    set terminal svg size 1000,800 font "DejaVu Sans,11" enhanced linewidth 1.2 background "white"
    set output "breathing_rcm_trocar_max.svg"
  }
  set title "rcm_error_trocar_max_m [um], log colour scale" noenhanced
  set xlabel "disturbance.trocar_motion.amplitude[2]" noenhanced
  set ylabel "control.incision_estimate" noenhanced
  set cblabel "um" noenhanced
  set xrange [-0.5:10.5]
  set yrange [-0.5:1.5]
  set xtics ("0" 0, "0.001" 1, "0.002" 2, "0.003" 3, "0.004" 4, "0.005" 5, "0.006" 6, "0.007" 7, "0.008" 8, "0.009" 9, "0.01" 10)
  set ytics ("nominal" 0, "measured" 1)
  set tics out nomirror
  set palette defined (0 "#440154", 0.25 "#3b528b", 0.5 "#21918c", 0.75 "#5ec962", 1 "#fde725")
  set logscale cb
  set format cb "%.2g"
  set object 1 rectangle from graph 0, graph 0 to graph 1, graph 1 behind fc rgb "#9a9a9a" fillstyle solid noborder
  set style textbox opaque noborder
  plot $grid using 1:2:3 with image pixels notitle, \
       $grid using 1:2:(sprintf("%.3g", $3)) with labels boxed notitle, \
       $failed using 1:2:("failed") with labels boxed notitle
  unset object 1

  unset output
}
