#!/usr/bin/env bash
# Every figure of the paper that spp reproduces, as PNG, PDF and SVG, into
# one folder with an index page (index.md)
# that shows each beside what the paper's caption says and the command that
# made it.
#   bash scripts/make_figures.sh [DIR]     (DIR: media/, the README's figures)
# after bash scripts/setup.sh build. The same checkout gives the same bytes:
# rebuilding media/ leaves git status clean.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

dir="${1:-media}"
spp="${SPP:-build/spp}"
mkdir -p "$dir"
index="$dir/index.md.part"
trap 'rm -f "$index"' EXIT

cat > "$index" <<'HEAD'
# The paper's figures, made by spp

Tarama & Ohta, *Dynamics of a deformable self-propelled particle under
external forcing*. Each figure below was made by the command under it (run
from the repository's root after `bash scripts/setup.sh build`); all of them
by `bash scripts/make_figures.sh`. Each is here as PNG, PDF (fonts
embedded) and SVG (glyphs as outlines).

HEAD

# figure NAME "CAPTION" spp ARGS... : runs spp once a format, for NAME.png, .pdf and .svg
# (-o OUT in ARGS is replaced), and adds the figure to the index.
figure() {
  local name="$1" caption="$2"
  shift 2
  local args=("$@") shown=()
  for ext in png pdf svg; do
    local run=()
    for a in "${args[@]}"; do run+=("${a//OUT/$dir/$name.$ext}"); done
    "$spp" "${run[@]}" -q
  done
  for a in "${args[@]}"; do shown+=("${a//OUT/$dir/$name.png}"); done
  {
    echo "## $name"
    echo
    echo "$caption"
    echo
    echo "![$name]($name.png) ([PDF]($name.pdf), [SVG]($name.svg))"
    echo
    echo '```'
    echo "spp ${shown[*]}"
    echo '```'
    echo
  } >> "$index"
  echo "$dir/$name.png, $dir/$name.pdf, $dir/$name.svg"
}

# paper NAME "CAPTION": the figure file scenes/figures/NAME.toml as PNG (300
# dpi), PDF and SVG, shown in the index at its printed width (CSS pixels of
# 1/96 in: 8.6 cm is 325).
paper() {
  local name="$1" caption="$2" file="scenes/figures/$1.toml"
  for ext in png pdf svg; do "$spp" figure "$file" -o "$dir/$name.$ext" -q; done
  local points
  points="$(pdfinfo "$dir/$name.pdf" | sed -n 's/^Page size: *\([0-9.]*\) x.*/\1/p')"
  local css=$(((${points%.*} * 96 + 36) / 72))
  {
    echo "## $name"
    echo
    echo "$caption"
    echo
    echo "<img src=\"$name.png\" width=\"$css\" alt=\"$name\"> ([PDF]($name.pdf), [SVG]($name.svg))"
    echo
    echo '```'
    echo "spp figure $file -o $dir/$name.pdf"
    echo '```'
    echo
  } >> "$index"
  echo "$dir/$name.png, $dir/$name.pdf, $dir/$name.svg"
}

# The paper's eleven figures, each from its figure file (scenes/figures/),
# at the journal's width: 8.6 cm for one column, 17.8 cm for the page.
paper fig1 "Fig 1: the dynamical phase diagrams on the γ-g plane under a gravity-like force, (a) κ = 0.2, (b) κ = 0.75: circular-drift (cross), zigzag-1 (diamond), zigzag-2 (square), straight-falling (circle); the Hopf line g* (thick) and the saddle-homoclinic line of the reduced equations (thin)."
paper fig2 "Fig 2: real-space trajectories under a gravity-like force: (a) straight-falling (γ = 2, κ = 0.75, g = 1), (b) zigzag-1 (γ = 3, κ = 0.2, g = 1.2), (c) zigzag-2 (g = 1), (d) circular-drift (g = 0.7). Snapshots of the particle with its long axis n; the arrows indicate the direction of migration; the force with its strength right of each plot."
paper fig3 "Fig 3: the four motions of Fig 2 as attractors in the φ-ψ plane, with the arrows of their sense of motion, over the reduced equations' direction field and fixed points (filled square stable, open circle unstable, cross saddle)."
paper fig4 "Fig 4: ω/ω0 of circular-drift, zigzag-1 and zigzag-2 against g, γ = 3, κ = 0.2, each branch followed up and down in g."
paper fig5 "Fig 5: the drift angle η of the circular-drift motion against g, γ = 3, κ = 0.75; below the zero line the particle drifts with the force."
paper fig6 "Fig 6: the dynamical phase diagram on the γ-h plane under an electric-like force, κ = 0.5: circular (cross), zigzag-1 (diamond), zigzag-2 (square), motionless (circle), straight with n perpendicular or parallel to E (up, down triangles); h_H (thick), h* (thick dotted), h_p (thin) and the circular/zigzag-1 line of the reduced equations (thin dotted)."
paper fig7 "Fig 7: real-space trajectories under an electric-like force, γ = 3: (a) straight (h = 1.3), (b) zigzag-1 (h = 0.6), (c) zigzag-2 (h = 0.5), (d) circular (h = 0.3)."
paper fig8 "Fig 8: the four motions of Fig 7 in the φ-ψ plane."
paper fig9 "Fig 9: ω/ω0 of circular, zigzag-1 and zigzag-2 against h, κ = 0.5, (a) γ = 1.5, (b) γ = 4."
paper fig10 "Fig 10: near the circular-drift / zigzag-1 boundary, γ = 3, κ = 0.75: (a) the full model at g = 0.232 in real space and (b) in the φ-ψ plane (spp names it unclassified: φ swings over more than 2π without winding); (c), (d) the reduced equations on either side of the saddle-homoclinic threshold: both circular-drift orbits, left- and right-moving, at g = 0.245132, and zigzag-1 at g = 0.245133."
paper fig11 "Fig 11: the speed against h near the pitchfork at γ = −0.5, κ = 0.5: simulation (symbols) and v_pf (dotted, from (h_p, 0))."

figure fig4_branches "Fig 4's three orbits followed by continuation (spp continue on the Fig 4 scan): stable parts solid, unstable dashed, each special point marked; zigzag-2 ends at two tori, circular-drift at a fold of cycles, zigzag-1 at a torus below which it goes on unstable (docs/continuation.md)." \
  continue scenes/paper/fig4_frequency_gravity.toml -o OUT

figure fig1a_refined "Fig 1(a) with its region boundaries refined: each pair of neighbouring grid points whose motions differ bisected three times, the boundaries drawn through the bisection points." \
  diagram scenes/paper/fig1a_gravity_kappa02.toml -o OUT --refine 3

figure fig1a_stability "Fig 1(a) with the lines where zigzag-1 and zigzag-2 lose stability (their torus bifurcations, by continuation, [[diagram.follow]]): zigzag-1 is stable above its line (orange) and coexists with circular-drift between it and the grid's zigzag-1 points; zigzag-2 is stable between its two lines (green), where the grid's states find it at a few points only. The lines stop near γ = 1.34 (zigzag-1), 2.05 and 2.55 (zigzag-2), where continuation makes no progress or does not converge." \
  diagram scenes/paper/fig1a_stability.toml -o OUT

figure fig6_zigzag2_stability "Fig 6 with the lines where zigzag-2 begins and ends (by continuation, [[diagram.follow]]): zigzag-2 exists below its fold of cycles only (above it the grid's two initial states find zigzag-1; the line stops near γ = 2.59, where continuation makes no progress), and is stable above its branch point of cycles, where the mirror-symmetric orbit loses its symmetry to a stable asymmetric pair that ends 0.0014 below it at γ = 3 (below it the grid's states find circular; the line stops after its 400 points near γ = 1.54, the orbit's period grown from 19 to 53)." \
  diagram scenes/paper/fig6_zigzag2_stability.toml -o OUT

# Beyond the paper's figures: coexisting attractors of Fig 1(a) in one plot,
# and an animation frame with the particle and its portrait side by side.
figure coexistence "Three attractors coexisting at γ = 3, κ = 0.2, g = 1 (Fig 1(a)): circular-drift, zigzag-1 and zigzag-2, with the nullclines of the reduced equations." \
  portrait scenes/gravity/coexistence.toml -o OUT --width 8.6cm --set portrait.nullclines=true
figure layout_both "An animation frame with render.layout = \"both\": the particle, its long axis n, its velocity and trail beside its path in the φ-ψ plane (zigzag-2, gravity)." \
  render scenes/gravity/zigzag2.toml --still 1012 -o OUT --set 'render.layout="both"'

# Each motion as its real-space trace over 40 time units (a fixed camera:
# snapshots along the path, arrows for the direction), 6 cm wide at 150 dpi:
# the README's gallery of motions.
motions=(
  free/motionless free/straight free/circular
  gravity/straight_falling gravity/zigzag1 gravity/zigzag2 gravity/circular_drift
  gravity/circular_drift_kappa075
  electric/straight electric/zigzag1 electric/zigzag2 electric/circular
)
echo "## Motions" >> "$index"
echo >> "$index"
echo "Each shipped scene as its trace over 40 time units after its transient:" >> "$index"
echo >> "$index"
for scene in "${motions[@]}"; do
  name="motion_${scene//\//_}"
  from="$(sed -n 's/^transient *= *\([0-9.e+]*\).*/\1/p' "scenes/$scene.toml" | head -1)"
  "$spp" trace "scenes/$scene.toml" -o "$dir/$name.png" --from "${from:-0}" \
    --to "$(awk "BEGIN { print ${from:-0} + 40 }")" --width 6cm --dpi 150 -q
  echo "![$scene]($name.png) \`scenes/$scene.toml\`" >> "$index"
  echo >> "$index"
  echo "$dir/$name.png"
done

mv "$index" "$dir/index.md"
trap - EXIT
echo "$dir/index.md"
