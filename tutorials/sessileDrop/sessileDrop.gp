# Contact angle and first-layer share of the drop against time, one line per
# wetting factor, Young-Dupre's angle dashed where it is partial wetting.
# Run from the tutorial folder after Allrun's cases:
#     gnuplot -e "factors='0.5 1 2'" sessileDrop.gp
if (!exists("factors")) factors = '0.5 1 2'
# outFile, width, height and fontSize (optional: gnuplot -e "outFile='F.png';
# width=640; height=420; fontSize=9" ...) draw it elsewhere at another size,
# as tests/benchmarks/docFigures does for the docs.
if (!exists("outFile")) outFile = 'sessileDrop.png'
if (!exists("width")) width = 900
if (!exists("height")) height = 800
if (!exists("fontSize")) fontSize = 11
set terminal pngcairo size width,height enhanced font sprintf(',%g', fontSize)
set output outFile
dat(w) = sprintf('wetting%s/postProcessing/sessileDrop/0/sessileDrop.dat', w)
# The header carries "cos theta = <c>"; the angle when c < 1.
youngCos(w) = real(system("sed -n 's/.*cos theta = \\([-0-9.]*\\).*/\\1/p' " . dat(w) . " | head -n 1"))
youngAngle(w) = youngCos(w) < 1 ? 180/pi*acos(youngCos(w) > -1 ? youngCos(w) : -1) : 1/0
set multiplot layout 2,1 title 'Water drop of 5 l0 set on a wall as a hemisphere (surfaceAttraction)'
set grid
set key center right box opaque
set xlabel 't [ms]'
set ylabel 'contact angle 2 atan(h/r) [degrees]'
set yrange [0:100]
plot for [i=1:words(factors)] dat(word(factors, i)) using ($1*1e3):5 with lines lw 2 lc i \
         title sprintf('w = %s', word(factors, i)), \
     for [i=1:words(factors)] youngAngle(word(factors, i)) with lines dt 2 lw 1 lc i \
         title (youngCos(word(factors, i)) < 1 ? sprintf('Young-Dupre, w = %s', word(factors, i)) \
                                               : sprintf('w = %s: complete wetting', word(factors, i)))
set ylabel 'share of the liquid in the first layer'
set yrange [0:1.05]
set key bottom right box opaque
plot for [i=1:words(factors)] dat(word(factors, i)) using ($1*1e3):6 with lines lw 2 lc i \
         title sprintf('w = %s', word(factors, i))
unset multiplot
