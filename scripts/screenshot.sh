#!/usr/bin/env bash
# Takes docs/screenshot.png: the native app on Design 3 in a real window under
# Xvfb (software rendering through Mesa). Installs Xvfb, Mesa and ImageMagick
# when missing. Run from anywhere: bash scripts/screenshot.sh
set -euo pipefail
cd "$(dirname "$0")/.."

need=()
for p in xvfb xauth mesa-vulkan-drivers libvulkan1 libgl1-mesa-dri libegl1 libegl-mesa0 imagemagick \
         libx11-xcb1 libxcursor1 libxi6 libxkbcommon-x11-0 libfontconfig1; do
    dpkg -s "$p" >/dev/null 2>&1 || need+=("$p")
done
if [ ${#need[@]} -gt 0 ]; then
    export DEBIAN_FRONTEND=noninteractive
    apt-get update -qq
    apt-get install -y -qq --no-install-recommends "${need[@]}" >/dev/null
fi

cargo build --release
mkdir -p docs
display=:97
Xvfb "$display" -screen 0 1280x800x24 -nolisten tcp &
xvfb=$!
trap 'kill "$app" "$xvfb" 2>/dev/null || true' EXIT
sleep 2
# A fresh persistence folder, so the app opens on its default design.
export XDG_DATA_HOME="$(mktemp -d)"
DISPLAY="$display" "${CARGO_TARGET_DIR:-target}/release/ringwing" &
app=$!
sleep 8
import -display "$display" -window root docs/screenshot.png
echo "wrote docs/screenshot.png"
