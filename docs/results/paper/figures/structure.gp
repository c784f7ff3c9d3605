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
plot "structure_flat.csv" using 1:6:7 with filledcurves lc 1 fs transparent solid 0.15 notitle, "structure_flat.csv" using 1:5 with lines lw 2 lc 1 title "flat neurons", "structure_flat.csv" using 1:2 axes x1y2 with steps dt 2 lc 1 title "flat joints", \
     "structure_flat-inhibitory.csv" using 1:6:7 with filledcurves lc 2 fs transparent solid 0.15 notitle, "structure_flat-inhibitory.csv" using 1:5 with lines lw 2 lc 2 title "flat-inhibitory neurons", "structure_flat-inhibitory.csv" using 1:2 axes x1y2 with steps dt 2 lc 2 title "flat-inhibitory joints", \
     "structure_rough.csv" using 1:6:7 with filledcurves lc 3 fs transparent solid 0.15 notitle, "structure_rough.csv" using 1:5 with lines lw 2 lc 3 title "rough neurons", "structure_rough.csv" using 1:2 axes x1y2 with steps dt 2 lc 3 title "rough joints", \
     "structure_rough-slope-5.csv" using 1:6:7 with filledcurves lc 4 fs transparent solid 0.15 notitle, "structure_rough-slope-5.csv" using 1:5 with lines lw 2 lc 4 title "rough-slope-5 neurons", "structure_rough-slope-5.csv" using 1:2 axes x1y2 with steps dt 2 lc 4 title "rough-slope-5 joints", \
     "structure_rough-slope-14.csv" using 1:6:7 with filledcurves lc 5 fs transparent solid 0.15 notitle, "structure_rough-slope-14.csv" using 1:5 with lines lw 2 lc 5 title "rough-slope-14 neurons", "structure_rough-slope-14.csv" using 1:2 axes x1y2 with steps dt 2 lc 5 title "rough-slope-14 joints", \
     "structure_rough-slope-20.csv" using 1:6:7 with filledcurves lc 6 fs transparent solid 0.15 notitle, "structure_rough-slope-20.csv" using 1:5 with lines lw 2 lc 6 title "rough-slope-20 neurons", "structure_rough-slope-20.csv" using 1:2 axes x1y2 with steps dt 2 lc 6 title "rough-slope-20 joints"
