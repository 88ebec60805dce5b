# A water column at rest: speed, density error and surface flatness in time.
# Run from the case folder after hydrostaticCheck: gnuplot hydrostatic.gp
# outFile, width, height and fontSize (optional: gnuplot -e "outFile='F.png';
# width=640; height=420; fontSize=9" ...) draw it elsewhere at another size,
# as tests/benchmarks/docFigures does for the docs.
if (!exists("outFile")) outFile = 'hydrostatic.png'
if (!exists("width")) width = 900
if (!exists("height")) height = 900
if (!exists("fontSize")) fontSize = 11
set terminal pngcairo size width,height enhanced font sprintf(',%g', fontSize)
set output outFile
dat = system('ls postProcessing/hydrostaticCheck/*/hydrostaticCheck.dat | head -n 1')
set multiplot layout 3,1 title 'Hydrostatic column: the limits of the test are dashed'
set grid
set key top right box opaque
set xlabel 't [s]'

set ylabel 'max |U| / (g H)^{1/2}'
set logscale y
set format y '10^{%T}'
plot dat using 1:5 with linespoints pt 7 ps 0.5 lw 2 title 'sphFoam', \
     0.01 with lines dt 2 lc rgb 'red' title '1 %'

set ylabel '|{/Symbol r} - {/Symbol r}_0| / {/Symbol r}_0'
plot dat using 1:7 with linespoints pt 7 ps 0.5 lw 2 title 'max (compression, or interior)', \
     dat using 1:8 with linespoints pt 6 ps 0.5 lw 2 title 'mean (interior)', \
     0.01 with lines dt 2 lc rgb 'red' title '1 %'

unset logscale y
set format y '%g'
set ylabel 'surface spread [l_0]'
set yrange [0:*]
plot dat using 1:9 with linespoints pt 7 ps 0.5 lw 2 title 'max - min of the column tops', \
     0.5 with lines dt 2 lc rgb 'red' title '0.5 l_0'
unset multiplot
