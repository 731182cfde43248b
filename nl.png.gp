unset multiplot
reset session
set terminal pngcairo size 1000,750 noenhanced font 'Sans,10'
set output './nl.png'
set encoding utf8
$s0 << EOD
0 0 0
0.5 -4.00574 -1.075801
1 -6.816028 -3.806617
1.5 -1.595095 -5.782351
2 2.15596 -5.614968
2.5 1.001856 -4.869306
3 0.5349299 -4.501943
3.5 0.3316872 -4.291731
4 0.2291945 -4.153966
EOD
$s1 << EOD
0 0 0
0.5 -4.003244 -1.074763
1 -6.781005 -3.804006
1.5 -0.9729049 -5.611608
2 2.704036 -5.12283
2.5 1.428331 -4.137001
3 0.8951925 -3.574372
3.5 0.6495042 -3.195297
4 0.5162852 -2.90666
EOD
$in << EOD
0 1
1 1
1 -1
2 -1
2 0
4 0
EOD
set datafile missing 'NaN'
set xrange [0:4]
set grid
set multiplot title 'f16: nonlinear doublet response (lon axis), dE doublet 1 deg for 2 x 1 s, against the linearization at the trim'
set lmargin at screen 0.09380
set rmargin at screen 0.98110
set bmargin at screen 0.65796
set tmargin at screen 0.92907
set ylabel 'dE (deg)'
set format x ''
unset xlabel
set key at screen 0.5,0.96267 center top horizontal samplen 3 width 1
set yrange [-1.16:1.16]
set ytics 0.5
plot $in u 1:2 w l lw 1.5 lc rgb '#303030' notitle, \
     NaN w l lw 2 dt 1 lc rgb '#1f4e9c' t 'nonlinear', \
     NaN w l lw 2 dt 2 lc rgb '#d62728' t 'linear'
set lmargin at screen 0.09380
set rmargin at screen 0.98110
set bmargin at screen 0.36258
set tmargin at screen 0.63369
set ylabel 'q (deg/s)'
set format x ''
unset xlabel
unset key
set yrange [-8:4]
set ytics 2
plot $s0 u 1:2 w l lw 2 dt 1 lc rgb '#1f4e9c' notitle, \
     $s1 u 1:2 w l lw 2 dt 2 lc rgb '#d62728' notitle
set lmargin at screen 0.09380
set rmargin at screen 0.98110
set bmargin at screen 0.06720
set tmargin at screen 0.33831
set ylabel 'θ (deg)'
set format x '%g'
set xlabel 'time (s)'
unset key
set yrange [-6:-0]
set ytics 1
plot $s0 u 1:3 w l lw 2 dt 1 lc rgb '#1f4e9c' notitle, \
     $s1 u 1:3 w l lw 2 dt 2 lc rgb '#d62728' notitle
unset multiplot
unset output
