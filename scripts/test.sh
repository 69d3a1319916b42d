#!/usr/bin/env bash
# Builds planemesh with its tests and runs the whole suite twice: in a gcc Release build, and in
# a clang build with AddressSanitizer and UndefinedBehaviorSanitizer that also builds the
# libFuzzer targets; each of these then runs a fixed number of inputs from its seed corpus.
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
# Python checker, the criterion matrix on two domains is long, and so are the million-node
# boundaries and the renumbering of the whole corpus; the Release run checks them, the sanitizers
# see the rest (the unit tests run every criterion and the same code on smaller inputs).
# The library of this build carries libFuzzer's coverage instrumentation as well, so that the fuzz
# targets need no library build of their own.
run_suite build-sanitize "-E ((gmsh_wing_flap|nlr7301_flap|naca0012_blunt_te|gmsh_naca12_spline|gmsh_machine)_angle30|_criterion_|BoundaryOfAMillionVertices|AMillionBoundaryNodes|RenumberCorpus)" \
  -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo -DPLANEMESH_BUILD_TESTS=ON \
  -DPLANEMESH_SANITIZE=ON -DPLANEMESH_BUILD_FUZZ=ON -DPLANEMESH_WERROR=ON
# A short run of every fuzz target on a scratch copy of its seeds and regression inputs: a fixed
# number of inputs from a fixed seed (about 10 s of one core per target), the same inputs on every
# machine, so that the verdict does not depend on the machine's speed. A finding fails the suite,
# its input kept under build-sanitize/artifacts/. Long campaigns: scripts/fuzz.sh SECONDS.
bash scripts/fuzz.sh --build-dir build-sanitize --runs
