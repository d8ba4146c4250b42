# plots/pareto_double.gp — Speed against accuracy, double
# Speed (benchmark) against the sampled maximum angle error (rounding study) in double.
# Data from: build/bin/orientcheck-bench --benchmark_out=reports/bench.json --benchmark_out_format=json --benchmark_repetitions=3 --benchmark_enable_random_interleaving=true --benchmark_report_aggregates_only=true
# Data from: build/bin/orientcheck accuracy --methods 'all' --precision float,float+fma,double --study approximation,rounding,search,drift --samples 500000 --seed 20261213 --grid 256 --grid-t 128 --drift-steps 1000000 --json reports/accuracy.json --csv reports/accuracy.csv
# Data and script written by: build/bin/orientcheck report --accuracy reports/accuracy.json --conformance reports/conformance.json --bench reports/bench.json --fits reports/fits.json --out-dir reports
# Run from the report directory: gnuplot plots/pareto_double.gp  (writes plots/pareto_double.svg and plots/pareto_double.png)
set encoding utf8
do for [format in "svg png"] {
  reset
  if (format eq "svg") {
    set terminal svg size 900,560 font "sans,12" enhanced background rgb "white"
  } else {
    set terminal pngcairo size 1200,747 font "sans,11" enhanced background rgb "white"
  }
  set output "plots/pareto_double.".format
  set lmargin at screen 0.095
  set rmargin at screen 0.975
  set bmargin at screen 0.105
  set tmargin at screen 0.925
  set xlabel "time per interpolation (ns, fastest repetition)"
  set ylabel "max angle error against exact slerp (rad, sampled)"
  set logscale xy
  set xrange [1.80075:303.254]
  set yrange [1e-16:10]
  set xtics (1, 2, 3, 5, 10, 20, 30, 50, 100, 200, 300, 500, 1000)
  set format y "10^{%L}"
  set grid xtics ytics mxtics mytics lc rgb "#e0e0e0" lw 1, lc rgb "#f0f0f0" lw 1
  set key bottom left Left reverse font ",9" samplen 1.5 spacing 0.95 box opaque
  set title "Speed against accuracy, double" noenhanced
  set label 1 "lerp" at 2.34008,0.142229 left font ",8" tc rgb "#000000" noenhanced front
  set label 2 "eberly_1" at 3.47865,0.00670963 left font ",8" tc rgb "#000000" noenhanced front
  set label 3 "eberly_2" at 4.80014,0.00371864 left font ",8" tc rgb "#000000" noenhanced front
  set label 4 "eberly_3" at 6.03024,0.00143036 right font ",8" tc rgb "#000000" noenhanced front
  set label 5 "eberly_restricted_1" at 6.41222,0.000606478 right font ",8" tc rgb "#000000" noenhanced front
  set label 6 "eberly_4" at 7.39045,0.000221563 center font ",8" tc rgb "#000000" noenhanced front
  set label 7 "eberly_restricted_2" at 8.80949,4.34184e-05 right font ",8" tc rgb "#000000" noenhanced front
  set label 8 "eberly_restricted_3" at 9.93593,3.90362e-06 right font ",8" tc rgb "#000000" noenhanced front
  set label 9 "eberly_restricted_4" at 10.8061,3.94806e-07 right font ",8" tc rgb "#000000" noenhanced front
  set label 10 "eberly_restricted_5" at 14.1375,2.16994e-08 left font ",8" tc rgb "#000000" noenhanced front
  set label 11 "eberly_restricted_6" at 17.237,4.8978e-09 left font ",8" tc rgb "#000000" noenhanced front
  set label 12 "eberly_restricted_7" at 19.6966,5.78936e-10 left font ",8" tc rgb "#000000" noenhanced front
  set label 13 "eberly_restricted_8" at 22.037,7.02691e-11 left font ",8" tc rgb "#000000" noenhanced front
  set label 14 "eberly_restricted_9" at 22.8353,8.70744e-12 left font ",8" tc rgb "#000000" noenhanced front
  set label 15 "eberly_restricted_10" at 24.7037,1.09735e-12 left font ",8" tc rgb "#000000" noenhanced front
  set label 16 "eberly_restricted_11" at 28.4158,1.40524e-13 left font ",8" tc rgb "#000000" noenhanced front
  set label 17 "eberly_restricted_12" at 30.0457,1.85468e-14 left font ",8" tc rgb "#000000" noenhanced front
  set label 18 "glm.slerp" at 35.8514,6.39973e-16 right font ",8" tc rgb "#505050" noenhanced front
  set label 19 "slerp_textbook" at 39.9262,1.56517e-15 center font ",8" tc rgb "#000000" noenhanced front
  set label 20 "nlerp" at 4.89887,0.142229 left font ",8" tc rgb "#000000" noenhanced front
  set label 21 "blow_article" at 9.80599,0.0184203 left font ",8" tc rgb "#000000" noenhanced front
  set label 22 "kapoulkine_k1" at 11.7527,0.00109566 left font ",8" tc rgb "#000000" noenhanced front
  set label 23 "eberly_8" at 16.5347,1.76232e-05 left font ",8" tc rgb "#000000" noenhanced front
  set label 24 "polyslerp_4" at 17.4049,2.41384e-06 right font ",8" tc rgb "#000000" noenhanced front
  set label 25 "eigen.slerp" at 44.6123,6.12817e-16 left font ",8" tc rgb "#505050" noenhanced front
  set label 26 "slerp" at 91.2194,6.90529e-16 left font ",8" tc rgb "#000000" noenhanced front
  set label 27 "assimp.slerp" at 38.3346,1.79267e-07 left font ",8" tc rgb "#505050" noenhanced front
  set label 28 "osg.slerp" at 45.8182,2.85197e-09 left font ",8" tc rgb "#505050" noenhanced front
  set label 29 "bullet.slerp" at 46.8565,3.09043e-08 right font ",8" tc rgb "#505050" noenhanced front
  set label 30 "tf2.slerp" at 53.2441,4.64182e-08 left font ",8" tc rgb "#505050" noenhanced front
  set label 31 "kdl.single_axis" at 185.449,3.14145 left font ",8" tc rgb "#505050" noenhanced front
  plot "data/pareto_double.dat" index 2 using 1:2 with steps lw 1.5 dt 2 lc rgb "#d62728" title "Pareto front", \
       "" index 0 using 1:2:3 with points pt 7 ps 0.9 lc rgb variable notitle, \
       "" index 1 using 1:2 with points pt 6 ps 1.1 lw 1.5 lc rgb "#606060" title "libraries (per-call rows)", \
       keyentry with points pt 7 ps 0.9 lc rgb "#b8860b" title "lerp, nlerp" noenhanced, \
       keyentry with points pt 7 ps 0.9 lc rgb "#000000" title "slerp, slerp_textbook" noenhanced, \
       keyentry with points pt 7 ps 0.9 lc rgb "#e31a1c" title "Blow" noenhanced, \
       keyentry with points pt 7 ps 0.9 lc rgb "#be5a20" title "Kapoulkine K0-K2" noenhanced, \
       keyentry with points pt 7 ps 0.9 lc rgb "#6f4da3" title "polyslerp 1-5" noenhanced, \
       keyentry with points pt 7 ps 0.9 lc rgb "#3e884c" title "Eberly 2011" noenhanced, \
       keyentry with points pt 7 ps 0.9 lc rgb "#3d73a4" title "Eberly 2023 revised" noenhanced, \
       keyentry with points pt 7 ps 0.9 lc rgb "#a83988" title "Eberly restricted" noenhanced, \
       keyentry with points pt 7 ps 0.9 lc rgb "#969696" title "slide46_literal" noenhanced
  unset output
}
