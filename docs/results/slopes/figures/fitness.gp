set datafile separator ','
set key outside right
set grid
set xlabel 'episodes requested'
set ylabel 'best fitness (lower is better)'
set logscale y
set multiplot layout 8,2 title 'Best fitness against episodes: median and interquartile range over the seeds'
set title "rough:height=0.03,spacing=0.15,seed=1+slope:14"
plot "fitness_slope14.csv" using 1:3:4 with filledcurves lc 1 fs transparent solid 0.2 notitle, "fitness_slope14.csv" using 1:2 with lines lw 2 lc 1 title "slope14", \
     "fitness_slope14-oscillation.csv" using 1:3:4 with filledcurves lc 2 fs transparent solid 0.2 notitle, "fitness_slope14-oscillation.csv" using 1:2 with lines lw 2 lc 2 title "slope14-oscillation", \
     "fitness_curriculum-14.csv" using 1:3:4 with filledcurves lc 3 fs transparent solid 0.2 notitle, "fitness_curriculum-14.csv" using 1:2 with lines lw 2 lc 3 title "curriculum-14", \
     "fitness_curriculum-14-fine.csv" using 1:3:4 with filledcurves lc 4 fs transparent solid 0.2 notitle, "fitness_curriculum-14-fine.csv" using 1:2 with lines lw 2 lc 4 title "curriculum-14-fine", \
     "fitness_curriculum-14-oscillation.csv" using 1:3:4 with filledcurves lc 5 fs transparent solid 0.2 notitle, "fitness_curriculum-14-oscillation.csv" using 1:2 with lines lw 2 lc 5 title "curriculum-14-oscillation", \
     "fitness_ode-14-oscillation.csv" using 1:3:4 with filledcurves lc 6 fs transparent solid 0.2 notitle, "fitness_ode-14-oscillation.csv" using 1:2 with lines lw 2 lc 6 title "ode-14-oscillation", \
     "fitness_slope14-rate.csv" using 1:3:4 with filledcurves lc 7 fs transparent solid 0.2 notitle, "fitness_slope14-rate.csv" using 1:2 with lines lw 2 lc 7 title "slope14-rate", \
     "fitness_ode-long-14-oscillation.csv" using 1:3:4 with filledcurves lc 8 fs transparent solid 0.2 notitle, "fitness_ode-long-14-oscillation.csv" using 1:2 with lines lw 2 lc 8 title "ode-long-14-oscillation"
set title "rough:height=0.03,spacing=0.15,seed=1+slope:20"
plot "fitness_slope20.csv" using 1:3:4 with filledcurves lc 1 fs transparent solid 0.2 notitle, "fitness_slope20.csv" using 1:2 with lines lw 2 lc 1 title "slope20", \
     "fitness_slope20-oscillation.csv" using 1:3:4 with filledcurves lc 2 fs transparent solid 0.2 notitle, "fitness_slope20-oscillation.csv" using 1:2 with lines lw 2 lc 2 title "slope20-oscillation", \
     "fitness_curriculum-20.csv" using 1:3:4 with filledcurves lc 3 fs transparent solid 0.2 notitle, "fitness_curriculum-20.csv" using 1:2 with lines lw 2 lc 3 title "curriculum-20", \
     "fitness_curriculum-20-oscillation.csv" using 1:3:4 with filledcurves lc 4 fs transparent solid 0.2 notitle, "fitness_curriculum-20-oscillation.csv" using 1:2 with lines lw 2 lc 4 title "curriculum-20-oscillation", \
     "fitness_ode-20-oscillation.csv" using 1:3:4 with filledcurves lc 5 fs transparent solid 0.2 notitle, "fitness_ode-20-oscillation.csv" using 1:2 with lines lw 2 lc 5 title "ode-20-oscillation", \
     "fitness_slope20-rate.csv" using 1:3:4 with filledcurves lc 6 fs transparent solid 0.2 notitle, "fitness_slope20-rate.csv" using 1:2 with lines lw 2 lc 6 title "slope20-rate", \
     "fitness_ode-long-20-oscillation.csv" using 1:3:4 with filledcurves lc 7 fs transparent solid 0.2 notitle, "fitness_ode-long-20-oscillation.csv" using 1:2 with lines lw 2 lc 7 title "ode-long-20-oscillation"
set title "rough:height=0.03,spacing=0.15,seed=1+slope:5"
plot "fitness_curriculum-5.csv" using 1:3:4 with filledcurves lc 1 fs transparent solid 0.2 notitle, "fitness_curriculum-5.csv" using 1:2 with lines lw 2 lc 1 title "curriculum-5"
set title "rough:height=0.03,spacing=0.15,seed=1+slope:8"
plot "fitness_curriculum-8.csv" using 1:3:4 with filledcurves lc 1 fs transparent solid 0.2 notitle, "fitness_curriculum-8.csv" using 1:2 with lines lw 2 lc 1 title "curriculum-8", \
     "fitness_curriculum-8-oscillation.csv" using 1:3:4 with filledcurves lc 2 fs transparent solid 0.2 notitle, "fitness_curriculum-8-oscillation.csv" using 1:2 with lines lw 2 lc 2 title "curriculum-8-oscillation", \
     "fitness_ode-8-oscillation.csv" using 1:3:4 with filledcurves lc 3 fs transparent solid 0.2 notitle, "fitness_ode-8-oscillation.csv" using 1:2 with lines lw 2 lc 3 title "ode-8-oscillation"
set title "rough:height=0.03,spacing=0.15,seed=1+slope:11"
plot "fitness_curriculum-11.csv" using 1:3:4 with filledcurves lc 1 fs transparent solid 0.2 notitle, "fitness_curriculum-11.csv" using 1:2 with lines lw 2 lc 1 title "curriculum-11", \
     "fitness_curriculum-11-oscillation.csv" using 1:3:4 with filledcurves lc 2 fs transparent solid 0.2 notitle, "fitness_curriculum-11-oscillation.csv" using 1:2 with lines lw 2 lc 2 title "curriculum-11-oscillation", \
     "fitness_ode-11-oscillation.csv" using 1:3:4 with filledcurves lc 3 fs transparent solid 0.2 notitle, "fitness_ode-11-oscillation.csv" using 1:2 with lines lw 2 lc 3 title "ode-11-oscillation"
set title "rough:height=0.03,spacing=0.15,seed=1+slope:17"
plot "fitness_ode-17-oscillation.csv" using 1:3:4 with filledcurves lc 1 fs transparent solid 0.2 notitle, "fitness_ode-17-oscillation.csv" using 1:2 with lines lw 2 lc 1 title "ode-17-oscillation"
set title "rough:height=0.03,spacing=0.15,seed=1+slope:10"
plot "fitness_ode-long-10-oscillation.csv" using 1:3:4 with filledcurves lc 1 fs transparent solid 0.2 notitle, "fitness_ode-long-10-oscillation.csv" using 1:2 with lines lw 2 lc 1 title "ode-long-10-oscillation"
set title "rough:height=0.03,spacing=0.15,seed=1+slope:12"
plot "fitness_ode-long-12-oscillation.csv" using 1:3:4 with filledcurves lc 1 fs transparent solid 0.2 notitle, "fitness_ode-long-12-oscillation.csv" using 1:2 with lines lw 2 lc 1 title "ode-long-12-oscillation"
set title "rough:height=0.03,spacing=0.15,seed=1+slope:16"
plot "fitness_ode-long-16-oscillation.csv" using 1:3:4 with filledcurves lc 1 fs transparent solid 0.2 notitle, "fitness_ode-long-16-oscillation.csv" using 1:2 with lines lw 2 lc 1 title "ode-long-16-oscillation"
set title "rough:height=0.03,spacing=0.15,seed=1+slope:18"
plot "fitness_ode-long-18-oscillation.csv" using 1:3:4 with filledcurves lc 1 fs transparent solid 0.2 notitle, "fitness_ode-long-18-oscillation.csv" using 1:2 with lines lw 2 lc 1 title "ode-long-18-oscillation"
set title "course:flat(2m),rough:height=0.03,spacing=0.15,seed=1+slope:14(10m)"
plot "fitness_ode-approach-14-oscillation.csv" using 1:3:4 with filledcurves lc 1 fs transparent solid 0.2 notitle, "fitness_ode-approach-14-oscillation.csv" using 1:2 with lines lw 2 lc 1 title "ode-approach-14-oscillation"
set title "course:flat(2m),rough:height=0.03,spacing=0.15,seed=1+slope:20(10m)"
plot "fitness_ode-approach-20-oscillation.csv" using 1:3:4 with filledcurves lc 1 fs transparent solid 0.2 notitle, "fitness_ode-approach-20-oscillation.csv" using 1:2 with lines lw 2 lc 1 title "ode-approach-20-oscillation"
set title "course:flat(0.05m),slope:14(10m)"
plot "fitness_ode-foot-14-oscillation.csv" using 1:3:4 with filledcurves lc 1 fs transparent solid 0.2 notitle, "fitness_ode-foot-14-oscillation.csv" using 1:2 with lines lw 2 lc 1 title "ode-foot-14-oscillation"
set title "course:flat(0.05m),slope:17(10m)"
plot "fitness_ode-foot-17-oscillation.csv" using 1:3:4 with filledcurves lc 1 fs transparent solid 0.2 notitle, "fitness_ode-foot-17-oscillation.csv" using 1:2 with lines lw 2 lc 1 title "ode-foot-17-oscillation"
set title "course:flat(0.05m),slope:20(10m)"
plot "fitness_ode-foot-20-oscillation.csv" using 1:3:4 with filledcurves lc 1 fs transparent solid 0.2 notitle, "fitness_ode-foot-20-oscillation.csv" using 1:2 with lines lw 2 lc 1 title "ode-foot-20-oscillation", \
     "fitness_ode-foot-20-long-oscillation.csv" using 1:3:4 with filledcurves lc 2 fs transparent solid 0.2 notitle, "fitness_ode-foot-20-long-oscillation.csv" using 1:2 with lines lw 2 lc 2 title "ode-foot-20-long-oscillation", \
     "fitness_ode-foot-20-direct-oscillation.csv" using 1:3:4 with filledcurves lc 3 fs transparent solid 0.2 notitle, "fitness_ode-foot-20-direct-oscillation.csv" using 1:2 with lines lw 2 lc 3 title "ode-foot-20-direct-oscillation"
set title "course:rough:height=0.03,spacing=0.15,seed=1(3m),slope:20(10m)"
plot "fitness_ode-rough-onto-20-oscillation.csv" using 1:3:4 with filledcurves lc 1 fs transparent solid 0.2 notitle, "fitness_ode-rough-onto-20-oscillation.csv" using 1:2 with lines lw 2 lc 1 title "ode-rough-onto-20-oscillation"
unset multiplot
