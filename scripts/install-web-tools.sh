#!/usr/bin/env bash
# Installs what the browser build needs, where it is missing, so that Trunk
# runs offline (this machine reaches crates.io, npm and Debian, not GitHub):
#   - the wasm32-unknown-unknown rustup target;
#   - wasm-bindgen-cli at exactly the wasm-bindgen version in Cargo.lock;
#   - Trunk 0.21.14 (0.22 needs a newer rustc);
#   - npm's binaryen@132 (wasm-opt) and playwright-core, from package.json;
#   - with --browser, Debian's chromium for the end-to-end test.
# The cargo tools go to $RINGWING_TOOLS/bin (default ~/.cache/ringwing-tools);
# put that and node_modules/.bin first on PATH (scripts/web.sh does).
set -euo pipefail
cd "$(dirname "$0")/.."

tools="${RINGWING_TOOLS:-$HOME/.cache/ringwing-tools}"
export PATH="$tools/bin:$PWD/node_modules/.bin:$PATH"

if ! rustup target list --installed | grep -qx wasm32-unknown-unknown; then
    echo "== adding the wasm32-unknown-unknown target"
    rustup target add wasm32-unknown-unknown
fi

bindgen="$(awk '/^name = "wasm-bindgen"$/ { getline; gsub(/"/, "", $3); print $3 }' Cargo.lock)"
configured="$(sed -n 's/^wasm_bindgen = "\(.*\)"$/\1/p' Trunk.toml)"
if [ "$bindgen" != "$configured" ]; then
    echo "Trunk.toml [tools] wasm_bindgen is \"$configured\" but Cargo.lock has wasm-bindgen $bindgen: make them equal" >&2
    exit 2
fi
if [ "$(wasm-bindgen --version 2>/dev/null || true)" != "wasm-bindgen $bindgen" ]; then
    echo "== installing wasm-bindgen-cli $bindgen (about 4 min)"
    # Not --locked: one of its locked dependencies is missing from crates.io.
    cargo install wasm-bindgen-cli --version "$bindgen" --root "$tools"
fi

if [ "$(trunk --version 2>/dev/null || true)" != "trunk 0.21.14" ]; then
    echo "== installing Trunk 0.21.14 (15 to 22 min on 2 cores)"
    cargo install trunk --version 0.21.14 --locked --root "$tools"
fi

if [ ! -x node_modules/.bin/wasm-opt ] || [ ! -d node_modules/playwright-core ]; then
    echo "== installing binaryen (wasm-opt) and playwright-core from npm"
    npm ci --no-audit --no-fund --loglevel=error
fi

if [ "${1:-}" = "--browser" ] && [ ! -x /usr/bin/chromium ]; then
    echo "== installing Debian's chromium for the browser test"
    export DEBIAN_FRONTEND=noninteractive
    apt-get update -qq
    apt-get install -y -qq --no-install-recommends chromium >/dev/null
fi
