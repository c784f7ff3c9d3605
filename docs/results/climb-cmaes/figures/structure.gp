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
plot "structure_slope14.csv" using 1:6:7 with filledcurves lc 1 fs transparent solid 0.15 notitle, "structure_slope14.csv" using 1:5 with lines lw 2 lc 1 title "slope14 neurons", "structure_slope14.csv" using 1:2 axes x1y2 with steps dt 2 lc 1 title "slope14 joints", \
     "structure_slope14-12nm.csv" using 1:6:7 with filledcurves lc 2 fs transparent solid 0.15 notitle, "structure_slope14-12nm.csv" using 1:5 with lines lw 2 lc 2 title "slope14-12nm neurons", "structure_slope14-12nm.csv" using 1:2 axes x1y2 with steps dt 2 lc 2 title "slope14-12nm joints", \
     "structure_slope14-mu1.5.csv" using 1:6:7 with filledcurves lc 3 fs transparent solid 0.15 notitle, "structure_slope14-mu1.5.csv" using 1:5 with lines lw 2 lc 3 title "slope14-mu1.5 neurons", "structure_slope14-mu1.5.csv" using 1:2 axes x1y2 with steps dt 2 lc 3 title "slope14-mu1.5 joints", \
     "structure_slope20.csv" using 1:6:7 with filledcurves lc 4 fs transparent solid 0.15 notitle, "structure_slope20.csv" using 1:5 with lines lw 2 lc 4 title "slope20 neurons", "structure_slope20.csv" using 1:2 axes x1y2 with steps dt 2 lc 4 title "slope20 joints", \
     "structure_slope20-12nm.csv" using 1:6:7 with filledcurves lc 5 fs transparent solid 0.15 notitle, "structure_slope20-12nm.csv" using 1:5 with lines lw 2 lc 5 title "slope20-12nm neurons", "structure_slope20-12nm.csv" using 1:2 axes x1y2 with steps dt 2 lc 5 title "slope20-12nm joints", \
     "structure_slope14-oscillation.csv" using 1:6:7 with filledcurves lc 6 fs transparent solid 0.15 notitle, "structure_slope14-oscillation.csv" using 1:5 with lines lw 2 lc 6 title "slope14-oscillation neurons", "structure_slope14-oscillation.csv" using 1:2 axes x1y2 with steps dt 2 lc 6 title "slope14-oscillation joints", \
     "structure_slope20-oscillation.csv" using 1:6:7 with filledcurves lc 7 fs transparent solid 0.15 notitle, "structure_slope20-oscillation.csv" using 1:5 with lines lw 2 lc 7 title "slope20-oscillation neurons", "structure_slope20-oscillation.csv" using 1:2 axes x1y2 with steps dt 2 lc 7 title "slope20-oscillation joints", \
     "structure_slope14-low-stance.csv" using 1:6:7 with filledcurves lc 8 fs transparent solid 0.15 notitle, "structure_slope14-low-stance.csv" using 1:5 with lines lw 2 lc 8 title "slope14-low-stance neurons", "structure_slope14-low-stance.csv" using 1:2 axes x1y2 with steps dt 2 lc 8 title "slope14-low-stance joints", \
     "structure_slope20-low-stance.csv" using 1:6:7 with filledcurves lc 1 fs transparent solid 0.15 notitle, "structure_slope20-low-stance.csv" using 1:5 with lines lw 2 lc 1 dt 4 title "slope20-low-stance neurons", "structure_slope20-low-stance.csv" using 1:2 axes x1y2 with steps dt 2 lc 1 title "slope20-low-stance joints", \
     "structure_slope14-ga-from-flat.csv" using 1:6:7 with filledcurves lc 2 fs transparent solid 0.15 notitle, "structure_slope14-ga-from-flat.csv" using 1:5 with lines lw 2 lc 2 dt 4 title "slope14-ga-from-flat neurons", "structure_slope14-ga-from-flat.csv" using 1:2 axes x1y2 with steps dt 2 lc 2 title "slope14-ga-from-flat joints", \
     "structure_slope14-bp-from-flat.csv" using 1:6:7 with filledcurves lc 3 fs transparent solid 0.15 notitle, "structure_slope14-bp-from-flat.csv" using 1:5 with lines lw 2 lc 3 dt 4 title "slope14-bp-from-flat neurons", "structure_slope14-bp-from-flat.csv" using 1:2 axes x1y2 with steps dt 2 lc 3 title "slope14-bp-from-flat joints"
