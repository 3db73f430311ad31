#!/usr/bin/env bash
# `npm run build`: dist/ is static files any server can host: the embed module
# (one minified ES module), the wasm beside it, and both pages.
set -euo pipefail
source "$(dirname "$0")/toolchain.sh"
WMS_STEP=build
cd "$ROOT"
bash scripts/provision.sh --web
bash scripts/build-wasm.sh
rm -rf dist
mkdir -p dist/pkg
node_modules/.bin/esbuild www/washing-machine-sim.js --bundle --format=esm --minify --target=es2022 \
  --legal-comments=none --log-level=warning --outfile=dist/washing-machine-sim.js
cp www/pkg/washing_machine_sim_bg.wasm dist/pkg/
cp www/index.html www/textbook.html dist/
say "dist/: $(cd dist && find . -type f | sort | tr '\n' ' ')"
