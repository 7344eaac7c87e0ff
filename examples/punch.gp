# punch.gp — the contact pressure of a punch other than the cylinder against x, with the
# plane-boundary pressure of the same punch and load dashed (the TSV's third column), from
# `impcontact --format=tsv -s output.points=401 SCENE > in`; `name` titles the figure.
set terminal pngcairo size 800,560 enhanced font "Sans,12"
set output out
set datafile separator "\t"
set title sprintf("Contact pressure: %s", name) noenhanced
set xlabel "x (mm)"
set ylabel "p (MPa)"
set key top right
set grid
if (exists("ymax")) set yrange [0:ymax]
plot in using (column(1)*1e3):(column(2)*1e-6) with lines lw 2 title "micro-undulated boundary", \
     in using (column(1)*1e3):(column(3)*1e-6) with lines dt 2 lw 2 title "plane boundary, same load"
