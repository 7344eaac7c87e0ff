# work-precision.gp — error against run time for every method, from
# `impcontact --convergence --format=tsv -s model.alpha0=0.5 -s model.beta0=2 > convergence.tsv`
set terminal pngcairo size 900,600 enhanced font "Sans,12"
set output out
set datafile separator "\t"
set title "Work-precision: relative error of {/Symbol l} = P_H/P ({/Symbol a}_0 = 0.5, {/Symbol b}_0 = 2)"
set xlabel "in-process solve time (s)"
set ylabel "relative error"
set logscale xy
set format x "10^{%L}"
set format y "10^{%L}"
set key bottom right
set xrange [1e-5:1e1]
set grid
plot in using (strcol(1) eq "enriched" ? column("time_s") : NaN):"error" with linespoints pt 9 lw 2 lc 3 title "enriched (default): error", \
     in using (strcol(1) eq "enriched" ? column("time_s") : NaN):"estimate" with lines dt 2 lw 1 lc 3 title "enriched: estimate", \
     in using (strcol(1) eq "mapped" ? column("time_s") : NaN):"error" with linespoints pt 13 lw 2 lc 4 title "mapped (tol 1e-9 and below, stiff scenes): error", \
     in using (strcol(1) eq "mapped" ? column("time_s") : NaN):"estimate" with lines dt 2 lw 1 lc 4 title "mapped: estimate", \
     in using (strcol(1) eq "spectral" ? column("time_s") : NaN):"error" with linespoints pt 7 lw 2 lc 1 title "spectral (last fallback): error", \
     in using (strcol(1) eq "spectral" ? column("time_s") : NaN):"estimate" with lines dt 2 lw 1 lc 1 title "spectral: estimate", \
     in using (strcol(1) eq "paper" ? column("time_s") : NaN):"error" with linespoints pt 5 lw 2 lc 2 title "paper (Gauss–Chebyshev): error", \
     in using (strcol(1) eq "paper" ? column("time_s") : NaN):"estimate" with lines dt 2 lw 1 lc 2 title "paper: estimate"
