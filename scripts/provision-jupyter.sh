#!/usr/bin/env bash
# The notebook tests' tools (issue 8), under the project's tool cache, outside
# the clone, so a fresh clone reuses them: a virtualenv with the pinned
# JupyterLab, anywidget, pytest, pandas and setuptools of
# python/requirements-test.txt, and mystmd (MYSTMD_VERSION, one bundled npm
# package) for the Jupyter Book example's build. Safe to run again: each part
# is skipped while it is the one asked for. It cannot install Python itself:
# that needs python3 (3.11 or newer) with its venv module, e.g. Debian's
# python3-venv.
set -euo pipefail
source "$(dirname "$0")/toolchain.sh"
WMS_STEP=provision-jupyter
cd "$ROOT"

MYSTMD_VERSION=1.8.3
MYSTMD_DIR=${XDG_CACHE_HOME:-$HOME/.cache}/washing-machine-sim/mystmd-$MYSTMD_VERSION
VENV=${WMS_JUPYTER_VENV:-${XDG_CACHE_HOME:-$HOME/.cache}/washing-machine-sim/jupyter-venv}
REQS=python/requirements-test.txt
PY=${WMS_PYTHON:-python3}

command -v "$PY" >/dev/null 2>&1 ||
  die "no python3 for the notebook tests: install Python 3.11 or newer with its venv module (Debian: apt-get install python3 python3-venv) and run again."
"$PY" -c 'import sys; sys.exit(sys.version_info < (3, 11))' ||
  die "the notebook tests need Python 3.11 or newer ($PY is $("$PY" --version 2>&1)); install one or set WMS_PYTHON to it."

if [ ! -x "$MYSTMD_DIR/node_modules/.bin/myst" ]; then
  say "installing mystmd $MYSTMD_VERSION with npm into $MYSTMD_DIR"
  timeout 300 npm install --silent --no-audit --no-fund --no-save --prefix "$MYSTMD_DIR" "mystmd@$MYSTMD_VERSION" ||
    die "npm could not install mystmd $MYSTMD_VERSION (it needs the npm registry); run scripts/provision-jupyter.sh again when it can."
fi

want="$(sha256sum "$REQS" | cut -d' ' -f1) $("$PY" -c 'import sys; print(sys.version.split()[0])')"
stamp=$VENV/.wms-requirements
if [ -f "$stamp" ] && [ "$(cat "$stamp")" = "$want" ] && [ -x "$VENV/bin/jupyter-lab" ]; then
  exit 0
fi

if [ ! -x "$VENV/bin/python" ]; then
  say "creating the virtualenv $VENV"
  "$PY" -m venv "$VENV" ||
    die "python3 could not create a virtualenv: install its venv module (Debian: apt-get install python3-venv) and run again."
fi
say "installing $REQS into it with pip (about a minute, once per machine)"
timeout 900 "$VENV/bin/pip" install --quiet --disable-pip-version-check -r "$REQS" ||
  die "pip could not install $REQS (it needs the Python package index); run scripts/provision-jupyter.sh again when it can."
echo "$want" >"$stamp"
say "ready: $("$VENV/bin/jupyter-lab" --version | head -1) (JupyterLab), anywidget $("$VENV/bin/python" -c 'import anywidget; print(anywidget.__version__)')"
