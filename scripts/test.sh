#!/usr/bin/env bash
# Every check and test of ringwing: formatting, lints (warnings denied) and the
# test suite, all in the release profile so dependencies compile once.
# Installs what the UI tests need to render headless (Mesa's lavapipe Vulkan
# driver) and the wasm32 target for the browser build's lint when they are
# missing; needs the Rust toolchain (rustup) with rustfmt and clippy.
set -euo pipefail
cd "$(dirname "$0")/.."

if ! dpkg -s mesa-vulkan-drivers libvulkan1 >/dev/null 2>&1; then
    echo "== installing Mesa's software Vulkan driver for the headless UI tests"
    export DEBIAN_FRONTEND=noninteractive
    apt-get update -qq
    apt-get install -y -qq --no-install-recommends mesa-vulkan-drivers libvulkan1 >/dev/null
fi

# wgpu's Wayland probe wants a runtime directory; headless machines have none.
if [ -z "${XDG_RUNTIME_DIR:-}" ] || [ ! -d "${XDG_RUNTIME_DIR}" ]; then
    XDG_RUNTIME_DIR="$(mktemp -d)"
    chmod 700 "$XDG_RUNTIME_DIR"
    export XDG_RUNTIME_DIR
fi

echo "== cargo fmt --check"
cargo fmt --check
echo "== cargo clippy --all-targets --release -- -D warnings"
cargo clippy --all-targets --release -- -D warnings
echo "== cargo clippy --no-default-features --lib --release -- -D warnings (the headless core)"
cargo clippy --no-default-features --lib --release -- -D warnings
echo "== cargo clippy --release --target wasm32-unknown-unknown -- -D warnings (the browser build compiles)"
if ! rustup target list --installed | grep -qx wasm32-unknown-unknown; then
    rustup target add wasm32-unknown-unknown
fi
cargo clippy --release --target wasm32-unknown-unknown -- -D warnings
echo "== cargo test --release"
cargo test --release
