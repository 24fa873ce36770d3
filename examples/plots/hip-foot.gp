# Hip-to-foot distance per leg with the limits d_min, d_max of Eq. 4.22 (thesis Fig. 6.7),
# from `frames report --series`; stance samples drawn bold, swing thin.
# gnuplot -e "data='series.csv'; out='hip-foot.png'; legs='LF RF LH RH'" hip-foot.gp
set datafile separator ","
set datafile columnheaders
n = words(legs)
set terminal pngcairo size 1000,(250 * ((n + 1) / 2)) font ",10"
set output out
set multiplot layout ((n + 1) / 2),2 title "Hip-to-foot distance ||r_H - r_F|| and its limits"
set grid
set xlabel "t (s)"
set ylabel "m"
set key outside right top vertical
do for [i = 1:n] {
  leg = word(legs, i)
  d = "hip_foot_".leg
  c = "contact_".leg
  plot data using "stamp":(column(d)) with lines lw 1 lc rgb "#999999" title leg." (swing)", \
       data using "stamp":(column(c) > 0 ? column(d) : NaN) with lines lw 2 lc rgb "#1f77b4" title leg." (stance)", \
       data using "stamp":"d_min" with lines dt 2 lw 1.5 lc rgb "#d62728" title "d_{min}", \
       data using "stamp":"d_max" with lines dt 2 lw 1.5 lc rgb "#2ca02c" title "d_{max}"
}
unset multiplot
