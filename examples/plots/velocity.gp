# Commanded against measured base velocity in the heading frame (what vel_rms measures), from
# `frames report --series`.
# gnuplot -e "data='series.csv'; out='velocity.png'" velocity.gp
set datafile separator ","
set datafile columnheaders
set terminal pngcairo size 900,600 font ",10"
set output out
set multiplot layout 2,1 title "Base velocity, heading frame"
set grid
set xlabel "t (s)"
set ylabel "v_x (m/s)"
plot data using "stamp":"v_x" with lines lw 1 title "measured", \
     data using "stamp":"cmd_v_x" with lines lw 2 dt 2 title "commanded"
set ylabel "v_y (m/s)"
plot data using "stamp":"v_y" with lines lw 1 title "measured", \
     data using "stamp":"cmd_v_y" with lines lw 2 dt 2 title "commanded"
unset multiplot
