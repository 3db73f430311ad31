#!/usr/bin/env bash
# The notebook side (issue 8), after `npm run build`: builds the anywidget
# module and installs the Python package into the provisioned virtualenv
# (no download), runs pytest on it, then the widget in a headless JupyterLab.
# Every step has a timeout; the server and its kernels are stopped on exit.
#   bash scripts/test-jupyter.sh            everything
#   bash scripts/test-jupyter.sh --pytest   the Python tests only
#   bash scripts/test-jupyter.sh --lab      JupyterLab only
set -euo pipefail
source "$(dirname "$0")/toolchain.sh"
WMS_STEP=jupyter
cd "$ROOT"
VENV=${WMS_JUPYTER_VENV:-${XDG_CACHE_HOME:-$HOME/.cache}/washing-machine-sim/jupyter-venv}
[ -x "$VENV/bin/jupyter-lab" ] && [ -x "$VENV/bin/pytest" ] ||
  die "no JupyterLab virtualenv at $VENV: run 'bash scripts/provision-jupyter.sh' first."

bash scripts/build-anywidget.sh
say "installing ./python into $VENV (no index: nothing is downloaded)"
timeout 300 "$VENV/bin/pip" install --quiet --no-deps --no-build-isolation --no-index --force-reinstall ./python
rm -rf python/build

if [ "${1:-}" != --lab ]; then
  say "pytest python/tests"
  timeout 600 "$VENV/bin/python" -m pytest -q -p no:cacheprovider python/tests
fi
[ "${1:-}" = --pytest ] && exit 0

# -- headless JupyterLab ----------------------------------------------------------
work=$(mktemp -d)
server_pid=""
stop_server() {
  if [ -n "$server_pid" ] && kill -0 "$server_pid" 2>/dev/null; then
    # SIGTERM: the server shuts its kernels down and exits; KILL if it does not within 15 s.
    kill -TERM "$server_pid" 2>/dev/null || true
    for _ in $(seq 30); do kill -0 "$server_pid" 2>/dev/null || break; sleep 0.5; done
    kill -KILL "$server_pid" 2>/dev/null || true
  fi
  rm -rf "$work"
}
trap stop_server EXIT

mkdir -p "$work/root" "$work/settings/@jupyterlab/apputils-extension" "$work/config" "$work/data" "$work/runtime" "$work/ipython"
cp tests/jupyter/widget.ipynb "$work/root/"
# No news, update or extension-index checks (extension_manager=readonly below): this machine reaches no such server, and a prompt would cover the notebook.
printf '{ "fetchNews": "false", "checkForUpdates": false }\n' \
  >"$work/settings/@jupyterlab/apputils-extension/notification.jupyterlab-settings"
port=$("$VENV/bin/python" -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
token=wms-$RANDOM$RANDOM
say "starting JupyterLab on 127.0.0.1:$port (headless)"
JUPYTER_CONFIG_DIR=$work/config JUPYTER_DATA_DIR=$work/data JUPYTER_RUNTIME_DIR=$work/runtime IPYTHONDIR=$work/ipython \
  JUPYTERLAB_SETTINGS_DIR=$work/settings JUPYTERLAB_WORKSPACES_DIR=$work/workspaces \
  "$VENV/bin/jupyter-lab" --no-browser --ip=127.0.0.1 --port="$port" --ServerApp.port_retries=0 \
  --IdentityProvider.token="$token" --ServerApp.root_dir="$work/root" \
  --LabApp.user_settings_dir="$work/settings" --LabApp.workspaces_dir="$work/workspaces" \
  --LabApp.extension_manager=readonly $([ "$(id -u)" = 0 ] && echo --allow-root) >"$work/server.log" 2>&1 &
server_pid=$!
# Up to 3 min: a loaded machine has taken over a minute to start it.
for i in $(seq 360); do
  if curl -fsS "http://127.0.0.1:$port/api/status?token=$token" >/dev/null 2>&1; then break; fi
  kill -0 "$server_pid" 2>/dev/null || { cat "$work/server.log" >&2; die "JupyterLab exited before it answered (log above)."; }
  [ "$i" = 360 ] && { cat "$work/server.log" >&2; die "JupyterLab did not answer within 180 s (log above)."; }
  sleep 0.5
done

say "Playwright: the widget in JupyterLab (tests/jupyter/)"
mkdir -p test-results screenshots/jupyter
status=0
WMS_JUPYTER_URL="http://127.0.0.1:$port" WMS_JUPYTER_TOKEN=$token CHROME_PATH=$(find_chromium) \
  timeout 600 node_modules/.bin/playwright test -c tests/jupyter/playwright.config.mjs || status=$?
if [ "$status" != 0 ]; then
  say "JupyterLab server log:"
  tail -40 "$work/server.log" >&2
fi
exit "$status"
