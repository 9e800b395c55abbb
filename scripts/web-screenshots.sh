#!/usr/bin/env bash
# Retakes the browser screenshots in docs/ (web.png, web-tablet.png,
# web-fe.png, web-compare.png, web-bench.png): builds the browser demo and the native command line, then
# runs the browser's end-to-end test with docs/ as its screenshot folder.
# Installs what it needs, as scripts/test.sh does. Run from anywhere:
# bash scripts/web-screenshots.sh
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-web-tools.sh --browser
cargo build --release
bash scripts/web.sh build
node tests/browser/e2e.mjs dist "${CARGO_TARGET_DIR:-target}/release/ringwing" docs
