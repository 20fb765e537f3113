#!/usr/bin/env bash
# Every test, Rust and Python: `cargo test --workspace`, then the Python package built into a
# virtual environment and its pytest suite (crates/python/tests), and the exported FMU under
# FMPy (crates/fmu/tests/python).
#
# Needs the Rust toolchain and Python >= 3.9 with pip and venv; the Python packages come from
# PyPI (maturin, pytest, numpy, pandas, dask[distributed], matplotlib, fmpy, gymnasium). The environment is kept
# in target/test-venv (KANGAROO_VENV to put it elsewhere) and reused on the next run. The
# extension is built in the dev profile into the workspace's target directory, so that it
# shares the dependencies `cargo test` has just built.
#
#   scripts/test-all.sh                 # every test (about 10-17 minutes on 2 cores, cold)
#   scripts/test-all.sh --rust-only     # cargo test --workspace alone
#   scripts/test-all.sh --python-only   # the Python package and FMU tests alone (builds what they need)
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD

rust=1
python_tests=1
for arg in "$@"; do
    case "$arg" in
        --rust-only) python_tests=0 ;;
        --python-only) rust=0 ;;
        -h | --help) sed -n '2,14p' "$0"; exit 0 ;;
        *) echo "test-all: unknown option '$arg' (--rust-only, --python-only)" >&2; exit 2 ;;
    esac
done

python=${PYTHON:-python3}
venv=${KANGAROO_VENV:-$root/target/test-venv}
# The Python packages are fetched and installed while the Rust tests build and run: the
# download is network-bound and the two cores are cargo's.
if [[ $python_tests == 1 ]]; then
    mkdir -p "$root/target"
    pip_log="$root/target/test-venv-install.log"
    (
        if [[ ! -x "$venv/bin/python" ]]; then
            "$python" -m venv "$venv"
        fi
        "$venv/bin/python" -m pip install --quiet --disable-pip-version-check \
            "maturin>=1.9,<2" pytest numpy pandas "dask[distributed]" matplotlib "fmpy>=0.3.20" "gymnasium>=1.0"
    ) >"$pip_log" 2>&1 &
    pip_pid=$!
    # An interrupted or failed run does not leave the installation running behind it.
    trap 'kill "$pip_pid" 2>/dev/null || true' EXIT
fi

if [[ $rust == 1 ]]; then
    cargo test --workspace --locked
fi
# The FMU tests export with the CLI, which packs the shared library built beside it. Built
# for the whole workspace with --tests, so with the features that `cargo test --workspace`
# just used: no dependency is compiled again (a build of the two packages alone unifies
# fewer features and compiled 21 crates again, serde's dependants among them, ≈ 5 minutes).
cargo build --locked --workspace --tests
echo "test-all: Rust tests done at ${SECONDS} s" >&2
if [[ $python_tests == 0 ]]; then
    exit 0
fi

if ! wait "$pip_pid"; then
    cat "$pip_log" >&2
    echo "test-all: installing the Python packages into $venv failed (log above)" >&2
    exit 1
fi
trap - EXIT
# --no-build-isolation: build with the maturin just installed instead of fetching it again
# (its build hook runs `maturin` from PATH).
export PATH="$venv/bin:$PATH"
CARGO_TARGET_DIR="$root/target" MATURIN_PEP517_ARGS="--profile dev" \
    "$venv/bin/python" -m pip install --quiet --disable-pip-version-check --no-build-isolation \
    --force-reinstall --no-deps ./crates/python
echo "test-all: Python environment and package ready at ${SECONDS} s" >&2
KANGAROO_BIN="$root/target/debug/kangaroo" "$venv/bin/python" -m pytest -q -p no:cacheprovider crates/python/tests \
    crates/fmu/tests/python
