# fig3.gp — the paper's Fig. 3 from `impcontact --format=tsv fig3.scene > fig3.tsv`
set terminal pngcairo size 800,560 enhanced font "Sans,12"
set output out
set datafile separator "\t"
set title "Contact pressure for {/Symbol b}_0 = 2"
set xlabel "s = x / a_0"
set ylabel "p^*(s) = a_0 p / P"
set key bottom center title "{/Symbol a}_0"
set grid
set yrange [0:0.7]
plot for [a in "0 0.25 0.5 1"] in using (column("model.alpha0") == real(a) ? column("s") : NaN):"p_star" \
     with lines lw 2 title (a eq "0" ? "0 (Hertz)" : a)
