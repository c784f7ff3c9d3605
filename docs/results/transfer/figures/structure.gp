set datafile separator ','
set key outside right
set grid
set xlabel 'generation'
set ylabel 'neurons of the best bacterium (4 legs)'
set y2label 'joints per leg'
set y2range [0:4.5]
set y2tics 1
set ytics nomirror
set title 'Fig. 6 over the seeds: structure of the best bacterium, median and range'
plot "structure_flat-nominal.csv" using 1:6:7 with filledcurves lc 1 fs transparent solid 0.15 notitle, "structure_flat-nominal.csv" using 1:5 with lines lw 2 lc 1 title "flat-nominal neurons", "structure_flat-nominal.csv" using 1:2 axes x1y2 with steps dt 2 lc 1 title "flat-nominal joints", \
     "structure_flat-worst.csv" using 1:6:7 with filledcurves lc 2 fs transparent solid 0.15 notitle, "structure_flat-worst.csv" using 1:5 with lines lw 2 lc 2 title "flat-worst neurons", "structure_flat-worst.csv" using 1:2 axes x1y2 with steps dt 2 lc 2 title "flat-worst joints", \
     "structure_flat-mean.csv" using 1:6:7 with filledcurves lc 3 fs transparent solid 0.15 notitle, "structure_flat-mean.csv" using 1:5 with lines lw 2 lc 3 title "flat-mean neurons", "structure_flat-mean.csv" using 1:2 axes x1y2 with steps dt 2 lc 3 title "flat-mean joints", \
     "structure_rough-nominal.csv" using 1:6:7 with filledcurves lc 4 fs transparent solid 0.15 notitle, "structure_rough-nominal.csv" using 1:5 with lines lw 2 lc 4 title "rough-nominal neurons", "structure_rough-nominal.csv" using 1:2 axes x1y2 with steps dt 2 lc 4 title "rough-nominal joints", \
     "structure_rough-worst.csv" using 1:6:7 with filledcurves lc 5 fs transparent solid 0.15 notitle, "structure_rough-worst.csv" using 1:5 with lines lw 2 lc 5 title "rough-worst neurons", "structure_rough-worst.csv" using 1:2 axes x1y2 with steps dt 2 lc 5 title "rough-worst joints", \
     "structure_rough-mean.csv" using 1:6:7 with filledcurves lc 6 fs transparent solid 0.15 notitle, "structure_rough-mean.csv" using 1:5 with lines lw 2 lc 6 title "rough-mean neurons", "structure_rough-mean.csv" using 1:2 axes x1y2 with steps dt 2 lc 6 title "rough-mean joints", \
     "structure_slope5-scratch-nominal.csv" using 1:6:7 with filledcurves lc 7 fs transparent solid 0.15 notitle, "structure_slope5-scratch-nominal.csv" using 1:5 with lines lw 2 lc 7 title "slope5-scratch-nominal neurons", "structure_slope5-scratch-nominal.csv" using 1:2 axes x1y2 with steps dt 2 lc 7 title "slope5-scratch-nominal joints", \
     "structure_slope5-scratch-worst.csv" using 1:6:7 with filledcurves lc 8 fs transparent solid 0.15 notitle, "structure_slope5-scratch-worst.csv" using 1:5 with lines lw 2 lc 8 title "slope5-scratch-worst neurons", "structure_slope5-scratch-worst.csv" using 1:2 axes x1y2 with steps dt 2 lc 8 title "slope5-scratch-worst joints", \
     "structure_slope5-scratch-mean.csv" using 1:6:7 with filledcurves lc 1 fs transparent solid 0.15 notitle, "structure_slope5-scratch-mean.csv" using 1:5 with lines lw 2 lc 1 dt 4 title "slope5-scratch-mean neurons", "structure_slope5-scratch-mean.csv" using 1:2 axes x1y2 with steps dt 2 lc 1 title "slope5-scratch-mean joints", \
     "structure_slope5-nominal.csv" using 1:6:7 with filledcurves lc 2 fs transparent solid 0.15 notitle, "structure_slope5-nominal.csv" using 1:5 with lines lw 2 lc 2 dt 4 title "slope5-nominal neurons", "structure_slope5-nominal.csv" using 1:2 axes x1y2 with steps dt 2 lc 2 title "slope5-nominal joints", \
     "structure_slope5-worst.csv" using 1:6:7 with filledcurves lc 3 fs transparent solid 0.15 notitle, "structure_slope5-worst.csv" using 1:5 with lines lw 2 lc 3 dt 4 title "slope5-worst neurons", "structure_slope5-worst.csv" using 1:2 axes x1y2 with steps dt 2 lc 3 title "slope5-worst joints", \
     "structure_slope5-mean.csv" using 1:6:7 with filledcurves lc 4 fs transparent solid 0.15 notitle, "structure_slope5-mean.csv" using 1:5 with lines lw 2 lc 4 dt 4 title "slope5-mean neurons", "structure_slope5-mean.csv" using 1:2 axes x1y2 with steps dt 2 lc 4 title "slope5-mean joints", \
     "structure_flat-worst-mj.csv" using 1:6:7 with filledcurves lc 5 fs transparent solid 0.15 notitle, "structure_flat-worst-mj.csv" using 1:5 with lines lw 2 lc 5 dt 4 title "flat-worst-mj neurons", "structure_flat-worst-mj.csv" using 1:2 axes x1y2 with steps dt 2 lc 5 title "flat-worst-mj joints", \
     "structure_rough-worst-mj.csv" using 1:6:7 with filledcurves lc 6 fs transparent solid 0.15 notitle, "structure_rough-worst-mj.csv" using 1:5 with lines lw 2 lc 6 dt 4 title "rough-worst-mj neurons", "structure_rough-worst-mj.csv" using 1:2 axes x1y2 with steps dt 2 lc 6 title "rough-worst-mj joints", \
     "structure_slope5-worst-mj.csv" using 1:6:7 with filledcurves lc 7 fs transparent solid 0.15 notitle, "structure_slope5-worst-mj.csv" using 1:5 with lines lw 2 lc 7 dt 4 title "slope5-worst-mj neurons", "structure_slope5-worst-mj.csv" using 1:2 axes x1y2 with steps dt 2 lc 7 title "slope5-worst-mj joints"
