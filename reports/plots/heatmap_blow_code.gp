# plots/heatmap_blow_code.gp — blow_code: exact-arithmetic angle error
# The exact-arithmetic angle error of blow_code against slerp over (rotation angle, t).
# Data and script written by: build/bin/orientcheck report --accuracy reports/accuracy.json --conformance reports/conformance.json --bench reports/bench.json --fits reports/fits.json --out-dir reports
# Run from the report directory: gnuplot plots/heatmap_blow_code.gp  (writes plots/heatmap_blow_code.svg and plots/heatmap_blow_code.png)
set encoding utf8
do for [format in "svg png"] {
  reset
  if (format eq "svg") {
    set terminal svg size 900,560 font "sans,12" enhanced background rgb "white"
  } else {
    set terminal pngcairo size 1200,747 font "sans,11" enhanced background rgb "white"
  }
  set output "plots/heatmap_blow_code.".format
  set xlabel "rotation angle between the keys (°)"
  set ylabel "t"
  set xrange [0:180]
  set yrange [-0.0125:1.0125]
  set xtics 0,30,180
  set ytics 0,0.1,1
  set logscale cb
  set cbrange [1e-09:0.1]
  set format cb "10^{%L}"
  set cblabel "angle error (rad)"
  set palette defined (0 "#440154", 1 "#3b528b", 2 "#21918c", 3 "#5ec962", 4 "#fde725")
  set tics out
  unset key
  set title "blow_code: exact-arithmetic angle error" noenhanced
  lo = 1e-09
  plot "data/heatmap_blow_code.dat" index 0 using 1:2:($3 > lo ? $3 : lo) with image, \
       "" index 1 using 1:2 with points pt 7 ps 2.2 lc rgb "white", \
       "" index 1 using 1:2 with points pt 2 ps 1.8 lw 2.5 lc rgb "black"
  unset output
}
