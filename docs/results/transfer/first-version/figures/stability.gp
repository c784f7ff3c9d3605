# Every best replayed in its run's world: its pitch (Fig. 10) and the return map of its
# pitch maxima (Fig. 11; on the dashed line a maximum repeats the one before).
set datafile separator ','
set key inside top right horizontal samplen 1 font ',9'
set multiplot layout 5,2
set title "flat-worst: pitch, the last 3 s (Fig. 10)"
set xlabel 't (s)'
set ylabel 'pitch (deg)'
set autoscale xy
plot "tilt_flat-worst.csv" using 1:2 with lines lw 1 lc 1 title "s1"
set title "flat-worst: p_{k+1} against p_k, the pitch maxima (Fig. 11)"
set xlabel 'p_k (deg)'
set ylabel 'p_{k+1} (deg)'
set xrange [0.12:1.18]
set yrange [0.12:1.18]
plot x with lines dt 2 lc rgb '#888888' notitle, \
     "return_flat-worst.csv" using 2:3 with points pt 7 ps 0.6 lc 1 title "s1"
set title "flat-mean: pitch, the last 3 s (Fig. 10)"
set xlabel 't (s)'
set ylabel 'pitch (deg)'
set autoscale xy
plot "tilt_flat-mean.csv" using 1:2 with lines lw 1 lc 1 title "s1"
set title "flat-mean: p_{k+1} against p_k, the pitch maxima (Fig. 11)"
set xlabel 'p_k (deg)'
set ylabel 'p_{k+1} (deg)'
set xrange [0.78:2.96]
set yrange [0.78:2.96]
plot x with lines dt 2 lc rgb '#888888' notitle, \
     "return_flat-mean.csv" using 2:3 with points pt 7 ps 0.6 lc 1 title "s1"
set title "rough-worst: pitch, the last 3 s (Fig. 10)"
set xlabel 't (s)'
set ylabel 'pitch (deg)'
set autoscale xy
plot "tilt_rough-worst.csv" using 1:2 with lines lw 1 lc 1 title "s1"
set title "rough-worst: p_{k+1} against p_k, the pitch maxima (Fig. 11)"
set xlabel 'p_k (deg)'
set ylabel 'p_{k+1} (deg)'
set xrange [0.39:4.50]
set yrange [0.39:4.50]
plot x with lines dt 2 lc rgb '#888888' notitle, \
     "return_rough-worst.csv" using 2:3 with points pt 7 ps 0.6 lc 1 title "s1"
set title "rough-mean: pitch, the last 3 s (Fig. 10)"
set xlabel 't (s)'
set ylabel 'pitch (deg)'
set autoscale xy
plot "tilt_rough-mean.csv" using 1:2 with lines lw 1 lc 1 title "s1"
set title "rough-mean: p_{k+1} against p_k, the pitch maxima (Fig. 11)"
set xlabel 'p_k (deg)'
set ylabel 'p_{k+1} (deg)'
set xrange [-1:1]
set yrange [-1:1]
plot x with lines dt 2 lc rgb '#888888' notitle
set title "slope5-worst: pitch, the last 3 s (Fig. 10)"
set xlabel 't (s)'
set ylabel 'pitch (deg)'
set autoscale xy
plot "tilt_slope5-worst.csv" using 1:2 with lines lw 1 lc 1 title "s1"
set title "slope5-worst: p_{k+1} against p_k, the pitch maxima (Fig. 11)"
set xlabel 'p_k (deg)'
set ylabel 'p_{k+1} (deg)'
set xrange [-1:1]
set yrange [-1:1]
plot x with lines dt 2 lc rgb '#888888' notitle
unset multiplot
