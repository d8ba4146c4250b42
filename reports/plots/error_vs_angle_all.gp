# plots/error_vs_angle_all.gp — Approximation error against rotation angle: every method
# Max over t of every approximation's exact-arithmetic angle error against slerp, per rotation angle.
# Data from: rounding floors from build/bin/orientcheck accuracy --methods 'all' --precision float,float+fma,double --study approximation,rounding,search,drift --samples 500000 --seed 20261213 --grid 256 --grid-t 128 --drift-steps 1000000 --json reports/accuracy.json --csv reports/accuracy.csv
# Data and script written by: build/bin/orientcheck report --accuracy reports/accuracy.json --conformance reports/conformance.json --bench reports/bench.json --fits reports/fits.json --out-dir reports
# Run from the report directory: gnuplot plots/error_vs_angle_all.gp  (writes plots/error_vs_angle_all.svg and plots/error_vs_angle_all.png)
set encoding utf8
do for [format in "svg png"] {
  reset
  if (format eq "svg") {
    set terminal svg size 1000,900 font "sans,12" enhanced background rgb "white"
  } else {
    set terminal pngcairo size 1333,1200 font "sans,11" enhanced background rgb "white"
  }
  set output "plots/error_vs_angle_all.".format
  set xlabel "rotation angle between the keys (°)"
  set xrange [0:180]
  set xtics 0,30,180
  set mxtics 3
  set ylabel "max over t of the angle error (rad)"
  set logscale y
  set yrange [1e-17:10]
  set format y "10^{%L}"
  set grid xtics ytics mxtics mytics lc rgb "#e0e0e0" lw 1, lc rgb "#f0f0f0" lw 1
  set lmargin at screen 0.08
  set rmargin at screen 0.97
  set tmargin at screen 0.95
  set bmargin at screen 0.27
  set key at screen 0.5,0.005 center bottom vertical Left reverse maxrows 16 font ",9" samplen 2 spacing 0.9
  set title "Approximation error against rotation angle: every method" noenhanced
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
  plot "data/error_vs_angle_all.dat" using 1:2 with lines lc rgb "#b8860b" dt 2 lw 1.2 title "lerp" noenhanced, \
       "data/error_vs_angle_all.dat" using 1:3 with lines lc rgb "#b8860b" dt 1 lw 1.2 title "nlerp" noenhanced, \
       "data/error_vs_angle_all.dat" using 1:4 with lines lc rgb "#e31a1c" dt 1 lw 1.2 title "blow_article" noenhanced, \
       "data/error_vs_angle_all.dat" using 1:5 with lines lc rgb "#a50f15" dt 2 lw 1.2 title "blow_code" noenhanced, \
       "data/error_vs_angle_all.dat" using 1:6 with lines lc rgb "#fd8d3c" dt 1 lw 1.2 title "kapoulkine_k0" noenhanced, \
       "data/error_vs_angle_all.dat" using 1:7 with lines lc rgb "#be5a20" dt 1 lw 1.2 title "kapoulkine_k1" noenhanced, \
       "data/error_vs_angle_all.dat" using 1:8 with lines lc rgb "#7f2704" dt 1 lw 1.2 title "kapoulkine_k2" noenhanced, \
       "data/error_vs_angle_all.dat" using 1:9 with lines lc rgb "#fd8d3c" dt 2 lw 1.2 title "kapoulkine_k0_notebook" noenhanced, \
       "data/error_vs_angle_all.dat" using 1:10 with lines lc rgb "#be5a20" dt 2 lw 1.2 title "kapoulkine_k1_notebook" noenhanced, \
       "data/error_vs_angle_all.dat" using 1:11 with lines lc rgb "#7f2704" dt 2 lw 1.2 title "kapoulkine_k2_notebook" noenhanced, \
       "data/error_vs_angle_all.dat" using 1:12 with lines lc rgb "#9e9ac8" dt 1 lw 1.2 title "polyslerp_1" noenhanced, \
       "data/error_vs_angle_all.dat" using 1:13 with lines lc rgb "#8674b5" dt 1 lw 1.2 title "polyslerp_2" noenhanced, \
       "data/error_vs_angle_all.dat" using 1:14 with lines lc rgb "#6f4da3" dt 1 lw 1.2 title "polyslerp_3" noenhanced, \
       "data/error_vs_angle_all.dat" using 1:15 with lines lc rgb "#572790" dt 1 lw 1.2 title "polyslerp_4" noenhanced, \
       "data/error_vs_angle_all.dat" using 1:16 with lines lc rgb "#3f007d" dt 1 lw 1.2 title "polyslerp_5" noenhanced, \
       "data/error_vs_angle_all.dat" using 1:17 with lines lc rgb "#969696" dt 4 lw 1.2 title "slide46_literal" noenhanced, \
       "data/error_vs_angle_all.dat" using 1:18 with lines lc rgb "#74c476" dt 1 lw 1.2 title "eberly_1" noenhanced, \
       "data/error_vs_angle_all.dat" using 1:19 with lines lc rgb "#6cbb70" dt 1 lw 1.2 title "eberly_2" noenhanced, \
       "data/error_vs_angle_all.dat" using 1:20 with lines lc rgb "#65b36a" dt 1 lw 1.2 title "eberly_3" noenhanced, \
       "data/error_vs_angle_all.dat" using 1:21 with lines lc rgb "#5daa64" dt 1 lw 1.2 title "eberly_4" noenhanced, \
       "data/error_vs_angle_all.dat" using 1:22 with lines lc rgb "#55a25e" dt 1 lw 1.2 title "eberly_5" noenhanced, \
       "data/error_vs_angle_all.dat" using 1:23 with lines lc rgb "#4d9958" dt 1 lw 1.2 title "eberly_6" noenhanced, \
       "data/error_vs_angle_all.dat" using 1:24 with lines lc rgb "#469152" dt 1 lw 1.2 title "eberly_7" noenhanced, \
       "data/error_vs_angle_all.dat" using 1:25 with lines lc rgb "#3e884c" dt 1 lw 1.2 title "eberly_8" noenhanced, \
       "data/error_vs_angle_all.dat" using 1:26 with lines lc rgb "#368045" dt 1 lw 1.2 title "eberly_9" noenhanced, \
       "data/error_vs_angle_all.dat" using 1:27 with lines lc rgb "#2e773f" dt 1 lw 1.2 title "eberly_10" noenhanced, \
       "data/error_vs_angle_all.dat" using 1:28 with lines lc rgb "#276f39" dt 1 lw 1.2 title "eberly_11" noenhanced, \
       "data/error_vs_angle_all.dat" using 1:29 with lines lc rgb "#1f6633" dt 1 lw 1.2 title "eberly_12" noenhanced, \
       "data/error_vs_angle_all.dat" using 1:30 with lines lc rgb "#175e2d" dt 1 lw 1.2 title "eberly_13" noenhanced, \
       "data/error_vs_angle_all.dat" using 1:31 with lines lc rgb "#0f5527" dt 1 lw 1.2 title "eberly_14" noenhanced, \
       "data/error_vs_angle_all.dat" using 1:32 with lines lc rgb "#084d21" dt 1 lw 1.2 title "eberly_15" noenhanced, \
       "data/error_vs_angle_all.dat" using 1:33 with lines lc rgb "#00441b" dt 1 lw 1.2 title "eberly_16" noenhanced, \
       "data/error_vs_angle_all.dat" using 1:34 with lines lc rgb "#6baed6" dt 1 lw 1.2 title "eberly_revised_1" noenhanced, \
       "data/error_vs_angle_all.dat" using 1:35 with lines lc rgb "#64a6cf" dt 1 lw 1.2 title "eberly_revised_2" noenhanced, \
       "data/error_vs_angle_all.dat" using 1:36 with lines lc rgb "#5e9dc8" dt 1 lw 1.2 title "eberly_revised_3" noenhanced, \
       "data/error_vs_angle_all.dat" using 1:37 with lines lc rgb "#5795c1" dt 1 lw 1.2 title "eberly_revised_4" noenhanced, \
       "data/error_vs_angle_all.dat" using 1:38 with lines lc rgb "#518cb9" dt 1 lw 1.2 title "eberly_revised_5" noenhanced, \
       "data/error_vs_angle_all.dat" using 1:39 with lines lc rgb "#4a84b2" dt 1 lw 1.2 title "eberly_revised_6" noenhanced, \
       "data/error_vs_angle_all.dat" using 1:40 with lines lc rgb "#437cab" dt 1 lw 1.2 title "eberly_revised_7" noenhanced, \
       "data/error_vs_angle_all.dat" using 1:41 with lines lc rgb "#3d73a4" dt 1 lw 1.2 title "eberly_revised_8" noenhanced, \
       "data/error_vs_angle_all.dat" using 1:42 with lines lc rgb "#366b9d" dt 1 lw 1.2 title "eberly_revised_9" noenhanced, \
       "data/error_vs_angle_all.dat" using 1:43 with lines lc rgb "#306296" dt 1 lw 1.2 title "eberly_revised_10" noenhanced, \
       "data/error_vs_angle_all.dat" using 1:44 with lines lc rgb "#295a8f" dt 1 lw 1.2 title "eberly_revised_11" noenhanced, \
       "data/error_vs_angle_all.dat" using 1:45 with lines lc rgb "#225288" dt 1 lw 1.2 title "eberly_revised_12" noenhanced, \
       "data/error_vs_angle_all.dat" using 1:46 with lines lc rgb "#1c4980" dt 1 lw 1.2 title "eberly_revised_13" noenhanced, \
       "data/error_vs_angle_all.dat" using 1:47 with lines lc rgb "#154179" dt 1 lw 1.2 title "eberly_revised_14" noenhanced, \
       "data/error_vs_angle_all.dat" using 1:48 with lines lc rgb "#0f3872" dt 1 lw 1.2 title "eberly_revised_15" noenhanced, \
       "data/error_vs_angle_all.dat" using 1:49 with lines lc rgb "#08306b" dt 1 lw 1.2 title "eberly_revised_16" noenhanced, \
       "data/error_vs_angle_all.dat" using 1:50 with lines lc rgb "#f768a1" dt 1 lw 1.2 title "eberly_restricted_1" noenhanced, \
       "data/error_vs_angle_all.dat" using 1:51 with lines lc rgb "#e75f9c" dt 1 lw 1.2 title "eberly_restricted_2" noenhanced, \
       "data/error_vs_angle_all.dat" using 1:52 with lines lc rgb "#d75597" dt 1 lw 1.2 title "eberly_restricted_3" noenhanced, \
       "data/error_vs_angle_all.dat" using 1:53 with lines lc rgb "#c84c92" dt 1 lw 1.2 title "eberly_restricted_4" noenhanced, \
       "data/error_vs_angle_all.dat" using 1:54 with lines lc rgb "#b8428d" dt 1 lw 1.2 title "eberly_restricted_5" noenhanced, \
       "data/error_vs_angle_all.dat" using 1:55 with lines lc rgb "#a83988" dt 1 lw 1.2 title "eberly_restricted_6" noenhanced, \
       "data/error_vs_angle_all.dat" using 1:56 with lines lc rgb "#982f83" dt 1 lw 1.2 title "eberly_restricted_7" noenhanced, \
       "data/error_vs_angle_all.dat" using 1:57 with lines lc rgb "#88267e" dt 1 lw 1.2 title "eberly_restricted_8" noenhanced, \
       "data/error_vs_angle_all.dat" using 1:58 with lines lc rgb "#781c79" dt 1 lw 1.2 title "eberly_restricted_9" noenhanced, \
       "data/error_vs_angle_all.dat" using 1:59 with lines lc rgb "#691374" dt 1 lw 1.2 title "eberly_restricted_10" noenhanced, \
       "data/error_vs_angle_all.dat" using 1:60 with lines lc rgb "#59096f" dt 1 lw 1.2 title "eberly_restricted_11" noenhanced, \
       "data/error_vs_angle_all.dat" using 1:61 with lines lc rgb "#49006a" dt 1 lw 1.2 title "eberly_restricted_12" noenhanced, \
       keyentry title " ", \
       keyentry title " ", \
       keyentry title " ", \
       keyentry title " "
  unset output
}
