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
# The optional panels (equation, energy, transmissibility and phase) are
# modules of their own, dist/src/*.js, that the element imports the first
# time a figure shows one: left out of the element's bundle (external, so
# its import("./src/…") stays as written) and bundled each with what it uses
# (a few shared helpers are then in both: esbuild's code splitting would put
# them in shared chunks that every page must fetch at start). The
# single-file and notebook builds (bundle-inline.mjs) carry them inline.
OPTIONAL_PANELS=(www/src/equation.js www/src/energy-panel.js www/src/ratio-plot.js)
ESBUILD=(node_modules/.bin/esbuild --bundle --format=esm --minify --target=es2022 --legal-comments=none --log-level=warning)
"${ESBUILD[@]}" www/washing-machine-sim.js "${OPTIONAL_PANELS[@]/#www\//--external:./}" --outfile=dist/washing-machine-sim.js
"${ESBUILD[@]}" "${OPTIONAL_PANELS[@]}" --outdir=dist/src
cp www/pkg/washing_machine_sim_bg.wasm dist/pkg/
# index.js is the standalone page's own script (URL state); it imports the
# embed module, so it is copied as written rather than bundled.
cp www/index.html www/index.js www/index.css www/textbook.html www/textbook.css www/embed.html www/embed.js www/embed.css www/favicon.svg dist/
node scripts/single-file.mjs
bash scripts/build-anywidget.sh
say "dist/: $(cd dist && find . -type f | sort | tr '\n' ' ')"
