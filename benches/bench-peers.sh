#!/bin/sh
# shadelab against Mesa llvmpipe (../shared/peers/mesa_render.py), one after the other in one
# session: the teapot, the Stanford bunny and the 64 × 32 UV sphere, flat / gouraud / phong,
# 1024 × 1024, median ms per frame of FRAMES frames after 3 warm-ups. Prints one table row per
# scene and model: llvmpipe, shadelab f32, shadelab f64, and the ratios llvmpipe / shadelab
# (≥ 1: shadelab is faster).
# Usage: benches/bench-peers.sh [SHADELAB_BINARY]   (default target/release/shadelab)
set -eu
BIN=${1:-${CARGO_TARGET_DIR:-target}/release/shadelab}
V=${PEERS_VENV:-$HOME/.cache/shadelab-peers/venv}
PEERS=../shared/peers
MESHES=tests/meshes
FRAMES=${FRAMES:-30}
median() { sed -n 's/^RESULT: median \([0-9.]*\).*/\1/p; s/.*"median_ms": *\([0-9.]*\).*/\1/p' | head -1; }
printf '| scene | model | llvmpipe ms | shadelab f32 ms | shadelab f64 ms | ratio f32 | ratio f64 |\n|---|---|---|---|---|---|---|\n'
for scene in teapot bunny sphere; do
  case $scene in
    teapot) mesa="--mesh $MESHES/teapot.obj"; ours="--mesh $MESHES/teapot.obj" ;;
    bunny) mesa="--mesh $MESHES/stanford-bunny.obj"; ours="--mesh $MESHES/stanford-bunny.obj" ;;
    sphere) mesa="--mesh sphere --slices 64 --stacks 32"; ours="--sphere 64x32" ;;
  esac
  for model in flat gouraud phong; do
    m=$(LP_NUM_THREADS=2 "$V/bin/python" "$PEERS/mesa_render.py" $mesa --mode "$model" --width 1024 --height 1024 \
        --frames "$FRAMES" --warmup 3 --out /tmp/mesa-$scene-$model.png | grep '^RESULT' | sed 's/.*median_ms=\([0-9.]*\).*/\1/')
    s32=$("$BIN" bench $ours --model "$model" --precision f32 --frames "$FRAMES" | median)
    s64=$("$BIN" bench $ours --model "$model" --precision f64 --frames "$FRAMES" | median)
    r32=$(echo "$m $s32" | awk '{printf "%.2f", $1 / $2}')
    r64=$(echo "$m $s64" | awk '{printf "%.2f", $1 / $2}')
    printf '| %s | %s | %s | %s | %s | %s | %s |\n' "$scene" "$model" "$m" "$s32" "$s64" "$r32" "$r64"
  done
done
