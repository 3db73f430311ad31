# Shared by scripts/provision.sh and the build/test scripts: where the tools
# live and how to point cargo at a Rust that can build wasm32. Source it.
# shellcheck shell=bash

ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
WASM_TARGET=wasm32-unknown-unknown
# Version-specific install roots outside the clone, so a fresh clone (CI) reuses
# what an earlier run built instead of spending minutes rebuilding it.
TOOLS_CACHE=${WMS_TOOLS_DIR:-${XDG_CACHE_HOME:-$HOME/.cache}/washing-machine-sim/tools}
WASM_PACK_VERSION=0.15.1
# geckodriver (Firefox's WebDriver), built from crates.io: npm's and GitHub's
# geckodriver packages download prebuilt binaries, which cannot work here.
GECKODRIVER_VERSION=0.37.1

# -- cargo's build directory ---------------------------------------------------
# Outside the clone, beside the tools, and shared by every checkout of this
# project on the machine: a fresh clone (CI's, a reviewer's) then compiles
# this crate only, not its dependencies again (measured on a second clone:
# the native test build 23 s -> 7 s, the wasm32 clippy 22 s -> 2 s).
# WMS_CARGO_TARGET moves it. Sharing needs two guards, both in cargo_locked:
#  - a lock, so one checkout's cargo (and what reads its output) runs at a time;
#  - cargo decides that a path crate is built from its files' times, so a
#    checkout whose files are older than another checkout's build would be
#    taken as built: when the checkout differs from the one that built last,
#    this crate's fingerprints are dropped and cargo rebuilds it from its
#    own sources (the dependencies, from the registry, are kept).
WMS_CARGO_BASE=${WMS_CARGO_TARGET:-${XDG_CACHE_HOME:-$HOME/.cache}/washing-machine-sim/cargo-target}
export CARGO_TARGET_DIR=$WMS_CARGO_BASE

# Runs a command (cargo, wasm-pack, or a function around them) with the build
# directory locked and this checkout's build its own; nested calls pass through.
cargo_locked() {
  if [ -n "${WMS_CARGO_LOCKED:-}" ]; then
    "$@"
    return
  fi
  mkdir -p "$WMS_CARGO_BASE"
  (
    if command -v flock >/dev/null 2>&1; then
      exec 9>"$WMS_CARGO_BASE/.wms-lock"
      if ! flock -n 9; then
        say "waiting for another checkout's cargo to finish with $WMS_CARGO_BASE"
        flock 9
      fi
    fi
    mark=$WMS_CARGO_BASE/.wms-checkout
    if [ "$(cat "$mark" 2>/dev/null)" != "$ROOT" ]; then
      find "$WMS_CARGO_BASE" -maxdepth 6 -type d -name 'washing-machine-sim-*' -path '*/.fingerprint/*' -prune -exec rm -rf {} +
      printf '%s\n' "$ROOT" >"$mark"
    fi
    export WMS_CARGO_LOCKED=1
    "$@"
  )
}

say() { printf '\033[1m[%s]\033[0m %s\n' "${WMS_STEP:-setup}" "$*" >&2; }
die() {
  printf '\n\033[1;31mcannot continue:\033[0m %s\n' "$*" >&2
  exit 1
}

# The wasm-bindgen version that Cargo.lock pins; the CLI must match it exactly.
wasm_bindgen_version() {
  awk '/^name = "wasm-bindgen"$/ { getline; gsub(/version = |"/, ""); print; exit }' "$ROOT/Cargo.lock"
}

wasm_bindgen_bin() { echo "$TOOLS_CACHE/wasm-bindgen-$(wasm_bindgen_version)/bin"; }
wasm_pack_bin() { echo "$TOOLS_CACHE/wasm-pack-$WASM_PACK_VERSION/bin"; }
geckodriver_bin() { echo "$TOOLS_CACHE/geckodriver-$GECKODRIVER_VERSION/bin"; }

# WMS_FORCE_DEBIAN_RUST=1 ignores rustup's wasm32 target, to exercise the
# Debian fallback on a machine where rustup happens to work.
# True when the given rustc has a compiled standard library for wasm32.
rustc_has_wasm_std() {
  local rustc=$1 dir
  command -v "$rustc" >/dev/null 2>&1 || return 1
  dir="$("$rustc" --print sysroot 2>/dev/null)/lib/rustlib/$WASM_TARGET/lib"
  compgen -G "$dir/libstd-*.rlib" >/dev/null
}

debian_lld() { command -v wasm-ld-22 || command -v wasm-ld || true; }

# Export PATH and cargo variables so that `cargo --target wasm32-unknown-unknown`,
# wasm-pack and wasm-bindgen-test-runner all work. Returns 1 if no Rust here
# can build wasm32 (run scripts/provision.sh first).
use_wasm_toolchain() {
  export PATH="$(wasm_bindgen_bin):$(wasm_pack_bin):$PATH"
  if [ -z "${WMS_FORCE_DEBIAN_RUST:-}" ] && rustc_has_wasm_std rustc; then
    WMS_WASM_RUST="rustup ($(rustc --version))"
  elif rustc_has_wasm_std /usr/bin/rustc && [ -x /usr/bin/cargo ]; then
    # Debian's rustc-web, with a std we built from its own sources. Its cargo
    # and rustc must come before rustup's shims, for the wasm build only.
    export PATH="$(wasm_bindgen_bin):$(wasm_pack_bin):/usr/bin:$PATH"
    export RUSTC=/usr/bin/rustc
    export CARGO_TARGET_WASM32_UNKNOWN_UNKNOWN_LINKER
    CARGO_TARGET_WASM32_UNKNOWN_UNKNOWN_LINKER=$(debian_lld)
    # Keep its artefacts apart from the native toolchain's.
    export CARGO_TARGET_DIR="$WMS_CARGO_BASE/wasm-debian"
    WMS_WASM_RUST="Debian ($(/usr/bin/rustc --version))"
  else
    return 1
  fi
  export WMS_WASM_RUST
  export CARGO_TARGET_WASM32_UNKNOWN_UNKNOWN_RUNNER=wasm-bindgen-test-runner
}

find_chromedriver() {
  local c
  for c in "${CHROMEDRIVER:-}" /usr/bin/chromedriver "$(command -v chromedriver 2>/dev/null)"; do
    [ -n "$c" ] && [ -x "$c" ] && { echo "$c"; return 0; }
  done
  return 1
}

find_chromium() {
  local c
  for c in "${CHROME_PATH:-}" /usr/bin/chromium "$(command -v chromium 2>/dev/null)" \
    "$(command -v google-chrome 2>/dev/null)" "$(command -v chromium-browser 2>/dev/null)"; do
    [ -n "$c" ] && [ -x "$c" ] && { echo "$c"; return 0; }
  done
  return 1
}

# Firefox and WebKit (Safari's engine) through W3C WebDriver. Each prints the
# path and returns 0 when usable here.
find_firefox() {
  local c
  for c in "${FIREFOX_PATH:-}" /usr/bin/firefox /usr/bin/firefox-esr "$(command -v firefox 2>/dev/null)"; do
    [ -n "$c" ] && [ -x "$c" ] && { echo "$c"; return 0; }
  done
  return 1
}

find_geckodriver() {
  local c
  for c in "${GECKODRIVER:-}" "$(geckodriver_bin)/geckodriver" "$(command -v geckodriver 2>/dev/null)"; do
    [ -n "$c" ] && [ -x "$c" ] && { echo "$c"; return 0; }
  done
  return 1
}

# WebKitGTK's driver; its MiniBrowser has no headless mode, so it needs an X
# server (xvfb-run) where there is no display.
find_webkitdriver() {
  local c
  for c in "${WEBKIT_WEBDRIVER:-}" /usr/bin/WebKitWebDriver "$(command -v WebKitWebDriver 2>/dev/null)"; do
    [ -n "$c" ] && [ -x "$c" ] && { echo "$c"; return 0; }
  done
  return 1
}

# xvfb-run also needs xauth, which Debian's xvfb only recommends.
have_display() { [ -n "${DISPLAY:-}" ] || { command -v xvfb-run >/dev/null 2>&1 && command -v xauth >/dev/null 2>&1; }; }

# Runs a command with a display: as is when there is one, else under Xvfb.
with_display() {
  if [ -n "${DISPLAY:-}" ]; then "$@"; else xvfb-run -a "$@"; fi
}
