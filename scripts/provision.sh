#!/usr/bin/env bash
# Install whatever `npm test` / `npm start` need and is not here yet. Safe to run
# again: every step first checks whether its result is already present.
#
#   scripts/provision.sh            everything (Rust wasm target, wasm-bindgen-cli,
#                                   wasm-pack, Chromium + ChromeDriver, Firefox +
#                                   geckodriver, WebKitGTK's WebKitWebDriver + Xvfb,
#                                   npm packages)
#   scripts/provision.sh --web      only what building and serving the page needs
set -euo pipefail
source "$(dirname "$0")/toolchain.sh"
WMS_STEP=provision
cd "$ROOT"

mode=${1:-all}
apt_wanted=()

# -- npm packages ----------------------------------------------------------
npm_deps() {
  local stamp=node_modules/.wms-lock-hash want
  want=$(sha256sum package-lock.json | cut -d' ' -f1)
  if [ -f "$stamp" ] && [ "$(cat "$stamp")" = "$want" ]; then return; fi
  say "installing npm packages (npm ci)"
  npm ci --no-audit --no-fund --loglevel=error
  echo "$want" >"$stamp"
}

can_apt() { [ "$(id -u)" = 0 ] && command -v apt-get >/dev/null 2>&1; }

apt_install() {
  [ $# -gt 0 ] || return 0
  can_apt || return 1
  say "installing Debian packages: $*"
  # A stale package list finds nothing; refresh once per run.
  if [ -z "${WMS_APT_UPDATED:-}" ]; then
    apt-get update -qq >/dev/null
    WMS_APT_UPDATED=1
  fi
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "$@" >/dev/null
}

# -- a Rust that can build wasm32 --------------------------------------------
wasm_rust() {
  if rustc_has_wasm_std /usr/bin/rustc; then return; fi
  if [ -z "${WMS_FORCE_DEBIAN_RUST:-}" ] && rustc_has_wasm_std rustc; then return; fi
  command -v cargo >/dev/null 2>&1 ||
    die "no Rust toolchain found: install rustup (https://rustup.rs) and run npm test again."
  if [ -z "${WMS_FORCE_DEBIAN_RUST:-}" ] && command -v rustup >/dev/null 2>&1; then
    say "adding the $WASM_TARGET target with rustup (60 s at most)"
    if timeout 60 rustup target add "$WASM_TARGET" >/dev/null 2>&1 && rustc_has_wasm_std rustc; then
      return
    fi
    say "rustup could not download it; building a wasm32 std for Debian's rustc-web instead"
  fi
  apt_install rustc-web cargo-web rust-web-src lld-22 ||
    die "no wasm32-unknown-unknown target: run 'rustup target add wasm32-unknown-unknown' (or, on Debian as root, apt-get install rustc-web cargo-web rust-web-src lld-22) and run npm test again."
  local sysroot scratch
  sysroot=$(/usr/bin/rustc --print sysroot)
  scratch=$(mktemp -d)
  say "building the wasm32 standard library from rust-web-src (about a minute)"
  (
    cd "$scratch"
    unset CARGO_TARGET_DIR # its own target/, read below
    mkdir src
    printf '[package]\nname = "wasm-std"\nversion = "0.0.0"\nedition = "2021"\n[lib]\npath = "src/lib.rs"\n' >Cargo.toml
    : >src/lib.rs
    RUSTC=/usr/bin/rustc RUSTC_BOOTSTRAP=1 CARGO_TARGET_WASM32_UNKNOWN_UNKNOWN_LINKER=$(debian_lld) \
      /usr/bin/cargo build --quiet --release --target "$WASM_TARGET" -Zbuild-std=std,panic_abort,test
    mkdir -p "$sysroot/lib/rustlib/$WASM_TARGET/lib"
    find "target/$WASM_TARGET/release/deps" -name '*.rlib' ! -name 'libwasm_std-*' \
      -exec cp {} "$sysroot/lib/rustlib/$WASM_TARGET/lib/" \;
  )
  rm -rf "$scratch"
  rustc_has_wasm_std /usr/bin/rustc || die "building the wasm32 std for /usr/bin/rustc failed (see above)."
}

# -- wasm-bindgen-cli at exactly Cargo.lock's version, and wasm-pack ----------
cargo_tool() { # name version bin-dir crate [extra cargo-install flags]
  local name=$1 version=$2 bin=$3 crate=$4
  shift 4
  if [ -x "$bin/$name" ] && "$bin/$name" --version 2>/dev/null | grep -q " $version"; then return; fi
  say "building $crate $version with cargo install (a few minutes, once per machine)"
  # One build directory for every tool: the crates they share are compiled
  # once. Unoptimised (--debug): these are test tools that handle one small
  # wasm module or relay WebDriver commands, and an optimised build of the
  # three takes most of a bare machine's first `npm test`.
  CARGO_TARGET_DIR=$TOOLS_CACHE/.build cargo install --quiet --debug --force "$crate" --version "$version" --root "$(dirname "$bin")" "$@" ||
    die "cargo install $crate --version $version failed; it needs the crates registry and a C compiler."
}

browser() {
  if find_chromium >/dev/null && find_chromedriver >/dev/null; then return; fi
  apt_install chromium chromium-driver ||
    die "no headless Chrome or Chromium with a matching ChromeDriver: install them (Debian: apt-get install chromium chromium-driver), or set CHROME_PATH and CHROMEDRIVER, and run npm test again."
}

# Firefox and WebKitGTK: installed where apt can, else the tests in those
# engines are skipped with a sentence saying what to install.
other_browsers() {
  local want=()
  find_firefox >/dev/null || want+=(firefox-esr)
  find_webkitdriver >/dev/null || want+=(webkit2gtk-driver)
  have_display || want+=(xvfb xauth)
  if [ ${#want[@]} -gt 0 ] && ! apt_install "${want[@]}"; then
    say "cannot install ${want[*]} here (needs root and apt): the tests in those engines will be skipped; install Firefox and WebKitGTK's WebKitWebDriver (Debian: firefox-esr webkit2gtk-driver xvfb xauth) to run them."
  fi
  if find_firefox >/dev/null && ! find_geckodriver >/dev/null; then
    cargo_tool geckodriver "$GECKODRIVER_VERSION" "$(geckodriver_bin)" geckodriver --locked
  fi
}

npm_deps
# The notebook tests' tools (a virtualenv with JupyterLab and anywidget, and
# mystmd) mostly download: they come beside the compiling below, not after it.
jupyter_pid=""
jupyter_log=$(mktemp)
trap 'rm -f "$jupyter_log"' EXIT
if [ "$mode" != --web ]; then
  bash scripts/provision-jupyter.sh >"$jupyter_log" 2>&1 &
  jupyter_pid=$!
fi
[ "$mode" = --web ] || browser
[ "$mode" = --web ] || other_browsers
wasm_rust
cargo_tool wasm-bindgen "$(wasm_bindgen_version)" "$(wasm_bindgen_bin)" wasm-bindgen-cli
cargo_tool wasm-pack "$WASM_PACK_VERSION" "$(wasm_pack_bin)" wasm-pack
rm -rf "$TOOLS_CACHE/.build" # the tools are installed; their build is not needed again
use_wasm_toolchain || die "no Rust here can build wasm32 (unexpected after provisioning)."
if [ -n "$jupyter_pid" ]; then
  jupyter_status=0
  wait "$jupyter_pid" || jupyter_status=$?
  cat "$jupyter_log" >&2
  [ "$jupyter_status" = 0 ] || exit "$jupyter_status"
fi
say "ready: wasm built with $WMS_WASM_RUST"
