#!/usr/bin/env bash
# Installs what is missing, builds Release into build/, and runs every test.
set -euo pipefail
repo="$(cd "$(dirname "$0")/.." && pwd)"
bash "$repo/scripts/setup.sh"
cd "$repo/build"
ctest --output-on-failure -j"$(nproc)" "$@"
