# Every best replayed in its run's world: its pitch (Fig. 10) and the return map of its
# pitch maxima (Fig. 11; on the dashed line a maximum repeats the one before).
set datafile separator ','
set key inside top right horizontal samplen 1 font ',9'
set multiplot layout 35,2
set title "slope14: pitch, the last 3 s (Fig. 10)"
set xlabel 't (s)'
set ylabel 'pitch (deg)'
set autoscale xy
plot "tilt_slope14.csv" using 1:2 with lines lw 1 lc 1 title "s1", \
     "tilt_slope14.csv" using 1:3 with lines lw 1 lc 2 title "s2", \
     "tilt_slope14.csv" using 1:4 with lines lw 1 lc 3 title "s3"
set title "slope14: p_{k+1} against p_k, the pitch maxima (Fig. 11)"
set xlabel 'p_k (deg)'
set ylabel 'p_{k+1} (deg)'
set xrange [4.81:15.53]
set yrange [4.81:15.53]
plot x with lines dt 2 lc rgb '#888888' notitle, \
     "return_slope14.csv" using 2:3 with points pt 7 ps 0.6 lc 1 title "s1", \
     "return_slope14.csv" using 4:5 with points pt 7 ps 0.6 lc 2 title "s2"
set title "slope14-oscillation: pitch, the last 3 s (Fig. 10)"
set xlabel 't (s)'
set ylabel 'pitch (deg)'
set autoscale xy
plot "tilt_slope14-oscillation.csv" using 1:2 with lines lw 1 lc 1 title "s1", \
     "tilt_slope14-oscillation.csv" using 1:3 with lines lw 1 lc 2 title "s2", \
     "tilt_slope14-oscillation.csv" using 1:4 with lines lw 1 lc 3 title "s3"
set title "slope14-oscillation: p_{k+1} against p_k, the pitch maxima (Fig. 11)"
set xlabel 'p_k (deg)'
set ylabel 'p_{k+1} (deg)'
set xrange [13.90:16.46]
set yrange [13.90:16.46]
plot x with lines dt 2 lc rgb '#888888' notitle, \
     "return_slope14-oscillation.csv" using 2:3 with points pt 7 ps 0.6 lc 1 title "s1", \
     "return_slope14-oscillation.csv" using 4:5 with points pt 7 ps 0.6 lc 2 title "s2", \
     "return_slope14-oscillation.csv" using 6:7 with points pt 7 ps 0.6 lc 3 title "s3"
set title "slope20: pitch, the last 3 s (Fig. 10)"
set xlabel 't (s)'
set ylabel 'pitch (deg)'
set autoscale xy
plot "tilt_slope20.csv" using 1:2 with lines lw 1 lc 1 title "s1", \
     "tilt_slope20.csv" using 1:3 with lines lw 1 lc 2 title "s2", \
     "tilt_slope20.csv" using 1:4 with lines lw 1 lc 3 title "s3"
set title "slope20: p_{k+1} against p_k, the pitch maxima (Fig. 11)"
set xlabel 'p_k (deg)'
set ylabel 'p_{k+1} (deg)'
set xrange [19.64:22.25]
set yrange [19.64:22.25]
plot x with lines dt 2 lc rgb '#888888' notitle, \
     "return_slope20.csv" using 4:5 with points pt 7 ps 0.6 lc 2 title "s2", \
     "return_slope20.csv" using 6:7 with points pt 7 ps 0.6 lc 3 title "s3"
set title "slope20-oscillation: pitch, the last 3 s (Fig. 10)"
set xlabel 't (s)'
set ylabel 'pitch (deg)'
set autoscale xy
plot "tilt_slope20-oscillation.csv" using 1:2 with lines lw 1 lc 1 title "s1", \
     "tilt_slope20-oscillation.csv" using 1:3 with lines lw 1 lc 2 title "s2", \
     "tilt_slope20-oscillation.csv" using 1:4 with lines lw 1 lc 3 title "s3"
set title "slope20-oscillation: p_{k+1} against p_k, the pitch maxima (Fig. 11)"
set xlabel 'p_k (deg)'
set ylabel 'p_{k+1} (deg)'
set xrange [19.93:20.18]
set yrange [19.93:20.18]
plot x with lines dt 2 lc rgb '#888888' notitle, \
     "return_slope20-oscillation.csv" using 4:5 with points pt 7 ps 0.6 lc 2 title "s2", \
     "return_slope20-oscillation.csv" using 6:7 with points pt 7 ps 0.6 lc 3 title "s3"
set title "curriculum-5: pitch, the last 3 s (Fig. 10)"
set xlabel 't (s)'
set ylabel 'pitch (deg)'
set autoscale xy
plot "tilt_curriculum-5.csv" using 1:2 with lines lw 1 lc 1 title "s1", \
     "tilt_curriculum-5.csv" using 1:3 with lines lw 1 lc 2 title "s2", \
     "tilt_curriculum-5.csv" using 1:4 with lines lw 1 lc 3 title "s3"
set title "curriculum-5: p_{k+1} against p_k, the pitch maxima (Fig. 11)"
set xlabel 'p_k (deg)'
set ylabel 'p_{k+1} (deg)'
set xrange [5.73:11.33]
set yrange [5.73:11.33]
plot x with lines dt 2 lc rgb '#888888' notitle, \
     "return_curriculum-5.csv" using 2:3 with points pt 7 ps 0.6 lc 1 title "s1", \
     "return_curriculum-5.csv" using 4:5 with points pt 7 ps 0.6 lc 2 title "s2", \
     "return_curriculum-5.csv" using 6:7 with points pt 7 ps 0.6 lc 3 title "s3"
set title "curriculum-14: pitch, the last 3 s (Fig. 10)"
set xlabel 't (s)'
set ylabel 'pitch (deg)'
set autoscale xy
plot "tilt_curriculum-14.csv" using 1:2 with lines lw 1 lc 1 title "s1", \
     "tilt_curriculum-14.csv" using 1:3 with lines lw 1 lc 2 title "s2", \
     "tilt_curriculum-14.csv" using 1:4 with lines lw 1 lc 3 title "s3"
set title "curriculum-14: p_{k+1} against p_k, the pitch maxima (Fig. 11)"
set xlabel 'p_k (deg)'
set ylabel 'p_{k+1} (deg)'
set xrange [1.44:15.81]
set yrange [1.44:15.81]
plot x with lines dt 2 lc rgb '#888888' notitle, \
     "return_curriculum-14.csv" using 2:3 with points pt 7 ps 0.6 lc 1 title "s1", \
     "return_curriculum-14.csv" using 6:7 with points pt 7 ps 0.6 lc 3 title "s3"
set title "curriculum-20: pitch, the last 3 s (Fig. 10)"
set xlabel 't (s)'
set ylabel 'pitch (deg)'
set autoscale xy
plot "tilt_curriculum-20.csv" using 1:2 with lines lw 1 lc 1 title "s1", \
     "tilt_curriculum-20.csv" using 1:3 with lines lw 1 lc 2 title "s2", \
     "tilt_curriculum-20.csv" using 1:4 with lines lw 1 lc 3 title "s3"
set title "curriculum-20: p_{k+1} against p_k, the pitch maxima (Fig. 11)"
set xlabel 'p_k (deg)'
set ylabel 'p_{k+1} (deg)'
set xrange [-5.57:41.31]
set yrange [-5.57:41.31]
plot x with lines dt 2 lc rgb '#888888' notitle, \
     "return_curriculum-20.csv" using 2:3 with points pt 7 ps 0.6 lc 1 title "s1", \
     "return_curriculum-20.csv" using 4:5 with points pt 7 ps 0.6 lc 2 title "s2", \
     "return_curriculum-20.csv" using 6:7 with points pt 7 ps 0.6 lc 3 title "s3"
set title "curriculum-8: pitch, the last 3 s (Fig. 10)"
set xlabel 't (s)'
set ylabel 'pitch (deg)'
set autoscale xy
plot "tilt_curriculum-8.csv" using 1:2 with lines lw 1 lc 1 title "s1", \
     "tilt_curriculum-8.csv" using 1:3 with lines lw 1 lc 2 title "s2", \
     "tilt_curriculum-8.csv" using 1:4 with lines lw 1 lc 3 title "s3"
set title "curriculum-8: p_{k+1} against p_k, the pitch maxima (Fig. 11)"
set xlabel 'p_k (deg)'
set ylabel 'p_{k+1} (deg)'
set xrange [7.97:15.49]
set yrange [7.97:15.49]
plot x with lines dt 2 lc rgb '#888888' notitle, \
     "return_curriculum-8.csv" using 2:3 with points pt 7 ps 0.6 lc 1 title "s1", \
     "return_curriculum-8.csv" using 4:5 with points pt 7 ps 0.6 lc 2 title "s2"
set title "curriculum-11: pitch, the last 3 s (Fig. 10)"
set xlabel 't (s)'
set ylabel 'pitch (deg)'
set autoscale xy
plot "tilt_curriculum-11.csv" using 1:2 with lines lw 1 lc 1 title "s1", \
     "tilt_curriculum-11.csv" using 1:3 with lines lw 1 lc 2 title "s2", \
     "tilt_curriculum-11.csv" using 1:4 with lines lw 1 lc 3 title "s3"
set title "curriculum-11: p_{k+1} against p_k, the pitch maxima (Fig. 11)"
set xlabel 'p_k (deg)'
set ylabel 'p_{k+1} (deg)'
set xrange [12.80:15.88]
set yrange [12.80:15.88]
plot x with lines dt 2 lc rgb '#888888' notitle, \
     "return_curriculum-11.csv" using 2:3 with points pt 7 ps 0.6 lc 1 title "s1"
set title "curriculum-14-fine: pitch, the last 3 s (Fig. 10)"
set xlabel 't (s)'
set ylabel 'pitch (deg)'
set autoscale xy
plot "tilt_curriculum-14-fine.csv" using 1:2 with lines lw 1 lc 1 title "s1", \
     "tilt_curriculum-14-fine.csv" using 1:3 with lines lw 1 lc 2 title "s2", \
     "tilt_curriculum-14-fine.csv" using 1:4 with lines lw 1 lc 3 title "s3"
set title "curriculum-14-fine: p_{k+1} against p_k, the pitch maxima (Fig. 11)"
set xlabel 'p_k (deg)'
set ylabel 'p_{k+1} (deg)'
set xrange [15.39:18.26]
set yrange [15.39:18.26]
plot x with lines dt 2 lc rgb '#888888' notitle, \
     "return_curriculum-14-fine.csv" using 2:3 with points pt 7 ps 0.6 lc 1 title "s1"
set title "curriculum-8-oscillation: pitch, the last 3 s (Fig. 10)"
set xlabel 't (s)'
set ylabel 'pitch (deg)'
set autoscale xy
plot "tilt_curriculum-8-oscillation.csv" using 1:2 with lines lw 1 lc 1 title "s1", \
     "tilt_curriculum-8-oscillation.csv" using 1:3 with lines lw 1 lc 2 title "s2", \
     "tilt_curriculum-8-oscillation.csv" using 1:4 with lines lw 1 lc 3 title "s3"
set title "curriculum-8-oscillation: p_{k+1} against p_k, the pitch maxima (Fig. 11)"
set xlabel 'p_k (deg)'
set ylabel 'p_{k+1} (deg)'
set xrange [9.34:15.43]
set yrange [9.34:15.43]
plot x with lines dt 2 lc rgb '#888888' notitle, \
     "return_curriculum-8-oscillation.csv" using 2:3 with points pt 7 ps 0.6 lc 1 title "s1", \
     "return_curriculum-8-oscillation.csv" using 4:5 with points pt 7 ps 0.6 lc 2 title "s2", \
     "return_curriculum-8-oscillation.csv" using 6:7 with points pt 7 ps 0.6 lc 3 title "s3"
set title "curriculum-11-oscillation: pitch, the last 3 s (Fig. 10)"
set xlabel 't (s)'
set ylabel 'pitch (deg)'
set autoscale xy
plot "tilt_curriculum-11-oscillation.csv" using 1:2 with lines lw 1 lc 1 title "s1", \
     "tilt_curriculum-11-oscillation.csv" using 1:3 with lines lw 1 lc 2 title "s2", \
     "tilt_curriculum-11-oscillation.csv" using 1:4 with lines lw 1 lc 3 title "s3"
set title "curriculum-11-oscillation: p_{k+1} against p_k, the pitch maxima (Fig. 11)"
set xlabel 'p_k (deg)'
set ylabel 'p_{k+1} (deg)'
set xrange [12.74:20.65]
set yrange [12.74:20.65]
plot x with lines dt 2 lc rgb '#888888' notitle, \
     "return_curriculum-11-oscillation.csv" using 2:3 with points pt 7 ps 0.6 lc 1 title "s1", \
     "return_curriculum-11-oscillation.csv" using 4:5 with points pt 7 ps 0.6 lc 2 title "s2", \
     "return_curriculum-11-oscillation.csv" using 6:7 with points pt 7 ps 0.6 lc 3 title "s3"
set title "curriculum-14-oscillation: pitch, the last 3 s (Fig. 10)"
set xlabel 't (s)'
set ylabel 'pitch (deg)'
set autoscale xy
plot "tilt_curriculum-14-oscillation.csv" using 1:2 with lines lw 1 lc 1 title "s1", \
     "tilt_curriculum-14-oscillation.csv" using 1:3 with lines lw 1 lc 2 title "s2", \
     "tilt_curriculum-14-oscillation.csv" using 1:4 with lines lw 1 lc 3 title "s3"
set title "curriculum-14-oscillation: p_{k+1} against p_k, the pitch maxima (Fig. 11)"
set xlabel 'p_k (deg)'
set ylabel 'p_{k+1} (deg)'
set xrange [15.41:24.20]
set yrange [15.41:24.20]
plot x with lines dt 2 lc rgb '#888888' notitle, \
     "return_curriculum-14-oscillation.csv" using 2:3 with points pt 7 ps 0.6 lc 1 title "s1", \
     "return_curriculum-14-oscillation.csv" using 4:5 with points pt 7 ps 0.6 lc 2 title "s2", \
     "return_curriculum-14-oscillation.csv" using 6:7 with points pt 7 ps 0.6 lc 3 title "s3"
set title "curriculum-20-oscillation: pitch, the last 3 s (Fig. 10)"
set xlabel 't (s)'
set ylabel 'pitch (deg)'
set autoscale xy
plot "tilt_curriculum-20-oscillation.csv" using 1:2 with lines lw 1 lc 1 title "s1", \
     "tilt_curriculum-20-oscillation.csv" using 1:3 with lines lw 1 lc 2 title "s2", \
     "tilt_curriculum-20-oscillation.csv" using 1:4 with lines lw 1 lc 3 title "s3"
set title "curriculum-20-oscillation: p_{k+1} against p_k, the pitch maxima (Fig. 11)"
set xlabel 'p_k (deg)'
set ylabel 'p_{k+1} (deg)'
set xrange [19.92:22.77]
set yrange [19.92:22.77]
plot x with lines dt 2 lc rgb '#888888' notitle, \
     "return_curriculum-20-oscillation.csv" using 2:3 with points pt 7 ps 0.6 lc 1 title "s1", \
     "return_curriculum-20-oscillation.csv" using 4:5 with points pt 7 ps 0.6 lc 2 title "s2", \
     "return_curriculum-20-oscillation.csv" using 6:7 with points pt 7 ps 0.6 lc 3 title "s3"
set title "ode-8-oscillation: pitch, the last 3 s (Fig. 10)"
set xlabel 't (s)'
set ylabel 'pitch (deg)'
set autoscale xy
plot "tilt_ode-8-oscillation.csv" using 1:2 with lines lw 1 lc 1 title "s1", \
     "tilt_ode-8-oscillation.csv" using 1:3 with lines lw 1 lc 2 title "s2", \
     "tilt_ode-8-oscillation.csv" using 1:4 with lines lw 1 lc 3 title "s3", \
     "tilt_ode-8-oscillation.csv" using 1:5 with lines lw 1 lc 4 title "s4", \
     "tilt_ode-8-oscillation.csv" using 1:6 with lines lw 1 lc 5 title "s5", \
     "tilt_ode-8-oscillation.csv" using 1:7 with lines lw 1 lc 6 title "s6", \
     "tilt_ode-8-oscillation.csv" using 1:8 with lines lw 1 lc 7 title "s7", \
     "tilt_ode-8-oscillation.csv" using 1:9 with lines lw 1 lc 8 title "s8", \
     "tilt_ode-8-oscillation.csv" using 1:10 with lines lw 1 lc 1 dt 4 title "s9", \
     "tilt_ode-8-oscillation.csv" using 1:11 with lines lw 1 lc 2 dt 4 title "s10", \
     "tilt_ode-8-oscillation.csv" using 1:12 with lines lw 1 lc 3 dt 4 title "s11", \
     "tilt_ode-8-oscillation.csv" using 1:13 with lines lw 1 lc 4 dt 4 title "s12", \
     "tilt_ode-8-oscillation.csv" using 1:14 with lines lw 1 lc 5 dt 4 title "s13", \
     "tilt_ode-8-oscillation.csv" using 1:15 with lines lw 1 lc 6 dt 4 title "s14", \
     "tilt_ode-8-oscillation.csv" using 1:16 with lines lw 1 lc 7 dt 4 title "s15", \
     "tilt_ode-8-oscillation.csv" using 1:17 with lines lw 1 lc 8 dt 4 title "s16", \
     "tilt_ode-8-oscillation.csv" using 1:18 with lines lw 1 lc 1 dt 3 title "s17", \
     "tilt_ode-8-oscillation.csv" using 1:19 with lines lw 1 lc 2 dt 3 title "s18", \
     "tilt_ode-8-oscillation.csv" using 1:20 with lines lw 1 lc 3 dt 3 title "s19", \
     "tilt_ode-8-oscillation.csv" using 1:21 with lines lw 1 lc 4 dt 3 title "s20"
set title "ode-8-oscillation: p_{k+1} against p_k, the pitch maxima (Fig. 11)"
set xlabel 'p_k (deg)'
set ylabel 'p_{k+1} (deg)'
set xrange [8.60:19.54]
set yrange [8.60:19.54]
plot x with lines dt 2 lc rgb '#888888' notitle, \
     "return_ode-8-oscillation.csv" using 2:3 with points pt 7 ps 0.6 lc 1 title "s1", \
     "return_ode-8-oscillation.csv" using 4:5 with points pt 7 ps 0.6 lc 2 title "s2", \
     "return_ode-8-oscillation.csv" using 6:7 with points pt 7 ps 0.6 lc 3 title "s3", \
     "return_ode-8-oscillation.csv" using 8:9 with points pt 7 ps 0.6 lc 4 title "s4", \
     "return_ode-8-oscillation.csv" using 10:11 with points pt 7 ps 0.6 lc 5 title "s5", \
     "return_ode-8-oscillation.csv" using 12:13 with points pt 7 ps 0.6 lc 6 title "s6", \
     "return_ode-8-oscillation.csv" using 14:15 with points pt 7 ps 0.6 lc 7 title "s7", \
     "return_ode-8-oscillation.csv" using 16:17 with points pt 7 ps 0.6 lc 8 title "s8", \
     "return_ode-8-oscillation.csv" using 18:19 with points pt 5 ps 0.6 lc 1 title "s9", \
     "return_ode-8-oscillation.csv" using 20:21 with points pt 5 ps 0.6 lc 2 title "s10", \
     "return_ode-8-oscillation.csv" using 22:23 with points pt 5 ps 0.6 lc 3 title "s11", \
     "return_ode-8-oscillation.csv" using 24:25 with points pt 5 ps 0.6 lc 4 title "s12", \
     "return_ode-8-oscillation.csv" using 26:27 with points pt 5 ps 0.6 lc 5 title "s13", \
     "return_ode-8-oscillation.csv" using 28:29 with points pt 5 ps 0.6 lc 6 title "s14", \
     "return_ode-8-oscillation.csv" using 30:31 with points pt 5 ps 0.6 lc 7 title "s15", \
     "return_ode-8-oscillation.csv" using 32:33 with points pt 5 ps 0.6 lc 8 title "s16", \
     "return_ode-8-oscillation.csv" using 34:35 with points pt 9 ps 0.6 lc 1 title "s17", \
     "return_ode-8-oscillation.csv" using 36:37 with points pt 9 ps 0.6 lc 2 title "s18", \
     "return_ode-8-oscillation.csv" using 38:39 with points pt 9 ps 0.6 lc 3 title "s19", \
     "return_ode-8-oscillation.csv" using 40:41 with points pt 9 ps 0.6 lc 4 title "s20"
set title "ode-11-oscillation: pitch, the last 3 s (Fig. 10)"
set xlabel 't (s)'
set ylabel 'pitch (deg)'
set autoscale xy
plot "tilt_ode-11-oscillation.csv" using 1:2 with lines lw 1 lc 1 title "s1", \
     "tilt_ode-11-oscillation.csv" using 1:3 with lines lw 1 lc 2 title "s2", \
     "tilt_ode-11-oscillation.csv" using 1:4 with lines lw 1 lc 3 title "s3"
set title "ode-11-oscillation: p_{k+1} against p_k, the pitch maxima (Fig. 11)"
set xlabel 'p_k (deg)'
set ylabel 'p_{k+1} (deg)'
set xrange [11.01:17.45]
set yrange [11.01:17.45]
plot x with lines dt 2 lc rgb '#888888' notitle, \
     "return_ode-11-oscillation.csv" using 2:3 with points pt 7 ps 0.6 lc 1 title "s1", \
     "return_ode-11-oscillation.csv" using 6:7 with points pt 7 ps 0.6 lc 3 title "s3"
set title "ode-14-oscillation: pitch, the last 3 s (Fig. 10)"
set xlabel 't (s)'
set ylabel 'pitch (deg)'
set autoscale xy
plot "tilt_ode-14-oscillation.csv" using 1:2 with lines lw 1 lc 1 title "s1", \
     "tilt_ode-14-oscillation.csv" using 1:3 with lines lw 1 lc 2 title "s2", \
     "tilt_ode-14-oscillation.csv" using 1:4 with lines lw 1 lc 3 title "s3"
set title "ode-14-oscillation: p_{k+1} against p_k, the pitch maxima (Fig. 11)"
set xlabel 'p_k (deg)'
set ylabel 'p_{k+1} (deg)'
set xrange [13.90:15.79]
set yrange [13.90:15.79]
plot x with lines dt 2 lc rgb '#888888' notitle, \
     "return_ode-14-oscillation.csv" using 2:3 with points pt 7 ps 0.6 lc 1 title "s1", \
     "return_ode-14-oscillation.csv" using 4:5 with points pt 7 ps 0.6 lc 2 title "s2", \
     "return_ode-14-oscillation.csv" using 6:7 with points pt 7 ps 0.6 lc 3 title "s3"
set title "ode-17-oscillation: pitch, the last 3 s (Fig. 10)"
set xlabel 't (s)'
set ylabel 'pitch (deg)'
set autoscale xy
plot "tilt_ode-17-oscillation.csv" using 1:2 with lines lw 1 lc 1 title "s1", \
     "tilt_ode-17-oscillation.csv" using 1:3 with lines lw 1 lc 2 title "s2", \
     "tilt_ode-17-oscillation.csv" using 1:4 with lines lw 1 lc 3 title "s3"
set title "ode-17-oscillation: p_{k+1} against p_k, the pitch maxima (Fig. 11)"
set xlabel 'p_k (deg)'
set ylabel 'p_{k+1} (deg)'
set xrange [17.68:18.05]
set yrange [17.68:18.05]
plot x with lines dt 2 lc rgb '#888888' notitle, \
     "return_ode-17-oscillation.csv" using 4:5 with points pt 7 ps 0.6 lc 2 title "s2", \
     "return_ode-17-oscillation.csv" using 6:7 with points pt 7 ps 0.6 lc 3 title "s3"
set title "ode-20-oscillation: pitch, the last 3 s (Fig. 10)"
set xlabel 't (s)'
set ylabel 'pitch (deg)'
set autoscale xy
plot "tilt_ode-20-oscillation.csv" using 1:2 with lines lw 1 lc 1 title "s1", \
     "tilt_ode-20-oscillation.csv" using 1:3 with lines lw 1 lc 2 title "s2", \
     "tilt_ode-20-oscillation.csv" using 1:4 with lines lw 1 lc 3 title "s3"
set title "ode-20-oscillation: p_{k+1} against p_k, the pitch maxima (Fig. 11)"
set xlabel 'p_k (deg)'
set ylabel 'p_{k+1} (deg)'
set xrange [19.93:21.22]
set yrange [19.93:21.22]
plot x with lines dt 2 lc rgb '#888888' notitle, \
     "return_ode-20-oscillation.csv" using 2:3 with points pt 7 ps 0.6 lc 1 title "s1", \
     "return_ode-20-oscillation.csv" using 6:7 with points pt 7 ps 0.6 lc 3 title "s3"
set title "slope14-rate: pitch, the last 3 s (Fig. 10)"
set xlabel 't (s)'
set ylabel 'pitch (deg)'
set autoscale xy
plot "tilt_slope14-rate.csv" using 1:2 with lines lw 1 lc 1 title "s1", \
     "tilt_slope14-rate.csv" using 1:3 with lines lw 1 lc 2 title "s2", \
     "tilt_slope14-rate.csv" using 1:4 with lines lw 1 lc 3 title "s3"
set title "slope14-rate: p_{k+1} against p_k, the pitch maxima (Fig. 11)"
set xlabel 'p_k (deg)'
set ylabel 'p_{k+1} (deg)'
set xrange [13.94:14.15]
set yrange [13.94:14.15]
plot x with lines dt 2 lc rgb '#888888' notitle, \
     "return_slope14-rate.csv" using 2:3 with points pt 7 ps 0.6 lc 1 title "s1", \
     "return_slope14-rate.csv" using 6:7 with points pt 7 ps 0.6 lc 3 title "s3"
set title "slope20-rate: pitch, the last 3 s (Fig. 10)"
set xlabel 't (s)'
set ylabel 'pitch (deg)'
set autoscale xy
plot "tilt_slope20-rate.csv" using 1:2 with lines lw 1 lc 1 title "s1", \
     "tilt_slope20-rate.csv" using 1:3 with lines lw 1 lc 2 title "s2", \
     "tilt_slope20-rate.csv" using 1:4 with lines lw 1 lc 3 title "s3"
set title "slope20-rate: p_{k+1} against p_k, the pitch maxima (Fig. 11)"
set xlabel 'p_k (deg)'
set ylabel 'p_{k+1} (deg)'
set xrange [19.97:20.18]
set yrange [19.97:20.18]
plot x with lines dt 2 lc rgb '#888888' notitle, \
     "return_slope20-rate.csv" using 4:5 with points pt 7 ps 0.6 lc 2 title "s2", \
     "return_slope20-rate.csv" using 6:7 with points pt 7 ps 0.6 lc 3 title "s3"
set title "ode-long-10-oscillation: pitch, the last 3 s (Fig. 10)"
set xlabel 't (s)'
set ylabel 'pitch (deg)'
set autoscale xy
plot "tilt_ode-long-10-oscillation.csv" using 1:2 with lines lw 1 lc 1 title "s1", \
     "tilt_ode-long-10-oscillation.csv" using 1:3 with lines lw 1 lc 2 title "s2", \
     "tilt_ode-long-10-oscillation.csv" using 1:4 with lines lw 1 lc 3 title "s3", \
     "tilt_ode-long-10-oscillation.csv" using 1:5 with lines lw 1 lc 4 title "s4", \
     "tilt_ode-long-10-oscillation.csv" using 1:6 with lines lw 1 lc 5 title "s5", \
     "tilt_ode-long-10-oscillation.csv" using 1:7 with lines lw 1 lc 6 title "s6", \
     "tilt_ode-long-10-oscillation.csv" using 1:8 with lines lw 1 lc 7 title "s7", \
     "tilt_ode-long-10-oscillation.csv" using 1:9 with lines lw 1 lc 8 title "s8", \
     "tilt_ode-long-10-oscillation.csv" using 1:10 with lines lw 1 lc 1 dt 4 title "s9", \
     "tilt_ode-long-10-oscillation.csv" using 1:11 with lines lw 1 lc 2 dt 4 title "s10", \
     "tilt_ode-long-10-oscillation.csv" using 1:12 with lines lw 1 lc 3 dt 4 title "s11", \
     "tilt_ode-long-10-oscillation.csv" using 1:13 with lines lw 1 lc 4 dt 4 title "s12", \
     "tilt_ode-long-10-oscillation.csv" using 1:14 with lines lw 1 lc 5 dt 4 title "s13", \
     "tilt_ode-long-10-oscillation.csv" using 1:15 with lines lw 1 lc 6 dt 4 title "s14", \
     "tilt_ode-long-10-oscillation.csv" using 1:16 with lines lw 1 lc 7 dt 4 title "s15", \
     "tilt_ode-long-10-oscillation.csv" using 1:17 with lines lw 1 lc 8 dt 4 title "s16", \
     "tilt_ode-long-10-oscillation.csv" using 1:18 with lines lw 1 lc 1 dt 3 title "s17", \
     "tilt_ode-long-10-oscillation.csv" using 1:19 with lines lw 1 lc 2 dt 3 title "s18", \
     "tilt_ode-long-10-oscillation.csv" using 1:20 with lines lw 1 lc 3 dt 3 title "s19", \
     "tilt_ode-long-10-oscillation.csv" using 1:21 with lines lw 1 lc 4 dt 3 title "s20"
set title "ode-long-10-oscillation: p_{k+1} against p_k, the pitch maxima (Fig. 11)"
set xlabel 'p_k (deg)'
set ylabel 'p_{k+1} (deg)'
set xrange [8.40:19.32]
set yrange [8.40:19.32]
plot x with lines dt 2 lc rgb '#888888' notitle, \
     "return_ode-long-10-oscillation.csv" using 2:3 with points pt 7 ps 0.6 lc 1 title "s1", \
     "return_ode-long-10-oscillation.csv" using 4:5 with points pt 7 ps 0.6 lc 2 title "s2", \
     "return_ode-long-10-oscillation.csv" using 6:7 with points pt 7 ps 0.6 lc 3 title "s3", \
     "return_ode-long-10-oscillation.csv" using 8:9 with points pt 7 ps 0.6 lc 4 title "s4", \
     "return_ode-long-10-oscillation.csv" using 10:11 with points pt 7 ps 0.6 lc 5 title "s5", \
     "return_ode-long-10-oscillation.csv" using 12:13 with points pt 7 ps 0.6 lc 6 title "s6", \
     "return_ode-long-10-oscillation.csv" using 14:15 with points pt 7 ps 0.6 lc 7 title "s7", \
     "return_ode-long-10-oscillation.csv" using 16:17 with points pt 7 ps 0.6 lc 8 title "s8", \
     "return_ode-long-10-oscillation.csv" using 20:21 with points pt 5 ps 0.6 lc 2 title "s10", \
     "return_ode-long-10-oscillation.csv" using 22:23 with points pt 5 ps 0.6 lc 3 title "s11", \
     "return_ode-long-10-oscillation.csv" using 24:25 with points pt 5 ps 0.6 lc 4 title "s12", \
     "return_ode-long-10-oscillation.csv" using 26:27 with points pt 5 ps 0.6 lc 5 title "s13", \
     "return_ode-long-10-oscillation.csv" using 32:33 with points pt 5 ps 0.6 lc 8 title "s16", \
     "return_ode-long-10-oscillation.csv" using 34:35 with points pt 9 ps 0.6 lc 1 title "s17", \
     "return_ode-long-10-oscillation.csv" using 36:37 with points pt 9 ps 0.6 lc 2 title "s18", \
     "return_ode-long-10-oscillation.csv" using 38:39 with points pt 9 ps 0.6 lc 3 title "s19", \
     "return_ode-long-10-oscillation.csv" using 40:41 with points pt 9 ps 0.6 lc 4 title "s20"
set title "ode-long-12-oscillation: pitch, the last 3 s (Fig. 10)"
set xlabel 't (s)'
set ylabel 'pitch (deg)'
set autoscale xy
plot "tilt_ode-long-12-oscillation.csv" using 1:2 with lines lw 1 lc 1 title "s1", \
     "tilt_ode-long-12-oscillation.csv" using 1:3 with lines lw 1 lc 2 title "s2", \
     "tilt_ode-long-12-oscillation.csv" using 1:4 with lines lw 1 lc 3 title "s3", \
     "tilt_ode-long-12-oscillation.csv" using 1:5 with lines lw 1 lc 4 title "s4", \
     "tilt_ode-long-12-oscillation.csv" using 1:6 with lines lw 1 lc 5 title "s5", \
     "tilt_ode-long-12-oscillation.csv" using 1:7 with lines lw 1 lc 6 title "s6", \
     "tilt_ode-long-12-oscillation.csv" using 1:8 with lines lw 1 lc 7 title "s7", \
     "tilt_ode-long-12-oscillation.csv" using 1:9 with lines lw 1 lc 8 title "s8", \
     "tilt_ode-long-12-oscillation.csv" using 1:10 with lines lw 1 lc 1 dt 4 title "s9", \
     "tilt_ode-long-12-oscillation.csv" using 1:11 with lines lw 1 lc 2 dt 4 title "s10", \
     "tilt_ode-long-12-oscillation.csv" using 1:12 with lines lw 1 lc 3 dt 4 title "s11", \
     "tilt_ode-long-12-oscillation.csv" using 1:13 with lines lw 1 lc 4 dt 4 title "s12", \
     "tilt_ode-long-12-oscillation.csv" using 1:14 with lines lw 1 lc 5 dt 4 title "s13", \
     "tilt_ode-long-12-oscillation.csv" using 1:15 with lines lw 1 lc 6 dt 4 title "s14", \
     "tilt_ode-long-12-oscillation.csv" using 1:16 with lines lw 1 lc 7 dt 4 title "s15", \
     "tilt_ode-long-12-oscillation.csv" using 1:17 with lines lw 1 lc 8 dt 4 title "s16", \
     "tilt_ode-long-12-oscillation.csv" using 1:18 with lines lw 1 lc 1 dt 3 title "s17", \
     "tilt_ode-long-12-oscillation.csv" using 1:19 with lines lw 1 lc 2 dt 3 title "s18", \
     "tilt_ode-long-12-oscillation.csv" using 1:20 with lines lw 1 lc 3 dt 3 title "s19", \
     "tilt_ode-long-12-oscillation.csv" using 1:21 with lines lw 1 lc 4 dt 3 title "s20"
set title "ode-long-12-oscillation: p_{k+1} against p_k, the pitch maxima (Fig. 11)"
set xlabel 'p_k (deg)'
set ylabel 'p_{k+1} (deg)'
set xrange [11.49:22.56]
set yrange [11.49:22.56]
plot x with lines dt 2 lc rgb '#888888' notitle, \
     "return_ode-long-12-oscillation.csv" using 2:3 with points pt 7 ps 0.6 lc 1 title "s1", \
     "return_ode-long-12-oscillation.csv" using 8:9 with points pt 7 ps 0.6 lc 4 title "s4", \
     "return_ode-long-12-oscillation.csv" using 10:11 with points pt 7 ps 0.6 lc 5 title "s5", \
     "return_ode-long-12-oscillation.csv" using 12:13 with points pt 7 ps 0.6 lc 6 title "s6", \
     "return_ode-long-12-oscillation.csv" using 14:15 with points pt 7 ps 0.6 lc 7 title "s7", \
     "return_ode-long-12-oscillation.csv" using 16:17 with points pt 7 ps 0.6 lc 8 title "s8", \
     "return_ode-long-12-oscillation.csv" using 20:21 with points pt 5 ps 0.6 lc 2 title "s10", \
     "return_ode-long-12-oscillation.csv" using 22:23 with points pt 5 ps 0.6 lc 3 title "s11", \
     "return_ode-long-12-oscillation.csv" using 26:27 with points pt 5 ps 0.6 lc 5 title "s13", \
     "return_ode-long-12-oscillation.csv" using 28:29 with points pt 5 ps 0.6 lc 6 title "s14", \
     "return_ode-long-12-oscillation.csv" using 30:31 with points pt 5 ps 0.6 lc 7 title "s15", \
     "return_ode-long-12-oscillation.csv" using 32:33 with points pt 5 ps 0.6 lc 8 title "s16", \
     "return_ode-long-12-oscillation.csv" using 36:37 with points pt 9 ps 0.6 lc 2 title "s18", \
     "return_ode-long-12-oscillation.csv" using 38:39 with points pt 9 ps 0.6 lc 3 title "s19", \
     "return_ode-long-12-oscillation.csv" using 40:41 with points pt 9 ps 0.6 lc 4 title "s20"
set title "ode-long-14-oscillation: pitch, the last 3 s (Fig. 10)"
set xlabel 't (s)'
set ylabel 'pitch (deg)'
set autoscale xy
plot "tilt_ode-long-14-oscillation.csv" using 1:2 with lines lw 1 lc 1 title "s1", \
     "tilt_ode-long-14-oscillation.csv" using 1:3 with lines lw 1 lc 2 title "s2", \
     "tilt_ode-long-14-oscillation.csv" using 1:4 with lines lw 1 lc 3 title "s3", \
     "tilt_ode-long-14-oscillation.csv" using 1:5 with lines lw 1 lc 4 title "s4", \
     "tilt_ode-long-14-oscillation.csv" using 1:6 with lines lw 1 lc 5 title "s5", \
     "tilt_ode-long-14-oscillation.csv" using 1:7 with lines lw 1 lc 6 title "s6", \
     "tilt_ode-long-14-oscillation.csv" using 1:8 with lines lw 1 lc 7 title "s7", \
     "tilt_ode-long-14-oscillation.csv" using 1:9 with lines lw 1 lc 8 title "s8", \
     "tilt_ode-long-14-oscillation.csv" using 1:10 with lines lw 1 lc 1 dt 4 title "s9", \
     "tilt_ode-long-14-oscillation.csv" using 1:11 with lines lw 1 lc 2 dt 4 title "s10", \
     "tilt_ode-long-14-oscillation.csv" using 1:12 with lines lw 1 lc 3 dt 4 title "s11", \
     "tilt_ode-long-14-oscillation.csv" using 1:13 with lines lw 1 lc 4 dt 4 title "s12", \
     "tilt_ode-long-14-oscillation.csv" using 1:14 with lines lw 1 lc 5 dt 4 title "s13", \
     "tilt_ode-long-14-oscillation.csv" using 1:15 with lines lw 1 lc 6 dt 4 title "s14", \
     "tilt_ode-long-14-oscillation.csv" using 1:16 with lines lw 1 lc 7 dt 4 title "s15", \
     "tilt_ode-long-14-oscillation.csv" using 1:17 with lines lw 1 lc 8 dt 4 title "s16", \
     "tilt_ode-long-14-oscillation.csv" using 1:18 with lines lw 1 lc 1 dt 3 title "s17", \
     "tilt_ode-long-14-oscillation.csv" using 1:19 with lines lw 1 lc 2 dt 3 title "s18", \
     "tilt_ode-long-14-oscillation.csv" using 1:20 with lines lw 1 lc 3 dt 3 title "s19", \
     "tilt_ode-long-14-oscillation.csv" using 1:21 with lines lw 1 lc 4 dt 3 title "s20"
set title "ode-long-14-oscillation: p_{k+1} against p_k, the pitch maxima (Fig. 11)"
set xlabel 'p_k (deg)'
set ylabel 'p_{k+1} (deg)'
set xrange [13.71:20.03]
set yrange [13.71:20.03]
plot x with lines dt 2 lc rgb '#888888' notitle, \
     "return_ode-long-14-oscillation.csv" using 4:5 with points pt 7 ps 0.6 lc 2 title "s2", \
     "return_ode-long-14-oscillation.csv" using 8:9 with points pt 7 ps 0.6 lc 4 title "s4", \
     "return_ode-long-14-oscillation.csv" using 10:11 with points pt 7 ps 0.6 lc 5 title "s5", \
     "return_ode-long-14-oscillation.csv" using 12:13 with points pt 7 ps 0.6 lc 6 title "s6", \
     "return_ode-long-14-oscillation.csv" using 14:15 with points pt 7 ps 0.6 lc 7 title "s7", \
     "return_ode-long-14-oscillation.csv" using 18:19 with points pt 5 ps 0.6 lc 1 title "s9", \
     "return_ode-long-14-oscillation.csv" using 20:21 with points pt 5 ps 0.6 lc 2 title "s10", \
     "return_ode-long-14-oscillation.csv" using 22:23 with points pt 5 ps 0.6 lc 3 title "s11", \
     "return_ode-long-14-oscillation.csv" using 24:25 with points pt 5 ps 0.6 lc 4 title "s12", \
     "return_ode-long-14-oscillation.csv" using 28:29 with points pt 5 ps 0.6 lc 6 title "s14", \
     "return_ode-long-14-oscillation.csv" using 30:31 with points pt 5 ps 0.6 lc 7 title "s15", \
     "return_ode-long-14-oscillation.csv" using 36:37 with points pt 9 ps 0.6 lc 2 title "s18", \
     "return_ode-long-14-oscillation.csv" using 38:39 with points pt 9 ps 0.6 lc 3 title "s19", \
     "return_ode-long-14-oscillation.csv" using 40:41 with points pt 9 ps 0.6 lc 4 title "s20"
set title "ode-long-16-oscillation: pitch, the last 3 s (Fig. 10)"
set xlabel 't (s)'
set ylabel 'pitch (deg)'
set autoscale xy
plot "tilt_ode-long-16-oscillation.csv" using 1:2 with lines lw 1 lc 1 title "s1", \
     "tilt_ode-long-16-oscillation.csv" using 1:3 with lines lw 1 lc 2 title "s2", \
     "tilt_ode-long-16-oscillation.csv" using 1:4 with lines lw 1 lc 3 title "s3", \
     "tilt_ode-long-16-oscillation.csv" using 1:5 with lines lw 1 lc 4 title "s4", \
     "tilt_ode-long-16-oscillation.csv" using 1:6 with lines lw 1 lc 5 title "s5", \
     "tilt_ode-long-16-oscillation.csv" using 1:7 with lines lw 1 lc 6 title "s6", \
     "tilt_ode-long-16-oscillation.csv" using 1:8 with lines lw 1 lc 7 title "s7", \
     "tilt_ode-long-16-oscillation.csv" using 1:9 with lines lw 1 lc 8 title "s8", \
     "tilt_ode-long-16-oscillation.csv" using 1:10 with lines lw 1 lc 1 dt 4 title "s9", \
     "tilt_ode-long-16-oscillation.csv" using 1:11 with lines lw 1 lc 2 dt 4 title "s10", \
     "tilt_ode-long-16-oscillation.csv" using 1:12 with lines lw 1 lc 3 dt 4 title "s11", \
     "tilt_ode-long-16-oscillation.csv" using 1:13 with lines lw 1 lc 4 dt 4 title "s12", \
     "tilt_ode-long-16-oscillation.csv" using 1:14 with lines lw 1 lc 5 dt 4 title "s13", \
     "tilt_ode-long-16-oscillation.csv" using 1:15 with lines lw 1 lc 6 dt 4 title "s14", \
     "tilt_ode-long-16-oscillation.csv" using 1:16 with lines lw 1 lc 7 dt 4 title "s15", \
     "tilt_ode-long-16-oscillation.csv" using 1:17 with lines lw 1 lc 8 dt 4 title "s16", \
     "tilt_ode-long-16-oscillation.csv" using 1:18 with lines lw 1 lc 1 dt 3 title "s17", \
     "tilt_ode-long-16-oscillation.csv" using 1:19 with lines lw 1 lc 2 dt 3 title "s18", \
     "tilt_ode-long-16-oscillation.csv" using 1:20 with lines lw 1 lc 3 dt 3 title "s19", \
     "tilt_ode-long-16-oscillation.csv" using 1:21 with lines lw 1 lc 4 dt 3 title "s20"
set title "ode-long-16-oscillation: p_{k+1} against p_k, the pitch maxima (Fig. 11)"
set xlabel 'p_k (deg)'
set ylabel 'p_{k+1} (deg)'
set xrange [15.69:22.52]
set yrange [15.69:22.52]
plot x with lines dt 2 lc rgb '#888888' notitle, \
     "return_ode-long-16-oscillation.csv" using 2:3 with points pt 7 ps 0.6 lc 1 title "s1", \
     "return_ode-long-16-oscillation.csv" using 4:5 with points pt 7 ps 0.6 lc 2 title "s2", \
     "return_ode-long-16-oscillation.csv" using 6:7 with points pt 7 ps 0.6 lc 3 title "s3", \
     "return_ode-long-16-oscillation.csv" using 8:9 with points pt 7 ps 0.6 lc 4 title "s4", \
     "return_ode-long-16-oscillation.csv" using 10:11 with points pt 7 ps 0.6 lc 5 title "s5", \
     "return_ode-long-16-oscillation.csv" using 12:13 with points pt 7 ps 0.6 lc 6 title "s6", \
     "return_ode-long-16-oscillation.csv" using 14:15 with points pt 7 ps 0.6 lc 7 title "s7", \
     "return_ode-long-16-oscillation.csv" using 16:17 with points pt 7 ps 0.6 lc 8 title "s8", \
     "return_ode-long-16-oscillation.csv" using 18:19 with points pt 5 ps 0.6 lc 1 title "s9", \
     "return_ode-long-16-oscillation.csv" using 22:23 with points pt 5 ps 0.6 lc 3 title "s11", \
     "return_ode-long-16-oscillation.csv" using 24:25 with points pt 5 ps 0.6 lc 4 title "s12", \
     "return_ode-long-16-oscillation.csv" using 26:27 with points pt 5 ps 0.6 lc 5 title "s13", \
     "return_ode-long-16-oscillation.csv" using 28:29 with points pt 5 ps 0.6 lc 6 title "s14", \
     "return_ode-long-16-oscillation.csv" using 30:31 with points pt 5 ps 0.6 lc 7 title "s15", \
     "return_ode-long-16-oscillation.csv" using 36:37 with points pt 9 ps 0.6 lc 2 title "s18", \
     "return_ode-long-16-oscillation.csv" using 38:39 with points pt 9 ps 0.6 lc 3 title "s19", \
     "return_ode-long-16-oscillation.csv" using 40:41 with points pt 9 ps 0.6 lc 4 title "s20"
set title "ode-long-18-oscillation: pitch, the last 3 s (Fig. 10)"
set xlabel 't (s)'
set ylabel 'pitch (deg)'
set autoscale xy
plot "tilt_ode-long-18-oscillation.csv" using 1:2 with lines lw 1 lc 1 title "s1", \
     "tilt_ode-long-18-oscillation.csv" using 1:3 with lines lw 1 lc 2 title "s2", \
     "tilt_ode-long-18-oscillation.csv" using 1:4 with lines lw 1 lc 3 title "s3", \
     "tilt_ode-long-18-oscillation.csv" using 1:5 with lines lw 1 lc 4 title "s4", \
     "tilt_ode-long-18-oscillation.csv" using 1:6 with lines lw 1 lc 5 title "s5", \
     "tilt_ode-long-18-oscillation.csv" using 1:7 with lines lw 1 lc 6 title "s6", \
     "tilt_ode-long-18-oscillation.csv" using 1:8 with lines lw 1 lc 7 title "s7", \
     "tilt_ode-long-18-oscillation.csv" using 1:9 with lines lw 1 lc 8 title "s8", \
     "tilt_ode-long-18-oscillation.csv" using 1:10 with lines lw 1 lc 1 dt 4 title "s9", \
     "tilt_ode-long-18-oscillation.csv" using 1:11 with lines lw 1 lc 2 dt 4 title "s10", \
     "tilt_ode-long-18-oscillation.csv" using 1:12 with lines lw 1 lc 3 dt 4 title "s11", \
     "tilt_ode-long-18-oscillation.csv" using 1:13 with lines lw 1 lc 4 dt 4 title "s12", \
     "tilt_ode-long-18-oscillation.csv" using 1:14 with lines lw 1 lc 5 dt 4 title "s13", \
     "tilt_ode-long-18-oscillation.csv" using 1:15 with lines lw 1 lc 6 dt 4 title "s14", \
     "tilt_ode-long-18-oscillation.csv" using 1:16 with lines lw 1 lc 7 dt 4 title "s15", \
     "tilt_ode-long-18-oscillation.csv" using 1:17 with lines lw 1 lc 8 dt 4 title "s16", \
     "tilt_ode-long-18-oscillation.csv" using 1:18 with lines lw 1 lc 1 dt 3 title "s17", \
     "tilt_ode-long-18-oscillation.csv" using 1:19 with lines lw 1 lc 2 dt 3 title "s18", \
     "tilt_ode-long-18-oscillation.csv" using 1:20 with lines lw 1 lc 3 dt 3 title "s19", \
     "tilt_ode-long-18-oscillation.csv" using 1:21 with lines lw 1 lc 4 dt 3 title "s20"
set title "ode-long-18-oscillation: p_{k+1} against p_k, the pitch maxima (Fig. 11)"
set xlabel 'p_k (deg)'
set ylabel 'p_{k+1} (deg)'
set xrange [17.70:24.39]
set yrange [17.70:24.39]
plot x with lines dt 2 lc rgb '#888888' notitle, \
     "return_ode-long-18-oscillation.csv" using 2:3 with points pt 7 ps 0.6 lc 1 title "s1", \
     "return_ode-long-18-oscillation.csv" using 4:5 with points pt 7 ps 0.6 lc 2 title "s2", \
     "return_ode-long-18-oscillation.csv" using 6:7 with points pt 7 ps 0.6 lc 3 title "s3", \
     "return_ode-long-18-oscillation.csv" using 10:11 with points pt 7 ps 0.6 lc 5 title "s5", \
     "return_ode-long-18-oscillation.csv" using 12:13 with points pt 7 ps 0.6 lc 6 title "s6", \
     "return_ode-long-18-oscillation.csv" using 14:15 with points pt 7 ps 0.6 lc 7 title "s7", \
     "return_ode-long-18-oscillation.csv" using 16:17 with points pt 7 ps 0.6 lc 8 title "s8", \
     "return_ode-long-18-oscillation.csv" using 18:19 with points pt 5 ps 0.6 lc 1 title "s9", \
     "return_ode-long-18-oscillation.csv" using 24:25 with points pt 5 ps 0.6 lc 4 title "s12", \
     "return_ode-long-18-oscillation.csv" using 26:27 with points pt 5 ps 0.6 lc 5 title "s13", \
     "return_ode-long-18-oscillation.csv" using 28:29 with points pt 5 ps 0.6 lc 6 title "s14", \
     "return_ode-long-18-oscillation.csv" using 34:35 with points pt 9 ps 0.6 lc 1 title "s17", \
     "return_ode-long-18-oscillation.csv" using 36:37 with points pt 9 ps 0.6 lc 2 title "s18", \
     "return_ode-long-18-oscillation.csv" using 40:41 with points pt 9 ps 0.6 lc 4 title "s20"
set title "ode-long-20-oscillation: pitch, the last 3 s (Fig. 10)"
set xlabel 't (s)'
set ylabel 'pitch (deg)'
set autoscale xy
plot "tilt_ode-long-20-oscillation.csv" using 1:2 with lines lw 1 lc 1 title "s1", \
     "tilt_ode-long-20-oscillation.csv" using 1:3 with lines lw 1 lc 2 title "s2", \
     "tilt_ode-long-20-oscillation.csv" using 1:4 with lines lw 1 lc 3 title "s3", \
     "tilt_ode-long-20-oscillation.csv" using 1:5 with lines lw 1 lc 4 title "s4", \
     "tilt_ode-long-20-oscillation.csv" using 1:6 with lines lw 1 lc 5 title "s5", \
     "tilt_ode-long-20-oscillation.csv" using 1:7 with lines lw 1 lc 6 title "s6", \
     "tilt_ode-long-20-oscillation.csv" using 1:8 with lines lw 1 lc 7 title "s7", \
     "tilt_ode-long-20-oscillation.csv" using 1:9 with lines lw 1 lc 8 title "s8", \
     "tilt_ode-long-20-oscillation.csv" using 1:10 with lines lw 1 lc 1 dt 4 title "s9", \
     "tilt_ode-long-20-oscillation.csv" using 1:11 with lines lw 1 lc 2 dt 4 title "s10", \
     "tilt_ode-long-20-oscillation.csv" using 1:12 with lines lw 1 lc 3 dt 4 title "s11", \
     "tilt_ode-long-20-oscillation.csv" using 1:13 with lines lw 1 lc 4 dt 4 title "s12", \
     "tilt_ode-long-20-oscillation.csv" using 1:14 with lines lw 1 lc 5 dt 4 title "s13", \
     "tilt_ode-long-20-oscillation.csv" using 1:15 with lines lw 1 lc 6 dt 4 title "s14", \
     "tilt_ode-long-20-oscillation.csv" using 1:16 with lines lw 1 lc 7 dt 4 title "s15", \
     "tilt_ode-long-20-oscillation.csv" using 1:17 with lines lw 1 lc 8 dt 4 title "s16", \
     "tilt_ode-long-20-oscillation.csv" using 1:18 with lines lw 1 lc 1 dt 3 title "s17", \
     "tilt_ode-long-20-oscillation.csv" using 1:19 with lines lw 1 lc 2 dt 3 title "s18", \
     "tilt_ode-long-20-oscillation.csv" using 1:20 with lines lw 1 lc 3 dt 3 title "s19", \
     "tilt_ode-long-20-oscillation.csv" using 1:21 with lines lw 1 lc 4 dt 3 title "s20"
set title "ode-long-20-oscillation: p_{k+1} against p_k, the pitch maxima (Fig. 11)"
set xlabel 'p_k (deg)'
set ylabel 'p_{k+1} (deg)'
set xrange [18.83:44.63]
set yrange [18.83:44.63]
plot x with lines dt 2 lc rgb '#888888' notitle, \
     "return_ode-long-20-oscillation.csv" using 2:3 with points pt 7 ps 0.6 lc 1 title "s1", \
     "return_ode-long-20-oscillation.csv" using 6:7 with points pt 7 ps 0.6 lc 3 title "s3", \
     "return_ode-long-20-oscillation.csv" using 8:9 with points pt 7 ps 0.6 lc 4 title "s4", \
     "return_ode-long-20-oscillation.csv" using 10:11 with points pt 7 ps 0.6 lc 5 title "s5", \
     "return_ode-long-20-oscillation.csv" using 12:13 with points pt 7 ps 0.6 lc 6 title "s6", \
     "return_ode-long-20-oscillation.csv" using 14:15 with points pt 7 ps 0.6 lc 7 title "s7", \
     "return_ode-long-20-oscillation.csv" using 16:17 with points pt 7 ps 0.6 lc 8 title "s8", \
     "return_ode-long-20-oscillation.csv" using 18:19 with points pt 5 ps 0.6 lc 1 title "s9", \
     "return_ode-long-20-oscillation.csv" using 28:29 with points pt 5 ps 0.6 lc 6 title "s14", \
     "return_ode-long-20-oscillation.csv" using 34:35 with points pt 9 ps 0.6 lc 1 title "s17", \
     "return_ode-long-20-oscillation.csv" using 40:41 with points pt 9 ps 0.6 lc 4 title "s20"
set title "ode-approach-14-oscillation: pitch, the last 3 s (Fig. 10)"
set xlabel 't (s)'
set ylabel 'pitch (deg)'
set autoscale xy
plot "tilt_ode-approach-14-oscillation.csv" using 1:2 with lines lw 1 lc 1 title "s1", \
     "tilt_ode-approach-14-oscillation.csv" using 1:3 with lines lw 1 lc 2 title "s2", \
     "tilt_ode-approach-14-oscillation.csv" using 1:4 with lines lw 1 lc 3 title "s3"
set title "ode-approach-14-oscillation: p_{k+1} against p_k, the pitch maxima (Fig. 11)"
set xlabel 'p_k (deg)'
set ylabel 'p_{k+1} (deg)'
set xrange [-0.23:3.12]
set yrange [-0.23:3.12]
plot x with lines dt 2 lc rgb '#888888' notitle, \
     "return_ode-approach-14-oscillation.csv" using 2:3 with points pt 7 ps 0.6 lc 1 title "s1", \
     "return_ode-approach-14-oscillation.csv" using 4:5 with points pt 7 ps 0.6 lc 2 title "s2", \
     "return_ode-approach-14-oscillation.csv" using 6:7 with points pt 7 ps 0.6 lc 3 title "s3"
set title "ode-approach-20-oscillation: pitch, the last 3 s (Fig. 10)"
set xlabel 't (s)'
set ylabel 'pitch (deg)'
set autoscale xy
plot "tilt_ode-approach-20-oscillation.csv" using 1:2 with lines lw 1 lc 1 title "s1", \
     "tilt_ode-approach-20-oscillation.csv" using 1:3 with lines lw 1 lc 2 title "s2", \
     "tilt_ode-approach-20-oscillation.csv" using 1:4 with lines lw 1 lc 3 title "s3"
set title "ode-approach-20-oscillation: p_{k+1} against p_k, the pitch maxima (Fig. 11)"
set xlabel 'p_k (deg)'
set ylabel 'p_{k+1} (deg)'
set xrange [-0.08:1.40]
set yrange [-0.08:1.40]
plot x with lines dt 2 lc rgb '#888888' notitle, \
     "return_ode-approach-20-oscillation.csv" using 2:3 with points pt 7 ps 0.6 lc 1 title "s1", \
     "return_ode-approach-20-oscillation.csv" using 4:5 with points pt 7 ps 0.6 lc 2 title "s2", \
     "return_ode-approach-20-oscillation.csv" using 6:7 with points pt 7 ps 0.6 lc 3 title "s3"
set title "ode-foot-14-oscillation: pitch, the last 3 s (Fig. 10)"
set xlabel 't (s)'
set ylabel 'pitch (deg)'
set autoscale xy
plot "tilt_ode-foot-14-oscillation.csv" using 1:2 with lines lw 1 lc 1 title "s1", \
     "tilt_ode-foot-14-oscillation.csv" using 1:3 with lines lw 1 lc 2 title "s2", \
     "tilt_ode-foot-14-oscillation.csv" using 1:4 with lines lw 1 lc 3 title "s3", \
     "tilt_ode-foot-14-oscillation.csv" using 1:5 with lines lw 1 lc 4 title "s4", \
     "tilt_ode-foot-14-oscillation.csv" using 1:6 with lines lw 1 lc 5 title "s5"
set title "ode-foot-14-oscillation: p_{k+1} against p_k, the pitch maxima (Fig. 11)"
set xlabel 'p_k (deg)'
set ylabel 'p_{k+1} (deg)'
set xrange [14.68:17.25]
set yrange [14.68:17.25]
plot x with lines dt 2 lc rgb '#888888' notitle, \
     "return_ode-foot-14-oscillation.csv" using 2:3 with points pt 7 ps 0.6 lc 1 title "s1", \
     "return_ode-foot-14-oscillation.csv" using 4:5 with points pt 7 ps 0.6 lc 2 title "s2", \
     "return_ode-foot-14-oscillation.csv" using 8:9 with points pt 7 ps 0.6 lc 4 title "s4", \
     "return_ode-foot-14-oscillation.csv" using 10:11 with points pt 7 ps 0.6 lc 5 title "s5"
set title "ode-foot-17-oscillation: pitch, the last 3 s (Fig. 10)"
set xlabel 't (s)'
set ylabel 'pitch (deg)'
set autoscale xy
plot "tilt_ode-foot-17-oscillation.csv" using 1:2 with lines lw 1 lc 1 title "s1", \
     "tilt_ode-foot-17-oscillation.csv" using 1:3 with lines lw 1 lc 2 title "s2", \
     "tilt_ode-foot-17-oscillation.csv" using 1:4 with lines lw 1 lc 3 title "s3", \
     "tilt_ode-foot-17-oscillation.csv" using 1:5 with lines lw 1 lc 4 title "s4", \
     "tilt_ode-foot-17-oscillation.csv" using 1:6 with lines lw 1 lc 5 title "s5"
set title "ode-foot-17-oscillation: p_{k+1} against p_k, the pitch maxima (Fig. 11)"
set xlabel 'p_k (deg)'
set ylabel 'p_{k+1} (deg)'
set xrange [11.97:17.59]
set yrange [11.97:17.59]
plot x with lines dt 2 lc rgb '#888888' notitle, \
     "return_ode-foot-17-oscillation.csv" using 4:5 with points pt 7 ps 0.6 lc 2 title "s2", \
     "return_ode-foot-17-oscillation.csv" using 10:11 with points pt 7 ps 0.6 lc 5 title "s5"
set title "ode-foot-20-oscillation: pitch, the last 3 s (Fig. 10)"
set xlabel 't (s)'
set ylabel 'pitch (deg)'
set autoscale xy
plot "tilt_ode-foot-20-oscillation.csv" using 1:2 with lines lw 1 lc 1 title "s1", \
     "tilt_ode-foot-20-oscillation.csv" using 1:3 with lines lw 1 lc 2 title "s2", \
     "tilt_ode-foot-20-oscillation.csv" using 1:4 with lines lw 1 lc 3 title "s3", \
     "tilt_ode-foot-20-oscillation.csv" using 1:5 with lines lw 1 lc 4 title "s4", \
     "tilt_ode-foot-20-oscillation.csv" using 1:6 with lines lw 1 lc 5 title "s5"
set title "ode-foot-20-oscillation: p_{k+1} against p_k, the pitch maxima (Fig. 11)"
set xlabel 'p_k (deg)'
set ylabel 'p_{k+1} (deg)'
set xrange [17.22:20.88]
set yrange [17.22:20.88]
plot x with lines dt 2 lc rgb '#888888' notitle, \
     "return_ode-foot-20-oscillation.csv" using 4:5 with points pt 7 ps 0.6 lc 2 title "s2", \
     "return_ode-foot-20-oscillation.csv" using 10:11 with points pt 7 ps 0.6 lc 5 title "s5"
set title "ode-foot-20-long-oscillation: pitch, the last 3 s (Fig. 10)"
set xlabel 't (s)'
set ylabel 'pitch (deg)'
set autoscale xy
plot "tilt_ode-foot-20-long-oscillation.csv" using 1:2 with lines lw 1 lc 1 title "s1", \
     "tilt_ode-foot-20-long-oscillation.csv" using 1:3 with lines lw 1 lc 2 title "s2", \
     "tilt_ode-foot-20-long-oscillation.csv" using 1:4 with lines lw 1 lc 3 title "s3", \
     "tilt_ode-foot-20-long-oscillation.csv" using 1:5 with lines lw 1 lc 4 title "s4", \
     "tilt_ode-foot-20-long-oscillation.csv" using 1:6 with lines lw 1 lc 5 title "s5", \
     "tilt_ode-foot-20-long-oscillation.csv" using 1:7 with lines lw 1 lc 6 title "s6", \
     "tilt_ode-foot-20-long-oscillation.csv" using 1:8 with lines lw 1 lc 7 title "s7", \
     "tilt_ode-foot-20-long-oscillation.csv" using 1:9 with lines lw 1 lc 8 title "s8", \
     "tilt_ode-foot-20-long-oscillation.csv" using 1:10 with lines lw 1 lc 1 dt 4 title "s9", \
     "tilt_ode-foot-20-long-oscillation.csv" using 1:11 with lines lw 1 lc 2 dt 4 title "s10", \
     "tilt_ode-foot-20-long-oscillation.csv" using 1:12 with lines lw 1 lc 3 dt 4 title "s11", \
     "tilt_ode-foot-20-long-oscillation.csv" using 1:13 with lines lw 1 lc 4 dt 4 title "s12", \
     "tilt_ode-foot-20-long-oscillation.csv" using 1:14 with lines lw 1 lc 5 dt 4 title "s13", \
     "tilt_ode-foot-20-long-oscillation.csv" using 1:15 with lines lw 1 lc 6 dt 4 title "s14", \
     "tilt_ode-foot-20-long-oscillation.csv" using 1:16 with lines lw 1 lc 7 dt 4 title "s15", \
     "tilt_ode-foot-20-long-oscillation.csv" using 1:17 with lines lw 1 lc 8 dt 4 title "s16", \
     "tilt_ode-foot-20-long-oscillation.csv" using 1:18 with lines lw 1 lc 1 dt 3 title "s17", \
     "tilt_ode-foot-20-long-oscillation.csv" using 1:19 with lines lw 1 lc 2 dt 3 title "s18", \
     "tilt_ode-foot-20-long-oscillation.csv" using 1:20 with lines lw 1 lc 3 dt 3 title "s19", \
     "tilt_ode-foot-20-long-oscillation.csv" using 1:21 with lines lw 1 lc 4 dt 3 title "s20"
set title "ode-foot-20-long-oscillation: p_{k+1} against p_k, the pitch maxima (Fig. 11)"
set xlabel 'p_k (deg)'
set ylabel 'p_{k+1} (deg)'
set xrange [9.66:26.19]
set yrange [9.66:26.19]
plot x with lines dt 2 lc rgb '#888888' notitle, \
     "return_ode-foot-20-long-oscillation.csv" using 12:13 with points pt 7 ps 0.6 lc 6 title "s6", \
     "return_ode-foot-20-long-oscillation.csv" using 14:15 with points pt 7 ps 0.6 lc 7 title "s7", \
     "return_ode-foot-20-long-oscillation.csv" using 18:19 with points pt 5 ps 0.6 lc 1 title "s9", \
     "return_ode-foot-20-long-oscillation.csv" using 34:35 with points pt 9 ps 0.6 lc 1 title "s17", \
     "return_ode-foot-20-long-oscillation.csv" using 40:41 with points pt 9 ps 0.6 lc 4 title "s20"
set title "ode-foot-20-direct-oscillation: pitch, the last 3 s (Fig. 10)"
set xlabel 't (s)'
set ylabel 'pitch (deg)'
set autoscale xy
plot "tilt_ode-foot-20-direct-oscillation.csv" using 1:2 with lines lw 1 lc 1 title "s1", \
     "tilt_ode-foot-20-direct-oscillation.csv" using 1:3 with lines lw 1 lc 2 title "s2", \
     "tilt_ode-foot-20-direct-oscillation.csv" using 1:4 with lines lw 1 lc 3 title "s3", \
     "tilt_ode-foot-20-direct-oscillation.csv" using 1:5 with lines lw 1 lc 4 title "s4", \
     "tilt_ode-foot-20-direct-oscillation.csv" using 1:6 with lines lw 1 lc 5 title "s5"
set title "ode-foot-20-direct-oscillation: p_{k+1} against p_k, the pitch maxima (Fig. 11)"
set xlabel 'p_k (deg)'
set ylabel 'p_{k+1} (deg)'
set xrange [20.39:23.59]
set yrange [20.39:23.59]
plot x with lines dt 2 lc rgb '#888888' notitle, \
     "return_ode-foot-20-direct-oscillation.csv" using 4:5 with points pt 7 ps 0.6 lc 2 title "s2", \
     "return_ode-foot-20-direct-oscillation.csv" using 10:11 with points pt 7 ps 0.6 lc 5 title "s5"
set title "ode-rough-onto-20-oscillation: pitch, the last 3 s (Fig. 10)"
set xlabel 't (s)'
set ylabel 'pitch (deg)'
set autoscale xy
plot "tilt_ode-rough-onto-20-oscillation.csv" using 1:2 with lines lw 1 lc 1 title "s7"
set title "ode-rough-onto-20-oscillation: p_{k+1} against p_k, the pitch maxima (Fig. 11)"
set xlabel 'p_k (deg)'
set ylabel 'p_{k+1} (deg)'
set xrange [0.33:3.80]
set yrange [0.33:3.80]
plot x with lines dt 2 lc rgb '#888888' notitle, \
     "return_ode-rough-onto-20-oscillation.csv" using 2:3 with points pt 7 ps 0.6 lc 1 title "s7"
unset multiplot
