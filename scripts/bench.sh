#!/usr/bin/env bash
# `npm run bench`: the throughput/accuracy tables quoted in the README.
set -euo pipefail
source "$(dirname "$0")/toolchain.sh"
cd "$ROOT"
bash scripts/provision.sh --web
cargo_locked cargo bench --quiet --bench throughput
bash scripts/build-wasm.sh --bench target/pkg-bench
node scripts/bench-wasm.mjs target/pkg-bench
