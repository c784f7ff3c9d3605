# Every best replayed in its run's world: its pitch (Fig. 10) and the return map of its
# pitch maxima (Fig. 11; on the dashed line a maximum repeats the one before).
set datafile separator ','
set key inside top right horizontal samplen 1 font ',9'
set multiplot layout 6,2
set title "flat: pitch, the last 3 s (Fig. 10)"
set xlabel 't (s)'
set ylabel 'pitch (deg)'
set autoscale xy
plot "tilt_flat.csv" using 1:2 with lines lw 1 lc 1 title "s1", \
     "tilt_flat.csv" using 1:3 with lines lw 1 lc 2 title "s2", \
     "tilt_flat.csv" using 1:4 with lines lw 1 lc 3 title "s3", \
     "tilt_flat.csv" using 1:5 with lines lw 1 lc 4 title "s4", \
     "tilt_flat.csv" using 1:6 with lines lw 1 lc 5 title "s5"
set title "flat: p_{k+1} against p_k, the pitch maxima (Fig. 11)"
set xlabel 'p_k (deg)'
set ylabel 'p_{k+1} (deg)'
set xrange [-0.51:3.58]
set yrange [-0.51:3.58]
plot x with lines dt 2 lc rgb '#888888' notitle, \
     "return_flat.csv" using 2:3 with points pt 7 ps 0.6 lc 1 title "s1", \
     "return_flat.csv" using 4:5 with points pt 7 ps 0.6 lc 2 title "s2", \
     "return_flat.csv" using 6:7 with points pt 7 ps 0.6 lc 3 title "s3", \
     "return_flat.csv" using 8:9 with points pt 7 ps 0.6 lc 4 title "s4", \
     "return_flat.csv" using 10:11 with points pt 7 ps 0.6 lc 5 title "s5"
set title "flat-inhibitory: pitch, the last 3 s (Fig. 10)"
set xlabel 't (s)'
set ylabel 'pitch (deg)'
set autoscale xy
plot "tilt_flat-inhibitory.csv" using 1:2 with lines lw 1 lc 1 title "s1", \
     "tilt_flat-inhibitory.csv" using 1:3 with lines lw 1 lc 2 title "s2", \
     "tilt_flat-inhibitory.csv" using 1:4 with lines lw 1 lc 3 title "s3", \
     "tilt_flat-inhibitory.csv" using 1:5 with lines lw 1 lc 4 title "s4", \
     "tilt_flat-inhibitory.csv" using 1:6 with lines lw 1 lc 5 title "s5"
set title "flat-inhibitory: p_{k+1} against p_k, the pitch maxima (Fig. 11)"
set xlabel 'p_k (deg)'
set ylabel 'p_{k+1} (deg)'
set xrange [0.05:9.12]
set yrange [0.05:9.12]
plot x with lines dt 2 lc rgb '#888888' notitle, \
     "return_flat-inhibitory.csv" using 2:3 with points pt 7 ps 0.6 lc 1 title "s1", \
     "return_flat-inhibitory.csv" using 4:5 with points pt 7 ps 0.6 lc 2 title "s2", \
     "return_flat-inhibitory.csv" using 6:7 with points pt 7 ps 0.6 lc 3 title "s3", \
     "return_flat-inhibitory.csv" using 8:9 with points pt 7 ps 0.6 lc 4 title "s4", \
     "return_flat-inhibitory.csv" using 10:11 with points pt 7 ps 0.6 lc 5 title "s5"
set title "rough: pitch, the last 3 s (Fig. 10)"
set xlabel 't (s)'
set ylabel 'pitch (deg)'
set autoscale xy
plot "tilt_rough.csv" using 1:2 with lines lw 1 lc 1 title "s1", \
     "tilt_rough.csv" using 1:3 with lines lw 1 lc 2 title "s2", \
     "tilt_rough.csv" using 1:4 with lines lw 1 lc 3 title "s3", \
     "tilt_rough.csv" using 1:5 with lines lw 1 lc 4 title "s4", \
     "tilt_rough.csv" using 1:6 with lines lw 1 lc 5 title "s5"
set title "rough: p_{k+1} against p_k, the pitch maxima (Fig. 11)"
set xlabel 'p_k (deg)'
set ylabel 'p_{k+1} (deg)'
set xrange [-0.43:10.06]
set yrange [-0.43:10.06]
plot x with lines dt 2 lc rgb '#888888' notitle, \
     "return_rough.csv" using 2:3 with points pt 7 ps 0.6 lc 1 title "s1", \
     "return_rough.csv" using 4:5 with points pt 7 ps 0.6 lc 2 title "s2", \
     "return_rough.csv" using 6:7 with points pt 7 ps 0.6 lc 3 title "s3", \
     "return_rough.csv" using 8:9 with points pt 7 ps 0.6 lc 4 title "s4", \
     "return_rough.csv" using 10:11 with points pt 7 ps 0.6 lc 5 title "s5"
set title "rough-slope-5: pitch, the last 3 s (Fig. 10)"
set xlabel 't (s)'
set ylabel 'pitch (deg)'
set autoscale xy
plot "tilt_rough-slope-5.csv" using 1:2 with lines lw 1 lc 1 title "s1", \
     "tilt_rough-slope-5.csv" using 1:3 with lines lw 1 lc 2 title "s2", \
     "tilt_rough-slope-5.csv" using 1:4 with lines lw 1 lc 3 title "s3", \
     "tilt_rough-slope-5.csv" using 1:5 with lines lw 1 lc 4 title "s4", \
     "tilt_rough-slope-5.csv" using 1:6 with lines lw 1 lc 5 title "s5"
set title "rough-slope-5: p_{k+1} against p_k, the pitch maxima (Fig. 11)"
set xlabel 'p_k (deg)'
set ylabel 'p_{k+1} (deg)'
set xrange [4.74:13.87]
set yrange [4.74:13.87]
plot x with lines dt 2 lc rgb '#888888' notitle, \
     "return_rough-slope-5.csv" using 2:3 with points pt 7 ps 0.6 lc 1 title "s1", \
     "return_rough-slope-5.csv" using 4:5 with points pt 7 ps 0.6 lc 2 title "s2", \
     "return_rough-slope-5.csv" using 6:7 with points pt 7 ps 0.6 lc 3 title "s3", \
     "return_rough-slope-5.csv" using 10:11 with points pt 7 ps 0.6 lc 5 title "s5"
set title "rough-slope-14: pitch, the last 3 s (Fig. 10)"
set xlabel 't (s)'
set ylabel 'pitch (deg)'
set autoscale xy
plot "tilt_rough-slope-14.csv" using 1:2 with lines lw 1 lc 1 title "s1", \
     "tilt_rough-slope-14.csv" using 1:3 with lines lw 1 lc 2 title "s2", \
     "tilt_rough-slope-14.csv" using 1:4 with lines lw 1 lc 3 title "s3", \
     "tilt_rough-slope-14.csv" using 1:5 with lines lw 1 lc 4 title "s4", \
     "tilt_rough-slope-14.csv" using 1:6 with lines lw 1 lc 5 title "s5"
set title "rough-slope-14: p_{k+1} against p_k, the pitch maxima (Fig. 11)"
set xlabel 'p_k (deg)'
set ylabel 'p_{k+1} (deg)'
set xrange [-1.36:10.30]
set yrange [-1.36:10.30]
plot x with lines dt 2 lc rgb '#888888' notitle, \
     "return_rough-slope-14.csv" using 4:5 with points pt 7 ps 0.6 lc 2 title "s2", \
     "return_rough-slope-14.csv" using 6:7 with points pt 7 ps 0.6 lc 3 title "s3", \
     "return_rough-slope-14.csv" using 10:11 with points pt 7 ps 0.6 lc 5 title "s5"
set title "rough-slope-20: pitch, the last 3 s (Fig. 10)"
set xlabel 't (s)'
set ylabel 'pitch (deg)'
set autoscale xy
plot "tilt_rough-slope-20.csv" using 1:2 with lines lw 1 lc 1 title "s1", \
     "tilt_rough-slope-20.csv" using 1:3 with lines lw 1 lc 2 title "s2", \
     "tilt_rough-slope-20.csv" using 1:4 with lines lw 1 lc 3 title "s3", \
     "tilt_rough-slope-20.csv" using 1:5 with lines lw 1 lc 4 title "s4", \
     "tilt_rough-slope-20.csv" using 1:6 with lines lw 1 lc 5 title "s5"
set title "rough-slope-20: p_{k+1} against p_k, the pitch maxima (Fig. 11)"
set xlabel 'p_k (deg)'
set ylabel 'p_{k+1} (deg)'
set xrange [19.70:19.91]
set yrange [19.70:19.91]
plot x with lines dt 2 lc rgb '#888888' notitle, \
     "return_rough-slope-20.csv" using 8:9 with points pt 7 ps 0.6 lc 4 title "s4"
unset multiplot
