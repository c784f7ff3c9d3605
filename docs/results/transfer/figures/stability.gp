# Every best replayed in its run's world: its pitch (Fig. 10) and the return map of its
# pitch maxima (Fig. 11; on the dashed line a maximum repeats the one before).
set datafile separator ','
set key inside top right horizontal samplen 1 font ',9'
set multiplot layout 20,2
set title "flat-nominal: pitch, the last 3 s (Fig. 10)"
set xlabel 't (s)'
set ylabel 'pitch (deg)'
set autoscale xy
plot "tilt_flat-nominal.csv" using 1:2 with lines lw 1 lc 1 title "s1", \
     "tilt_flat-nominal.csv" using 1:3 with lines lw 1 lc 2 title "s2", \
     "tilt_flat-nominal.csv" using 1:4 with lines lw 1 lc 3 title "s3", \
     "tilt_flat-nominal.csv" using 1:5 with lines lw 1 lc 4 title "s4", \
     "tilt_flat-nominal.csv" using 1:6 with lines lw 1 lc 5 title "s5"
set title "flat-nominal: p_{k+1} against p_k, the pitch maxima (Fig. 11)"
set xlabel 'p_k (deg)'
set ylabel 'p_{k+1} (deg)'
set xrange [-0.02:6.14]
set yrange [-0.02:6.14]
plot x with lines dt 2 lc rgb '#888888' notitle, \
     "return_flat-nominal.csv" using 2:3 with points pt 7 ps 0.6 lc 1 title "s1", \
     "return_flat-nominal.csv" using 4:5 with points pt 7 ps 0.6 lc 2 title "s2", \
     "return_flat-nominal.csv" using 6:7 with points pt 7 ps 0.6 lc 3 title "s3", \
     "return_flat-nominal.csv" using 8:9 with points pt 7 ps 0.6 lc 4 title "s4", \
     "return_flat-nominal.csv" using 10:11 with points pt 7 ps 0.6 lc 5 title "s5"
set title "flat-worst: pitch, the last 3 s (Fig. 10)"
set xlabel 't (s)'
set ylabel 'pitch (deg)'
set autoscale xy
plot "tilt_flat-worst.csv" using 1:2 with lines lw 1 lc 1 title "s1", \
     "tilt_flat-worst.csv" using 1:3 with lines lw 1 lc 2 title "s2"
set title "flat-worst: p_{k+1} against p_k, the pitch maxima (Fig. 11)"
set xlabel 'p_k (deg)'
set ylabel 'p_{k+1} (deg)'
set xrange [0.47:2.01]
set yrange [0.47:2.01]
plot x with lines dt 2 lc rgb '#888888' notitle, \
     "return_flat-worst.csv" using 2:3 with points pt 7 ps 0.6 lc 1 title "s1", \
     "return_flat-worst.csv" using 4:5 with points pt 7 ps 0.6 lc 2 title "s2"
set title "flat-mean: pitch, the last 3 s (Fig. 10)"
set xlabel 't (s)'
set ylabel 'pitch (deg)'
set autoscale xy
plot "tilt_flat-mean.csv" using 1:2 with lines lw 1 lc 1 title "s1"
set title "flat-mean: p_{k+1} against p_k, the pitch maxima (Fig. 11)"
set xlabel 'p_k (deg)'
set ylabel 'p_{k+1} (deg)'
set xrange [0.68:2.62]
set yrange [0.68:2.62]
plot x with lines dt 2 lc rgb '#888888' notitle, \
     "return_flat-mean.csv" using 2:3 with points pt 7 ps 0.6 lc 1 title "s1"
set title "rough-nominal: pitch, the last 3 s (Fig. 10)"
set xlabel 't (s)'
set ylabel 'pitch (deg)'
set autoscale xy
plot "tilt_rough-nominal.csv" using 1:2 with lines lw 1 lc 1 title "s1", \
     "tilt_rough-nominal.csv" using 1:3 with lines lw 1 lc 2 title "s2", \
     "tilt_rough-nominal.csv" using 1:4 with lines lw 1 lc 3 title "s3", \
     "tilt_rough-nominal.csv" using 1:5 with lines lw 1 lc 4 title "s4", \
     "tilt_rough-nominal.csv" using 1:6 with lines lw 1 lc 5 title "s5"
set title "rough-nominal: p_{k+1} against p_k, the pitch maxima (Fig. 11)"
set xlabel 'p_k (deg)'
set ylabel 'p_{k+1} (deg)'
set xrange [0.28:5.64]
set yrange [0.28:5.64]
plot x with lines dt 2 lc rgb '#888888' notitle, \
     "return_rough-nominal.csv" using 2:3 with points pt 7 ps 0.6 lc 1 title "s1", \
     "return_rough-nominal.csv" using 4:5 with points pt 7 ps 0.6 lc 2 title "s2", \
     "return_rough-nominal.csv" using 6:7 with points pt 7 ps 0.6 lc 3 title "s3", \
     "return_rough-nominal.csv" using 8:9 with points pt 7 ps 0.6 lc 4 title "s4", \
     "return_rough-nominal.csv" using 10:11 with points pt 7 ps 0.6 lc 5 title "s5"
set title "rough-worst: pitch, the last 3 s (Fig. 10)"
set xlabel 't (s)'
set ylabel 'pitch (deg)'
set autoscale xy
plot "tilt_rough-worst.csv" using 1:2 with lines lw 1 lc 1 title "s1", \
     "tilt_rough-worst.csv" using 1:3 with lines lw 1 lc 2 title "s2"
set title "rough-worst: p_{k+1} against p_k, the pitch maxima (Fig. 11)"
set xlabel 'p_k (deg)'
set ylabel 'p_{k+1} (deg)'
set xrange [1.43:7.80]
set yrange [1.43:7.80]
plot x with lines dt 2 lc rgb '#888888' notitle, \
     "return_rough-worst.csv" using 2:3 with points pt 7 ps 0.6 lc 1 title "s1", \
     "return_rough-worst.csv" using 4:5 with points pt 7 ps 0.6 lc 2 title "s2"
set title "rough-mean: pitch, the last 3 s (Fig. 10)"
set xlabel 't (s)'
set ylabel 'pitch (deg)'
set autoscale xy
plot "tilt_rough-mean.csv" using 1:2 with lines lw 1 lc 1 title "s1"
set title "rough-mean: p_{k+1} against p_k, the pitch maxima (Fig. 11)"
set xlabel 'p_k (deg)'
set ylabel 'p_{k+1} (deg)'
set xrange [0.86:6.82]
set yrange [0.86:6.82]
plot x with lines dt 2 lc rgb '#888888' notitle, \
     "return_rough-mean.csv" using 2:3 with points pt 7 ps 0.6 lc 1 title "s1"
set title "slope5-scratch-nominal: pitch, the last 3 s (Fig. 10)"
set xlabel 't (s)'
set ylabel 'pitch (deg)'
set autoscale xy
plot "tilt_slope5-scratch-nominal.csv" using 1:2 with lines lw 1 lc 1 title "s1"
set title "slope5-scratch-nominal: p_{k+1} against p_k, the pitch maxima (Fig. 11)"
set xlabel 'p_k (deg)'
set ylabel 'p_{k+1} (deg)'
set xrange [-1:1]
set yrange [-1:1]
plot x with lines dt 2 lc rgb '#888888' notitle
set title "slope5-scratch-worst: pitch, the last 3 s (Fig. 10)"
set xlabel 't (s)'
set ylabel 'pitch (deg)'
set autoscale xy
plot "tilt_slope5-scratch-worst.csv" using 1:2 with lines lw 1 lc 1 title "s1"
set title "slope5-scratch-worst: p_{k+1} against p_k, the pitch maxima (Fig. 11)"
set xlabel 'p_k (deg)'
set ylabel 'p_{k+1} (deg)'
set xrange [-1:1]
set yrange [-1:1]
plot x with lines dt 2 lc rgb '#888888' notitle
set title "slope5-scratch-mean: pitch, the last 3 s (Fig. 10)"
set xlabel 't (s)'
set ylabel 'pitch (deg)'
set autoscale xy
plot "tilt_slope5-scratch-mean.csv" using 1:2 with lines lw 1 lc 1 title "s1"
set title "slope5-scratch-mean: p_{k+1} against p_k, the pitch maxima (Fig. 11)"
set xlabel 'p_k (deg)'
set ylabel 'p_{k+1} (deg)'
set xrange [-1:1]
set yrange [-1:1]
plot x with lines dt 2 lc rgb '#888888' notitle
set title "slope5-nominal: pitch, the last 3 s (Fig. 10)"
set xlabel 't (s)'
set ylabel 'pitch (deg)'
set autoscale xy
plot "tilt_slope5-nominal.csv" using 1:2 with lines lw 1 lc 1 title "s1", \
     "tilt_slope5-nominal.csv" using 1:3 with lines lw 1 lc 2 title "s2", \
     "tilt_slope5-nominal.csv" using 1:4 with lines lw 1 lc 3 title "s3", \
     "tilt_slope5-nominal.csv" using 1:5 with lines lw 1 lc 4 title "s4", \
     "tilt_slope5-nominal.csv" using 1:6 with lines lw 1 lc 5 title "s5"
set title "slope5-nominal: p_{k+1} against p_k, the pitch maxima (Fig. 11)"
set xlabel 'p_k (deg)'
set ylabel 'p_{k+1} (deg)'
set xrange [5.25:11.85]
set yrange [5.25:11.85]
plot x with lines dt 2 lc rgb '#888888' notitle, \
     "return_slope5-nominal.csv" using 2:3 with points pt 7 ps 0.6 lc 1 title "s1", \
     "return_slope5-nominal.csv" using 4:5 with points pt 7 ps 0.6 lc 2 title "s2", \
     "return_slope5-nominal.csv" using 6:7 with points pt 7 ps 0.6 lc 3 title "s3", \
     "return_slope5-nominal.csv" using 8:9 with points pt 7 ps 0.6 lc 4 title "s4", \
     "return_slope5-nominal.csv" using 10:11 with points pt 7 ps 0.6 lc 5 title "s5"
set title "slope5-worst: pitch, the last 3 s (Fig. 10)"
set xlabel 't (s)'
set ylabel 'pitch (deg)'
set autoscale xy
plot "tilt_slope5-worst.csv" using 1:2 with lines lw 1 lc 1 title "s1", \
     "tilt_slope5-worst.csv" using 1:3 with lines lw 1 lc 2 title "s2"
set title "slope5-worst: p_{k+1} against p_k, the pitch maxima (Fig. 11)"
set xlabel 'p_k (deg)'
set ylabel 'p_{k+1} (deg)'
set xrange [4.81:12.32]
set yrange [4.81:12.32]
plot x with lines dt 2 lc rgb '#888888' notitle, \
     "return_slope5-worst.csv" using 2:3 with points pt 7 ps 0.6 lc 1 title "s1", \
     "return_slope5-worst.csv" using 4:5 with points pt 7 ps 0.6 lc 2 title "s2"
set title "slope5-mean: pitch, the last 3 s (Fig. 10)"
set xlabel 't (s)'
set ylabel 'pitch (deg)'
set autoscale xy
plot "tilt_slope5-mean.csv" using 1:2 with lines lw 1 lc 1 title "s1"
set title "slope5-mean: p_{k+1} against p_k, the pitch maxima (Fig. 11)"
set xlabel 'p_k (deg)'
set ylabel 'p_{k+1} (deg)'
set xrange [8.33:17.22]
set yrange [8.33:17.22]
plot x with lines dt 2 lc rgb '#888888' notitle, \
     "return_slope5-mean.csv" using 2:3 with points pt 7 ps 0.6 lc 1 title "s1"
set title "flat-worst-mj: pitch, the last 3 s (Fig. 10)"
set xlabel 't (s)'
set ylabel 'pitch (deg)'
set autoscale xy
plot "tilt_flat-worst-mj.csv" using 1:2 with lines lw 1 lc 1 title "s1", \
     "tilt_flat-worst-mj.csv" using 1:3 with lines lw 1 lc 2 title "s2", \
     "tilt_flat-worst-mj.csv" using 1:4 with lines lw 1 lc 3 title "s3", \
     "tilt_flat-worst-mj.csv" using 1:5 with lines lw 1 lc 4 title "s4", \
     "tilt_flat-worst-mj.csv" using 1:6 with lines lw 1 lc 5 title "s5"
set title "flat-worst-mj: p_{k+1} against p_k, the pitch maxima (Fig. 11)"
set xlabel 'p_k (deg)'
set ylabel 'p_{k+1} (deg)'
set xrange [-0.27:4.32]
set yrange [-0.27:4.32]
plot x with lines dt 2 lc rgb '#888888' notitle, \
     "return_flat-worst-mj.csv" using 2:3 with points pt 7 ps 0.6 lc 1 title "s1", \
     "return_flat-worst-mj.csv" using 4:5 with points pt 7 ps 0.6 lc 2 title "s2", \
     "return_flat-worst-mj.csv" using 6:7 with points pt 7 ps 0.6 lc 3 title "s3", \
     "return_flat-worst-mj.csv" using 8:9 with points pt 7 ps 0.6 lc 4 title "s4", \
     "return_flat-worst-mj.csv" using 10:11 with points pt 7 ps 0.6 lc 5 title "s5"
set title "rough-worst-mj: pitch, the last 3 s (Fig. 10)"
set xlabel 't (s)'
set ylabel 'pitch (deg)'
set autoscale xy
plot "tilt_rough-worst-mj.csv" using 1:2 with lines lw 1 lc 1 title "s1", \
     "tilt_rough-worst-mj.csv" using 1:3 with lines lw 1 lc 2 title "s2"
set title "rough-worst-mj: p_{k+1} against p_k, the pitch maxima (Fig. 11)"
set xlabel 'p_k (deg)'
set ylabel 'p_{k+1} (deg)'
set xrange [1.24:3.93]
set yrange [1.24:3.93]
plot x with lines dt 2 lc rgb '#888888' notitle, \
     "return_rough-worst-mj.csv" using 2:3 with points pt 7 ps 0.6 lc 1 title "s1", \
     "return_rough-worst-mj.csv" using 4:5 with points pt 7 ps 0.6 lc 2 title "s2"
set title "slope5-worst-mj: pitch, the last 3 s (Fig. 10)"
set xlabel 't (s)'
set ylabel 'pitch (deg)'
set autoscale xy
plot "tilt_slope5-worst-mj.csv" using 1:2 with lines lw 1 lc 1 title "s1", \
     "tilt_slope5-worst-mj.csv" using 1:3 with lines lw 1 lc 2 title "s2"
set title "slope5-worst-mj: p_{k+1} against p_k, the pitch maxima (Fig. 11)"
set xlabel 'p_k (deg)'
set ylabel 'p_{k+1} (deg)'
set xrange [5.11:7.93]
set yrange [5.11:7.93]
plot x with lines dt 2 lc rgb '#888888' notitle, \
     "return_slope5-worst-mj.csv" using 2:3 with points pt 7 ps 0.6 lc 1 title "s1", \
     "return_slope5-worst-mj.csv" using 4:5 with points pt 7 ps 0.6 lc 2 title "s2"
set title "rough-worst-mj-cur: pitch, the last 3 s (Fig. 10)"
set xlabel 't (s)'
set ylabel 'pitch (deg)'
set autoscale xy
plot "tilt_rough-worst-mj-cur.csv" using 1:2 with lines lw 1 lc 1 title "s1", \
     "tilt_rough-worst-mj-cur.csv" using 1:3 with lines lw 1 lc 2 title "s2", \
     "tilt_rough-worst-mj-cur.csv" using 1:4 with lines lw 1 lc 3 title "s3", \
     "tilt_rough-worst-mj-cur.csv" using 1:5 with lines lw 1 lc 4 title "s4"
set title "rough-worst-mj-cur: p_{k+1} against p_k, the pitch maxima (Fig. 11)"
set xlabel 'p_k (deg)'
set ylabel 'p_{k+1} (deg)'
set xrange [0.42:7.28]
set yrange [0.42:7.28]
plot x with lines dt 2 lc rgb '#888888' notitle, \
     "return_rough-worst-mj-cur.csv" using 2:3 with points pt 7 ps 0.6 lc 1 title "s1", \
     "return_rough-worst-mj-cur.csv" using 4:5 with points pt 7 ps 0.6 lc 2 title "s2", \
     "return_rough-worst-mj-cur.csv" using 6:7 with points pt 7 ps 0.6 lc 3 title "s3", \
     "return_rough-worst-mj-cur.csv" using 8:9 with points pt 7 ps 0.6 lc 4 title "s4"
set title "slope5-worst-mj-cur: pitch, the last 3 s (Fig. 10)"
set xlabel 't (s)'
set ylabel 'pitch (deg)'
set autoscale xy
plot "tilt_slope5-worst-mj-cur.csv" using 1:2 with lines lw 1 lc 1 title "s1"
set title "slope5-worst-mj-cur: p_{k+1} against p_k, the pitch maxima (Fig. 11)"
set xlabel 'p_k (deg)'
set ylabel 'p_{k+1} (deg)'
set xrange [6.04:7.31]
set yrange [6.04:7.31]
plot x with lines dt 2 lc rgb '#888888' notitle, \
     "return_slope5-worst-mj-cur.csv" using 2:3 with points pt 7 ps 0.6 lc 1 title "s1"
set title "slope2.5-worst-mj-cur: pitch, the last 3 s (Fig. 10)"
set xlabel 't (s)'
set ylabel 'pitch (deg)'
set autoscale xy
plot "tilt_slope2.5-worst-mj-cur.csv" using 1:2 with lines lw 1 lc 1 title "s1"
set title "slope2.5-worst-mj-cur: p_{k+1} against p_k, the pitch maxima (Fig. 11)"
set xlabel 'p_k (deg)'
set ylabel 'p_{k+1} (deg)'
set xrange [3.30:6.60]
set yrange [3.30:6.60]
plot x with lines dt 2 lc rgb '#888888' notitle, \
     "return_slope2.5-worst-mj-cur.csv" using 2:3 with points pt 7 ps 0.6 lc 1 title "s1"
set title "slope5-via2.5-worst-mj-cur: pitch, the last 3 s (Fig. 10)"
set xlabel 't (s)'
set ylabel 'pitch (deg)'
set autoscale xy
plot "tilt_slope5-via2.5-worst-mj-cur.csv" using 1:2 with lines lw 1 lc 1 title "s1"
set title "slope5-via2.5-worst-mj-cur: p_{k+1} against p_k, the pitch maxima (Fig. 11)"
set xlabel 'p_k (deg)'
set ylabel 'p_{k+1} (deg)'
set xrange [6.04:7.31]
set yrange [6.04:7.31]
plot x with lines dt 2 lc rgb '#888888' notitle, \
     "return_slope5-via2.5-worst-mj-cur.csv" using 2:3 with points pt 7 ps 0.6 lc 1 title "s1"
set title "slope5-perturb-worst-mj-cur: pitch, the last 3 s (Fig. 10)"
set xlabel 't (s)'
set ylabel 'pitch (deg)'
set autoscale xy
plot "tilt_slope5-perturb-worst-mj-cur.csv" using 1:2 with lines lw 1 lc 1 title "s1", \
     "tilt_slope5-perturb-worst-mj-cur.csv" using 1:3 with lines lw 1 lc 2 title "s2", \
     "tilt_slope5-perturb-worst-mj-cur.csv" using 1:4 with lines lw 1 lc 3 title "s3", \
     "tilt_slope5-perturb-worst-mj-cur.csv" using 1:5 with lines lw 1 lc 4 title "s4"
set title "slope5-perturb-worst-mj-cur: p_{k+1} against p_k, the pitch maxima (Fig. 11)"
set xlabel 'p_k (deg)'
set ylabel 'p_{k+1} (deg)'
set xrange [4.69:11.46]
set yrange [4.69:11.46]
plot x with lines dt 2 lc rgb '#888888' notitle, \
     "return_slope5-perturb-worst-mj-cur.csv" using 2:3 with points pt 7 ps 0.6 lc 1 title "s1", \
     "return_slope5-perturb-worst-mj-cur.csv" using 4:5 with points pt 7 ps 0.6 lc 2 title "s2", \
     "return_slope5-perturb-worst-mj-cur.csv" using 6:7 with points pt 7 ps 0.6 lc 3 title "s3", \
     "return_slope5-perturb-worst-mj-cur.csv" using 8:9 with points pt 7 ps 0.6 lc 4 title "s4"
unset multiplot
