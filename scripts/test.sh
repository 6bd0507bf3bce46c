#!/usr/bin/env bash
# The project's test command, for a fresh Debian machine as for a developer's:
#
#   scripts/test.sh             everything: engine, command line, GUI (lavapipe), browser
#   SKIP_WEB=1 scripts/test.sh  without the browser test (no wasm build, no Chromium)
#
# It installs what the tests need and is missing: Mesa's lavapipe Vulkan driver for the wgpu
# snapshot tests (apt), and, through scripts/test-web.sh, the wasm target, wasm-bindgen-cli,
# Debian's chromium and playwright-core (npm). Nothing downloads a browser of its own.
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"
say() { printf 'test: [%4d s] %s\n' "$SECONDS" "$*" >&2; }

apt_install() {
  local missing=()
  for pkg in "$@"; do
    dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q "install ok installed" || missing+=("$pkg")
  done
  [[ ${#missing[@]} -eq 0 ]] && return 0
  local sudo=""
  [[ "$(id -u)" == 0 ]] || sudo=sudo
  say "installing ${missing[*]} (apt)"
  $sudo env DEBIAN_FRONTEND=noninteractive apt-get update -qq
  $sudo env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
}

# wgpu finds no adapter on a machine without a GPU unless Mesa's software Vulkan is there.
apt_install mesa-vulkan-drivers libvulkan1

# The web build (its own target folder, target/web) goes on in the background while the native
# tests build: most of its time is the size-optimised module's single-threaded link-time
# optimisation, which leaves a core to the native build. Its output waits in a log until the
# browser test, which runs alone (it times frames).
WEB_BUILD_PID=""
WEB_BUILD_LOG="$(mktemp)"
trap 'rm -f "$WEB_BUILD_LOG"; [[ -n "$WEB_BUILD_PID" ]] && kill "$WEB_BUILD_PID" 2>/dev/null || true' EXIT
if [[ "${SKIP_WEB:-0}" != 1 ]]; then
  say "web build (scripts/build-web.sh) in the background"
  bash scripts/build-web.sh >"$WEB_BUILD_LOG" 2>&1 &
  WEB_BUILD_PID=$!
fi

say "cargo test (engine, command line, GUI)"
cargo test --all-targets --locked

# Without the GUI stack: the engine and the command line alone build and run. (Not `cargo test`:
# the dev-dependencies would bring the GUI stack back in.)
say "cargo build --no-default-features (the engine and command line without the GUI)"
cargo build --no-default-features --locked --bin rins-explorer
NO_GUI_TARGET="${CARGO_TARGET_DIR:-$ROOT/target}/debug/rins-explorer"
"$NO_GUI_TARGET" simulate assets/scenarios/sec3_1_one_direction.toml --json |
  python3 -c 'import json, sys; assert json.load(sys.stdin)["period_s"] > 0'
"$NO_GUI_TARGET" | grep "simulate" >/dev/null # without the GUI, no arguments print the help

if [[ -n "$WEB_BUILD_PID" ]]; then
  say "waiting for the web build"
  web_status=0
  wait "$WEB_BUILD_PID" || web_status=$?
  WEB_BUILD_PID=""
  cat "$WEB_BUILD_LOG" >&2
  if [[ $web_status != 0 ]]; then
    say "the web build failed (exit $web_status)"
    exit "$web_status"
  fi
  say "browser test"
  SKIP_BUILD=1 bash scripts/test-web.sh
fi
say "all tests passed"
