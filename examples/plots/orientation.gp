# Base orientation roll, pitch, yaw over time (thesis Fig. 6.6), from `frames report --series`.
# gnuplot -e "data='series.csv'; out='orientation.png'" orientation.gp
set datafile separator ","
set datafile columnheaders
set terminal pngcairo size 900,600 font ",10"
set output out
set title "Base orientation, R = Rz(yaw) Ry(pitch) Rx(roll)"
set grid
set xlabel "t (s)"
set ylabel "angle (deg)"
deg(x) = x * 180.0 / pi
plot data using "stamp":(deg(column("roll"))) with lines lw 2 title "roll", \
     data using "stamp":(deg(column("pitch"))) with lines lw 2 title "pitch", \
     data using "stamp":(deg(column("yaw"))) with lines lw 2 title "yaw"
