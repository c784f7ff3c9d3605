set datafile separator ','
set key outside right
set grid
set xlabel 'episodes requested'
set ylabel 'best fitness (lower is better)'
set logscale y
set multiplot layout 2,2 title 'Best fitness against episodes: median and interquartile range over the seeds'
set title "rough:height=0.03,spacing=0.15,seed=1+slope:14"
plot "fitness_slope14.csv" using 1:3:4 with filledcurves lc 1 fs transparent solid 0.2 notitle, "fitness_slope14.csv" using 1:2 with lines lw 2 lc 1 title "slope14", \
     "fitness_slope14-12nm.csv" using 1:3:4 with filledcurves lc 2 fs transparent solid 0.2 notitle, "fitness_slope14-12nm.csv" using 1:2 with lines lw 2 lc 2 title "slope14-12nm", \
     "fitness_slope14-oscillation.csv" using 1:3:4 with filledcurves lc 3 fs transparent solid 0.2 notitle, "fitness_slope14-oscillation.csv" using 1:2 with lines lw 2 lc 3 title "slope14-oscillation", \
     "fitness_slope14-low-stance.csv" using 1:3:4 with filledcurves lc 4 fs transparent solid 0.2 notitle, "fitness_slope14-low-stance.csv" using 1:2 with lines lw 2 lc 4 title "slope14-low-stance", \
     "fitness_slope14-ga-from-flat.csv" using 1:3:4 with filledcurves lc 5 fs transparent solid 0.2 notitle, "fitness_slope14-ga-from-flat.csv" using 1:2 with lines lw 2 lc 5 title "slope14-ga-from-flat", \
     "fitness_slope14-bp-from-flat.csv" using 1:3:4 with filledcurves lc 6 fs transparent solid 0.2 notitle, "fitness_slope14-bp-from-flat.csv" using 1:2 with lines lw 2 lc 6 title "slope14-bp-from-flat"
set title "rough:height=0.03,spacing=0.15,seed=1+slope:14+friction=1.5"
plot "fitness_slope14-mu1.5.csv" using 1:3:4 with filledcurves lc 1 fs transparent solid 0.2 notitle, "fitness_slope14-mu1.5.csv" using 1:2 with lines lw 2 lc 1 title "slope14-mu1.5"
set title "rough:height=0.03,spacing=0.15,seed=1+slope:20"
plot "fitness_slope20.csv" using 1:3:4 with filledcurves lc 1 fs transparent solid 0.2 notitle, "fitness_slope20.csv" using 1:2 with lines lw 2 lc 1 title "slope20", \
     "fitness_slope20-12nm.csv" using 1:3:4 with filledcurves lc 2 fs transparent solid 0.2 notitle, "fitness_slope20-12nm.csv" using 1:2 with lines lw 2 lc 2 title "slope20-12nm", \
     "fitness_slope20-oscillation.csv" using 1:3:4 with filledcurves lc 3 fs transparent solid 0.2 notitle, "fitness_slope20-oscillation.csv" using 1:2 with lines lw 2 lc 3 title "slope20-oscillation", \
     "fitness_slope20-low-stance.csv" using 1:3:4 with filledcurves lc 4 fs transparent solid 0.2 notitle, "fitness_slope20-low-stance.csv" using 1:2 with lines lw 2 lc 4 title "slope20-low-stance"
unset multiplot
