# Ligaments in the 2 pi/10 window against t/T (the paper's Fig. 3) and the
# drop sizes of the latest time, from ligamentCount's tables. Shared by the
# sector cases; run from a case folder after ligamentCount:
#     gnuplot ../ligamentCount.gp
# Writes postProcessing/ligamentCount/ligamentCount.png and dropSizes.png;
# outFile, dropsFile, width, height and fontSize (optional: gnuplot -e
# "outFile='F.png'; dropsFile=''; width=640; height=420; fontSize=9" ...) draw
# them elsewhere at another size, as tests/benchmarks/docFigures does for the
# docs (a file '' is not drawn).
if (!exists("outFile")) outFile = 'postProcessing/ligamentCount/ligamentCount.png'
if (!exists("dropsFile")) dropsFile = 'postProcessing/ligamentCount/dropSizes.png'
if (!exists("width")) width = 900
if (!exists("height")) height = 600
if (!exists("fontSize")) fontSize = 11
set terminal pngcairo size width,height enhanced font sprintf(',%g', fontSize)
set grid
set offsets 0, 0, graph 0.1, 0     # room above the largest count
set key top left box opaque

caseName = system('basename "$PWD"')
# The table of the earliest start (a full run; -latestTime runs start later).
dat = system("ls postProcessing/ligamentCount/*/ligamentCount.dat 2>/dev/null | sort -t/ -k3 -g | head -n 1")
hist = system("ls postProcessing/ligamentCount/*/dropSizeHistogram.dat 2>/dev/null | sort -t/ -k3 -g | tail -n 1")
if (strlen(dat) == 0) { print "ligamentCount.gp: no postProcessing/ligamentCount/*/ligamentCount.dat (run ligamentCount)"; exit status 1 }
window = system("sed -n 's/.*window \\([0-9.]*\\) deg.*/\\1/p' ".dat." | head -n 1")

if (strlen(outFile) > 0) {
set output outFile
set title sprintf("%s: ligaments in a %s deg window", caseName, window)
set xlabel 't/T'
set ylabel 'ligaments'
set yrange [0:*]
set xrange [0:*]
plot dat using 2:3 with linespoints pt 7 ps 0.8 lw 2 lc rgb '#1f77b4' title 'in the window (with periodic copies)', \
     dat using 2:4 with linespoints pt 6 ps 0.8 lw 1 lc rgb '#7f7f7f' title 'in the computed sector', \
     4 with lines dt 2 lw 2 lc rgb 'black' title 'Kanaya et al., Fig. 3: about 4'
}

if (strlen(dropsFile) > 0) {
set output dropsFile
latest = system("echo ".hist." | awk -F/ '{print $(NF-1)}'")
set title sprintf("%s: drop sizes at t = %s s", caseName, latest)
set xlabel 'equivalent diameter [{/Symbol m}m]'
set ylabel 'drops'
set yrange [0:*]
set style fill solid 0.6 border -1
set boxwidth 0.9 relative
set xrange [0:*]
plot hist using ($3*1e6):4 with boxes lc rgb '#ff7f0e' title 'drops'
}
