# plots/velocity_90.gp — Angular velocity over t at 90°
# Angular velocity relative to slerp over t at a rotation of 90 degrees (exact arithmetic).
# Data and script written by: build/bin/orientcheck report --accuracy reports/accuracy.json --conformance reports/conformance.json --bench reports/bench.json --fits reports/fits.json --out-dir reports
# Run from the report directory: gnuplot plots/velocity_90.gp  (writes plots/velocity_90.svg and plots/velocity_90.png)
set encoding utf8
do for [format in "svg png"] {
  reset
  if (format eq "svg") {
    set terminal svg size 900,700 font "sans,12" enhanced background rgb "white"
  } else {
    set terminal pngcairo size 1200,933 font "sans,11" enhanced background rgb "white"
  }
  set output "plots/velocity_90.".format
  set multiplot title "Angular velocity over t at 90°" noenhanced
  set lmargin at screen 0.1
  set rmargin at screen 0.8
  set xrange [0:1]
  set xtics 0,0.1,1
  set grid xtics ytics mxtics mytics lc rgb "#e0e0e0" lw 1, lc rgb "#f0f0f0" lw 1
  set tmargin at screen 0.92
  set bmargin at screen 0.44
  set format x ""
  set ylabel "angular velocity / slerp's"
  set key at screen 0.99,0.68 right center Left reverse font ",10" samplen 3 spacing 1.1
  plot "data/velocity_90.dat" using 1:2 with lines lc rgb "#b8860b" dt 2 lw 4 title "lerp (= nlerp)" noenhanced, \
       "data/velocity_90.dat" using 1:3 with lines lc rgb "#b8860b" dt 1 lw 2 title "nlerp" noenhanced, \
       "data/velocity_90.dat" using 1:4 with lines lc rgb "#000000" dt 1 lw 2 title "slerp" noenhanced, \
       "data/velocity_90.dat" using 1:5 with lines lc rgb "#e31a1c" dt 1 lw 2 title "blow_article" noenhanced, \
       "data/velocity_90.dat" using 1:6 with lines lc rgb "#be5a20" dt 1 lw 2 title "kapoulkine_k1" noenhanced, \
       "data/velocity_90.dat" using 1:7 with lines lc rgb "#3e884c" dt 1 lw 2 title "eberly_8" noenhanced, \
       "data/velocity_90.dat" using 1:8 with lines lc rgb "#572790" dt 1 lw 2 title "polyslerp_4" noenhanced
  set tmargin at screen 0.41
  set bmargin at screen 0.09
  set format x "%g"
  set xlabel "t"
  set ylabel "|velocity ratio − 1|"
  set logscale y
  set yrange [1e-11:0.1]
  set format y "10^{%L}"
  unset key
  plot "data/velocity_90.dat" using 1:(abs($3 - 1) > 0 ? abs($3 - 1) : 1/0) with lines lc rgb "#b8860b" dt 1 lw 1.6 notitle, \
       "data/velocity_90.dat" using 1:(abs($5 - 1) > 0 ? abs($5 - 1) : 1/0) with lines lc rgb "#e31a1c" dt 1 lw 1.6 notitle, \
       "data/velocity_90.dat" using 1:(abs($6 - 1) > 0 ? abs($6 - 1) : 1/0) with lines lc rgb "#be5a20" dt 1 lw 1.6 notitle, \
       "data/velocity_90.dat" using 1:(abs($7 - 1) > 0 ? abs($7 - 1) : 1/0) with lines lc rgb "#3e884c" dt 1 lw 1.6 notitle, \
       "data/velocity_90.dat" using 1:(abs($8 - 1) > 0 ? abs($8 - 1) : 1/0) with lines lc rgb "#572790" dt 1 lw 1.6 notitle
  unset multiplot
  unset output
}
