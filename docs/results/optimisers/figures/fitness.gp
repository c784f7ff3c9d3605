set datafile separator ','
set key outside right
set grid
set xlabel 'episodes requested (median over seeds)'
set ylabel 'best fitness (lower is better)'
set logscale y
set title 'Best fitness against episodes: median and interquartile range over the seeds'
plot "fitness_flat-bp.csv" using 2:4:5 with filledcurves lc 1 fs transparent solid 0.2 notitle, "fitness_flat-bp.csv" using 2:3 with lines lw 2 lc 1 title "flat-bp"
