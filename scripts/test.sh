#!/usr/bin/env bash
# Runs every test: native (cargo test), the core as wasm in headless Chromium
# (wasm-bindgen-test), the page in headless Chromium (playwright-core), and
# the Python package and its Spark job (pytest, Spark in local mode).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
export PATH="${CARGO_HOME:-$HOME/.cargo}/bin:$HOME/.cargo/bin:$PWD/node_modules/.bin:$PATH"

# Each suite's wall time, printed when the next starts and at the end.
STEP_PREFIX='=='
# shellcheck source=scripts/steps.sh
source scripts/steps.sh

step "native tests (cargo test)"
# Profile "ci" (Cargo.toml): release optimisation without LTO. It also builds
# target/ci/texroll, the native CLI the page tests compare against.
cargo test --profile ci
export TEXROLL_BIN="$PWD/target/ci/texroll"

step "the core as WebAssembly in headless Chromium"
# Profile "ci" here too: the rolling-resistance run is too slow unoptimised
# for the runner's default 20 s per test.
WASM_BINDGEN_TEST_TIMEOUT=300 CHROMEDRIVER=$(command -v chromedriver) \
  wasm-pack test --headless --chrome -- --test wasm --profile ci

step "the page in headless Chromium"
node --test tests/page/

step "the Python package and the Spark job (pytest)"
# Built from this checkout with `pip install .` (maturin, profile ci, into
# this checkout's target/, so the dependencies cargo test compiled are not
# compiled again). With --no-build-isolation pip's build backend calls
# `maturin` by name: the environment's bin goes first on PATH, as
# `source .venv/bin/activate` would put it.
export PATH="$PWD/.venv/bin:$PATH"
pip install -q --disable-pip-version-check --no-build-isolation .
python -m pytest -q -p no:cacheprovider python/tests
step ""
