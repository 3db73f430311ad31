#!/usr/bin/env bash
# `npm run test:quick`: the inner loop, in about a minute once `npm test` (or
# `npm run build`) has run here: the lints, the native physics tests, the
# node tests and a smoke test of every page in headless Chromium
# (tests/e2e/smoke.spec.mjs), against a build brought up to date first. The
# same stage table as `npm test` at the end; `npm test` is still what CI runs.
set -uo pipefail
source "$(dirname "$0")/toolchain.sh"
cd "$ROOT"
STAGE_RUN="npm run test:quick"
source scripts/stages.sh

stage fmt check -- cargo fmt --check
stage clippy check -- cargo_locked cargo clippy --quiet --all-targets -- -D warnings
stage build check -- bash scripts/build.sh
stage typecheck check --needs build -- node_modules/.bin/tsc -p tsconfig.json
stage native cargo -- cargo_locked cargo test --quiet
stage node node --needs build -- node --test --test-concurrency=2 tests/js/
stage smoke report --needs build -- env WMS_SMOKE=1 CHROME_PATH="$(find_chromium)" node_modules/.bin/playwright test
summary
