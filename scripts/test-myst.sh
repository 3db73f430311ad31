#!/usr/bin/env bash
# The Jupyter Book 2 example (examples/jupyter-book), after `npm run build`:
# builds the anywidget module, then the book's MyST site content with the
# provisioned mystmd, and checks it in Chromium (tests/myst/). MyST's HTML
# theme is downloaded at build time, which cannot happen here: `myst build
# --site` writes the site content (the pages' AST and the copied module) and
# then fails fetching the theme, so this accepts that one failure only.
set -euo pipefail
source "$(dirname "$0")/toolchain.sh"
WMS_STEP=myst
cd "$ROOT"
MYSTMD_VERSION=1.8.3
MYST=${XDG_CACHE_HOME:-$HOME/.cache}/washing-machine-sim/mystmd-$MYSTMD_VERSION/node_modules/.bin/myst
[ -x "$MYST" ] || die "no mystmd $MYSTMD_VERSION: run 'bash scripts/provision-jupyter.sh' first."

bash scripts/build-anywidget.sh
book=examples/jupyter-book
rm -rf "$book/_build"
say "myst build --site (the site content; the theme cannot be fetched here)"
log=$(mktemp)
trap 'rm -f "$log"' EXIT
status=0
(cd "$book" && timeout 300 "$MYST" build --site --ci) >"$log" 2>&1 || status=$?
if [ "$status" != 0 ]; then
  if [ -f "$book/_build/site/content/index.json" ] && grep -q "templates/site/myst/book-theme" "$log"; then
    say "site content built; the theme download failed, as it must here"
  else
    cat "$log" >&2
    die "myst build --site failed before writing the site content (log above)."
  fi
fi
say "Playwright: the book's figures (tests/myst/)"
CHROME_PATH=$(find_chromium) timeout 600 node_modules/.bin/playwright test -c tests/myst/playwright.config.mjs
