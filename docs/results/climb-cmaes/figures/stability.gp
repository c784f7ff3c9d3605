# Every best replayed in its run's world: its pitch (Fig. 10) and the return map of its
# pitch maxima (Fig. 11; on the dashed line a maximum repeats the one before).
set datafile separator ','
set key inside top right horizontal samplen 1 font ',9'
set multiplot layout 11,2
set title "slope14: pitch, the last 3 s (Fig. 10)"
set xlabel 't (s)'
set ylabel 'pitch (deg)'
set autoscale xy
plot "tilt_slope14.csv" using 1:2 with lines lw 1 lc 1 title "s1"
set title "slope14: p_{k+1} against p_k, the pitch maxima (Fig. 11)"
set xlabel 'p_k (deg)'
set ylabel 'p_{k+1} (deg)'
set xrange [3.56:12.35]
set yrange [3.56:12.35]
plot x with lines dt 2 lc rgb '#888888' notitle, \
     "return_slope14.csv" using 2:3 with points pt 7 ps 0.6 lc 1 title "s1"
set title "slope14-12nm: pitch, the last 3 s (Fig. 10)"
set xlabel 't (s)'
set ylabel 'pitch (deg)'
set autoscale xy
plot "tilt_slope14-12nm.csv" using 1:2 with lines lw 1 lc 1 title "s1"
set title "slope14-12nm: p_{k+1} against p_k, the pitch maxima (Fig. 11)"
set xlabel 'p_k (deg)'
set ylabel 'p_{k+1} (deg)'
set xrange [13.94:14.14]
set yrange [13.94:14.14]
plot x with lines dt 2 lc rgb '#888888' notitle, \
     "return_slope14-12nm.csv" using 2:3 with points pt 7 ps 0.6 lc 1 title "s1"
set title "slope14-mu1.5: pitch, the last 3 s (Fig. 10)"
set xlabel 't (s)'
set ylabel 'pitch (deg)'
set autoscale xy
plot "tilt_slope14-mu1.5.csv" using 1:2 with lines lw 1 lc 1 title "s1"
set title "slope14-mu1.5: p_{k+1} against p_k, the pitch maxima (Fig. 11)"
set xlabel 'p_k (deg)'
set ylabel 'p_{k+1} (deg)'
set xrange [10.86:11.13]
set yrange [10.86:11.13]
plot x with lines dt 2 lc rgb '#888888' notitle, \
     "return_slope14-mu1.5.csv" using 2:3 with points pt 7 ps 0.6 lc 1 title "s1"
set title "slope20: pitch, the last 3 s (Fig. 10)"
set xlabel 't (s)'
set ylabel 'pitch (deg)'
set autoscale xy
plot "tilt_slope20.csv" using 1:2 with lines lw 1 lc 1 title "s1"
set title "slope20: p_{k+1} against p_k, the pitch maxima (Fig. 11)"
set xlabel 'p_k (deg)'
set ylabel 'p_{k+1} (deg)'
set xrange [12.71:13.53]
set yrange [12.71:13.53]
plot x with lines dt 2 lc rgb '#888888' notitle, \
     "return_slope20.csv" using 2:3 with points pt 7 ps 0.6 lc 1 title "s1"
set title "slope20-12nm: pitch, the last 3 s (Fig. 10)"
set xlabel 't (s)'
set ylabel 'pitch (deg)'
set autoscale xy
plot "tilt_slope20-12nm.csv" using 1:2 with lines lw 1 lc 1 title "s1"
set title "slope20-12nm: p_{k+1} against p_k, the pitch maxima (Fig. 11)"
set xlabel 'p_k (deg)'
set ylabel 'p_{k+1} (deg)'
set xrange [-4.34:-3.60]
set yrange [-4.34:-3.60]
plot x with lines dt 2 lc rgb '#888888' notitle, \
     "return_slope20-12nm.csv" using 2:3 with points pt 7 ps 0.6 lc 1 title "s1"
set title "slope14-oscillation: pitch, the last 3 s (Fig. 10)"
set xlabel 't (s)'
set ylabel 'pitch (deg)'
set autoscale xy
plot "tilt_slope14-oscillation.csv" using 1:2 with lines lw 1 lc 1 title "s1"
set title "slope14-oscillation: p_{k+1} against p_k, the pitch maxima (Fig. 11)"
set xlabel 'p_k (deg)'
set ylabel 'p_{k+1} (deg)'
set xrange [-1:1]
set yrange [-1:1]
plot x with lines dt 2 lc rgb '#888888' notitle
set title "slope20-oscillation: pitch, the last 3 s (Fig. 10)"
set xlabel 't (s)'
set ylabel 'pitch (deg)'
set autoscale xy
plot "tilt_slope20-oscillation.csv" using 1:2 with lines lw 1 lc 1 title "s1"
set title "slope20-oscillation: p_{k+1} against p_k, the pitch maxima (Fig. 11)"
set xlabel 'p_k (deg)'
set ylabel 'p_{k+1} (deg)'
set xrange [19.45:19.67]
set yrange [19.45:19.67]
plot x with lines dt 2 lc rgb '#888888' notitle, \
     "return_slope20-oscillation.csv" using 2:3 with points pt 7 ps 0.6 lc 1 title "s1"
set title "slope14-low-stance: pitch, the last 3 s (Fig. 10)"
set xlabel 't (s)'
set ylabel 'pitch (deg)'
set autoscale xy
plot "tilt_slope14-low-stance.csv" using 1:2 with lines lw 1 lc 1 title "s1"
set title "slope14-low-stance: p_{k+1} against p_k, the pitch maxima (Fig. 11)"
set xlabel 'p_k (deg)'
set ylabel 'p_{k+1} (deg)'
set xrange [-1:1]
set yrange [-1:1]
plot x with lines dt 2 lc rgb '#888888' notitle
set title "slope20-low-stance: pitch, the last 3 s (Fig. 10)"
set xlabel 't (s)'
set ylabel 'pitch (deg)'
set autoscale xy
plot "tilt_slope20-low-stance.csv" using 1:2 with lines lw 1 lc 1 title "s1"
set title "slope20-low-stance: p_{k+1} against p_k, the pitch maxima (Fig. 11)"
set xlabel 'p_k (deg)'
set ylabel 'p_{k+1} (deg)'
set xrange [-1:1]
set yrange [-1:1]
plot x with lines dt 2 lc rgb '#888888' notitle
set title "slope14-ga-from-flat: pitch, the last 3 s (Fig. 10)"
set xlabel 't (s)'
set ylabel 'pitch (deg)'
set autoscale xy
plot "tilt_slope14-ga-from-flat.csv" using 1:2 with lines lw 1 lc 1 title "s1"
set title "slope14-ga-from-flat: p_{k+1} against p_k, the pitch maxima (Fig. 11)"
set xlabel 'p_k (deg)'
set ylabel 'p_{k+1} (deg)'
set xrange [13.90:14.10]
set yrange [13.90:14.10]
plot x with lines dt 2 lc rgb '#888888' notitle, \
     "return_slope14-ga-from-flat.csv" using 2:3 with points pt 7 ps 0.6 lc 1 title "s1"
set title "slope14-bp-from-flat: pitch, the last 3 s (Fig. 10)"
set xlabel 't (s)'
set ylabel 'pitch (deg)'
set autoscale xy
plot "tilt_slope14-bp-from-flat.csv" using 1:2 with lines lw 1 lc 1 title "s1"
set title "slope14-bp-from-flat: p_{k+1} against p_k, the pitch maxima (Fig. 11)"
set xlabel 'p_k (deg)'
set ylabel 'p_{k+1} (deg)'
set xrange [-10.60:-8.99]
set yrange [-10.60:-8.99]
plot x with lines dt 2 lc rgb '#888888' notitle, \
     "return_slope14-bp-from-flat.csv" using 2:3 with points pt 7 ps 0.6 lc 1 title "s1"
unset multiplot
