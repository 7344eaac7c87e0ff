# load-width.gp — contact half-width against load, from
# `impcontact --format=tsv load-width.scene > load-width.tsv`
set terminal pngcairo size 800,560 enhanced font "Sans,12"
set output out
set datafile separator "\t"
# name='...' (gnuplot -e) names the scene in the title
if (!exists("name")) name = ""
set title (name eq "" ? "Contact half-width against load" : "Contact half-width against load (".name.")") noenhanced
set xlabel "load P (N/m)"
set ylabel "half-width (m)"
set logscale xy
set format x "10^{%L}"
set format y "10^{%L}"
set y2label "a_0 / a_H"
set y2tics
unset logscale y2
set key top left
set grid
plot in using "load.P_N_per_m":"a0_m" with linespoints pt 7 ps 0.6 lw 2 title "a_0 (micro-undulated boundary)", \
     in using "load.P_N_per_m":"a_H_m" with lines dt 2 lw 2 title "a_H (Hertz, plane boundary)", \
     in using "load.P_N_per_m":"a0_over_aH" axes x1y2 with lines lw 1 lc rgb "gray40" title "a_0 / a_H (right axis)"
