# Every best replayed in its run's world: its pitch (Fig. 10) and the return map of its
# pitch maxima (Fig. 11; on the dashed line a maximum repeats the one before).
set datafile separator ','
set key inside top right horizontal samplen 1 font ',9'
set multiplot layout 8,2
set title "flat-bp: pitch, the last 3 s (Fig. 10)"
set xlabel 't (s)'
set ylabel 'pitch (deg)'
set autoscale xy
plot "tilt_flat-bp.csv" using 1:2 with lines lw 1 lc 1 title "s1", \
     "tilt_flat-bp.csv" using 1:3 with lines lw 1 lc 2 title "s2", \
     "tilt_flat-bp.csv" using 1:4 with lines lw 1 lc 3 title "s3", \
     "tilt_flat-bp.csv" using 1:5 with lines lw 1 lc 4 title "s4", \
     "tilt_flat-bp.csv" using 1:6 with lines lw 1 lc 5 title "s5"
set title "flat-bp: p_{k+1} against p_k, the pitch maxima (Fig. 11)"
set xlabel 'p_k (deg)'
set ylabel 'p_{k+1} (deg)'
set xrange [-0.24:7.12]
set yrange [-0.24:7.12]
plot x with lines dt 2 lc rgb '#888888' notitle, \
     "return_flat-bp.csv" using 2:3 with points pt 7 ps 0.6 lc 1 title "s1", \
     "return_flat-bp.csv" using 4:5 with points pt 7 ps 0.6 lc 2 title "s2", \
     "return_flat-bp.csv" using 6:7 with points pt 7 ps 0.6 lc 3 title "s3", \
     "return_flat-bp.csv" using 8:9 with points pt 7 ps 0.6 lc 4 title "s4", \
     "return_flat-bp.csv" using 10:11 with points pt 7 ps 0.6 lc 5 title "s5"
set title "flat-cmaes: pitch, the last 3 s (Fig. 10)"
set xlabel 't (s)'
set ylabel 'pitch (deg)'
set autoscale xy
plot "tilt_flat-cmaes.csv" using 1:2 with lines lw 1 lc 1 title "s1", \
     "tilt_flat-cmaes.csv" using 1:3 with lines lw 1 lc 2 title "s2", \
     "tilt_flat-cmaes.csv" using 1:4 with lines lw 1 lc 3 title "s3", \
     "tilt_flat-cmaes.csv" using 1:5 with lines lw 1 lc 4 title "s4", \
     "tilt_flat-cmaes.csv" using 1:6 with lines lw 1 lc 5 title "s5"
set title "flat-cmaes: p_{k+1} against p_k, the pitch maxima (Fig. 11)"
set xlabel 'p_k (deg)'
set ylabel 'p_{k+1} (deg)'
set xrange [0.16:6.63]
set yrange [0.16:6.63]
plot x with lines dt 2 lc rgb '#888888' notitle, \
     "return_flat-cmaes.csv" using 2:3 with points pt 7 ps 0.6 lc 1 title "s1", \
     "return_flat-cmaes.csv" using 4:5 with points pt 7 ps 0.6 lc 2 title "s2", \
     "return_flat-cmaes.csv" using 8:9 with points pt 7 ps 0.6 lc 4 title "s4", \
     "return_flat-cmaes.csv" using 10:11 with points pt 7 ps 0.6 lc 5 title "s5"
set title "flat-ga: pitch, the last 3 s (Fig. 10)"
set xlabel 't (s)'
set ylabel 'pitch (deg)'
set autoscale xy
plot "tilt_flat-ga.csv" using 1:2 with lines lw 1 lc 1 title "s1", \
     "tilt_flat-ga.csv" using 1:3 with lines lw 1 lc 2 title "s2", \
     "tilt_flat-ga.csv" using 1:4 with lines lw 1 lc 3 title "s3", \
     "tilt_flat-ga.csv" using 1:5 with lines lw 1 lc 4 title "s4", \
     "tilt_flat-ga.csv" using 1:6 with lines lw 1 lc 5 title "s5"
set title "flat-ga: p_{k+1} against p_k, the pitch maxima (Fig. 11)"
set xlabel 'p_k (deg)'
set ylabel 'p_{k+1} (deg)'
set xrange [-0.15:7.67]
set yrange [-0.15:7.67]
plot x with lines dt 2 lc rgb '#888888' notitle, \
     "return_flat-ga.csv" using 2:3 with points pt 7 ps 0.6 lc 1 title "s1", \
     "return_flat-ga.csv" using 4:5 with points pt 7 ps 0.6 lc 2 title "s2", \
     "return_flat-ga.csv" using 6:7 with points pt 7 ps 0.6 lc 3 title "s3", \
     "return_flat-ga.csv" using 8:9 with points pt 7 ps 0.6 lc 4 title "s4", \
     "return_flat-ga.csv" using 10:11 with points pt 7 ps 0.6 lc 5 title "s5"
set title "flat-random: pitch, the last 3 s (Fig. 10)"
set xlabel 't (s)'
set ylabel 'pitch (deg)'
set autoscale xy
plot "tilt_flat-random.csv" using 1:2 with lines lw 1 lc 1 title "s1", \
     "tilt_flat-random.csv" using 1:3 with lines lw 1 lc 2 title "s2", \
     "tilt_flat-random.csv" using 1:4 with lines lw 1 lc 3 title "s3", \
     "tilt_flat-random.csv" using 1:5 with lines lw 1 lc 4 title "s4", \
     "tilt_flat-random.csv" using 1:6 with lines lw 1 lc 5 title "s5"
set title "flat-random: p_{k+1} against p_k, the pitch maxima (Fig. 11)"
set xlabel 'p_k (deg)'
set ylabel 'p_{k+1} (deg)'
set xrange [-0.16:5.97]
set yrange [-0.16:5.97]
plot x with lines dt 2 lc rgb '#888888' notitle, \
     "return_flat-random.csv" using 2:3 with points pt 7 ps 0.6 lc 1 title "s1", \
     "return_flat-random.csv" using 4:5 with points pt 7 ps 0.6 lc 2 title "s2", \
     "return_flat-random.csv" using 6:7 with points pt 7 ps 0.6 lc 3 title "s3", \
     "return_flat-random.csv" using 8:9 with points pt 7 ps 0.6 lc 4 title "s4", \
     "return_flat-random.csv" using 10:11 with points pt 7 ps 0.6 lc 5 title "s5"
set title "rough-bp: pitch, the last 3 s (Fig. 10)"
set xlabel 't (s)'
set ylabel 'pitch (deg)'
set autoscale xy
plot "tilt_rough-bp.csv" using 1:2 with lines lw 1 lc 1 title "s1", \
     "tilt_rough-bp.csv" using 1:3 with lines lw 1 lc 2 title "s2", \
     "tilt_rough-bp.csv" using 1:4 with lines lw 1 lc 3 title "s3", \
     "tilt_rough-bp.csv" using 1:5 with lines lw 1 lc 4 title "s4", \
     "tilt_rough-bp.csv" using 1:6 with lines lw 1 lc 5 title "s5"
set title "rough-bp: p_{k+1} against p_k, the pitch maxima (Fig. 11)"
set xlabel 'p_k (deg)'
set ylabel 'p_{k+1} (deg)'
set xrange [-0.26:7.80]
set yrange [-0.26:7.80]
plot x with lines dt 2 lc rgb '#888888' notitle, \
     "return_rough-bp.csv" using 2:3 with points pt 7 ps 0.6 lc 1 title "s1", \
     "return_rough-bp.csv" using 4:5 with points pt 7 ps 0.6 lc 2 title "s2", \
     "return_rough-bp.csv" using 6:7 with points pt 7 ps 0.6 lc 3 title "s3", \
     "return_rough-bp.csv" using 8:9 with points pt 7 ps 0.6 lc 4 title "s4", \
     "return_rough-bp.csv" using 10:11 with points pt 7 ps 0.6 lc 5 title "s5"
set title "rough-cmaes: pitch, the last 3 s (Fig. 10)"
set xlabel 't (s)'
set ylabel 'pitch (deg)'
set autoscale xy
plot "tilt_rough-cmaes.csv" using 1:2 with lines lw 1 lc 1 title "s1", \
     "tilt_rough-cmaes.csv" using 1:3 with lines lw 1 lc 2 title "s2", \
     "tilt_rough-cmaes.csv" using 1:4 with lines lw 1 lc 3 title "s3", \
     "tilt_rough-cmaes.csv" using 1:5 with lines lw 1 lc 4 title "s4", \
     "tilt_rough-cmaes.csv" using 1:6 with lines lw 1 lc 5 title "s5"
set title "rough-cmaes: p_{k+1} against p_k, the pitch maxima (Fig. 11)"
set xlabel 'p_k (deg)'
set ylabel 'p_{k+1} (deg)'
set xrange [0.59:8.84]
set yrange [0.59:8.84]
plot x with lines dt 2 lc rgb '#888888' notitle, \
     "return_rough-cmaes.csv" using 2:3 with points pt 7 ps 0.6 lc 1 title "s1", \
     "return_rough-cmaes.csv" using 4:5 with points pt 7 ps 0.6 lc 2 title "s2", \
     "return_rough-cmaes.csv" using 6:7 with points pt 7 ps 0.6 lc 3 title "s3", \
     "return_rough-cmaes.csv" using 8:9 with points pt 7 ps 0.6 lc 4 title "s4", \
     "return_rough-cmaes.csv" using 10:11 with points pt 7 ps 0.6 lc 5 title "s5"
set title "rough-ga: pitch, the last 3 s (Fig. 10)"
set xlabel 't (s)'
set ylabel 'pitch (deg)'
set autoscale xy
plot "tilt_rough-ga.csv" using 1:2 with lines lw 1 lc 1 title "s1", \
     "tilt_rough-ga.csv" using 1:3 with lines lw 1 lc 2 title "s2", \
     "tilt_rough-ga.csv" using 1:4 with lines lw 1 lc 3 title "s3", \
     "tilt_rough-ga.csv" using 1:5 with lines lw 1 lc 4 title "s4", \
     "tilt_rough-ga.csv" using 1:6 with lines lw 1 lc 5 title "s5"
set title "rough-ga: p_{k+1} against p_k, the pitch maxima (Fig. 11)"
set xlabel 'p_k (deg)'
set ylabel 'p_{k+1} (deg)'
set xrange [0.26:7.23]
set yrange [0.26:7.23]
plot x with lines dt 2 lc rgb '#888888' notitle, \
     "return_rough-ga.csv" using 2:3 with points pt 7 ps 0.6 lc 1 title "s1", \
     "return_rough-ga.csv" using 4:5 with points pt 7 ps 0.6 lc 2 title "s2", \
     "return_rough-ga.csv" using 6:7 with points pt 7 ps 0.6 lc 3 title "s3", \
     "return_rough-ga.csv" using 8:9 with points pt 7 ps 0.6 lc 4 title "s4", \
     "return_rough-ga.csv" using 10:11 with points pt 7 ps 0.6 lc 5 title "s5"
set title "rough-random: pitch, the last 3 s (Fig. 10)"
set xlabel 't (s)'
set ylabel 'pitch (deg)'
set autoscale xy
plot "tilt_rough-random.csv" using 1:2 with lines lw 1 lc 1 title "s1", \
     "tilt_rough-random.csv" using 1:3 with lines lw 1 lc 2 title "s2", \
     "tilt_rough-random.csv" using 1:4 with lines lw 1 lc 3 title "s3", \
     "tilt_rough-random.csv" using 1:5 with lines lw 1 lc 4 title "s4", \
     "tilt_rough-random.csv" using 1:6 with lines lw 1 lc 5 title "s5"
set title "rough-random: p_{k+1} against p_k, the pitch maxima (Fig. 11)"
set xlabel 'p_k (deg)'
set ylabel 'p_{k+1} (deg)'
set xrange [0.02:5.01]
set yrange [0.02:5.01]
plot x with lines dt 2 lc rgb '#888888' notitle, \
     "return_rough-random.csv" using 2:3 with points pt 7 ps 0.6 lc 1 title "s1", \
     "return_rough-random.csv" using 4:5 with points pt 7 ps 0.6 lc 2 title "s2", \
     "return_rough-random.csv" using 6:7 with points pt 7 ps 0.6 lc 3 title "s3", \
     "return_rough-random.csv" using 8:9 with points pt 7 ps 0.6 lc 4 title "s4", \
     "return_rough-random.csv" using 10:11 with points pt 7 ps 0.6 lc 5 title "s5"
unset multiplot
