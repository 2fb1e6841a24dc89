set terminal pngcairo size 1100,700 font ",10"
set datafile separator whitespace
set key outside right

set output "fig3_day.png"
set multiplot layout 2,1 title "Fig. 3: a typical summer day once learned (NFQ against fixed set-points)"
set ylabel "air temperature (C)"
set xrange [0:24]
plot for [i=0:5] "fig3_day.dat" using 1:(column(2+2*i)) with lines lw 2 title columnhead(2+2*i)
set ylabel "PMV"
set xlabel "hour"
plot for [i=0:5] "fig3_day.dat" using 1:(column(3+2*i)) with lines lw 2 title columnhead(3+2*i)
unset multiplot

set output "fig4_td.png"
set title "Fig. 4: daily mean squared TD error of the learning controller"
set xlabel "day of the season"
set ylabel "mean squared TD"
set logscale y
set xrange [*:*]
plot "fig4_td.dat" using 1:2 with lines title "winter tr=0", "" using 1:3 with lines title "winter tr=0.5", \
     "" using 1:4 with lines title "winter tr=1", "" using 1:5 with lines title "summer tr=0", \
     "" using 1:6 with lines title "summer tr=0.5", "" using 1:7 with lines title "summer tr=1"
unset logscale y

set output "fig5_energy_comfort.png"
set terminal pngcairo size 1200,760 font ",10"
set multiplot layout 1,2 title "Fig. 5: energy against comfort (colour: controller; symbol: trade-off; line: the fixed set-points' Pareto front)"
set xlabel "electricity (kWh)"
set ylabel "mean |PMV| (occupied)"
set grid
families = "nfq nfq-paper pmv-rule oracle schedule"
colours = "#1f77b4 #ff7f0e #2ca02c #d62728 #9467bd"
trpt(t) = t < 0 ? 13 : (t == 0 ? 7 : (t == 1 ? 5 : 9))
set key inside top left box opaque samplen 1 spacing 1.1
do for [season = 0:1] {
  set title (season == 0 ? "winter" : "summer")
  if (season == 1) { unset key }
  plot "fig5_energy_comfort.dat" index 2*season+1 using 1:2 with linespoints lw 2 pt 6 ps 1.4 lc rgb "gray50" title "fixed set-point", \
       "" index 2*season+1 using 1:2:(sprintf("%g C", $3)) with labels left offset 1,0.4 font ",8" textcolor rgb "gray30" notitle, \
       "" index 2*season using (strcol(1) eq "fixed" ? $3 : 1/0):4 with points pt 6 ps 1.2 lc rgb "gray70" notitle, \
       for [i=1:words(families)] "" index 2*season using (strcol(1) eq word(families, i) ? $3 : 1/0):4:(trpt($2)) \
           with points pt variable ps 1.8 lc rgb word(colours, i) notitle, \
       for [i=1:words(families)] NaN with points pt 7 ps 1.8 lc rgb word(colours, i) title word(families, i), \
       NaN with points pt 7 lc rgb "black" title "tr = 0", NaN with points pt 9 lc rgb "black" title "tr = 0.5", \
       NaN with points pt 5 lc rgb "black" title "tr = 1"
}
unset multiplot
