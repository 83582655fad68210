#!/usr/bin/env bash
# Renders issue 16's viewpoints (README.md beside this script) with one viewer build against a
# running server, 1280x720, and keeps each as a 640x360 PNG of 256 colours in OUT_DIR.
# Usage: render-viewpoints.sh VIEWER SERVER_HOST:PORT OUT_DIR [extra viewer flags...]
# Needs DISPLAY (deploy/lib.sh: ensure_display) and ffmpeg for the downscale.
set -euo pipefail
V=$1 S=$2 OUT=$3; shift 3
mkdir -p "$OUT"
shot() { # name experiment time camera look-at [flags...]
  local name=$1 exp=$2 t=$3 cam=$4 at=$5; shift 5
  local big="$OUT/$name.full.png"
  "$V" --server "$S" --experiment "$exp" --offscreen --size 1280x720 --time "$t" \
       --camera "$cam" --look-at "$at" --out "$big" --sensor-marks off "$@" "${EXTRA[@]}" >/dev/null
  # 640x360, 256 colours (about half the size of a truecolour PNG; no dithering)
  ffmpeg -loglevel error -y -i "$big" -vf "scale=640:360:flags=area,split[a][b];[a]palettegen=stats_mode=full[p];[b][p]paletteuse=dither=none" "$OUT/$name.png"
  rm -f "$big"
}
EXTRA=("$@")
M=memorial-615b
# Fire box: x 609.0..624.3 m, 3.6 m wide, 0.6 m tall; tunnel 8.8 m wide, 7.9 m high.
shot 615b-t900-at-fire        $M 900  600,-2.5,1.7 620,0,2.5
shot 615b-t900-30m-upstream   $M 900  579,0,1.7    617,0,2.5
shot 615b-t900-50m-downstream $M 900  674,0,1.7    617,0,2.5
shot 615b-t1800-near-fire     $M 1800 640,1.5,1.7  617,0,2.0
shot 615b-t1580-reversal      $M 1580 585,0,1.7    617,0,2.5
shot 615b-t900-markers-side   $M 900  560,1.7,1.7  620,-1,1.7 --markers --section y=-2.5,temperature
# The FDS model tunnel: 10 m x 0.4 m x 0.3 m, fire at x = 3 m (model metres).
F=model_tunnel
shot fds-t60-upstream         $F 60   2.2,0.0,0.15 3.4,0.0,0.12
shot fds-t60-downstream       $F 60   4.2,0.05,0.15 3.0,0.0,0.1
