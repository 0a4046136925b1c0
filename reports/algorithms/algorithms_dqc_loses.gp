# olc_sweep --instance examples/algorithms_dqc_loses.json (run: gnuplot reports/algorithms/algorithms_dqc_loses.gp)
set terminal svg size 960,640 dynamic noenhanced font 'Sans,12' background rgb 'white'
set output 'reports/algorithms/algorithms_dqc_loses.svg'
$c0 << EOD
1 0.825
2 0.825
3 0.825
4 0.825
EOD
$c1 << EOD
1 0.35
2 0.575
3 0.575
4 0.575
EOD
$c2 << EOD
1 0.35
2 0.125
3 0.125
4 0.125
EOD
$c3 << EOD
1 0.35
2 0.125
3 0.125
4 0.125
EOD
$c4 << EOD
1 0.125
2 0.125
3 0.125
4 0.125
EOD
$c5 << EOD
1 0.35
2 0.35
3 0.35
4 0.35
EOD
$c6 << EOD
1 0.125
2 0.125
3 0.125
4 0.125
EOD
set title 'true value of each algorithm, expected under P_D(s_t) (h_a = 1)'
set xlabel 'h'
set ylabel 'value'
set key outside right top box
set grid
plot $c0 using 1:2 with linespoints lw 3 dt 2 pt 4 lc rgb '#000000' title 'V* (closed-loop optimum)', $c1 using 1:2 with linespoints lw 2 dt 3 pt 5 lc rgb '#1f77b4' title 'QC', $c2 using 1:2 with linespoints lw 2 dt 4 pt 6 lc rgb '#d62728' title 'DQC', $c3 using 1:2 with linespoints lw 2 dt 1 pt 7 lc rgb '#ff7f0e' title 'DQC-naive', $c4 using 1:2 with linespoints lw 2 dt 2 pt 8 lc rgb '#2ca02c' title 'NS', $c5 using 1:2 with linespoints lw 2 dt 3 pt 9 lc rgb '#9467bd' title 'OS', $c6 using 1:2 with linespoints lw 2 dt 4 pt 10 lc rgb '#8c564b' title 'QC-NS'
set terminal pngcairo size 960,640 noenhanced font 'Sans,10' background rgb 'white'
set output 'reports/algorithms/algorithms_dqc_loses.png'
replot
unset output
