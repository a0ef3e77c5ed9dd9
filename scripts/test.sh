#!/usr/bin/env bash
# Runs every test: native (cargo test), the core as wasm in headless Chromium
# (wasm-bindgen-test), and the page in headless Chromium (playwright-core).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
export PATH="$HOME/.cargo/bin:$PWD/node_modules/.bin:$PATH"

echo "== native tests (cargo test)"
# Profile "ci" (Cargo.toml): release optimisation without LTO. It also builds
# target/ci/texroll, the native CLI the page tests compare against.
cargo test --profile ci
export TEXROLL_BIN="$PWD/target/ci/texroll"

echo "== the core as WebAssembly in headless Chromium"
CHROMEDRIVER=$(command -v chromedriver) wasm-pack test --headless --chrome -- --test wasm

echo "== the page in headless Chromium"
node --test tests/page/
