# rcmsim heatmap: rcm_error_max_m [um], log colour scale
# Written by rcmsim; re-run with: gnuplot sensing_rcm_error_max.gp  (writes sensing_rcm_error_max.png and sensing_rcm_error_max.svg)
set encoding utf8
$grid << EOD
0 0 1.24113463
1 0 4.04071497
2 0 10.4005887
3 0 37.4230451
4 0 145.359084

0 1 1.44245355
1 1 4.41224333
2 1 10.8814887
3 1 34.4423961
4 1 146.597725

0 2 1.7022087
1 2 4.78654898
2 2 11.280552
3 2 34.8025543
4 2 148.505288

0 3 2.81010955
1 3 5.89981422
2 3 12.6402524
3 3 37.0268328
4 3 184.391276

0 4 4.80339385
1 4 7.79535984
2 4 14.7689842
3 4 40.8824497
4 4 148.516157

EOD
do for [fmt in "png svg"] {
  if (fmt eq "png") {
    set terminal pngcairo size 1000,800 font "DejaVu Sans,11" enhanced linewidth 1.2
    set output "sensing_rcm_error_max.png"
  } else {
    set terminal svg size 1000,800 font "DejaVu Sans,11" enhanced linewidth 1.2 background "white"
    set output "sensing_rcm_error_max.svg"
  }
  set title "rcm_error_max_m [um], log colour scale" noenhanced
  set xlabel "sensing.joint_noise_std" noenhanced
  set ylabel "sensing.command_delay" noenhanced
  set cblabel "um" noenhanced
  set xrange [-0.5:4.5]
  set yrange [-0.5:4.5]
  set xtics ("0" 0, "1e-05" 1, "3e-05" 2, "0.0001" 3, "0.0003" 4)
  set ytics ("0" 0, "1" 1, "2" 2, "5" 3, "10" 4)
  set tics out nomirror
  set palette defined (0 "#440154", 0.25 "#3b528b", 0.5 "#21918c", 0.75 "#5ec962", 1 "#fde725")
  set logscale cb
  set format cb "%.2g"
  set object 1 rectangle from graph 0, graph 0 to graph 1, graph 1 behind fc rgb "#9a9a9a" fillstyle solid noborder
  set style textbox opaque noborder
  plot $grid using 1:2:3 with image pixels notitle, \
       $grid using 1:2:(sprintf("%.3g", $3)) with labels boxed notitle
  unset object 1

  unset output
}
