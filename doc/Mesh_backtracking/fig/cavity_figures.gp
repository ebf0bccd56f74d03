# Draws the user manual's figures of the back-tracking procedure in 2D from the data written by
# make_cavity_figures:
#
#   gnuplot -e "data='DATA_DIR'; out='OUTPUT_DIR'" cavity_figures.gp
#
# writes OUTPUT_DIR/cavity_star_shaped.png (the paper's Figure 1) and
# OUTPUT_DIR/cavity_growth.png (the paper's Figure 2).

if(!exists("data")) data = "."
if(!exists("out")) out = "."

unset key
unset border
unset tics
set size ratio -1
set lmargin 0.5; set rmargin 0.5; set bmargin 0.5

mesh_color = "#b0b0b0"
region_color = "#cfe3f7"
seed_color = "#f4a259"
star_color = "#d5efc9"
seen_color = "#1f4e99"
hidden_color = "#d62728"

f(prefix, name) = sprintf("%s/%s_%s.dat", data, prefix, name)
s(prefix, stage, name) = sprintf("%s/%s_stage%d_%s.dat", data, prefix, stage, name)

# One stage of a region: the mesh, the region and the seed filled, the sight lines from the
# centroid to the ends of the edges it sees (thin) and does not see (dashed, red), the boundary
# edges, the centroid.
stage_plot(prefix, stage) = sprintf( \
  "plot '%s' with filledcurves closed fc rgb '%s' fs solid noborder, " . \
  "'%s' with filledcurves closed fc rgb '%s' fs solid noborder, " . \
  "'%s' with lines lc rgb '%s' lw 1, " . \
  "'%s' with lines lc rgb '%s' lw 1 dt 3, " . \
  "'%s' with lines lc rgb '%s' lw 1.5 dt 2, " . \
  "'%s' with lines lc rgb '%s' lw 3, " . \
  "'%s' with lines lc rgb '%s' lw 4, " . \
  "'%s' with points pt 7 ps 1.6 lc rgb 'black'", \
  s(prefix, stage, "region"), region_color, f(prefix, "seed"), seed_color, f(prefix, "mesh"), mesh_color, \
  s(prefix, stage, "sight_seen"), seen_color, s(prefix, stage, "sight_hidden"), hidden_color, \
  s(prefix, stage, "seen"), seen_color, s(prefix, stage, "hidden"), hidden_color, s(prefix, stage, "centroid"))

# The re-meshed region: the star of the new vertex over the old mesh.
star_plot(prefix) = sprintf( \
  "plot '%s' with lines lc rgb '%s' lw 1, " . \
  "'%s' with filledcurves closed fc rgb '%s' fs solid noborder, " . \
  "'%s' with lines lc rgb '%s' lw 2, " . \
  "'%s' with points pt 7 ps 1.6 lc rgb 'black'", \
  f(prefix, "mesh"), mesh_color, f(prefix, "star"), star_color, f(prefix, "star"), seen_color, \
  f(prefix, "new_vertex"))

# Figure 1: a region star-shaped from its centroid at once, and its re-meshing.
set terminal pngcairo size 1000,520 font "Sans,13"
set output out . "/cavity_star_shaped.png"
load data . "/fig1_window.gp"
set multiplot layout 1,2
set title "(a) the ill-shaped triangle and its vertex neighbours"
eval stage_plot("fig1", 0)
set title "(b) re-meshed from the centroid"
eval star_plot("fig1")
unset multiplot
unset output

# Figure 2: a region that its centroid does not see whole, grown until it does, and re-meshed.
load data . "/fig2_window.gp"
rows = (stages + 1 + 2) / 3
set terminal pngcairo size 1500,520 * rows font "Sans,13"
set output out . "/cavity_growth.png"
set multiplot layout rows,3
do for [k = 0:stages - 1] {
  if(k == 0) { set title "(a) initial region: some edges hidden" }
  if(k > 0 && k < stages - 1) { set title sprintf("(%c) after %d expansion%s: edges still hidden", 97 + k, k, k > 1 ? "s" : "") }
  if(k == stages - 1) { set title sprintf("(%c) after %d expansions: star-shaped", 97 + k, k) }
  eval stage_plot("fig2", k)
}
set title sprintf("(%c) re-meshed from the centroid", 97 + stages)
eval star_plot("fig2")
unset multiplot
unset output
