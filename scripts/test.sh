#!/usr/bin/env bash
# `npm test`: provision what is missing, then every check CI holds.
set -euo pipefail
source "$(dirname "$0")/toolchain.sh"
cd "$ROOT"

bash scripts/provision.sh

WMS_STEP=lint
say "cargo fmt --check"
cargo fmt --check
say "cargo clippy (native, warnings denied)"
cargo clippy --quiet --all-targets -- -D warnings

WMS_STEP=native
say "cargo test (native: physics against closed forms)"
cargo test --quiet

(
  use_wasm_toolchain
  WMS_STEP=wasm
  if [ -z "${CARGO_TARGET_DIR:-}" ]; then
    say "cargo clippy (wasm32 facade, warnings denied)"
    cargo clippy --quiet --target wasm32-unknown-unknown --all-targets -- -D warnings
  else
    # Debian's rustc-web ships no clippy; rustc's own warnings still fail the build.
    say "no clippy for $WMS_WASM_RUST: the wasm32 facade is linted with rustc warnings denied"
    RUSTFLAGS="-D warnings" cargo build --quiet --target wasm32-unknown-unknown
  fi
  say "wasm-pack test --headless --chrome (the JS API in a real browser)"
  CHROMEDRIVER=$(find_chromedriver) wasm-pack test --headless --chrome -- --test web
  if find_firefox >/dev/null && find_geckodriver >/dev/null; then
    say "wasm-pack test --headless --firefox"
    PATH="$(dirname "$(find_firefox)"):$PATH" wasm-pack test --headless --firefox --geckodriver "$(find_geckodriver)" -- --test web
  else
    say "skipped in Firefox: no Firefox with geckodriver here (see the provisioning message above)"
  fi
  if find_webkitdriver >/dev/null && have_display; then
    say "wasm-pack test --headless --safari (WebKitGTK's WebKitWebDriver)"
    with_display wasm-pack test --headless --safari --safaridriver "$(find_webkitdriver)" -- --test web
  else
    say "skipped in WebKit: no WebKitWebDriver with a display or Xvfb here (see the provisioning message above)"
  fi
)

bash scripts/build.sh
WMS_STEP=js
# After the build: the type check reads the generated www/pkg/*.d.ts.
say "front-end type check (tsc --checkJs)"
node_modules/.bin/tsc -p tsconfig.json
say "node --test (the generated bindings as JS sees them)"
node --test tests/js/
say "Playwright: the built pages in headless Chromium"
CHROME_PATH=$(find_chromium) node_modules/.bin/playwright test
say "the cross-engine suite (tests/engines/) in Chromium, Firefox and WebKitGTK through WebDriver"
bash scripts/test-engines.sh

WMS_STEP=jupyter
say "notebooks: pytest on python/, the widget in headless JupyterLab, the Jupyter Book example"
if ! bash scripts/test-jupyter.sh; then
  # JupyterLab's start-up has timed out once on a heavily loaded machine; a
  # second failure is a real one.
  say "the JupyterLab run failed; running it once more"
  bash scripts/test-jupyter.sh
fi
bash scripts/test-myst.sh
