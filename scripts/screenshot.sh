#!/usr/bin/env bash
# Takes docs/screenshot.png: the native app on Design 3 in a real window under
# Xvfb (software rendering through Mesa); then opens the Sensitivity and
# Design-space map sections with xdotool and takes docs/studies.png, then
# the Tolerances section for docs/tolerance.png. Installs
# Xvfb, Mesa, ImageMagick and xdotool when missing. Run from anywhere: bash scripts/screenshot.sh
set -euo pipefail
cd "$(dirname "$0")/.."

need=()
for p in xvfb xauth mesa-vulkan-drivers libvulkan1 libgl1-mesa-dri libegl1 libegl-mesa0 imagemagick \
         libx11-xcb1 libxcursor1 libxi6 libxkbcommon-x11-0 libfontconfig1 xdotool; do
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
# The section headers' places in the 1280 x 800 window on Design 3: the map's
# first (opening the sensitivity above it would move it), then the
# sensitivity's; both solve across frames.
DISPLAY="$display" xdotool mousemove 80 238 click 1
sleep 1
DISPLAY="$display" xdotool mousemove 60 215 click 1
DISPLAY="$display" xdotool mousemove 640 790
sleep 100
import -display "$display" -window root docs/studies.png
echo "wrote docs/studies.png"
# The Tolerances section, under the folded Sensitivity and Design-space map
# headers of a fresh start: its 200 samples solve across frames.
kill "$app"
wait "$app" 2>/dev/null || true
export XDG_DATA_HOME="$(mktemp -d)"
DISPLAY="$display" "${CARGO_TARGET_DIR:-target}/release/ringwing" &
app=$!
sleep 8
DISPLAY="$display" xdotool mousemove 60 261 click 1
DISPLAY="$display" xdotool mousemove 640 790
sleep 40
import -display "$display" -window root docs/tolerance.png
echo "wrote docs/tolerance.png"
