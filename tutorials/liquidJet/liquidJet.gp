# Neck radius, mode amplitude and drop count of the jet against time, with
# Rayleigh's growth and the fastest mode's drop count.
# Run from the case folder after jetBreakup: gnuplot liquidJet.gp
# outFile, width, height and fontSize (optional: gnuplot -e "outFile='F.png';
# width=640; height=420; fontSize=9" ...) draw it elsewhere at another size,
# as tests/benchmarks/docFigures does for the docs.
if (!exists("outFile")) outFile = 'liquidJet.png'
if (!exists("width")) width = 900
if (!exists("height")) height = 1100
if (!exists("fontSize")) fontSize = 11
set terminal pngcairo size width,height enhanced font sprintf(',%g', fontSize)
set output outFile
dir = system('ls -d postProcessing/jetBreakup/* | head -n 1')
dat = dir . '/jetBreakup.dat'
growth = dir . '/growthRate.dat'
# The header carries the theory: "... L/lambda_opt = <n> drops; omega at ... : <w> 1/s ...".
N = real(system("sed -n 's/.*L\\/lambda_opt = \\([^ ]*\\) drops.*/\\1/p' " . dat . " | head -n 1"))
R = real(system("sed -n 's/.*, R = \\([^ ]*\\) m .*/\\1/p' " . dat . " | head -n 1"))
set multiplot layout 3,1 title sprintf("Water jet, R = %.3f mm, Rayleigh-Plateau: L/{/Symbol l}_{opt} = %.2f", 1e3*R, N)
set grid
set key top left box opaque
set xlabel 't [ms]'
set ylabel 'radius / R'
plot dat using ($1*1e3):($4/R) with lines lw 2 title 'neck (smallest radius)', \
     dat using ($1*1e3):($5/R) with lines lw 2 title 'bulge (largest radius)'
set logscale y
set yrange [1e-3:1]
set ylabel 'mode amplitude (relative)'
plot dat using ($1*1e3):6 with linespoints pt 7 ps 0.5 lw 2 title 'sphFoam', \
     growth using ($1*1e3):2 with lines dt 2 lw 2 lc rgb 'black' title 'Rayleigh, inviscid growth', \
     growth using ($1*1e3):3 with lines dt 3 lw 1 lc rgb '#aa0000' title 'fit'
unset logscale y
set autoscale y
set ylabel 'drops'
set yrange [0:2*N + 1]
plot dat using ($1*1e3):2 with steps lw 2 title 'sphFoam', \
     N with lines dt 2 lw 2 lc rgb 'black' title 'L/{/Symbol l}_{opt}'
unset multiplot
