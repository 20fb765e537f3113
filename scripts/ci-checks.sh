#!/usr/bin/env bash
# What CI does, runnable locally: the same script CI runs.
set -euo pipefail
exec "$(dirname "$0")/../.ci/run"
