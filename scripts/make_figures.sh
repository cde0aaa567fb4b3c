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

# A real-space trace (spp trace) over a trace scene's [time] window, as PNG:
# the path at one scale on x and y, snapshots, direction arrows, the force.
trace() {
  local name="$1" caption="$2" scene="$3"
  for ext in png pdf svg; do "$spp" trace "$scene" -o "$dir/$name.$ext" -q; done
  {
    echo "## $name"
    echo
    echo "$caption"
    echo
    echo "![$name]($name.png) ([PDF]($name.pdf), [SVG]($name.svg))"
    echo
    echo '```'
    echo "spp trace $scene -o $dir/$name.png"
    echo '```'
    echo
  } >> "$index"
  echo "$dir/$name.png, $dir/$name.pdf, $dir/$name.svg"
}

# A still after the scene's transient with a long trail (Fig 7(d), which
# has no trace scene).
still() {
  local name="$1" caption="$2" scene="$3" at="$4"
  figure "$name" "$caption" render "$scene" --still "$at" -o OUT --size 960x540 \
    --set render.view=22 --set render.trail=80
}

trace fig2a "Fig 2(a): straight-falling motion under a gravity-like force, γ = 2, κ = 0.75, g = 1: a segment of 10 time units, n across the fall. The arrows indicate the direction of migration." \
  scenes/paper/fig2a_trace_straight_falling.toml
trace fig2b "Fig 2(b): zigzag-1 under a gravity-like force, γ = 3, κ = 0.2, g = 1.2: three periods." \
  scenes/paper/fig2b_trace_zigzag1.toml
trace fig2c "Fig 2(c): zigzag-2 under a gravity-like force, γ = 3, κ = 0.2, g = 1: three periods." \
  scenes/paper/fig2c_trace_zigzag2.toml
trace fig2d "Fig 2(d): circular-drift motion under a gravity-like force, γ = 3, κ = 0.2, g = 0.7: three turns, the circle's centre drifting nearly across the force." \
  scenes/paper/fig2d_trace_circular_drift.toml

figure fig3 "Fig 3: the four motions of Fig 2 as attractors in the φ-ψ plane, over the reduced equations' direction field and fixed points (filled square stable, open circle unstable, cross saddle)." \
  portrait scenes/gravity/straight_falling.toml scenes/gravity/zigzag1.toml \
  scenes/gravity/zigzag2.toml scenes/gravity/circular_drift.toml -o OUT

figure fig1a "Fig 1(a): the dynamical phase diagram on the γ-g plane under a gravity-like force, κ = 0.2, with the Hopf line g* (thick)." \
  diagram scenes/paper/fig1a_gravity_kappa02.toml -o OUT
figure fig1a_refined "Fig 1(a) with its region boundaries refined: each pair of neighbouring grid points whose motions differ bisected three times, the boundaries drawn through the bisection points." \
  diagram scenes/paper/fig1a_gravity_kappa02.toml -o OUT --refine 3
figure fig1b "Fig 1(b): the same at κ = 0.75." \
  diagram scenes/paper/fig1b_gravity_kappa075.toml -o OUT
figure fig4 "Fig 4: ω/ω₀ of circular-drift, zigzag-1 and zigzag-2 against g, γ = 3, κ = 0.2, each branch followed up and down in g." \
  diagram scenes/paper/fig4_frequency_gravity.toml -o OUT
figure fig5 "Fig 5: the drift angle η of the circular-drift motion against g, γ = 3, κ = 0.75." \
  diagram scenes/paper/fig5_drift_angle.toml -o OUT

figure fig6 "Fig 6: the dynamical phase diagram on the γ-h plane under an electric-like force, κ = 0.5, with h_H (thick), h* (thick dotted) and h_p (thin)." \
  diagram scenes/paper/fig6_electric_kappa05.toml -o OUT

trace fig7a "Fig 7(a): straight motion along E, n perpendicular to E, γ = 3, h = 1.3: a segment of 10 time units." \
  scenes/paper/fig7a_trace_straight.toml
trace fig7b "Fig 7(b): zigzag-1 under an electric-like force, γ = 3, h = 0.6: three periods along E." \
  scenes/paper/fig7b_trace_zigzag1.toml
trace fig7c "Fig 7(c): zigzag-2 under an electric-like force, γ = 3, h = 0.5: three periods, drifting across E." \
  scenes/paper/fig7c_trace_zigzag2.toml
still fig7d "Fig 7(d): circular motion under an electric-like force, γ = 3, h = 0.3." \
  scenes/electric/circular.toml 1080

figure fig8 "Fig 8: the four motions of Fig 7 in the φ-ψ plane." \
  portrait scenes/electric/straight.toml scenes/electric/zigzag1.toml \
  scenes/electric/zigzag2.toml scenes/electric/circular.toml -o OUT

figure fig9a "Fig 9(a): ω/ω₀ of circular, zigzag-1 and zigzag-2 against h, γ = 1.5, κ = 0.5." \
  diagram scenes/paper/fig9a_frequency_electric_gamma15.toml -o OUT
figure fig9b "Fig 9(b): the same at γ = 4." \
  diagram scenes/paper/fig9b_frequency_electric_gamma4.toml -o OUT

trace fig10a "Fig 10(a): the full model near the circular-drift / zigzag-1 boundary, γ = 3, κ = 0.75, g = 0.232, in real space: two periods of an orbit that mixes circular drift and zigzag swings." \
  scenes/paper/fig10a_trace_full_g0232.toml
figure fig10b "Fig 10(b): the same in the φ-ψ plane (spp names it unclassified: φ swings over more than 2π without winding); (c), (d): the reduced equations on either side of the saddle-homoclinic threshold, circular-drift at g = 0.245132 and zigzag-1 at g = 0.245133." \
  portrait scenes/paper/fig10a_full_g0232.toml scenes/paper/fig10c_reduced_g0245132.toml \
  scenes/paper/fig10d_reduced_g0245133.toml -o OUT --size 1800x600

figure fig11 "Fig 11: the speed against h near the pitchfork at γ = −0.5, κ = 0.5: simulation (symbols) and v_pf (line)." \
  diagram scenes/paper/fig11_pitchfork.toml -o OUT

# Beyond the paper's figures: coexisting attractors of Fig 1(a) in one plot,
# and an animation frame with the particle and its portrait side by side.
figure coexistence "Three attractors coexisting at γ = 3, κ = 0.2, g = 1 (Fig 1(a)): circular-drift, zigzag-1 and zigzag-2, with the nullclines of the reduced equations." \
  portrait scenes/gravity/coexistence.toml -o OUT --size 1200x800 --set portrait.nullclines=true
figure layout_both "An animation frame with render.layout = \"both\": the particle, its long axis n, its velocity and trail beside its path in the φ-ψ plane (zigzag-2, gravity)." \
  render scenes/gravity/zigzag2.toml --still 1012 -o OUT --set 'render.layout="both"'

# Each motion as three frames of a short render, evenly spread over 40 time
# units, tiled by ffmpeg (PNG only): the README's gallery of motions.
motions=(
  free/motionless free/straight free/circular
  gravity/straight_falling gravity/zigzag1 gravity/zigzag2 gravity/circular_drift
  gravity/circular_drift_kappa075
  electric/straight electric/zigzag1 electric/zigzag2 electric/circular
)
work="$(mktemp -d)"
trap 'rm -f "$index"; rm -rf "$work"' EXIT
echo "## Motions" >> "$index"
echo >> "$index"
echo "Each shipped scene as three frames 20 time units apart (640x360, 20 world units high, a trail of 40):" >> "$index"
echo >> "$index"
for scene in "${motions[@]}"; do
  name="motion_${scene//\//_}"
  "$spp" render "scenes/$scene.toml" -o "$work/$name" --size 640x360 --set time.duration=40 \
    --set render.view=20 --set render.trail=40 -q
  frames=$(find "$work/$name" -name 'frame_*.png' | wc -l)
  step=$(((frames - 1) / 2))
  ffmpeg -y -loglevel error -i "$work/$name/frame_%05d.png" \
    -vf "select='not(mod(n\,$step))',scale=426:240:flags=area,tile=3x1:padding=4:color=white" \
    -frames:v 1 -map_metadata -1 -fflags +bitexact "$dir/$name.png"
  echo "![$scene]($name.png) \`scenes/$scene.toml\`" >> "$index"
  echo >> "$index"
  echo "$dir/$name.png"
done

mv "$index" "$dir/index.md"
trap - EXIT
echo "$dir/index.md"
