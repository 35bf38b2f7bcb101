#------------------------------------------------------------------------------
# emParticleFoam tutorial mrFluid: wall stress against the field, and the
# chain statistics over time (Allrun: gnuplot -e "fields='0 0.01'" plot.gp)
# Copyright (C) 2026 emParticleFoam authors. GPL-3.0-or-later.
#------------------------------------------------------------------------------
set datafile separator ','
set terminal pngcairo size 800,560 font ',11'
set key top left

set output 'stress.png'
set title 'Couette cell: shear stress on the moving wall against the field'
set xlabel 'B_3 [T]'
set ylabel 'wall shear stress {/Symbol t} [Pa]'
set y2label 'particles in chains [%]'
set ytics nomirror
set y2tics
set y2range [0:100]
set yrange [0:*]
plot 'stress.csv' every ::1 using 1:2 with linespoints lw 2 pt 7 title 'stress (fluid + particles)', \
     '' every ::1 using 1:3 with linespoints lw 1 pt 6 title 'fluid traction', \
     '' every ::1 using 1:4 with linespoints lw 1 pt 4 title 'particle contact', \
     '' every ::1 using 1:($5*100) axes x1y2 with linespoints lw 2 pt 5 dt 2 title 'in chains (last time)'

set output 'chains.png'
set multiplot layout 1,2 title 'Chains over time, per field'
unset y2label
unset y2tics
set key bottom right
set xlabel 't [s]'
set ylabel 'particles in chains [%]'
set yrange [0:100]
unset title
plot for [B in fields] 'B'.B.'/chains.csv' every ::1 using 1:($2*100) with lines lw 2 title 'B_3 = '.B.' T'
set ylabel 'order <P_2(cos {/Symbol q})> of the bonds'
set yrange [-0.5:1]
plot for [B in fields] 'B'.B.'/chains.csv' every ::1 using 1:4 with lines lw 2 title 'B_3 = '.B.' T'
unset multiplot
