#!/usr/bin/env bash
# Build www/pkg/: wasm-pack with the size-tuned `wasm` profile, then wasm-opt
# -Oz from the npm package `binaryen`. The generated glue becomes
# washing_machine_sim_glue.js; the entry module washing_machine_sim.js is
# src/facade.js, which re-exports it with every call checked in JS first (its
# header says why). The .d.ts describes the entry module unchanged.
#
#   bash scripts/build-wasm.sh                 the web build, in www/pkg
#   bash scripts/build-wasm.sh --bench DIR     with the benchmark's Rk4Baseline
#                                              export (cargo feature
#                                              rk4-baseline), in DIR
#   bash scripts/build-wasm.sh --names DIR     the web build with its name
#                                              section kept, for
#                                              benches/wasm-size.mjs
set -euo pipefail
source "$(dirname "$0")/toolchain.sh"
WMS_STEP=build-wasm
cd "$ROOT"
out=www/pkg features=() strip=(--strip-debug)
case "${1:-}" in
  "") ;;
  --bench) out=${2:?--bench needs a directory} features=(--features rk4-baseline) ;;
  --names) out=${2:?--names needs a directory} strip=(-g) && export CARGO_PROFILE_WASM_STRIP=none ;;
  *) die "unknown argument $1 (see the top of scripts/build-wasm.sh)" ;;
esac
use_wasm_toolchain || die "no Rust here can build wasm32-unknown-unknown: run scripts/provision.sh (npm test does)."
case $out in /*) ;; *) out=$ROOT/$out ;; esac
wasm=$out/washing_machine_sim_bg.wasm
build() {
  wasm-pack --quiet build --profile wasm --target web --out-dir "$out" --no-pack -- "${features[@]}" >/dev/null
  mv "$out/washing_machine_sim.js" "$out/washing_machine_sim_glue.js"
  cp src/facade.js "$out/washing_machine_sim.js"
  if [ ${#features[@]} -gt 0 ]; then
    echo 'export const Rk4Baseline = guarded(glue.Rk4Baseline, "Rk4Baseline");' >>"$out/washing_machine_sim.js"
  fi
  # Features as rustc emits them for wasm32-unknown-unknown; names and debug
  # info are dropped here rather than by `strip`, which would also drop the
  # target_features section that wasm-bindgen reads.
  node_modules/.bin/wasm-opt -Oz --enable-bulk-memory --enable-nontrapping-float-to-int --enable-sign-ext \
    --enable-mutable-globals --enable-multivalue --enable-reference-types "${strip[@]}" --strip-producers \
    "$wasm" -o "$wasm.opt"
  mv "$wasm.opt" "$wasm"
}
# Locked to the end: wasm-opt reads cargo's output in the shared build directory.
cargo_locked build
say "${out#"$ROOT"/}: $(wc -c <"$wasm") bytes of wasm, $(gzip -9c "$wasm" | wc -c) gzipped"
