# Surge front of the dam break against Martin & Moyce (1952), Table 2.
# Run from the case folder after surgeFront: gnuplot damBreak.gp
# outFile, width, height and fontSize (optional: gnuplot -e "outFile='F.png';
# width=640; height=420; fontSize=9" ...) draw it elsewhere at another size,
# as tests/benchmarks/docFigures does for the docs.
if (!exists("outFile")) outFile = 'damBreak.png'
if (!exists("width")) width = 900
if (!exists("height")) height = 650
if (!exists("fontSize")) fontSize = 11
set terminal pngcairo size width,height enhanced font sprintf(',%g', fontSize)
set output outFile
set title "Dam break, column a wide and 2a high: surge front"
set xlabel 'T = t (2g/a)^{1/2}'
set ylabel 'Z = x_{front}/a'
set key top left box opaque
set grid
set xrange [0:3.5]
set yrange [1:5.2]                # the end wall is at Z = 5

$martinMoyce << EOD
0.41 1.11
0.84 1.22
1.19 1.44
1.43 1.67
1.63 1.89
1.83 2.11
1.98 2.33
2.20 2.56
2.32 2.78
2.51 3.00
2.65 3.22
2.83 3.44
2.98 3.67
3.11 3.89
3.33 4.11
EOD

sph = system('ls postProcessing/surgeFront/*/surgeFront.dat | head -n 1')
l0 = system("sed -n 's/^particleSpacing[[:space:]]*\\([^;]*\\);.*/\\1/p' constant/sphProperties")
# The experiment's release lag (releaseLag of system/surgeFrontDict): the
# computed front delayed by it, as if the column had been released as slowly.
lag = system("sed -n 's/^releaseLag[[:space:]]*\\([^;]*\\);.*/\\1/p' system/surgeFrontDict")
if (strlen(lag) == 0) lag = '0'
plot $martinMoyce using 1:2 with points pt 7 ps 1.3 lc rgb 'black' \
         title 'Martin and Moyce (1952), Table 2', \
     sph using 3:4 with linespoints pt 6 ps 0.6 lw 2 lc rgb '#1f77b4' \
         title sprintf('sphFoam, l_0 = %s m', l0), \
     sph using ($3 + lag):4 with lines dt 2 lw 2 lc rgb '#ff7f0e' \
         title sprintf('sphFoam delayed by the experiment''s release lag {/Symbol D}T = %s', lag)
