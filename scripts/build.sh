#!/usr/bin/env bash
# `npm run build`: dist/ is static files any server can host: the embed module
# (one minified ES module), the wasm beside it, and both pages (index.js is
# the standalone page's script).
set -euo pipefail
source "$(dirname "$0")/toolchain.sh"
WMS_STEP=build
cd "$ROOT"
bash scripts/provision.sh --web
bash scripts/build-wasm.sh
rm -rf dist
mkdir -p dist/pkg
# The element's bundle and the modules it loads on demand (the optional
# panels: equation, energy, transmissibility and phase), each a file of its
# own under dist/src/ (scripts/bundle-web.mjs). The single-file and notebook
# builds (bundle-inline.mjs) carry them inline.
node scripts/bundle-web.mjs
cp www/pkg/washing_machine_sim_bg.wasm dist/pkg/
# index.js is the standalone page's own script (URL state); it imports the
# embed module, so it is copied as written rather than bundled.
cp www/index.html www/index.js www/index.css www/textbook.html www/textbook.css www/embed.html www/embed.js www/embed.css www/favicon.svg dist/
node scripts/single-file.mjs
bash scripts/build-anywidget.sh
say "dist/: $(cd dist && find . -type f | sort | tr '\n' ' ')"
