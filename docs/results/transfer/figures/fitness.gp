set datafile separator ','
set key outside right
set grid
set xlabel 'episodes requested'
set ylabel 'best fitness (lower is better)'
set yrange [-9:50]
set label 'falls: off the top' at graph 0.02, graph 0.96
set multiplot layout 2,2 title 'Best fitness against episodes: median and interquartile range over the seeds'
set title "flat"
plot "fitness_flat-nominal.csv" using 1:3:4 with filledcurves lc 1 fs transparent solid 0.2 notitle, "fitness_flat-nominal.csv" using 1:2 with lines lw 2 lc 1 title "flat-nominal", \
     "fitness_flat-worst.csv" using 1:3:4 with filledcurves lc 2 fs transparent solid 0.2 notitle, "fitness_flat-worst.csv" using 1:2 with lines lw 2 lc 2 title "flat-worst", \
     "fitness_flat-mean.csv" using 1:3:4 with filledcurves lc 3 fs transparent solid 0.2 notitle, "fitness_flat-mean.csv" using 1:2 with lines lw 2 lc 3 title "flat-mean", \
     "fitness_flat-worst-mj.csv" using 1:3:4 with filledcurves lc 4 fs transparent solid 0.2 notitle, "fitness_flat-worst-mj.csv" using 1:2 with lines lw 2 lc 4 title "flat-worst-mj"
set title "rough:height=0.03,spacing=0.15,seed=1"
plot "fitness_rough-nominal.csv" using 1:3:4 with filledcurves lc 1 fs transparent solid 0.2 notitle, "fitness_rough-nominal.csv" using 1:2 with lines lw 2 lc 1 title "rough-nominal", \
     "fitness_rough-worst.csv" using 1:3:4 with filledcurves lc 2 fs transparent solid 0.2 notitle, "fitness_rough-worst.csv" using 1:2 with lines lw 2 lc 2 title "rough-worst", \
     "fitness_rough-mean.csv" using 1:3:4 with filledcurves lc 3 fs transparent solid 0.2 notitle, "fitness_rough-mean.csv" using 1:2 with lines lw 2 lc 3 title "rough-mean", \
     "fitness_rough-worst-mj.csv" using 1:3:4 with filledcurves lc 4 fs transparent solid 0.2 notitle, "fitness_rough-worst-mj.csv" using 1:2 with lines lw 2 lc 4 title "rough-worst-mj", \
     "fitness_rough-worst-mj-cur.csv" using 1:3:4 with filledcurves lc 5 fs transparent solid 0.2 notitle, "fitness_rough-worst-mj-cur.csv" using 1:2 with lines lw 2 lc 5 title "rough-worst-mj-cur"
set title "rough:height=0.03,spacing=0.15,seed=1+slope:5"
plot "fitness_slope5-scratch-nominal.csv" using 1:3:4 with filledcurves lc 1 fs transparent solid 0.2 notitle, "fitness_slope5-scratch-nominal.csv" using 1:2 with lines lw 2 lc 1 title "slope5-scratch-nominal", \
     "fitness_slope5-scratch-worst.csv" using 1:3:4 with filledcurves lc 2 fs transparent solid 0.2 notitle, "fitness_slope5-scratch-worst.csv" using 1:2 with lines lw 2 lc 2 title "slope5-scratch-worst", \
     "fitness_slope5-scratch-mean.csv" using 1:3:4 with filledcurves lc 3 fs transparent solid 0.2 notitle, "fitness_slope5-scratch-mean.csv" using 1:2 with lines lw 2 lc 3 title "slope5-scratch-mean", \
     "fitness_slope5-nominal.csv" using 1:3:4 with filledcurves lc 4 fs transparent solid 0.2 notitle, "fitness_slope5-nominal.csv" using 1:2 with lines lw 2 lc 4 title "slope5-nominal", \
     "fitness_slope5-worst.csv" using 1:3:4 with filledcurves lc 5 fs transparent solid 0.2 notitle, "fitness_slope5-worst.csv" using 1:2 with lines lw 2 lc 5 title "slope5-worst", \
     "fitness_slope5-mean.csv" using 1:3:4 with filledcurves lc 6 fs transparent solid 0.2 notitle, "fitness_slope5-mean.csv" using 1:2 with lines lw 2 lc 6 title "slope5-mean", \
     "fitness_slope5-worst-mj.csv" using 1:3:4 with filledcurves lc 7 fs transparent solid 0.2 notitle, "fitness_slope5-worst-mj.csv" using 1:2 with lines lw 2 lc 7 title "slope5-worst-mj", \
     "fitness_slope5-worst-mj-cur.csv" using 1:3:4 with filledcurves lc 8 fs transparent solid 0.2 notitle, "fitness_slope5-worst-mj-cur.csv" using 1:2 with lines lw 2 lc 8 title "slope5-worst-mj-cur", \
     "fitness_slope5-via2.5-worst-mj-cur.csv" using 1:3:4 with filledcurves lc 1 fs transparent solid 0.2 notitle, "fitness_slope5-via2.5-worst-mj-cur.csv" using 1:2 with lines lw 2 lc 1 dt 4 title "slope5-via2.5-worst-mj-cur", \
     "fitness_slope5-perturb-worst-mj-cur.csv" using 1:3:4 with filledcurves lc 2 fs transparent solid 0.2 notitle, "fitness_slope5-perturb-worst-mj-cur.csv" using 1:2 with lines lw 2 lc 2 dt 4 title "slope5-perturb-worst-mj-cur"
set title "rough:height=0.03,spacing=0.15,seed=1+slope:2.5"
plot "fitness_slope2.5-worst-mj-cur.csv" using 1:3:4 with filledcurves lc 1 fs transparent solid 0.2 notitle, "fitness_slope2.5-worst-mj-cur.csv" using 1:2 with lines lw 2 lc 1 title "slope2.5-worst-mj-cur"
unset multiplot
