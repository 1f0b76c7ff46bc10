# rcmsim heatmap: trocar_force_max_n [N]
# Written by rcmsim; re-run with: gnuplot breathing_force_max.gp  (writes breathing_force_max.png and breathing_force_max.svg)
set encoding utf8
$grid << EOD
0 0 0.0594575536
1 0 0.244129724
2 0 0.465257859
3 0 0.746619431
4 0 1.05706784
5 0 NaN
6 0 NaN
7 0 NaN
8 0 NaN
9 0 NaN
10 0 NaN

0 1 0.060408133
1 1 0.0641338093
2 1 0.0618411317
3 1 0.0604736672
4 1 0.0618376541
5 1 0.0600161706
6 1 0.0597405457
7 1 0.0611968833
8 1 0.0614479309
9 1 0.0594663604
10 1 0.0640741246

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
    set output "breathing_force_max.png"
  } else {
    set terminal svg size 1000,800 font "DejaVu Sans,11" enhanced linewidth 1.2 background "white"
    set output "breathing_force_max.svg"
  }
  set title "trocar_force_max_n [N]" noenhanced
  set xlabel "disturbance.trocar_motion.amplitude[2]" noenhanced
  set ylabel "control.incision_estimate" noenhanced
  set cblabel "N" noenhanced
  set xrange [-0.5:10.5]
  set yrange [-0.5:1.5]
  set xtics ("0" 0, "0.001" 1, "0.002" 2, "0.003" 3, "0.004" 4, "0.005" 5, "0.006" 6, "0.007" 7, "0.008" 8, "0.009" 9, "0.01" 10)
  set ytics ("nominal" 0, "measured" 1)
  set tics out nomirror
  set palette defined (0 "#440154", 0.25 "#3b528b", 0.5 "#21918c", 0.75 "#5ec962", 1 "#fde725")
  unset logscale cb
  set object 1 rectangle from graph 0, graph 0 to graph 1, graph 1 behind fc rgb "#9a9a9a" fillstyle solid noborder
  set style textbox opaque noborder
  plot $grid using 1:2:3 with image pixels notitle, \
       $grid using 1:2:(sprintf("%.3g", $3)) with labels boxed notitle, \
       $failed using 1:2:("failed") with labels boxed notitle
  unset object 1

  unset output
}
