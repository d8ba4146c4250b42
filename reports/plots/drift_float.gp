# plots/drift_float.gp — Drift under repeated composition, float
# The drift study in float: angle error and norm / orthogonality error after N steps.
# Data from: build/bin/orientcheck accuracy --methods 'all' --precision float,float+fma,double --study approximation,rounding,search,drift --samples 500000 --seed 20261213 --grid 256 --grid-t 128 --drift-steps 1000000 --json reports/accuracy.json --csv reports/accuracy.csv
# Data and script written by: build/bin/orientcheck report --accuracy reports/accuracy.json --conformance reports/conformance.json --bench reports/bench.json --fits reports/fits.json --out-dir reports
# Run from the report directory: gnuplot plots/drift_float.gp  (writes plots/drift_float.svg and plots/drift_float.png)
set encoding utf8
do for [format in "svg png"] {
  reset
  if (format eq "svg") {
    set terminal svg size 900,700 font "sans,12" enhanced background rgb "white"
  } else {
    set terminal pngcairo size 1200,933 font "sans,11" enhanced background rgb "white"
  }
  set output "plots/drift_float.".format
  set multiplot layout 2,2 title "Drift under repeated composition, float" noenhanced margins 0.09,0.77,0.085,0.9 spacing 0.085,0.1
  set logscale xy
  set format x "10^{%L}"
  set format y "10^{%L}"
  set grid xtics ytics lc rgb "#e0e0e0" lw 1
  set mxtics 10
  set title "same rotation 0.01 rad about (1, 2, 3)" font ",10" noenhanced
  set ylabel "angle error (rad)"
  set xlabel ""
  set yrange [1e-10:0.01]
  set key at screen 0.99,0.5 right center Left reverse font ",10" samplen 3.5 spacing 1.15 title "renormalized"
  plot "data/drift_float.dat" index 0 using 1:($4 > 0 ? $4 : 1/0) with linespoints lc rgb "#1f4e9a" dt 1 lw 2.2 pt 7 ps 0.55 title "quaternion, never" noenhanced, \
       "data/drift_float.dat" index 1 using 1:($4 > 0 ? $4 : 1/0) with linespoints lc rgb "#1f4e9a" dt 2 lw 1.4 pt 5 ps 0.55 title "quaternion, every step" noenhanced, \
       "data/drift_float.dat" index 2 using 1:($4 > 0 ? $4 : 1/0) with linespoints lc rgb "#1f4e9a" dt 4 lw 1.4 pt 9 ps 0.55 title "quaternion, every 10 steps" noenhanced, \
       "data/drift_float.dat" index 3 using 1:($4 > 0 ? $4 : 1/0) with linespoints lc rgb "#1f4e9a" dt 5 lw 1.4 pt 13 ps 0.55 title "quaternion, every 100 steps" noenhanced, \
       "data/drift_float.dat" index 4 using 1:($4 > 0 ? $4 : 1/0) with linespoints lc rgb "#d62728" dt 1 lw 2.2 pt 7 ps 0.55 title "matrix, never" noenhanced, \
       "data/drift_float.dat" index 5 using 1:($4 > 0 ? $4 : 1/0) with linespoints lc rgb "#d62728" dt 2 lw 1.4 pt 5 ps 0.55 title "matrix, every step" noenhanced, \
       "data/drift_float.dat" index 6 using 1:($4 > 0 ? $4 : 1/0) with linespoints lc rgb "#d62728" dt 4 lw 1.4 pt 9 ps 0.55 title "matrix, every 10 steps" noenhanced, \
       "data/drift_float.dat" index 7 using 1:($4 > 0 ? $4 : 1/0) with linespoints lc rgb "#d62728" dt 5 lw 1.4 pt 13 ps 0.55 title "matrix, every 100 steps" noenhanced
  set title "random axes, 0.01 rad each" font ",10" noenhanced
  set ylabel "angle error (rad)"
  set xlabel ""
  set yrange [1e-10:0.0001]
  unset key
  plot "data/drift_float.dat" index 8 using 1:($4 > 0 ? $4 : 1/0) with linespoints lc rgb "#1f4e9a" dt 1 lw 2.2 pt 7 ps 0.55 title "quaternion, never" noenhanced, \
       "data/drift_float.dat" index 9 using 1:($4 > 0 ? $4 : 1/0) with linespoints lc rgb "#1f4e9a" dt 2 lw 1.4 pt 5 ps 0.55 title "quaternion, every step" noenhanced, \
       "data/drift_float.dat" index 10 using 1:($4 > 0 ? $4 : 1/0) with linespoints lc rgb "#1f4e9a" dt 4 lw 1.4 pt 9 ps 0.55 title "quaternion, every 10 steps" noenhanced, \
       "data/drift_float.dat" index 11 using 1:($4 > 0 ? $4 : 1/0) with linespoints lc rgb "#1f4e9a" dt 5 lw 1.4 pt 13 ps 0.55 title "quaternion, every 100 steps" noenhanced, \
       "data/drift_float.dat" index 12 using 1:($4 > 0 ? $4 : 1/0) with linespoints lc rgb "#d62728" dt 1 lw 2.2 pt 7 ps 0.55 title "matrix, never" noenhanced, \
       "data/drift_float.dat" index 13 using 1:($4 > 0 ? $4 : 1/0) with linespoints lc rgb "#d62728" dt 2 lw 1.4 pt 5 ps 0.55 title "matrix, every step" noenhanced, \
       "data/drift_float.dat" index 14 using 1:($4 > 0 ? $4 : 1/0) with linespoints lc rgb "#d62728" dt 4 lw 1.4 pt 9 ps 0.55 title "matrix, every 10 steps" noenhanced, \
       "data/drift_float.dat" index 15 using 1:($4 > 0 ? $4 : 1/0) with linespoints lc rgb "#d62728" dt 5 lw 1.4 pt 13 ps 0.55 title "matrix, every 100 steps" noenhanced
  set title "" font ",10" noenhanced
  set ylabel "norm or orthogonality error"
  set xlabel "steps N"
  set yrange [1e-09:0.1]
  unset key
  plot "data/drift_float.dat" index 0 using 1:($2 > 0 ? $2 : 1/0) with linespoints lc rgb "#1f4e9a" dt 1 lw 2.2 pt 7 ps 0.55 title "quaternion, never" noenhanced, \
       "data/drift_float.dat" index 1 using 1:($2 > 0 ? $2 : 1/0) with linespoints lc rgb "#1f4e9a" dt 2 lw 1.4 pt 5 ps 0.55 title "quaternion, every step" noenhanced, \
       "data/drift_float.dat" index 2 using 1:($2 > 0 ? $2 : 1/0) with linespoints lc rgb "#1f4e9a" dt 4 lw 1.4 pt 9 ps 0.55 title "quaternion, every 10 steps" noenhanced, \
       "data/drift_float.dat" index 3 using 1:($2 > 0 ? $2 : 1/0) with linespoints lc rgb "#1f4e9a" dt 5 lw 1.4 pt 13 ps 0.55 title "quaternion, every 100 steps" noenhanced, \
       "data/drift_float.dat" index 4 using 1:($2 > 0 ? $2 : 1/0) with linespoints lc rgb "#d62728" dt 1 lw 2.2 pt 7 ps 0.55 title "matrix, never" noenhanced, \
       "data/drift_float.dat" index 5 using 1:($2 > 0 ? $2 : 1/0) with linespoints lc rgb "#d62728" dt 2 lw 1.4 pt 5 ps 0.55 title "matrix, every step" noenhanced, \
       "data/drift_float.dat" index 6 using 1:($2 > 0 ? $2 : 1/0) with linespoints lc rgb "#d62728" dt 4 lw 1.4 pt 9 ps 0.55 title "matrix, every 10 steps" noenhanced, \
       "data/drift_float.dat" index 7 using 1:($2 > 0 ? $2 : 1/0) with linespoints lc rgb "#d62728" dt 5 lw 1.4 pt 13 ps 0.55 title "matrix, every 100 steps" noenhanced
  set title "" font ",10" noenhanced
  set ylabel "norm or orthogonality error"
  set xlabel "steps N"
  set yrange [1e-09:0.01]
  unset key
  plot "data/drift_float.dat" index 8 using 1:($2 > 0 ? $2 : 1/0) with linespoints lc rgb "#1f4e9a" dt 1 lw 2.2 pt 7 ps 0.55 title "quaternion, never" noenhanced, \
       "data/drift_float.dat" index 9 using 1:($2 > 0 ? $2 : 1/0) with linespoints lc rgb "#1f4e9a" dt 2 lw 1.4 pt 5 ps 0.55 title "quaternion, every step" noenhanced, \
       "data/drift_float.dat" index 10 using 1:($2 > 0 ? $2 : 1/0) with linespoints lc rgb "#1f4e9a" dt 4 lw 1.4 pt 9 ps 0.55 title "quaternion, every 10 steps" noenhanced, \
       "data/drift_float.dat" index 11 using 1:($2 > 0 ? $2 : 1/0) with linespoints lc rgb "#1f4e9a" dt 5 lw 1.4 pt 13 ps 0.55 title "quaternion, every 100 steps" noenhanced, \
       "data/drift_float.dat" index 12 using 1:($2 > 0 ? $2 : 1/0) with linespoints lc rgb "#d62728" dt 1 lw 2.2 pt 7 ps 0.55 title "matrix, never" noenhanced, \
       "data/drift_float.dat" index 13 using 1:($2 > 0 ? $2 : 1/0) with linespoints lc rgb "#d62728" dt 2 lw 1.4 pt 5 ps 0.55 title "matrix, every step" noenhanced, \
       "data/drift_float.dat" index 14 using 1:($2 > 0 ? $2 : 1/0) with linespoints lc rgb "#d62728" dt 4 lw 1.4 pt 9 ps 0.55 title "matrix, every 10 steps" noenhanced, \
       "data/drift_float.dat" index 15 using 1:($2 > 0 ? $2 : 1/0) with linespoints lc rgb "#d62728" dt 5 lw 1.4 pt 13 ps 0.55 title "matrix, every 100 steps" noenhanced
  unset multiplot
  unset output
}
