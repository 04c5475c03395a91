#!/bin/sh
# shadelab against Mesa llvmpipe (../shared/peers/mesa_render.py, LP_NUM_THREADS=2): the teapot,
# the Stanford bunny and the 64 × 32 UV sphere, flat / gouraud / phong, 1024 × 1024.
#
# Noise-robust: the renderers alternate batch by batch. For each scene and model, ROUNDS
# rounds (default 5) each run llvmpipe, shadelab f32 and shadelab f64 one after the other,
# FRAMES frames a batch (default 20, after 3 warm-ups), and take each batch's median ms per
# frame. A round's ratio is llvmpipe / shadelab of that round (≥ 1: shadelab is faster), so a
# slow spell of the machine hits both sides of a ratio. The table shows the medians over the
# rounds and each ratio's spread (min–max over the rounds).
#
# Usage: benches/bench-peers.sh [SHADELAB_BINARY]   (default target/release/shadelab)
#        ROUNDS=7 FRAMES=30 SCENES="teapot sphere" MODELS=phong benches/bench-peers.sh
set -eu
BIN=${1:-${CARGO_TARGET_DIR:-target}/release/shadelab}
V=${PEERS_VENV:-$HOME/.cache/shadelab-peers/venv}
PEERS=${PEERS:-../shared/peers}
MESHES=tests/meshes
FRAMES=${FRAMES:-20}
ROUNDS=${ROUNDS:-5}
SCENES=${SCENES:-teapot bunny sphere}
MODELS=${MODELS:-flat gouraud phong}
ours_ms() { "$BIN" bench $ours --model "$1" --precision "$2" --frames "$FRAMES" | sed -n 's/^RESULT: median \([0-9.]*\).*/\1/p'; }
mesa_ms() {
  LP_NUM_THREADS=2 "$V/bin/python" "$PEERS/mesa_render.py" $mesa --mode "$1" --width 1024 --height 1024 \
    --frames "$FRAMES" --warmup 3 --out "/tmp/bench-peers-$$.png" | sed -n 's/^RESULT:.*median_ms=\([0-9.]*\).*/\1/p'
}
# stats "v1 v2 …" → "median min max"
stats() { echo "$1" | tr ' ' '\n' | grep . | sort -g | awk '{v[NR]=$1} END {m=(NR%2)?v[(NR+1)/2]:(v[NR/2]+v[NR/2+1])/2; printf "%.2f %.2f %.2f", m, v[1], v[NR]}'; }
ratio() { echo "$1 $2" | awk '{printf "%.3f", $1 / $2}'; }
echo "shadelab $BIN (checkout $(git rev-parse --short HEAD 2>/dev/null || echo unknown)), $ROUNDS rounds of $FRAMES frames, $(date -u +%Y-%m-%dT%H:%MZ)"
printf '| scene | model | llvmpipe ms | shadelab f32 ms | shadelab f64 ms | ratio f32 (spread) | ratio f64 (spread) |\n|---|---|---|---|---|---|---|\n'
for scene in $SCENES; do
  case $scene in
    teapot) mesa="--mesh $MESHES/teapot.obj"; ours="--mesh $MESHES/teapot.obj" ;;
    bunny) mesa="--mesh $MESHES/stanford-bunny.obj"; ours="--mesh $MESHES/stanford-bunny.obj" ;;
    sphere) mesa="--mesh sphere --slices 64 --stacks 32"; ours="--sphere 64x32" ;;
    *) echo "unknown scene $scene" >&2; exit 2 ;;
  esac
  for model in $MODELS; do
    m_all=""; s32_all=""; s64_all=""; r32_all=""; r64_all=""
    round=0
    while [ "$round" -lt "$ROUNDS" ]; do
      m=$(mesa_ms "$model"); s32=$(ours_ms "$model" f32); s64=$(ours_ms "$model" f64)
      m_all="$m_all $m"; s32_all="$s32_all $s32"; s64_all="$s64_all $s64"
      r32_all="$r32_all $(ratio "$m" "$s32")"; r64_all="$r64_all $(ratio "$m" "$s64")"
      round=$((round + 1))
    done
    set -- $(stats "$m_all"); m=$1
    set -- $(stats "$s32_all"); s32=$1
    set -- $(stats "$s64_all"); s64=$1
    set -- $(stats "$r32_all"); r32="$1 ($2–$3)"
    set -- $(stats "$r64_all"); r64="$1 ($2–$3)"
    printf '| %s | %s | %s | %s | %s | %s | %s |\n' "$scene" "$model" "$m" "$s32" "$s64" "$r32" "$r64"
  done
done
rm -f "/tmp/bench-peers-$$.png"
