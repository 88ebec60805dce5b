# Start-up Poiseuille flow: velocity profiles across the gap against the series solution of
# Morris, Fox & Zhu (1997) at several times.
# Run from the case folder after channelProfile: gnuplot poiseuille.gp
# outFile, width, height and fontSize (optional: gnuplot -e "outFile='F.png';
# width=640; height=420; fontSize=9" ...) draw it elsewhere at another size,
# as tests/benchmarks/docFigures does for the docs.
if (!exists("outFile")) outFile = 'poiseuille.png'
if (!exists("width")) width = 900
if (!exists("height")) height = 650
if (!exists("fontSize")) fontSize = 11
set terminal pngcairo size width,height enhanced font sprintf(',%g', fontSize)
set output outFile
set title "Start-up Poiseuille flow, L = 1 mm, {/Symbol n} = 10^{-6} m^2/s: lines Morris et al. (1997), points sphFoam"
set xlabel 'y [mm]'
set ylabel 'u [{/Symbol m}m/s]'
set key outside right box
set grid
times = '0.025 0.05 0.1 0.2 0.4 1'
file(t) = sprintf('postProcessing/channelProfile/%s/profile.dat', t)
plot for [i=1:words(times)] file(word(times, i)) using ($1*1e3):($3*1e6) \
         with lines lw 2 lc i notitle, \
     for [i=1:words(times)] file(word(times, i)) using ($1*1e3):($2*1e6) \
         with points pt 7 ps 0.9 lc i title sprintf('t = %s s', word(times, i))
