#!/usr/bin/env bash
# Remakes the README's gallery: for each motion, spp renders the shipped scene
# at 640x360 (20 world units high, a trail of 40 time units) and ffmpeg tiles
# three frames, evenly spread over 40 time units, into media/NAME.png.
#   bash scripts/make_gallery.sh        (after bash scripts/setup.sh build)
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

scenes=(
  free/motionless free/straight free/circular
  gravity/straight_falling gravity/zigzag1 gravity/zigzag2 gravity/circular_drift
  gravity/circular_drift_kappa075
  electric/straight electric/zigzag1 electric/zigzag2 electric/circular
)
mkdir -p media out/gallery
for scene in "${scenes[@]}"; do
  name="${scene//\//_}"
  dir="out/gallery/$name"
  build/spp render "scenes/$scene.toml" -o "$dir" --set render.width=640 --set render.height=360 \
    --set time.duration=40 --set render.view=20 --set render.trail=40 --png-level 6 >/dev/null
  frames=$(find "$dir" -name 'frame_*.png' | wc -l)
  step=$(((frames - 1) / 2))
  ffmpeg -y -loglevel error -i "$dir/frame_%05d.png" \
    -vf "select='not(mod(n\,$step))',scale=426:240:flags=area,tile=3x1:padding=4:color=white" \
    -frames:v 1 "media/$name.png"
  echo "media/$name.png: $(du -k "media/$name.png" | cut -f1) KB"
done

# Phase portraits: the paper's Figs 3 and 8 as four panels each, the
# coexisting attractors of Fig 1(a) in one plot, and an animation frame with
# the particle and its portrait side by side.
build/spp portrait scenes/gravity/{straight_falling,zigzag1,zigzag2,circular_drift}.toml \
  -o media/portrait_gravity.png --width 1400 --height 1000
build/spp portrait scenes/electric/{straight,zigzag1,zigzag2,circular}.toml \
  -o media/portrait_electric.png --width 1400 --height 1000
build/spp portrait scenes/gravity/coexistence.toml -o media/portrait_coexistence.png \
  --width 1200 --height 800 --set portrait.nullclines=true
build/spp render scenes/gravity/zigzag2.toml -o out/gallery/both --set render.layout='"both"' \
  --set time.duration=12 --png-level 6 >/dev/null
cp "out/gallery/both/$(ls out/gallery/both | grep frame_ | tail -n 1)" media/layout_both.png
du -k media/portrait_*.png media/layout_both.png
