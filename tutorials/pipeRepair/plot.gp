# emParticleFoam tutorial pipeRepair: capture fraction against the field
# strength at the damaged wall (capture.csv, written by capture.py)
set terminal pngcairo size 900,600 font ",12"
set output "capture.png"
set datafile separator ","
set key autotitle columnhead top left
set xlabel "|B| at the damaged wall, 3 mm above the magnet [T]"
set ylabel "fraction of the particles introduced"
set yrange [0:1]
set grid
plot "capture.csv" using 2:10 with linespoints lw 2 pt 7 title "landed on the damaged zone", \
     "" using 2:11 with linespoints lw 2 pt 5 title "landed on the rest of the wall", \
     "" using 2:(($9)/$4) with linespoints lw 2 pt 9 title "escaped"
