set datafile separator ','
set key outside right
set grid
set xlabel 'episodes requested'
set ylabel 'best fitness (lower is better)'
set yrange [-14:50]
set label 'falls: off the top' at graph 0.02, graph 0.96
set title "Best fitness against episodes: median and interquartile range over the seeds"
plot "fitness_flat.csv" using 1:3:4 with filledcurves lc 1 fs transparent solid 0.2 notitle, "fitness_flat.csv" using 1:2 with lines lw 2 lc 1 title "flat"
