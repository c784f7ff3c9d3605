set datafile separator ','
set key outside right
set grid
set xlabel 'episodes requested'
set ylabel 'best fitness (lower is better)'
set logscale y
set multiplot layout 1,2 title 'Best fitness against episodes: median and interquartile range over the seeds'
set title "course:flat(3m),rough:height=0.03,spacing=0.15,seed=101(3m),slope:20(3m),flat(3m)"
plot "fitness_d20-loop-oscillation.csv" using 1:3:4 with filledcurves lc 1 fs transparent solid 0.2 notitle, "fitness_d20-loop-oscillation.csv" using 1:2 with lines lw 2 lc 1 title "d20-loop-oscillation", \
     "fitness_d20-rough-loop-oscillation.csv" using 1:3:4 with filledcurves lc 2 fs transparent solid 0.2 notitle, "fitness_d20-rough-loop-oscillation.csv" using 1:2 with lines lw 2 lc 2 title "d20-rough-loop-oscillation", \
     "fitness_d20-rough-loop-terrains-oscillation.csv" using 1:3:4 with filledcurves lc 3 fs transparent solid 0.2 notitle, "fitness_d20-rough-loop-terrains-oscillation.csv" using 1:2 with lines lw 2 lc 3 title "d20-rough-loop-terrains-oscillation", \
     "fitness_d20-rough-loop-terrains-from-loop-oscillation.csv" using 1:3:4 with filledcurves lc 4 fs transparent solid 0.2 notitle, "fitness_d20-rough-loop-terrains-from-loop-oscillation.csv" using 1:2 with lines lw 2 lc 4 title "d20-rough-loop-terrains-from-loop-oscillation", \
     "fitness_d20-loop-terrains-from-s20-oscillation.csv" using 1:3:4 with filledcurves lc 5 fs transparent solid 0.2 notitle, "fitness_d20-loop-terrains-from-s20-oscillation.csv" using 1:2 with lines lw 2 lc 5 title "d20-loop-terrains-from-s20-oscillation", \
     "fitness_d20-rough-loop-terrains-crossed-from-loop-oscillation.csv" using 1:3:4 with filledcurves lc 6 fs transparent solid 0.2 notitle, "fitness_d20-rough-loop-terrains-crossed-from-loop-oscillation.csv" using 1:2 with lines lw 2 lc 6 title "d20-rough-loop-terrains-crossed-from-loop-oscillation", \
     "fitness_d20-loop-terrains-crossed-from-s20-oscillation.csv" using 1:3:4 with filledcurves lc 7 fs transparent solid 0.2 notitle, "fitness_d20-loop-terrains-crossed-from-s20-oscillation.csv" using 1:2 with lines lw 2 lc 7 title "d20-loop-terrains-crossed-from-s20-oscillation", \
     "fitness_d20-rough-loop-terrains-crossed-from-crossed-oscillation.csv" using 1:3:4 with filledcurves lc 8 fs transparent solid 0.2 notitle, "fitness_d20-rough-loop-terrains-crossed-from-crossed-oscillation.csv" using 1:2 with lines lw 2 lc 8 title "d20-rough-loop-terrains-crossed-from-crossed-oscillation", \
     "fitness_d20-rough-loop-5terrains-crossed-from-crossed2-oscillation.csv" using 1:3:4 with filledcurves lc 1 fs transparent solid 0.2 notitle, "fitness_d20-rough-loop-5terrains-crossed-from-crossed2-oscillation.csv" using 1:2 with lines lw 2 lc 1 dt 4 title "d20-rough-loop-5terrains-crossed-from-crossed2-oscillation", \
     "fitness_d20-steep-loop-behind-g4-crossed-from-s7-oscillation.csv" using 1:3:4 with filledcurves lc 2 fs transparent solid 0.2 notitle, "fitness_d20-steep-loop-behind-g4-crossed-from-s7-oscillation.csv" using 1:2 with lines lw 2 lc 2 dt 4 title "d20-steep-loop-behind-g4-crossed-from-s7-oscillation", \
     "fitness_d20-steep-loop-fresh-crossed-from-s7-oscillation.csv" using 1:3:4 with filledcurves lc 3 fs transparent solid 0.2 notitle, "fitness_d20-steep-loop-fresh-crossed-from-s7-oscillation.csv" using 1:2 with lines lw 2 lc 3 dt 4 title "d20-steep-loop-fresh-crossed-from-s7-oscillation", \
     "fitness_d20-steep-loop-stand-crossed-from-long-s1-oscillation.csv" using 1:3:4 with filledcurves lc 4 fs transparent solid 0.2 notitle, "fitness_d20-steep-loop-stand-crossed-from-long-s1-oscillation.csv" using 1:2 with lines lw 2 lc 4 dt 4 title "d20-steep-loop-stand-crossed-from-long-s1-oscillation", \
     "fitness_d20-rough-loop-stand-crossed-from-rough-s1-oscillation.csv" using 1:3:4 with filledcurves lc 5 fs transparent solid 0.2 notitle, "fitness_d20-rough-loop-stand-crossed-from-rough-s1-oscillation.csv" using 1:2 with lines lw 2 lc 5 dt 4 title "d20-rough-loop-stand-crossed-from-rough-s1-oscillation", \
     "fitness_d20-steep-loop-reflex-crossed-from-loop-s1-oscillation.csv" using 1:3:4 with filledcurves lc 6 fs transparent solid 0.2 notitle, "fitness_d20-steep-loop-reflex-crossed-from-loop-s1-oscillation.csv" using 1:2 with lines lw 2 lc 6 dt 4 title "d20-steep-loop-reflex-crossed-from-loop-s1-oscillation", \
     "fitness_d20-steep-loop-reflex8-crossed-from-reflex-s1-oscillation.csv" using 1:3:4 with filledcurves lc 7 fs transparent solid 0.2 notitle, "fitness_d20-steep-loop-reflex8-crossed-from-reflex-s1-oscillation.csv" using 1:2 with lines lw 2 lc 7 dt 4 title "d20-steep-loop-reflex8-crossed-from-reflex-s1-oscillation", \
     "fitness_d20-tuned-loop-from-reflex8.csv" using 1:3:4 with filledcurves lc 8 fs transparent solid 0.2 notitle, "fitness_d20-tuned-loop-from-reflex8.csv" using 1:2 with lines lw 2 lc 8 dt 4 title "d20-tuned-loop-from-reflex8"
set title "course:flat(3m),rough:height=0.03,spacing=0.15,seed=109(3m),slope:20(3m),flat(3m)"
plot "fitness_d20-tuned-loop-16courses.csv" using 1:3:4 with filledcurves lc 1 fs transparent solid 0.2 notitle, "fitness_d20-tuned-loop-16courses.csv" using 1:2 with lines lw 2 lc 1 title "d20-tuned-loop-16courses"
unset multiplot
