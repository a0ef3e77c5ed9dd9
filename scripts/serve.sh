#!/usr/bin/env bash
# Sets up what is missing, builds, and serves the calculator on localhost.
#   scripts/serve.sh [--port 8080]
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
exec node scripts/serve.mjs "$@"
