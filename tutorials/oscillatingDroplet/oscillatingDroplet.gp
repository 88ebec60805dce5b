# Extent and deformation of the droplet against time, Rayleigh's period marked.
# Run from the case folder after dropletOscillation: gnuplot oscillatingDroplet.gp
# outFile, width, height and fontSize (optional: gnuplot -e "outFile='F.png';
# width=640; height=420; fontSize=9" ...) draw it elsewhere at another size,
# as tests/benchmarks/docFigures does for the docs.
if (!exists("outFile")) outFile = 'oscillatingDroplet.png'
if (!exists("width")) width = 900
if (!exists("height")) height = 800
if (!exists("fontSize")) fontSize = 11
set terminal pngcairo size width,height enhanced font sprintf(',%g', fontSize)
set output outFile
dat = system('ls postProcessing/dropletOscillation/*/dropletOscillation.dat | head -n 1')
# The header comments carry the theory: "Rayleigh period <T> s; ..." and
# "<N> fluid particles, R = <R> m ...".
T = real(system("sed -n 's/^# Rayleigh period \\([^ ]*\\) s.*/\\1/p' " . dat))
R = real(system("sed -n 's/^# .* fluid particles, R = \\([^ ]*\\) m.*/\\1/p' " . dat))
eps = 0.1       # the amplitude the set-up flow aims at (system/particleSetupDict)
set multiplot layout 2,1 title sprintf("Free water droplet, l = 2 mode: Rayleigh period %.3f ms", 1e3*T)
set grid
set key top right box opaque
set xlabel 't [ms]'
set ylabel 'extent [mm]'
set for [k=1:4] arrow k from first 1e3*k*T, graph 0 to first 1e3*k*T, graph 1 nohead dt 2 lc rgb '#888888'
plot dat using ($1*1e3):($2*1e3) with lines lw 2 title 'x (axis of the l = 2 flow)', \
     dat using ($1*1e3):($3*1e3) with lines lw 2 title 'y', \
     dat using ($1*1e3):($4*1e3) with lines lw 1 title 'z'
set ylabel 'D = I_{xx} - (I_{yy} + I_{zz})/2 [mm^2]'
set key bottom right box opaque
D0 = real(system("awk '!/^#/ {print $5; exit}' " . dat))
# Started round with the l = 2 flow: D = D0 + (3/5) R^2 eps sin(omega t).
plot dat using ($1*1e3):($5*1e6) with lines lw 2 title 'sphFoam', \
     (D0 + 0.6*R*R*eps*sin(2*pi*x/(1e3*T)))*1e6 with lines dt 3 lw 1 lc rgb 'black' title 'Rayleigh, undamped'
unset multiplot
