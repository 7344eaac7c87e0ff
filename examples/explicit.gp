# explicit.gp — the explicit solution's pressure (local, and averaged over one period) beside
# the model's, from
#   impcontact --explicit --format=tsv -s output.pressure=yes -s explicit.load_curve=0 > explicit.tsv
# usage: gnuplot -e "in='explicit.tsv'; out='explicit.png'" explicit.gp
#        (name: the title's scene; ymax: the pressure axis's top in MPa, default 2000: the
#        local pressure on the crests, ten times higher, is clipped)
set terminal pngcairo size 900,560 enhanced font "Sans,12"
set output out
set datafile separator "\t"
if (!exists("name")) name = ""
if (!exists("ymax")) ymax = 2000
set title (name eq "" ? "Explicit solution and model" : "Explicit solution and model, ".name) noenhanced
set xlabel "x (mm)"
set ylabel "p (MPa)"
set yrange [0:ymax]
set key top right
set grid
plot in using (column("x_m")*1e3):(column("p_Pa")*1e-6) with lines lw 1 lc rgb "#b0b0b0" title "explicit, local (clipped)", \
     in using (column("x_m")*1e3):(column("p_period_Pa")*1e-6) with lines lw 2 lc rgb "#d62728" title "explicit, averaged over a period", \
     in using (column("x_m")*1e3):(column("p_model_Pa")*1e-6) with lines dt 2 lw 2 lc rgb "#1f77b4" title "two-parameter model"
