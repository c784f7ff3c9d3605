set datafile separator ','
set key outside right
set grid
set xlabel 'episodes requested'
set ylabel 'best fitness (lower is better)'
set yrange [-9:50]
set label 'falls: off the top' at graph 0.02, graph 0.96
set multiplot layout 3,2 title 'Best fitness against episodes: median and interquartile range over the seeds'
set title "flat"
plot "fitness_flat.csv" using 1:3:4 with filledcurves lc 1 fs transparent solid 0.2 notitle, "fitness_flat.csv" using 1:2 with lines lw 2 lc 1 title "flat", \
     "fitness_flat-inhibitory.csv" using 1:3:4 with filledcurves lc 2 fs transparent solid 0.2 notitle, "fitness_flat-inhibitory.csv" using 1:2 with lines lw 2 lc 2 title "flat-inhibitory"
set title "rough:height=0.03,spacing=0.15,seed=1"
plot "fitness_rough.csv" using 1:3:4 with filledcurves lc 1 fs transparent solid 0.2 notitle, "fitness_rough.csv" using 1:2 with lines lw 2 lc 1 title "rough"
set title "rough:height=0.03,spacing=0.15,seed=1+slope:5"
plot "fitness_rough-slope-5.csv" using 1:3:4 with filledcurves lc 1 fs transparent solid 0.2 notitle, "fitness_rough-slope-5.csv" using 1:2 with lines lw 2 lc 1 title "rough-slope-5"
set title "rough:height=0.03,spacing=0.15,seed=1+slope:14"
plot "fitness_rough-slope-14.csv" using 1:3:4 with filledcurves lc 1 fs transparent solid 0.2 notitle, "fitness_rough-slope-14.csv" using 1:2 with lines lw 2 lc 1 title "rough-slope-14"
set title "rough:height=0.03,spacing=0.15,seed=1+slope:20"
plot "fitness_rough-slope-20.csv" using 1:3:4 with filledcurves lc 1 fs transparent solid 0.2 notitle, "fitness_rough-slope-20.csv" using 1:2 with lines lw 2 lc 1 title "rough-slope-20"
unset multiplot
