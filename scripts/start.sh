#!/usr/bin/env bash
# `npm start`: build the widget and serve www/ on http://localhost:8080/.
set -euo pipefail
source "$(dirname "$0")/toolchain.sh"
cd "$ROOT"
bash scripts/provision.sh --web
bash scripts/build-wasm.sh
exec node scripts/serve.mjs www "${PORT:-8080}"
