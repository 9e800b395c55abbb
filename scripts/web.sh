#!/usr/bin/env bash
# The browser demo, built by Trunk from index.html:
#   bash scripts/web.sh          serves it at http://127.0.0.1:8080 (rebuilds on change)
#   bash scripts/web.sh build    writes the release build to dist/
# Installs the tools it needs first (scripts/install-web-tools.sh).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-web-tools.sh
export PATH="${RINGWING_TOOLS:-$HOME/.cache/ringwing-tools}/bin:$PWD/node_modules/.bin:$PATH"
case "${1:-serve}" in
    serve) exec trunk --skip-version-check serve --release ;;
    build) exec trunk --skip-version-check build --release ;;
    *)
        echo "usage: scripts/web.sh [serve|build]" >&2
        exit 2
        ;;
esac
