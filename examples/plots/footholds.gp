# Foothold evolution, LIP (Eq. 3.1, Eq. 3.2, Eq. 3.3) against terrain-adapted (optimized, Eq. 3.7) per leg
# (thesis Fig. 6.3), from `frames csv --type Footholds` with the columns stamp, seq, then per
# leg lip.x, lip.z, optimized.x, optimized.z (plot-record.sh writes it).
# gnuplot -e "data='footholds.csv'; out='footholds.png'; legs='LF RF LH RH'" footholds.gp
set datafile separator ","
set datafile columnheaders
n = words(legs)
set terminal pngcairo size 1000,(250 * ((n + 1) / 2)) font ",10"
set output out
set multiplot layout ((n + 1) / 2),2 title "Footholds: LIP against terrain-adapted (side view)"
set grid
set xlabel "x (m)"
set ylabel "z (m)"
set key inside top left opaque
do for [i = 1:n] {
  b = 3 + 4 * (i - 1)
  plot data using b:(column(b + 1)) with points pt 6 ps 0.6 title word(legs, i)." LIP", \
       data using (column(b + 2)):(column(b + 3)) with points pt 7 ps 0.6 title word(legs, i)." optimized"
}
unset multiplot
