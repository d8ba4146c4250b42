# plots/histogram_double.gp — Rounding error distribution, double
# Angle-error histograms of the rounding study in double (sampled).
# Data from: build/bin/orientcheck accuracy --methods 'all' --precision float,float+fma,double --study approximation,rounding,search,drift --samples 500000 --seed 20261213 --grid 256 --grid-t 128 --drift-steps 1000000 --json reports/accuracy.json --csv reports/accuracy.csv
# Data and script written by: build/bin/orientcheck report --accuracy reports/accuracy.json --conformance reports/conformance.json --bench reports/bench.json --fits reports/fits.json --out-dir reports
# Run from the report directory: gnuplot plots/histogram_double.gp  (writes plots/histogram_double.svg and plots/histogram_double.png)
set encoding utf8
do for [format in "svg png"] {
  reset
  if (format eq "svg") {
    set terminal svg size 900,560 font "sans,12" enhanced background rgb "white"
  } else {
    set terminal pngcairo size 1200,747 font "sans,11" enhanced background rgb "white"
  }
  set output "plots/histogram_double.".format
  set xlabel "angle error against exact slerp (rad)"
  set ylabel "fraction of the samples per 1/5 decade"
  set logscale xy
  set xrange [1e-20:1]
  set yrange [6e-07:1]
  set format x "10^{%L}"
  set format y "10^{%L}"
  set grid xtics ytics mxtics mytics lc rgb "#e0e0e0" lw 1, lc rgb "#f0f0f0" lw 1
  set key outside right top Left reverse font ",10" samplen 2.5
  set title "Rounding error distribution, double" noenhanced
  plot "data/histogram_double.dat" index 0 using 1:2 with lines lc rgb "#000000" dt 1 lw 2 title "slerp" noenhanced, \
       "data/histogram_double.dat" index 1 using 1:2 with lines lc rgb "#737373" dt 2 lw 2 title "slerp_textbook" noenhanced, \
       "data/histogram_double.dat" index 2 using 1:2 with lines lc rgb "#b8860b" dt 1 lw 2 title "nlerp" noenhanced, \
       "data/histogram_double.dat" index 3 using 1:2 with lines lc rgb "#be5a20" dt 1 lw 2 title "kapoulkine_k1" noenhanced, \
       "data/histogram_double.dat" index 4 using 1:2 with lines lc rgb "#3e884c" dt 1 lw 2 title "eberly_8" noenhanced, \
       "data/histogram_double.dat" index 5 using 1:2 with lines lc rgb "#572790" dt 1 lw 2 title "polyslerp_4" noenhanced, \
       "data/histogram_double.dat" index 6 using 1:2 with lines lc rgb "#17becf" dt 1 lw 2 title "eigen.slerp" noenhanced, \
       "data/histogram_double.dat" index 7 using 1:2 with lines lc rgb "#ff1493" dt 2 lw 2 title "glm.slerp" noenhanced
  unset output
}
