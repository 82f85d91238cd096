# common.gp: terminal and style shared by the figure scripts (loaded by each).
set terminal pngcairo size 860,540 enhanced font 'DejaVu Sans,11'
set output out
set grid front lc rgb '#80808080' lw 0.5
set key box opaque
# Line colours that read on white (the default cycle ends in a pale yellow).
set linetype 1 lc rgb '#1b9e77'
set linetype 2 lc rgb '#d95f02'
set linetype 3 lc rgb '#7570b3'
set linetype 4 lc rgb '#e7298a'
set linetype 5 lc rgb '#66a61e'
set linetype 6 lc rgb '#a6761d'
set linetype 7 lc rgb '#377eb8'
set linetype 8 lc rgb '#444444'
