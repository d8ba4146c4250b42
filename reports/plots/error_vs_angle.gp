# plots/error_vs_angle.gp — Approximation error against rotation angle
# Max over t of each method's exact-arithmetic angle error against slerp, per rotation angle.
# Data from: rounding floors from build/bin/orientcheck accuracy --methods 'all' --precision float,float+fma,double --study approximation,rounding,search,drift --samples 500000 --seed 20261213 --grid 256 --grid-t 128 --drift-steps 1000000 --json reports/accuracy.json --csv reports/accuracy.csv
# Data and script written by: build/bin/orientcheck report --accuracy reports/accuracy.json --conformance reports/conformance.json --bench reports/bench.json --fits reports/fits.json --out-dir reports
# Run from the report directory: gnuplot plots/error_vs_angle.gp  (writes plots/error_vs_angle.svg and plots/error_vs_angle.png)
set encoding utf8
do for [format in "svg png"] {
  reset
  if (format eq "svg") {
    set terminal svg size 900,560 font "sans,12" enhanced background rgb "white"
  } else {
    set terminal pngcairo size 1200,747 font "sans,11" enhanced background rgb "white"
  }
  set output "plots/error_vs_angle.".format
  set xlabel "rotation angle between the keys (°)"
  set xrange [0:180]
  set xtics 0,30,180
  set mxtics 3
  set ylabel "max over t of the angle error (rad)"
  set logscale y
  set yrange [1e-17:1]
  set format y "10^{%L}"
  set grid xtics ytics mxtics mytics lc rgb "#e0e0e0" lw 1, lc rgb "#f0f0f0" lw 1
  set key outside right top vertical Left reverse font ",10" samplen 2.5 spacing 1.05
  set title "Approximation error against rotation angle" noenhanced
  set style textbox opaque noborder margins 1,1
  set arrow from graph 0, first 0.000174533 to graph 1, first 0.000174533 nohead dt 2 lw 1 lc rgb "#808080" back
  set label "0.01° = 1.75e-04 rad" at graph 0.008, first 0.000174533 left offset 0,0.6 font ",9" tc rgb "#505050" boxed front noenhanced
  set arrow from graph 0, first 0.00174533 to graph 1, first 0.00174533 nohead dt 2 lw 1 lc rgb "#808080" back
  set label "0.1° = 0.00175 rad" at graph 0.008, first 0.00174533 left offset 0,0.6 font ",9" tc rgb "#505050" boxed front noenhanced
  set arrow from graph 0, first 0.0174533 to graph 1, first 0.0174533 nohead dt 2 lw 1 lc rgb "#808080" back
  set label "1° = 0.0175 rad" at graph 0.008, first 0.0174533 left offset 0,0.6 font ",9" tc rgb "#505050" boxed front noenhanced
  set arrow from graph 0, first 4.93785e-07 to graph 1, first 4.93785e-07 nohead dt 3 lw 2 lc rgb "#303030" back
  set label "float rounding floor (slerp, sampled) (4.94e-07 rad)" at graph 0.992, first 4.93785e-07 right offset 0,0.65 font ",9" tc rgb "#303030" boxed front noenhanced
  set arrow from graph 0, first 6.90529e-16 to graph 1, first 6.90529e-16 nohead dt 5 lw 2 lc rgb "#303030" back
  set label "double rounding floor (slerp, sampled) (6.91e-16 rad)" at graph 0.992, first 6.90529e-16 right offset 0,0.65 font ",9" tc rgb "#303030" boxed front noenhanced
  plot "data/error_vs_angle.dat" using 1:2 with lines lc rgb "#b8860b" dt 1 lw 2 title "nlerp" noenhanced, \
       "data/error_vs_angle.dat" using 1:3 with lines lc rgb "#e31a1c" dt 1 lw 2 title "blow_article" noenhanced, \
       "data/error_vs_angle.dat" using 1:4 with lines lc rgb "#a50f15" dt 2 lw 2 title "blow_code" noenhanced, \
       "data/error_vs_angle.dat" using 1:5 with lines lc rgb "#fd8d3c" dt 1 lw 2 title "kapoulkine_k0" noenhanced, \
       "data/error_vs_angle.dat" using 1:6 with lines lc rgb "#be5a20" dt 1 lw 2 title "kapoulkine_k1" noenhanced, \
       "data/error_vs_angle.dat" using 1:7 with lines lc rgb "#7f2704" dt 1 lw 2 title "kapoulkine_k2" noenhanced, \
       "data/error_vs_angle.dat" using 1:8 with lines lc rgb "#6cbb70" dt 1 lw 2 title "eberly_2" noenhanced, \
       "data/error_vs_angle.dat" using 1:9 with lines lc rgb "#5daa64" dt 1 lw 2 title "eberly_4" noenhanced, \
       "data/error_vs_angle.dat" using 1:10 with lines lc rgb "#3e884c" dt 1 lw 2 title "eberly_8" noenhanced, \
       "data/error_vs_angle.dat" using 1:11 with lines lc rgb "#c84c92" dt 1 lw 2 title "eberly_restricted_4" noenhanced, \
       "data/error_vs_angle.dat" using 1:12 with lines lc rgb "#9e9ac8" dt 1 lw 2 title "polyslerp_1" noenhanced, \
       "data/error_vs_angle.dat" using 1:13 with lines lc rgb "#8674b5" dt 1 lw 2 title "polyslerp_2" noenhanced, \
       "data/error_vs_angle.dat" using 1:14 with lines lc rgb "#6f4da3" dt 1 lw 2 title "polyslerp_3" noenhanced, \
       "data/error_vs_angle.dat" using 1:15 with lines lc rgb "#572790" dt 1 lw 2 title "polyslerp_4" noenhanced, \
       "data/error_vs_angle.dat" using 1:16 with lines lc rgb "#3f007d" dt 1 lw 2 title "polyslerp_5" noenhanced
  unset output
}
