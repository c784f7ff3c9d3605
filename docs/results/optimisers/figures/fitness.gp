set datafile separator ','
set key outside right
set grid
set xlabel 'episodes requested'
set ylabel 'best fitness (lower is better)'
set yrange [-12:50]
set label 'falls: off the top' at graph 0.02, graph 0.96
set multiplot layout 1,2 title 'Best fitness against episodes: median and interquartile range over the seeds'
set title "flat"
plot "fitness_flat-bp.csv" using 1:3:4 with filledcurves lc 1 fs transparent solid 0.2 notitle, "fitness_flat-bp.csv" using 1:2 with lines lw 2 lc 1 title "flat-bp", \
     "fitness_flat-cmaes.csv" using 1:3:4 with filledcurves lc 2 fs transparent solid 0.2 notitle, "fitness_flat-cmaes.csv" using 1:2 with lines lw 2 lc 2 title "flat-cmaes", \
     "fitness_flat-ga.csv" using 1:3:4 with filledcurves lc 3 fs transparent solid 0.2 notitle, "fitness_flat-ga.csv" using 1:2 with lines lw 2 lc 3 title "flat-ga", \
     "fitness_flat-random.csv" using 1:3:4 with filledcurves lc 4 fs transparent solid 0.2 notitle, "fitness_flat-random.csv" using 1:2 with lines lw 2 lc 4 title "flat-random"
set title "rough:height=0.03,spacing=0.15,seed=1"
plot "fitness_rough-bp.csv" using 1:3:4 with filledcurves lc 1 fs transparent solid 0.2 notitle, "fitness_rough-bp.csv" using 1:2 with lines lw 2 lc 1 title "rough-bp", \
     "fitness_rough-cmaes.csv" using 1:3:4 with filledcurves lc 2 fs transparent solid 0.2 notitle, "fitness_rough-cmaes.csv" using 1:2 with lines lw 2 lc 2 title "rough-cmaes", \
     "fitness_rough-ga.csv" using 1:3:4 with filledcurves lc 3 fs transparent solid 0.2 notitle, "fitness_rough-ga.csv" using 1:2 with lines lw 2 lc 3 title "rough-ga", \
     "fitness_rough-random.csv" using 1:3:4 with filledcurves lc 4 fs transparent solid 0.2 notitle, "fitness_rough-random.csv" using 1:2 with lines lw 2 lc 4 title "rough-random"
unset multiplot
