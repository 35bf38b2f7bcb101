# rve: Fig. 8 (x1 velocity of particles and fluid against time, one panel per
# case) and Fig. 7-style frames of case 6 (particles coloured by v1), from
# caseN/postProcessing. Run by Allrun (gnuplot plot.gp).

series(n) = sprintf("case%d/postProcessing/emParticleFoam/0/timeSeries.dat", n)
fileExists(f) = system("[ -f ".f." ] && echo 1 || echo 0") + 0
Bz(n) = word("0 0 1 10 100 1000", n)
Ez(n) = (n == 1 ? "0" : "1")

set terminal png size 1500,850 font ",11"
set output "fig8.png"
set multiplot layout 2,3 title "RVE (Sec. 8): x1 velocity of particles and fluid, 1000 particles, E = (0,0,E3), B = (0,0,B3)"
set xlabel "t [s]"
set ylabel "v1 [m/s]"
set key top right font ",9"
set grid
do for [n=1:6] {
    set title sprintf("case %d: E3 = %s V/m, B3 = %s T", n, Ez(n), Bz(n))
    if (fileExists(series(n))) {
        # A panel whose velocities are constant to round-off (case 1) gets
        # a range of +-5 % around them, not ticks 1e-16 apart that all read
        # the same
        stats series(n) using 9 nooutput; lo = STATS_min
        stats series(n) using 12 nooutput; hi = STATS_max
        stats series(n) using 15 nooutput
        lo = (STATS_min < lo ? STATS_min : lo); hi = (STATS_max > hi ? STATS_max : hi)
        pad = 0.05*(abs(lo) > abs(hi) ? abs(lo) : abs(hi)) + 1e-12
        if (hi - lo < 1e-6*pad) { set yrange [lo - pad : hi + pad] } else { set autoscale y }
        # Enough digits that neighbouring ticks differ
        span = (hi - lo < 1e-6*pad ? 2*pad : hi - lo)
        digits = int(ceil(log10(20*pad/span))) + 2
        set format y sprintf("%%.%dg", digits < 3 ? 3 : digits)
        plot series(n) using 1:9:12 with filledcurves lc rgb "#c6dbef" title "particles min-max", \
             series(n) using 1:6 with lines lw 1 lc rgb "#6baed6" title "particles mean, at t", \
             series(n) using 1:25 with lines lw 2 lc rgb "#08519c" title "particles mean over each step", \
             series(n) using 1:15 with lines lw 2 dt 2 lc rgb "#e6550d" title "fluid mean"
    } else {
        set label 1 "not run" at graph 0.45, 0.5
        set xrange [0:1]; set yrange [0:1]
        plot -1 notitle
        unset label 1
        set autoscale
    }
}
unset multiplot

traj = "case6/postProcessing/emCloud/0/trajectories.dat"
if (fileExists(traj)) {
    tEnd = system("awk '!/^#/ {t = $1} END {print t}' ".traj) + 0
    frame(k) = system(sprintf("awk -v want=%g '!/^#/ && !($1 in seen) {seen[$1]; d = $1 - want; if (d < 0) d = -d; if (best == \"\" || d < best) {best = d; t = $1}} END {print t}' %s", k*tEnd/3, traj))
    set terminal png size 1500,1100 font ",11"
    set output "fig7.png"
    set multiplot layout 2,2 title "RVE case 6 (E = (0,0,1), B = (0,0,1000)): particles coloured by v1"
    set xlabel "x1"; set ylabel "x2"; set zlabel "x3"
    set xrange [0:2]; set yrange [0:1]; set zrange [0:1]
    set view 60, 30
    set view equal xyz
    set view 60, 30, 1.5
    set palette defined (0 "#3b4cc0", 1 "#6a6a6a", 2 "#b40426")
    set cblabel "v1 [m/s]"
    set cbrange [-0.01:0.01]
    unset grid
    do for [k=0:3] {
        tk = frame(k)
        set title sprintf("t = %.3g s", tk + 0)
        splot sprintf("< awk -v t=%s '$1 == t' %s", tk, traj) using 3:4:5:6 with points pt 7 ps 1.0 lc palette notitle
    }
    unset multiplot
}
