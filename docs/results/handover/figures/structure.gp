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
plot "structure_d20-loop-oscillation.csv" using 1:6:7 with filledcurves lc 1 fs transparent solid 0.15 notitle, "structure_d20-loop-oscillation.csv" using 1:5 with lines lw 2 lc 1 title "d20-loop-oscillation neurons", "structure_d20-loop-oscillation.csv" using 1:2 axes x1y2 with steps dt 2 lc 1 title "d20-loop-oscillation joints", \
     "structure_d20-rough-loop-oscillation.csv" using 1:6:7 with filledcurves lc 2 fs transparent solid 0.15 notitle, "structure_d20-rough-loop-oscillation.csv" using 1:5 with lines lw 2 lc 2 title "d20-rough-loop-oscillation neurons", "structure_d20-rough-loop-oscillation.csv" using 1:2 axes x1y2 with steps dt 2 lc 2 title "d20-rough-loop-oscillation joints", \
     "structure_d20-rough-loop-terrains-oscillation.csv" using 1:6:7 with filledcurves lc 3 fs transparent solid 0.15 notitle, "structure_d20-rough-loop-terrains-oscillation.csv" using 1:5 with lines lw 2 lc 3 title "d20-rough-loop-terrains-oscillation neurons", "structure_d20-rough-loop-terrains-oscillation.csv" using 1:2 axes x1y2 with steps dt 2 lc 3 title "d20-rough-loop-terrains-oscillation joints", \
     "structure_d20-rough-loop-terrains-from-loop-oscillation.csv" using 1:6:7 with filledcurves lc 4 fs transparent solid 0.15 notitle, "structure_d20-rough-loop-terrains-from-loop-oscillation.csv" using 1:5 with lines lw 2 lc 4 title "d20-rough-loop-terrains-from-loop-oscillation neurons", "structure_d20-rough-loop-terrains-from-loop-oscillation.csv" using 1:2 axes x1y2 with steps dt 2 lc 4 title "d20-rough-loop-terrains-from-loop-oscillation joints", \
     "structure_d20-loop-terrains-from-s20-oscillation.csv" using 1:6:7 with filledcurves lc 5 fs transparent solid 0.15 notitle, "structure_d20-loop-terrains-from-s20-oscillation.csv" using 1:5 with lines lw 2 lc 5 title "d20-loop-terrains-from-s20-oscillation neurons", "structure_d20-loop-terrains-from-s20-oscillation.csv" using 1:2 axes x1y2 with steps dt 2 lc 5 title "d20-loop-terrains-from-s20-oscillation joints"
