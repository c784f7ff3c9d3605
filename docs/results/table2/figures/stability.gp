# Every best replayed in its run's world: its pitch (Fig. 10) and the return map of its
# pitch maxima (Fig. 11; on the dashed line a maximum repeats the one before).
set datafile separator ','
set key inside top right horizontal samplen 1 font ',9'
set multiplot layout 2,2
set title "flat: pitch, the last 3 s (Fig. 10)"
set xlabel 't (s)'
set ylabel 'pitch (deg)'
set autoscale xy
plot "tilt_flat.csv" using 1:2 with lines lw 1 lc 1 title "s1"
set title "flat: p_{k+1} against p_k, the pitch maxima (Fig. 11)"
set xlabel 'p_k (deg)'
set ylabel 'p_{k+1} (deg)'
set xrange [1.33:3.71]
set yrange [1.33:3.71]
plot x with lines dt 2 lc rgb '#888888' notitle, \
     "return_flat.csv" using 2:3 with points pt 7 ps 0.6 lc 1 title "s1"
set title "rough: pitch, the last 3 s (Fig. 10)"
set xlabel 't (s)'
set ylabel 'pitch (deg)'
set autoscale xy
plot "tilt_rough.csv" using 1:2 with lines lw 1 lc 1 title "s1"
set title "rough: p_{k+1} against p_k, the pitch maxima (Fig. 11)"
set xlabel 'p_k (deg)'
set ylabel 'p_{k+1} (deg)'
set xrange [1.00:8.10]
set yrange [1.00:8.10]
plot x with lines dt 2 lc rgb '#888888' notitle, \
     "return_rough.csv" using 2:3 with points pt 7 ps 0.6 lc 1 title "s1"
unset multiplot
