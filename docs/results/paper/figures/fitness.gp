set datafile separator ','
set key outside right
set grid
set xlabel 'episodes requested (median over seeds)'
set ylabel 'best fitness (lower is better)'
set logscale y
set title 'Best fitness against episodes: median and interquartile range over the seeds'
plot "fitness_flat.csv" using 2:4:5 with filledcurves lc 1 fs transparent solid 0.2 notitle, "fitness_flat.csv" using 2:3 with lines lw 2 lc 1 title "flat", \
     "fitness_flat-inhibitory.csv" using 2:4:5 with filledcurves lc 2 fs transparent solid 0.2 notitle, "fitness_flat-inhibitory.csv" using 2:3 with lines lw 2 lc 2 title "flat-inhibitory", \
     "fitness_rough.csv" using 2:4:5 with filledcurves lc 3 fs transparent solid 0.2 notitle, "fitness_rough.csv" using 2:3 with lines lw 2 lc 3 title "rough", \
     "fitness_rough-slope-5.csv" using 2:4:5 with filledcurves lc 4 fs transparent solid 0.2 notitle, "fitness_rough-slope-5.csv" using 2:3 with lines lw 2 lc 4 title "rough-slope-5", \
     "fitness_rough-slope-14.csv" using 2:4:5 with filledcurves lc 5 fs transparent solid 0.2 notitle, "fitness_rough-slope-14.csv" using 2:3 with lines lw 2 lc 5 title "rough-slope-14"
