#!/usr/bin/env bash
# Sets up what is missing, builds the static site (scripts/build-site.sh) into
# target/site, and serves it on localhost.
#   scripts/serve.sh [--port 8080]
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
# Serve the deployable site, not the repository: what works here works on
# any static server.
bash scripts/build-site.sh target/site
exec node scripts/serve.mjs --root target/site "$@"
