# emParticleFoam: charged and magnetizable particles in a flowing fluid
# Copyright (C) 2026 emParticleFoam authors
# License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.
#
# Work-precision plots of accuracyCost.csv (Allrun): error against the wall
# time of the time loop, log-log, one curve per knob, one column per scene;
# top row the largest particle position error, bottom row the largest
# particle velocity error. A knob without effect is a vertical run of
# points (cost changes, error does not); exact zeros are not drawn.
set terminal pngcairo size 1600,950 font ",10"
set output "workPrecision.png"
set datafile separator ","
set logscale xy
set format y "10^{%L}"
set grid
set key bottom left font ",8"
csv = "accuracyCost.csv"
if (!exists("scenes")) scenes = "helix stokes rve"    # gnuplot -e "scenes='...'"
title(s) = (s eq "helix") ? "helix: Sec. 3.1 particle" : \
           (s eq "stokes") ? "stokes: Stokes settling in B" : "rve: case 6 reduced"
knobs = "dt_lim subSteps phi tolerance TOL K_d mesh skin"
sel(s, k, col) = (strcol(1) eq s && strcol(2) eq k && column(col) > 0) ? column(col) : NaN
set multiplot layout 2,words(scenes) title "accuracyCost: error against wall time (each knob swept from the base setting)"
do for [row = 1:2] {
    col = (row == 1) ? 9 : 10
    do for [i = 1:words(scenes)] {
        s = word(scenes, i)
        set title title(s)." — ".(row == 1 ? "position" : "velocity")
        set xlabel "wall time of the time loop [s]"
        set ylabel (row == 1 ? "largest position error [m]" : "largest velocity error [m/s]")
        plot for [k = 1:words(knobs)] csv every ::1 \
            using (sel(s, word(knobs, k), 4)):(sel(s, word(knobs, k), col)) \
            with linespoints pt k lw 1.5 title word(knobs, k) noenhanced
    }
}
unset multiplot
