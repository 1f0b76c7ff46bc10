# rcmsim heatmap: rcm_error_trocar_max_m [um]
# Written by rcmsim; re-run with: gnuplot issue27_rcm_trocar_sharp_x30_noise.gp  (writes issue27_rcm_trocar_sharp_x30_noise.png and issue27_rcm_trocar_sharp_x30_noise.svg)
set encoding utf8
$grid << EOD
0 0 13.7820858
1 0 14.3380365
2 0 14.381953
3 0 14.5042554

0 1 14.340146
1 1 13.924988
2 1 15.5207021
3 1 15.5947702

0 2 14.4090693
1 2 14.7025995
2 2 14.2243651
3 2 13.9142415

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
