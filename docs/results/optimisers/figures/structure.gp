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
plot "structure_flat-bp.csv" using 1:6:7 with filledcurves lc 1 fs transparent solid 0.15 notitle, "structure_flat-bp.csv" using 1:5 with lines lw 2 lc 1 title "flat-bp neurons", "structure_flat-bp.csv" using 1:2 axes x1y2 with steps dt 2 lc 1 title "flat-bp joints", \
     "structure_flat-cmaes.csv" using 1:6:7 with filledcurves lc 2 fs transparent solid 0.15 notitle, "structure_flat-cmaes.csv" using 1:5 with lines lw 2 lc 2 title "flat-cmaes neurons", "structure_flat-cmaes.csv" using 1:2 axes x1y2 with steps dt 2 lc 2 title "flat-cmaes joints", \
     "structure_flat-ga.csv" using 1:6:7 with filledcurves lc 3 fs transparent solid 0.15 notitle, "structure_flat-ga.csv" using 1:5 with lines lw 2 lc 3 title "flat-ga neurons", "structure_flat-ga.csv" using 1:2 axes x1y2 with steps dt 2 lc 3 title "flat-ga joints", \
     "structure_flat-random.csv" using 1:6:7 with filledcurves lc 4 fs transparent solid 0.15 notitle, "structure_flat-random.csv" using 1:5 with lines lw 2 lc 4 title "flat-random neurons", "structure_flat-random.csv" using 1:2 axes x1y2 with steps dt 2 lc 4 title "flat-random joints", \
     "structure_rough-bp.csv" using 1:6:7 with filledcurves lc 5 fs transparent solid 0.15 notitle, "structure_rough-bp.csv" using 1:5 with lines lw 2 lc 5 title "rough-bp neurons", "structure_rough-bp.csv" using 1:2 axes x1y2 with steps dt 2 lc 5 title "rough-bp joints", \
     "structure_rough-cmaes.csv" using 1:6:7 with filledcurves lc 6 fs transparent solid 0.15 notitle, "structure_rough-cmaes.csv" using 1:5 with lines lw 2 lc 6 title "rough-cmaes neurons", "structure_rough-cmaes.csv" using 1:2 axes x1y2 with steps dt 2 lc 6 title "rough-cmaes joints", \
     "structure_rough-ga.csv" using 1:6:7 with filledcurves lc 7 fs transparent solid 0.15 notitle, "structure_rough-ga.csv" using 1:5 with lines lw 2 lc 7 title "rough-ga neurons", "structure_rough-ga.csv" using 1:2 axes x1y2 with steps dt 2 lc 7 title "rough-ga joints", \
     "structure_rough-random.csv" using 1:6:7 with filledcurves lc 8 fs transparent solid 0.15 notitle, "structure_rough-random.csv" using 1:5 with lines lw 2 lc 8 title "rough-random neurons", "structure_rough-random.csv" using 1:2 axes x1y2 with steps dt 2 lc 8 title "rough-random joints"
