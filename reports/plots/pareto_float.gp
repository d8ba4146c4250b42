# plots/pareto_float.gp — Speed against accuracy, float
# Speed (benchmark) against the sampled maximum angle error (rounding study) in float.
# Data from: build/bin/orientcheck-bench --benchmark_out=reports/bench.json --benchmark_out_format=json --benchmark_repetitions=3 --benchmark_enable_random_interleaving=true --benchmark_report_aggregates_only=true
# Data from: build/bin/orientcheck accuracy --methods 'all' --precision float,float+fma,double --study approximation,rounding,search,drift --samples 500000 --seed 20261213 --grid 256 --grid-t 128 --drift-steps 1000000 --json reports/accuracy.json --csv reports/accuracy.csv
# Data and script written by: build/bin/orientcheck report --accuracy reports/accuracy.json --conformance reports/conformance.json --bench reports/bench.json --fits reports/fits.json --out-dir reports
# Run from the report directory: gnuplot plots/pareto_float.gp  (writes plots/pareto_float.svg and plots/pareto_float.png)
set encoding utf8
do for [format in "svg png"] {
  reset
  if (format eq "svg") {
    set terminal svg size 900,560 font "sans,12" enhanced background rgb "white"
  } else {
    set terminal pngcairo size 1200,747 font "sans,11" enhanced background rgb "white"
  }
  set output "plots/pareto_float.".format
  set lmargin at screen 0.095
  set rmargin at screen 0.975
  set bmargin at screen 0.105
  set tmargin at screen 0.925
  set xlabel "time per interpolation (ns, fastest repetition)"
  set ylabel "max angle error against exact slerp (rad, sampled)"
  set logscale xy
  set xrange [1.72873:115.819]
  set yrange [1e-07:10]
  set xtics (1, 2, 3, 5, 10, 20, 30, 50, 100, 200, 300, 500, 1000)
  set format y "10^{%L}"
  set grid xtics ytics mxtics mytics lc rgb "#e0e0e0" lw 1, lc rgb "#f0f0f0" lw 1
  set key bottom left Left reverse font ",9" samplen 1.5 spacing 0.95 box opaque
  set title "Speed against accuracy, float" noenhanced
  set label 1 "lerp" at 2.23086,0.142229 left font ",8" tc rgb "#000000" noenhanced front
  set label 2 "eberly_1" at 2.9829,0.01327 left font ",8" tc rgb "#000000" noenhanced front
  set label 3 "eberly_revised_2" at 4.22096,0.00541507 left font ",8" tc rgb "#000000" noenhanced front
  set label 4 "eberly_2" at 4.2221,0.0026978 left font ",8" tc rgb "#000000" noenhanced front
  set label 5 "eberly_3" at 5.52265,0.00103771 left font ",8" tc rgb "#000000" noenhanced front
  set label 6 "eberly_4" at 7.38345,0.000410558 left font ",8" tc rgb "#000000" noenhanced front
  set label 7 "eberly_restricted_2" at 9.32541,6.00667e-05 left font ",8" tc rgb "#000000" noenhanced front
  set label 8 "eberly_restricted_3" at 9.96556,4.08086e-06 right font ",8" tc rgb "#000000" noenhanced front
  set label 9 "eberly_restricted_4" at 11.7613,6.16852e-07 left font ",8" tc rgb "#000000" noenhanced front
  set label 10 "eberly_restricted_5" at 13.5264,2.70359e-07 right font ",8" tc rgb "#000000" noenhanced front
  set label 11 "eberly_restricted_6" at 15.3236,4.04297e-07 center font ",8" tc rgb "#000000" noenhanced front
  set label 12 "nlerp" at 4.3773,0.142229 left font ",8" tc rgb "#000000" noenhanced front
  set label 13 "blow_article" at 9.62389,0.0184204 left font ",8" tc rgb "#000000" noenhanced front
  set label 14 "kapoulkine_k1" at 11.9048,0.00109572 left font ",8" tc rgb "#000000" noenhanced front
  set label 15 "eberly_8" at 16.1885,1.77809e-05 left font ",8" tc rgb "#000000" noenhanced front
  set label 16 "polyslerp_4" at 17.5695,1.94202e-06 right font ",8" tc rgb "#000000" noenhanced front
  set label 17 "slerp_textbook" at 27.0498,5.8672e-07 left font ",8" tc rgb "#000000" noenhanced front
  set label 18 "eigen.slerp" at 27.6255,1.50002e-07 left font ",8" tc rgb "#505050" noenhanced front
  set label 19 "glm.slerp" at 34.3317,3.01964e-07 left font ",8" tc rgb "#505050" noenhanced front
  set label 20 "slerp" at 70.3339,4.93785e-07 left font ",8" tc rgb "#000000" noenhanced front
  set label 21 "cglm.nlerp" at 8.4352,0.142229 left font ",8" tc rgb "#505050" noenhanced front
  set label 22 "ogre.nlerp_shortest" at 15.9328,0.142229 left font ",8" tc rgb "#505050" noenhanced front
  set label 23 "cglm.slerp" at 22.3766,2.29791 left font ",8" tc rgb "#505050" noenhanced front
  set label 24 "assimp.slerp" at 22.2188,1.50002e-07 right font ",8" tc rgb "#505050" noenhanced front
  set label 25 "bullet.slerp" at 33.8537,0.00137135 left font ",8" tc rgb "#505050" noenhanced front
  set label 26 "ogre.slerp_shortest" at 47.4312,2.91244e-06 left font ",8" tc rgb "#505050" noenhanced front
  plot "data/pareto_float.dat" index 2 using 1:2 with steps lw 1.5 dt 2 lc rgb "#d62728" title "Pareto front", \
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
