# rcmsim heatmap: rcm_error_trocar_max_m [um]
# Written by rcmsim; re-run with: gnuplot issue27_rcm_trocar_sharp_x30_noise.gp  (writes issue27_rcm_trocar_sharp_x30_noise.png and issue27_rcm_trocar_sharp_x30_noise.svg)
set encoding utf8
$grid << EOD
0 0 17.9893521
1 0 18.9197796
2 0 18.8726822
3 0 18.6436571

0 1 18.9866038
1 1 17.9481406
2 1 19.2867492
3 1 19.8160765

0 2 18.8846824
1 2 19.1585934
2 2 19.0202464
3 2 18.7190097

EOD
do for [fmt in "png svg"] {
  if (fmt eq "png") {
    set terminal pngcairo size 1000,800 font "DejaVu Sans,11" enhanced linewidth 1.2
    set output "issue27_rcm_trocar_sharp_x30_noise.png"
  } else {
    set terminal svg size 1000,800 font "DejaVu Sans,11" enhanced linewidth 1.2 background "white"
    set output "issue27_rcm_trocar_sharp_x30_noise.svg"
  }
  set title "rcm_error_trocar_max_m [um]" noenhanced
  set xlabel "disturbance.trocar_motion.amplitude[2]" noenhanced
  set ylabel "disturbance.trocar_motion.frequency" noenhanced
  set cblabel "um" noenhanced
  set xrange [-0.5:3.5]
  set yrange [-0.5:2.5]
  set xtics ("0" 0, "0.002" 1, "0.004" 2, "0.006" 3)
  set ytics ("0.1" 0, "0.25" 1, "0.5" 2)
  set tics out nomirror
  set palette defined (0 "#440154", 0.25 "#3b528b", 0.5 "#21918c", 0.75 "#5ec962", 1 "#fde725")
  unset logscale cb
  set object 1 rectangle from graph 0, graph 0 to graph 1, graph 1 behind fc rgb "#9a9a9a" fillstyle solid noborder
  set style textbox opaque noborder
  plot $grid using 1:2:3 with image pixels notitle, \
       $grid using 1:2:(sprintf("%.3g", $3)) with labels boxed notitle
  unset object 1

  unset output
}
