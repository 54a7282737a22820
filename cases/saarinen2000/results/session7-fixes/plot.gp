# docs/img/saarinen_physics_fixes_fl.png from the committed records:
#   cd cases/saarinen2000/results/session7-fixes && gnuplot plot.gp
set terminal pngcairo size 1000,460 font "DejaVu Sans,11"
set output '../../../../docs/img/saarinen_physics_fixes_fl.png'
set datafile separator ','
set xlabel 'L, length of ice pushed [m]'; set ylabel 'F / 4.6 m [kN/m] (1 Hz low-pass)'
set title 'Saarinen case, 1 422 elements, seed 1: the validation-physics fixes one by one'
set grid; set key top left
set xrange [0:3]
plot '< zcat fl_base.csv.gz' u 2:($6/4600) every ::1 w l lw 1.5 lc rgb '#888888' t 'before (dfbbebf)', \
     '< zcat fl_crack.csv.gz' u 2:($6/4600) every ::1 w l lw 1.5 lc rgb '#1f77b4' t '+ crack closure', \
     '< zcat fl_no_tdamp.csv.gz' u 2:($6/4600) every ::1 w l lw 1.5 lc rgb '#2ca02c' t '+ contact dashpots at the mid-step velocity', \
     '< zcat fl_all.csv.gz' u 2:($6/4600) every ::1 w l lw 2 lc rgb '#d62728' t '+ tangential dashpot (all fixes)'
