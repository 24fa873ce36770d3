# CoM x, y, z over time (thesis Fig. 6.5), from `frames report --series` CSV.
# gnuplot -e "data='series.csv'; out='com.png'" com.gp
set datafile separator ","
set datafile columnheaders
set terminal pngcairo size 900,900 font ",10"
set output out
set multiplot layout 3,1 title "Centre of mass (W)"
set grid
set xlabel "t (s)"
set ylabel "x (m)"
plot data using "stamp":"com_x" with lines lw 2 title "CoM x"
set ylabel "y (m)"
plot data using "stamp":"com_y" with lines lw 2 title "CoM y"
set ylabel "z (m)"
plot data using "stamp":"com_z" with lines lw 2 title "CoM z"
unset multiplot
