#!/usr/bin/env bash
# What CI does, runnable locally: format, lint with warnings as errors, tests.
set -euo pipefail
cd "$(dirname "$0")/.."
cargo fmt --all --check
cargo clippy --workspace --all-targets --locked -- -D warnings
cargo test --workspace --locked
