set datafile separator ','
set key outside right
set grid
set xlabel 'episodes requested'
set ylabel 'best fitness (lower is better)'
set yrange [-20:50]
set label 'falls: off the top' at graph 0.02, graph 0.96
set multiplot layout 1,2 title 'Best fitness against episodes: median and interquartile range over the seeds'
set title "flat"
plot "fitness_flat.csv" using 1:3:4 with filledcurves lc 1 fs transparent solid 0.2 notitle, "fitness_flat.csv" using 1:2 with lines lw 2 lc 1 title "flat"
set title "rough:height=0.03,spacing=0.15,seed=1"
plot "fitness_rough.csv" using 1:3:4 with filledcurves lc 1 fs transparent solid 0.2 notitle, "fitness_rough.csv" using 1:2 with lines lw 2 lc 1 title "rough"
unset multiplot
