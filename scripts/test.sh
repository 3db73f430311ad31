#!/usr/bin/env bash
# `npm test`: provision what is missing, then every check CI holds, as stages
# (scripts/stages.sh). Every stage runs even when one before it failed, unless
# it needs what failed; the run ends with one table of them all (and the time
# per spec file), and exits non-zero if any failed.
set -uo pipefail
source "$(dirname "$0")/toolchain.sh"
cd "$ROOT"
source scripts/stages.sh

stage provision check -- bash scripts/provision.sh
# The build first: the notebook stages need it, and they mostly wait (a
# server, a kernel, pip), so they run in the background beside the Rust
# stages, which leave part of the machine idle (their `cores` column).
stage build check --needs provision -- bash scripts/build.sh
stage_bg pytest pytest --needs build -- bash scripts/test-jupyter.sh --pytest
stage_bg jupyterlab report --needs build -- bash scripts/test-jupyter.sh --lab
stage_bg myst report --needs build -- bash scripts/test-myst.sh

# -- Rust --------------------------------------------------------------------
stage fmt check -- cargo fmt --check
stage clippy check -- cargo_locked cargo clippy --quiet --all-targets -- -D warnings
stage native cargo -- cargo_locked cargo test --quiet

wasm_lint() {
  use_wasm_toolchain
  if [ "${WMS_WASM_RUST#Debian}" = "$WMS_WASM_RUST" ]; then
    cargo clippy --quiet --target wasm32-unknown-unknown --all-targets -- -D warnings
  else
    echo "no clippy for $WMS_WASM_RUST: the wasm32 facade is linted with rustc warnings denied"
    RUSTFLAGS="-D warnings" cargo build --quiet --target wasm32-unknown-unknown
  fi
}
stage wasm-lint check --needs provision -- cargo_locked wasm_lint

# wasm-pack test --headless: the JS API in each real engine (tests/web.rs).
wasm_test() { # chrome|firefox|safari
  use_wasm_toolchain
  case $1 in
    chrome) CHROMEDRIVER=$(find_chromedriver) wasm-pack test --headless --chrome -- --test web ;;
    firefox) PATH="$(dirname "$(find_firefox)"):$PATH" wasm-pack test --headless --firefox --geckodriver "$(find_geckodriver)" -- --test web ;;
    safari) with_display wasm-pack test --headless --safari --safaridriver "$(find_webkitdriver)" -- --test web ;;
  esac
}
stage wasm-chromium cargo --needs provision -- cargo_locked wasm_test chrome
if find_firefox >/dev/null && find_geckodriver >/dev/null; then
  stage wasm-firefox cargo --needs provision -- cargo_locked wasm_test firefox
else
  skip wasm-firefox "no Firefox with geckodriver here (see provision)"
fi
if find_webkitdriver >/dev/null && have_display; then
  stage wasm-webkit cargo --needs provision -- cargo_locked wasm_test safari
else
  skip wasm-webkit "no WebKitWebDriver with a display or Xvfb here (see provision)"
fi

# -- the built pages -----------------------------------------------------------
# After the build: the type check reads the generated www/pkg/*.d.ts.
stage typecheck check --needs build -- node_modules/.bin/tsc -p tsconfig.json
stage node node --needs build -- node --test --test-concurrency=2 tests/js/
playwright() { CHROME_PATH=$(find_chromium) node_modules/.bin/playwright test "$@"; }
stage playwright report --needs build -- playwright
stage engines report --needs build -- bash scripts/test-engines.sh

summary
