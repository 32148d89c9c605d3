#!/usr/bin/env bash
# Runs the Python binding's tests against target/release/libshellgrid.so (built first if missing;
# $CARGO_TARGET_DIR and $SHELLGRID_LIB are honoured).
# Installs pytest and numpy with pip when they are not importable (and tries pymoo, optional). Exits non-zero on any failure.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
repo="$(cd "$here/../.." && pwd)"
python="${PYTHON:-python3}"

target="${CARGO_TARGET_DIR:-$repo/target}"
if [ ! -f "$target/release/libshellgrid.so" ] && [ -z "${SHELLGRID_LIB:-}" ]; then
    echo "bindings/python: $target/release/libshellgrid.so is missing, running cargo build --release" >&2
    (cd "$repo" && cargo build --release --lib)
fi
if ! "$python" -c "import pytest, numpy" 2>/dev/null; then
    "$python" -m pip install --quiet --disable-pip-version-check pytest numpy
fi
# pymoo is optional (tests/test_problem.py::test_pymoo_adapter skips without it): one bounded attempt.
if ! "$python" -c "import pymoo" 2>/dev/null; then
    timeout 120 "$python" -m pip install --quiet --disable-pip-version-check pymoo \
        || echo "bindings/python: pymoo did not install; the pymoo adapter test will be skipped" >&2
fi
if ! command -v cc >/dev/null 2>&1 && [ -z "${CC:-}" ]; then
    apt-get update -qq >/dev/null && apt-get install -y -qq gcc >/dev/null
fi
cd "$here"
exec "$python" -m pytest -q -rs -p no:cacheprovider tests "$@"
