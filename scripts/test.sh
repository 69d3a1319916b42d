#!/usr/bin/env bash
# Builds planemesh with its tests and runs the whole suite twice: in a Release build, and in a
# build with AddressSanitizer and UndefinedBehaviorSanitizer.
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=$(nproc)
bash scripts/install-deps.sh

# run_suite DIR "CTEST ARGS" CMAKE ARGS...
run_suite() {
  local dir=$1
  local ctest_args=$2
  shift 2
  cmake -S . -B "$dir" -G Ninja "$@" >/dev/null
  cmake --build "$dir" -j "$jobs"
  # shellcheck disable=SC2086
  ctest --test-dir "$dir" --output-on-failure -j "$jobs" $ctest_args
}

run_suite build "" -DCMAKE_BUILD_TYPE=Release -DPLANEMESH_BUILD_TESTS=ON -DPLANEMESH_WERROR=ON
# The quality meshes of the five largest corpus domains (200k-800k triangles) take minutes in the
# Python checker, and the criterion matrix on two domains is long; the Release run checks them,
# the sanitizers see the rest (the unit tests run every criterion under them).
run_suite build-sanitize "-E ((gmsh_wing_flap|nlr7301_flap|naca0012_blunt_te|gmsh_naca12_spline|gmsh_machine)_angle30|_criterion_)" \
  -DCMAKE_BUILD_TYPE=RelWithDebInfo -DPLANEMESH_BUILD_TESTS=ON -DPLANEMESH_SANITIZE=ON \
  -DPLANEMESH_WERROR=ON
