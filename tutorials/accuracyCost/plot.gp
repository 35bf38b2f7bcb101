# emParticleFoam: charged and magnetizable particles in a flowing fluid
# Copyright (C) 2026 emParticleFoam authors
# License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.
#
# The diagrams of accuracyCost.csv (Allrun):
#
# workPrecision.png: error against the wall time of the time loop,
#   log-log, one column per scene; each integrator (phi 0.5, phi 1, the
#   exponential step) a curve over its particle steps, the other knobs
#   single points; x: the median over the repeats, the bar its min-max.
#   Top row the relative error relErr (./table), bottom row the largest
#   particle velocity error and, where the particles change the fluid
#   (rve), the fluid's error (dashed). Exact zeros are not drawn.
#   The key is that of the first column (the same symbols in every one).
# errorEstimate.png: the run's own estimate (the step-doubling estimates
#   summed over the steps, runSummary) against the measured error, every
#   run, velocity and position; the line is estimate = truth, the dashed
#   lines a factor 3 (./check: phi 0.5 within it, the others bounded)
set terminal pngcairo size 1650,1000 font ",10"
set datafile separator ","
set logscale xy
set format y "10^{%L}"
set format x "%g"
set grid
csv = "accuracyCost.csv"
if (!exists("scenes")) scenes = "helix stokes rve"    # gnuplot -e "scenes='...'"
# what the machine was doing (Allrun: machine.txt), for the title
if (!exists("machine")) machine = system("head -1 machine.txt 2>/dev/null")
if (machine eq "") machine = "machine not recorded"
title(s) = (s eq "helix") ? "helix: Sec. 3.1 particle, quadratic drag" : \
           (s eq "stokes") ? "stokes: Stokes settling in B" : "rve: case 6 reduced, two-way coupled"
ints = "phi05 phi1 exp"
intName(m) = (m eq "phi05") ? "phi 0.5" : (m eq "phi1") ? "phi 1" : (m eq "exp") ? "exponential" : "exponential, the reference's fluid"
knobs = "dt_lim TOL K_d mesh tolerance skin expDt"
pos(v) = (v > 0) ? v : NaN
sel(s, k, col) = (strcol(1) eq s && strcol(2) eq k) ? pos(column(col)) : NaN

set output "workPrecision.png"
set multiplot layout 2,words(scenes) title "accuracyCost: error against the time loop's wall time (median of the repeats, bars min-max), measured ".machine noenhanced
do for [row = 1:2] {
    do for [i = 1:words(scenes)] {
        s = word(scenes, i)
        set title title(s)
        set xlabel "wall time of the time loop [s]"
        if (row == 1) {
            set ylabel "relative error max(|dv|/V, |dr|/(V T))"
            if (i == 1) { set key bottom left font ",8" } else { unset key }
            plot for [m = 1:3] csv every ::1 \
                    using (sel(s, word(ints, m), 5)):(sel(s, word(ints, m), 17)):6:7 \
                    with xerrorlines pt m + 4 lw 2 title intName(word(ints, m)) noenhanced, \
                 for [k = 1:words(knobs)] csv every ::1 \
                    using (sel(s, word(knobs, k), 5)):(sel(s, word(knobs, k), 17)):6:7 \
                    with xerrorbars pt k lw 1 ps 1.3 title word(knobs, k).(word(knobs, k) eq "expDt" ? " (exponential)" : " (phi 0.5)") noenhanced
        } else {
            set ylabel "largest velocity error [m/s]"
            if (i == 1 || s eq "rve") { set key bottom left font ",8" } else { unset key }
            if (s eq "rve") { set key top right }
            plot for [m = 1:3] csv every ::1 \
                    using (sel(s, word(ints, m), 5)):(sel(s, word(ints, m), 16)):6:7 \
                    with xerrorlines pt m + 4 lw 2 lc m title intName(word(ints, m))." particles" noenhanced, \
                 for [m = 1:3] csv every ::1 \
                    using (sel(s, word(ints, m), 5)):(sel(s, word(ints, m), 18)) \
                    with linespoints dt 2 pt m + 4 lw 1 lc m title (s eq "rve" ? intName(word(ints, m))." fluid" : "") noenhanced
        }
    }
}
unset multiplot

set output "errorEstimate.png"
set key
set terminal pngcairo size 1300,600 font ",10"
set multiplot layout 1,2 title "accuracyCost: the run's error estimate (step doubling summed over the steps) against the reference, every run (".machine.")" noenhanced
set key bottom right font ",8"
F = 3
sints = "phi05 phi1 exp expDt"
do for [q = 1:2] {
    ct = (q == 1) ? 16 : 15
    ce = (q == 1) ? 21 : 20
    set title (q == 1) ? "velocity" : "position"
    set xlabel (q == 1) ? "measured error [m/s]" : "measured error [m]"
    set ylabel (q == 1) ? "estimated error [m/s]" : "estimated error [m]"
    plot for [i = 1:words(scenes)] for [m = 1:4] csv every ::1 \
            using (sel(word(scenes, i), word(sints, m), ct)):(sel(word(scenes, i), word(sints, m), ce)) \
            with points pt m + 4 lc i ps 1.5 title word(scenes, i)." ".intName(word(sints, m)) noenhanced, \
         x lc "black" title "estimate = truth", x*F lc "gray" dt 2 title "factor 3", x/F lc "gray" dt 2 notitle
}
unset multiplot
