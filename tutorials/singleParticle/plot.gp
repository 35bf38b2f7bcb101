# singleParticle: the trajectory of constant/emCloudProperties' particle,
# from postProcessing/emCloud/0/trajectories.dat (gnuplot, run by Allrun).
set terminal png size 1400,600 font ",11"
set output "trajectory.png"
set multiplot layout 1,2 title "Sec. 3.1: one charged particle, v_f = (0.5,0,0), E = (0,0,1), B = (0,0,1000), t = 0..120 s"

set title "trajectory (x1, x2, x3) [m]"
set xlabel "x1"; set ylabel "x2"; set zlabel "x3" rotate parallel
set view 62, 32
set ticslevel 0
splot "postProcessing/emCloud/0/trajectories.dat" using 3:4:5 with lines lw 2 lc rgb "#1f77b4" notitle

set title "projection on the x1-x2 plane, coloured by time [s]"
set xlabel "x1 [m]"; set ylabel "x2 [m]"
set size ratio -1
set palette defined (0 "#440154", 1 "#31688e", 2 "#35b779", 3 "#fde725")
set cblabel "t [s]"
set cbrange [0:120]
set key bottom right
plot "postProcessing/emCloud/0/trajectories.dat" using 3:4:1 with lines lw 2 lc palette notitle, \
     "< head -3 postProcessing/emCloud/0/trajectories.dat | tail -1" using 3:4 with points pt 7 ps 2 lc rgb "red" title "start"
unset multiplot
