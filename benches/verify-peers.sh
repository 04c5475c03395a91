#!/bin/sh
# shadelab verify against Mesa llvmpipe at 1024 × 1024: the teapot, the Stanford bunny and the
# 64 × 32 UV sphere in flat, Gouraud and Phong mode, each rendered by ../shared/peers/mesa_render.py
# (its own conventions), then verified with --peer-json under the lecture's conventions. One
# table row per scene and model: the figures under the lecture's conventions, the first
# diagnosis and its figures, whether it agrees with what the peer declares.
# Usage: benches/verify-peers.sh [SHADELAB_BINARY]   (default target/release/shadelab)
set -eu
BIN=$(realpath "${1:-${CARGO_TARGET_DIR:-target}/release/shadelab}")
V=${PEERS_VENV:-$HOME/.cache/shadelab-peers/venv}
PEERS=$(realpath ../shared/peers)
MESHES=$(realpath ../shared/meshes)
OUT=${OUT:-/tmp/verify-peers}
mkdir -p "$OUT"
printf '| scene | model | within 1 | within 2 | coverage | FLIP | diagnosis | its within 1 | within 2 | coverage | FLIP | declared agrees |\n|---|---|---|---|---|---|---|---|---|---|---|---|\n'
for scene in teapot bunny sphere; do
  case $scene in
    teapot) mesa="--mesh $MESHES/teapot.obj" ;;
    bunny) mesa="--mesh $MESHES/stanford-bunny.obj" ;;
    sphere) mesa="--mesh sphere --slices 64 --stacks 32" ;;
  esac
  for model in flat gouraud phong; do
    LP_NUM_THREADS=2 "$V/bin/python" "$PEERS/mesa_render.py" $mesa --mode "$model" --width 1024 --height 1024 \
      --frames 1 --warmup 0 --out "$OUT/$scene-$model.png" --json "$OUT/$scene-$model.json" > /dev/null
    "$BIN" verify "$OUT/$scene-$model.png" --peer-json "$OUT/$scene-$model.json" --json \
      -o "$OUT/$scene-$model" > "$OUT/$scene-$model.report.json" || true
    python3 - "$scene" "$model" "$OUT/$scene-$model.report.json" <<'PY'
import json, sys
scene, model, path = sys.argv[1:]
r = json.load(open(path))
pct = lambda v: "%.3f %%" % (100 * v)
d = r["diagnosis"][0] if r["diagnosis"] else None
cells = [scene, model, pct(r["within_1"]), pct(r["within_2"]), str(r["coverage_mismatch"]), "%.5f" % r["flip_mean"]]
if d:
    cells += [d["variant"], pct(d["within_1"]), pct(d["within_2"]), str(d["coverage_mismatch"]), "%.5f" % d["flip_mean"]]
else:
    cells += ["(matches as claimed)", "", "", "", ""]
cells.append("yes" if r["declared_agrees"] else "no")
print("| " + " | ".join(cells) + " |")
PY
  done
done
