#!/usr/bin/env bash
# The README's commands in either order: a build folder configured while pybind11 was missing (as
# scripts/reproduce configures build/ on a fresh machine before scripts/test installs pybind11), or by an
# older checkout that cached AUTOTELIC_PYTHON=OFF, gains the Python module at the next scripts/configure
# (which scripts/build and so scripts/test run) once pybind11 is there. Configures only: the module's target
# is what the build would make. Usage: configure_python_test.sh SOURCE_DIR
set -euo pipefail
src=$1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
has_module() { cmake --build "$1" --target help | grep 'autotelic_python' >/dev/null; }
quick=(-DAUTOTELIC_TESTS=OFF -DAUTOTELIC_BENCH=OFF)

# pybind11 must be there for the second half; scripts/deps installs it.
[ -d /usr/lib/cmake/pybind11 ] || [ -d /usr/share/cmake/pybind11 ] ||
  fail "pybind11's CMake files are not installed (scripts/deps installs pybind11-dev)"

# 1. pybind11 hidden, as scripts/reproduce configures build/ on a fresh machine.
cmake -S "$src" -B "$tmp/fresh" "${quick[@]}" -DCMAKE_DISABLE_FIND_PACKAGE_pybind11=ON >/dev/null
! has_module "$tmp/fresh" || fail "the module was configured with pybind11 hidden"
grep -q '^AUTOTELIC_PYTHON:STRING=AUTO$' "$tmp/fresh/CMakeCache.txt" || fail "AUTOTELIC_PYTHON is not AUTO"
# pybind11 installed since (scripts/deps of scripts/test): the next configure of scripts/build finds it.
(cd "$src" && scripts/configure "$tmp/fresh" "${quick[@]}" -DCMAKE_DISABLE_FIND_PACKAGE_pybind11=OFF)
has_module "$tmp/fresh" || fail "scripts/configure did not bring the module once pybind11 was there"

# 2. A folder whose cache holds the BOOL OFF that the AUTOTELIC_PYTHON option of older checkouts cached.
cmake -S "$src" -B "$tmp/old" "${quick[@]}" -DAUTOTELIC_PYTHON:BOOL=OFF >/dev/null
! has_module "$tmp/old" || fail "AUTOTELIC_PYTHON=OFF configured the module"
(cd "$src" && scripts/configure "$tmp/old" "${quick[@]}")
has_module "$tmp/old" || fail "scripts/configure did not bring the module to a folder that cached OFF"

# 3. ON without pybind11 is refused at configure, naming what to install.
if out=$(cmake -S "$src" -B "$tmp/on" "${quick[@]}" -DAUTOTELIC_PYTHON=ON \
  -DCMAKE_DISABLE_FIND_PACKAGE_pybind11=ON 2>&1); then
  fail "AUTOTELIC_PYTHON=ON without pybind11 configured"
fi
grep -q "AUTOTELIC_PYTHON=ON needs pybind11" <<<"$out" || fail "no message naming pybind11: $out"
echo "configure_python: ok"
