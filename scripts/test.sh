#!/usr/bin/env bash
# Every check and test of ringwing: formatting, lints (warnings denied) and the
# test suite, all in the release profile so dependencies compile once.
# Needs only the Rust toolchain with rustfmt and clippy.
set -euo pipefail
cd "$(dirname "$0")/.."

echo "== cargo fmt --check"
cargo fmt --check
echo "== cargo clippy --all-targets --release -- -D warnings"
cargo clippy --all-targets --release -- -D warnings
echo "== cargo test --release"
cargo test --release
