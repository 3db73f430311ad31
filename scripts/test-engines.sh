#!/usr/bin/env bash
# The cross-engine suite (tests/engines/) against the built pages in every
# engine this machine has: Chromium (ChromeDriver), Firefox (geckodriver,
# with BiDi) and WebKitGTK (WebKitWebDriver, under Xvfb without a display).
# An engine that is missing is skipped with a sentence saying what is
# missing; none at all is an error.
#
#   bash scripts/test-engines.sh [--engines chromium,firefox,webkit] [--grep REGEXP] [--jobs N]
#
# WMS_DIST serves another folder (default dist/, e.g. WMS_DIST=www);
# WMS_ENGINE_PORT the pages (default 4183, the drivers take the next four);
# WMS_ENGINE_LOADS the page loads of the ResizeObserver test (default 20 in
# WebKit, 8 in Firefox, 4 in Chromium).
set -euo pipefail
source "$(dirname "$0")/toolchain.sh"
cd "$ROOT"
WMS_STEP=${WMS_STEP:-engines}

if chromium=$(find_chromium) && chromedriver=$(find_chromedriver); then
  export WMS_CHROMIUM=$chromium WMS_CHROMEDRIVER=$chromedriver
else
  say "skipped in Chromium: no Chromium with ChromeDriver here (see the provisioning message above)"
fi
if firefox=$(find_firefox) && geckodriver=$(find_geckodriver); then
  export WMS_FIREFOX=$firefox WMS_GECKODRIVER=$geckodriver
else
  say "skipped in Firefox: no Firefox with geckodriver here (see the provisioning message above)"
fi
if webkitdriver=$(find_webkitdriver) && have_display; then
  export WMS_WEBKITDRIVER=$webkitdriver
  [ -n "${DISPLAY:-}" ] || export WMS_XVFB_RUN=$(command -v xvfb-run)
else
  say "skipped in WebKit: no WebKitWebDriver with a display or Xvfb here (see the provisioning message above)"
fi
[ -n "${WMS_CHROMIUM:-}${WMS_FIREFOX:-}${WMS_WEBKITDRIVER:-}" ] || die "no browser with a WebDriver here for the cross-engine suite."

node tests/engines/run.mjs --dist "${WMS_DIST:-dist}" "$@"
