#!/usr/bin/env bash
# dist/anywidget.mjs, the anywidget front-end module (www/src/platform/anywidget.js,
# the element and the wasm in one ES module, the wasm inline so that it loads
# from a blob: URL or under any file name), and the Python package's copy of
# it with the model description it validates against. Run after
# scripts/build.sh (it needs www/pkg and dist/):  bash scripts/build-anywidget.sh
set -euo pipefail
source "$(dirname "$0")/toolchain.sh"
WMS_STEP=build-anywidget
cd "$ROOT"
[ -f www/pkg/washing_machine_sim_bg.wasm ] && [ -d dist ] ||
  die "no wasm build yet: run 'npm run build' (scripts/build.sh) first."
node scripts/anywidget-bundle.mjs dist/anywidget.mjs
static=python/src/washing_machine_sim/static
mkdir -p "$static"
cp dist/anywidget.mjs "$static/anywidget.mjs"
node scripts/anywidget-model.mjs "$static/model.json"
say "dist/anywidget.mjs: $(wc -c <dist/anywidget.mjs) bytes; $static: anywidget.mjs, model.json"
