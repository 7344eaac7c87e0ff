# pressure.gp — physical contact pressure against x with Hertz dashed, from
# `impcontact --format=tsv -s output.points=201 steel.scene > pressure.tsv`
# usage: gnuplot -e "in='pressure.tsv'; out='pressure.png'" pressure.gp
#        gnuplot -e "in='p.tsv'; out='p.png'; name='aluminium, P = 2e4 N/m'" pressure.gp
# (name: the title's scene; without it the title names no material or load)
set terminal pngcairo size 800,560 enhanced font "Sans,12"
set output out
set datafile separator "\t"
if (!exists("name")) name = ""
set title (name eq "" ? "Contact pressure" : "Contact pressure, ".name) noenhanced
set xlabel "x (mm)"
set ylabel "p (MPa)"
set key top right
set grid
plot in using (column("x_m")*1e3):(column("p_Pa")*1e-6) with lines lw 2 title "micro-undulated boundary", \
     in using (column("x_m")*1e3):(column("p_hertz_Pa")*1e-6) with lines dt 2 lw 2 title "Hertz (plane boundary)"
