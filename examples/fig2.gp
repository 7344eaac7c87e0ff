# fig2.gp — the paper's Fig. 2 from `impcontact --format=tsv fig2.scene > fig2.tsv`
# usage: gnuplot -e "in='fig2.tsv'; out='fig2.png'" fig2.gp
set terminal pngcairo size 800,560 enhanced font "Sans,12"
set output out
set datafile separator "\t"
set title "Load ratio against the layer length scale (simplified problem, a_0 = a_H)"
set xlabel "{/Symbol a}_0 = sqrt(2t/k) / a_0"
set ylabel "P / P_H"
set key top right title "{/Symbol b}_0"
set grid
set yrange [0:1.05]
plot for [b in "0.5 1 2 5"] in using (column("model.beta0") == real(b) ? column("model.alpha0") : NaN):"P_over_PH" \
     with linespoints pt 7 ps 0.5 lw 2 title b
