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
