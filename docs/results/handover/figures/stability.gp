# Every best replayed in its run's world: its pitch (Fig. 10) and the return map of its
# pitch maxima (Fig. 11; on the dashed line a maximum repeats the one before).
set datafile separator ','
set key inside top right horizontal samplen 1 font ',9'
set multiplot layout 17,2
set title "d20-loop-oscillation: pitch, the last 3 s (Fig. 10)"
set xlabel 't (s)'
set ylabel 'pitch (deg)'
set autoscale xy
plot "tilt_d20-loop-oscillation.csv" using 1:2 with lines lw 1 lc 1 title "s1", \
     "tilt_d20-loop-oscillation.csv" using 1:3 with lines lw 1 lc 2 title "s2", \
     "tilt_d20-loop-oscillation.csv" using 1:4 with lines lw 1 lc 3 title "s3"
set title "d20-loop-oscillation: p_{k+1} against p_k, the pitch maxima (Fig. 11)"
set xlabel 'p_k (deg)'
set ylabel 'p_{k+1} (deg)'
set xrange [1.61:18.22]
set yrange [1.61:18.22]
plot x with lines dt 2 lc rgb '#888888' notitle, \
     "return_d20-loop-oscillation.csv" using 2:3 with points pt 7 ps 0.6 lc 1 title "s1", \
     "return_d20-loop-oscillation.csv" using 4:5 with points pt 7 ps 0.6 lc 2 title "s2", \
     "return_d20-loop-oscillation.csv" using 6:7 with points pt 7 ps 0.6 lc 3 title "s3"
set title "d20-rough-loop-oscillation: pitch, the last 3 s (Fig. 10)"
set xlabel 't (s)'
set ylabel 'pitch (deg)'
set autoscale xy
plot "tilt_d20-rough-loop-oscillation.csv" using 1:2 with lines lw 1 lc 1 title "s1"
set title "d20-rough-loop-oscillation: p_{k+1} against p_k, the pitch maxima (Fig. 11)"
set xlabel 'p_k (deg)'
set ylabel 'p_{k+1} (deg)'
set xrange [10.10:29.82]
set yrange [10.10:29.82]
plot x with lines dt 2 lc rgb '#888888' notitle, \
     "return_d20-rough-loop-oscillation.csv" using 2:3 with points pt 7 ps 0.6 lc 1 title "s1"
set title "d20-rough-loop-terrains-oscillation: pitch, the last 3 s (Fig. 10)"
set xlabel 't (s)'
set ylabel 'pitch (deg)'
set autoscale xy
plot "tilt_d20-rough-loop-terrains-oscillation.csv" using 1:2 with lines lw 1 lc 1 title "s1"
set title "d20-rough-loop-terrains-oscillation: p_{k+1} against p_k, the pitch maxima (Fig. 11)"
set xlabel 'p_k (deg)'
set ylabel 'p_{k+1} (deg)'
set xrange [-1.25:8.08]
set yrange [-1.25:8.08]
plot x with lines dt 2 lc rgb '#888888' notitle, \
     "return_d20-rough-loop-terrains-oscillation.csv" using 2:3 with points pt 7 ps 0.6 lc 1 title "s1"
set title "d20-rough-loop-terrains-from-loop-oscillation: pitch, the last 3 s (Fig. 10)"
set xlabel 't (s)'
set ylabel 'pitch (deg)'
set autoscale xy
plot "tilt_d20-rough-loop-terrains-from-loop-oscillation.csv" using 1:2 with lines lw 1 lc 1 title "s1"
set title "d20-rough-loop-terrains-from-loop-oscillation: p_{k+1} against p_k, the pitch maxima (Fig. 11)"
set xlabel 'p_k (deg)'
set ylabel 'p_{k+1} (deg)'
set xrange [-1.04:8.07]
set yrange [-1.04:8.07]
plot x with lines dt 2 lc rgb '#888888' notitle, \
     "return_d20-rough-loop-terrains-from-loop-oscillation.csv" using 2:3 with points pt 7 ps 0.6 lc 1 title "s1"
set title "d20-loop-terrains-from-s20-oscillation: pitch, the last 3 s (Fig. 10)"
set xlabel 't (s)'
set ylabel 'pitch (deg)'
set autoscale xy
plot "tilt_d20-loop-terrains-from-s20-oscillation.csv" using 1:2 with lines lw 1 lc 1 title "s1"
set title "d20-loop-terrains-from-s20-oscillation: p_{k+1} against p_k, the pitch maxima (Fig. 11)"
set xlabel 'p_k (deg)'
set ylabel 'p_{k+1} (deg)'
set xrange [4.75:18.07]
set yrange [4.75:18.07]
plot x with lines dt 2 lc rgb '#888888' notitle, \
     "return_d20-loop-terrains-from-s20-oscillation.csv" using 2:3 with points pt 7 ps 0.6 lc 1 title "s1"
set title "d20-rough-loop-terrains-crossed-from-loop-oscillation: pitch, the last 3 s (Fig. 10)"
set xlabel 't (s)'
set ylabel 'pitch (deg)'
set autoscale xy
plot "tilt_d20-rough-loop-terrains-crossed-from-loop-oscillation.csv" using 1:2 with lines lw 1 lc 1 title "s1"
set title "d20-rough-loop-terrains-crossed-from-loop-oscillation: p_{k+1} against p_k, the pitch maxima (Fig. 11)"
set xlabel 'p_k (deg)'
set ylabel 'p_{k+1} (deg)'
set xrange [0.84:11.15]
set yrange [0.84:11.15]
plot x with lines dt 2 lc rgb '#888888' notitle, \
     "return_d20-rough-loop-terrains-crossed-from-loop-oscillation.csv" using 2:3 with points pt 7 ps 0.6 lc 1 title "s1"
set title "d20-loop-terrains-crossed-from-s20-oscillation: pitch, the last 3 s (Fig. 10)"
set xlabel 't (s)'
set ylabel 'pitch (deg)'
set autoscale xy
plot "tilt_d20-loop-terrains-crossed-from-s20-oscillation.csv" using 1:2 with lines lw 1 lc 1 title "s1"
set title "d20-loop-terrains-crossed-from-s20-oscillation: p_{k+1} against p_k, the pitch maxima (Fig. 11)"
set xlabel 'p_k (deg)'
set ylabel 'p_{k+1} (deg)'
set xrange [4.75:18.07]
set yrange [4.75:18.07]
plot x with lines dt 2 lc rgb '#888888' notitle, \
     "return_d20-loop-terrains-crossed-from-s20-oscillation.csv" using 2:3 with points pt 7 ps 0.6 lc 1 title "s1"
set title "d20-rough-loop-terrains-crossed-from-crossed-oscillation: pitch, the last 3 s (Fig. 10)"
set xlabel 't (s)'
set ylabel 'pitch (deg)'
set autoscale xy
plot "tilt_d20-rough-loop-terrains-crossed-from-crossed-oscillation.csv" using 1:2 with lines lw 1 lc 1 title "s1"
set title "d20-rough-loop-terrains-crossed-from-crossed-oscillation: p_{k+1} against p_k, the pitch maxima (Fig. 11)"
set xlabel 'p_k (deg)'
set ylabel 'p_{k+1} (deg)'
set xrange [0.84:11.15]
set yrange [0.84:11.15]
plot x with lines dt 2 lc rgb '#888888' notitle, \
     "return_d20-rough-loop-terrains-crossed-from-crossed-oscillation.csv" using 2:3 with points pt 7 ps 0.6 lc 1 title "s1"
set title "d20-rough-loop-5terrains-crossed-from-crossed2-oscillation: pitch, the last 3 s (Fig. 10)"
set xlabel 't (s)'
set ylabel 'pitch (deg)'
set autoscale xy
plot "tilt_d20-rough-loop-5terrains-crossed-from-crossed2-oscillation.csv" using 1:2 with lines lw 1 lc 1 title "s1"
set title "d20-rough-loop-5terrains-crossed-from-crossed2-oscillation: p_{k+1} against p_k, the pitch maxima (Fig. 11)"
set xlabel 'p_k (deg)'
set ylabel 'p_{k+1} (deg)'
set xrange [0.84:11.15]
set yrange [0.84:11.15]
plot x with lines dt 2 lc rgb '#888888' notitle, \
     "return_d20-rough-loop-5terrains-crossed-from-crossed2-oscillation.csv" using 2:3 with points pt 7 ps 0.6 lc 1 title "s1"
set title "d20-steep-loop-behind-g4-crossed-from-s7-oscillation: pitch, the last 3 s (Fig. 10)"
set xlabel 't (s)'
set ylabel 'pitch (deg)'
set autoscale xy
plot "tilt_d20-steep-loop-behind-g4-crossed-from-s7-oscillation.csv" using 1:2 with lines lw 1 lc 1 title "s1"
set title "d20-steep-loop-behind-g4-crossed-from-s7-oscillation: p_{k+1} against p_k, the pitch maxima (Fig. 11)"
set xlabel 'p_k (deg)'
set ylabel 'p_{k+1} (deg)'
set xrange [-1:1]
set yrange [-1:1]
plot x with lines dt 2 lc rgb '#888888' notitle
set title "d20-steep-loop-fresh-crossed-from-s7-oscillation: pitch, the last 3 s (Fig. 10)"
set xlabel 't (s)'
set ylabel 'pitch (deg)'
set autoscale xy
plot "tilt_d20-steep-loop-fresh-crossed-from-s7-oscillation.csv" using 1:2 with lines lw 1 lc 1 title "s1"
set title "d20-steep-loop-fresh-crossed-from-s7-oscillation: p_{k+1} against p_k, the pitch maxima (Fig. 11)"
set xlabel 'p_k (deg)'
set ylabel 'p_{k+1} (deg)'
set xrange [-1:1]
set yrange [-1:1]
plot x with lines dt 2 lc rgb '#888888' notitle
set title "d20-steep-loop-stand-crossed-from-long-s1-oscillation: pitch, the last 3 s (Fig. 10)"
set xlabel 't (s)'
set ylabel 'pitch (deg)'
set autoscale xy
plot "tilt_d20-steep-loop-stand-crossed-from-long-s1-oscillation.csv" using 1:2 with lines lw 1 lc 1 title "s1"
set title "d20-steep-loop-stand-crossed-from-long-s1-oscillation: p_{k+1} against p_k, the pitch maxima (Fig. 11)"
set xlabel 'p_k (deg)'
set ylabel 'p_{k+1} (deg)'
set xrange [-1:1]
set yrange [-1:1]
plot x with lines dt 2 lc rgb '#888888' notitle
set title "d20-rough-loop-stand-crossed-from-rough-s1-oscillation: pitch, the last 3 s (Fig. 10)"
set xlabel 't (s)'
set ylabel 'pitch (deg)'
set autoscale xy
plot "tilt_d20-rough-loop-stand-crossed-from-rough-s1-oscillation.csv" using 1:2 with lines lw 1 lc 1 title "s1"
set title "d20-rough-loop-stand-crossed-from-rough-s1-oscillation: p_{k+1} against p_k, the pitch maxima (Fig. 11)"
set xlabel 'p_k (deg)'
set ylabel 'p_{k+1} (deg)'
set xrange [15.06:29.74]
set yrange [15.06:29.74]
plot x with lines dt 2 lc rgb '#888888' notitle, \
     "return_d20-rough-loop-stand-crossed-from-rough-s1-oscillation.csv" using 2:3 with points pt 7 ps 0.6 lc 1 title "s1"
set title "d20-steep-loop-reflex-crossed-from-loop-s1-oscillation: pitch, the last 3 s (Fig. 10)"
set xlabel 't (s)'
set ylabel 'pitch (deg)'
set autoscale xy
plot "tilt_d20-steep-loop-reflex-crossed-from-loop-s1-oscillation.csv" using 1:2 with lines lw 1 lc 1 title "s1"
set title "d20-steep-loop-reflex-crossed-from-loop-s1-oscillation: p_{k+1} against p_k, the pitch maxima (Fig. 11)"
set xlabel 'p_k (deg)'
set ylabel 'p_{k+1} (deg)'
set xrange [23.38:23.87]
set yrange [23.38:23.87]
plot x with lines dt 2 lc rgb '#888888' notitle, \
     "return_d20-steep-loop-reflex-crossed-from-loop-s1-oscillation.csv" using 2:3 with points pt 7 ps 0.6 lc 1 title "s1"
set title "d20-steep-loop-reflex8-crossed-from-reflex-s1-oscillation: pitch, the last 3 s (Fig. 10)"
set xlabel 't (s)'
set ylabel 'pitch (deg)'
set autoscale xy
plot "tilt_d20-steep-loop-reflex8-crossed-from-reflex-s1-oscillation.csv" using 1:2 with lines lw 1 lc 1 title "s1"
set title "d20-steep-loop-reflex8-crossed-from-reflex-s1-oscillation: p_{k+1} against p_k, the pitch maxima (Fig. 11)"
set xlabel 'p_k (deg)'
set ylabel 'p_{k+1} (deg)'
set xrange [23.38:23.87]
set yrange [23.38:23.87]
plot x with lines dt 2 lc rgb '#888888' notitle, \
     "return_d20-steep-loop-reflex8-crossed-from-reflex-s1-oscillation.csv" using 2:3 with points pt 7 ps 0.6 lc 1 title "s1"
set title "d20-tuned-loop-from-reflex8: pitch, the last 3 s (Fig. 10)"
set xlabel 't (s)'
set ylabel 'pitch (deg)'
set autoscale xy
plot "tilt_d20-tuned-loop-from-reflex8.csv" using 1:2 with lines lw 1 lc 1 title "s1"
set title "d20-tuned-loop-from-reflex8: p_{k+1} against p_k, the pitch maxima (Fig. 11)"
set xlabel 'p_k (deg)'
set ylabel 'p_{k+1} (deg)'
set xrange [19.47:23.12]
set yrange [19.47:23.12]
plot x with lines dt 2 lc rgb '#888888' notitle, \
     "return_d20-tuned-loop-from-reflex8.csv" using 2:3 with points pt 7 ps 0.6 lc 1 title "s1"
set title "d20-tuned-loop-16courses: pitch, the last 3 s (Fig. 10)"
set xlabel 't (s)'
set ylabel 'pitch (deg)'
set autoscale xy
plot "tilt_d20-tuned-loop-16courses.csv" using 1:2 with lines lw 1 lc 1 title "s1"
set title "d20-tuned-loop-16courses: p_{k+1} against p_k, the pitch maxima (Fig. 11)"
set xlabel 'p_k (deg)'
set ylabel 'p_{k+1} (deg)'
set xrange [-1:1]
set yrange [-1:1]
plot x with lines dt 2 lc rgb '#888888' notitle
unset multiplot
