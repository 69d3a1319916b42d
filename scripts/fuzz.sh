#!/usr/bin/env bash
# Builds the libFuzzer targets (fuzz/) with clang in build-fuzz and runs each on a scratch copy of
# its seed corpus and regression inputs, so the committed corpus never grows. Prints the
# executions per target; exits non-zero when any target finds a crash, a leak, a timeout or an
# out-of-memory input, whose file is kept under <build>/artifacts/<target>/.
#
#   scripts/fuzz.sh [--build-dir DIR] [--seed SEED] [SECONDS_PER_TARGET]   time budget (20 s)
#   scripts/fuzz.sh [--build-dir DIR] [--seed SEED] --runs [N]             fixed number of inputs
#
# The time budget is for campaigns: each target runs for that long, and how many inputs that is
# depends on the machine (the seed is libFuzzer's own unless given). With --runs, each target runs
# exactly N inputs (by default its own count, below: about 10 s of one core each in test.sh's
# sanitizer build) from a fixed seed (default 1): the same inputs on every machine, so that the
# verdict is the same everywhere. This is what scripts/test.sh runs. Besides the executions, each
# target prints the coverage it reached, which with --runs is the same on every run too.
#
# With --build-dir, the targets already built in DIR (a clang build configured with
# -DPLANEMESH_BUILD_FUZZ=ON, such as test.sh's sanitizer build) are run as they are.
set -euo pipefail
cd "$(dirname "$0")/.."
usage() {
  echo "usage: scripts/fuzz.sh [--build-dir DIR] [--seed SEED] [SECONDS_PER_TARGET]" >&2
  echo "       scripts/fuzz.sh [--build-dir DIR] [--seed SEED] --runs [N]" >&2
  exit 2
}
is_count() { [[ ${1:-} =~ ^[1-9][0-9]*$ ]]; }
build=""
seconds=20
runs=""
seed=""
mode="time"
while [ $# -gt 0 ]; do
  case $1 in
    --build-dir)
      [ $# -ge 2 ] || usage
      build=$2
      shift 2
      ;;
    --runs)
      mode=count
      shift
      if is_count "${1:-}"; then
        runs=$1
        shift
      fi
      ;;
    --seed)
      is_count "${2:-}" || usage
      seed=$2
      shift 2
      ;;
    *)
      is_count "$1" || usage
      seconds=$1
      shift
      ;;
  esac
done
jobs=$(nproc)

if [ -z "$build" ]; then
  if ! command -v clang++ >/dev/null; then
    echo "fuzz.sh needs clang++ and libFuzzer (Debian: clang, libclang-rt-dev)" >&2
    exit 2
  fi
  build="build-fuzz"
  # Release optimisation with the assertions kept: they are checks the fuzzer should trip. No
  # -Werror: clang warns about things gcc does not, and the gcc builds of test.sh gate warnings.
  cmake -S . -B "$build" -G Ninja -DCMAKE_CXX_COMPILER=clang++ \
    -DCMAKE_BUILD_TYPE=RelWithDebInfo "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O2 -g" \
    -DPLANEMESH_BUILD_FUZZ=ON -DPLANEMESH_BUILD_TESTS=OFF -DPLANEMESH_BUILD_CLI=OFF \
    -DPLANEMESH_BUILD_BENCH=OFF -DPLANEMESH_WERROR=OFF -DPLANEMESH_SANITIZE=OFF >/dev/null
  cmake --build "$build" -j "$jobs"
fi

# target, the longest input worth mutating (text files of a few dozen lines, and for the pipeline
# about what its decoder reads for the largest domain), and the inputs of a --runs without N.
targets=(node:4096:100000 poly:4096:110000 ele_edge:2048:170000 domain_json:4096:90000
  geo:4096:85000 msh:4096:170000 pipeline:512:4000)

if [ ! -d "$build/fuzz" ]; then
  echo "fuzz.sh: no fuzz targets in $build/fuzz (a build with -DPLANEMESH_BUILD_FUZZ=ON)" >&2
  exit 2
fi
build_dir=$(cd "$build" && pwd)
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
artifacts=$build/artifacts
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}

# How libFuzzer runs, besides its corpus, for each mode.
#
# Time budget: as many inputs as fit, from a seed libFuzzer draws; the per-input timeout is short,
# since every input should take milliseconds.
#
# Count: libFuzzer's choice of inputs depends only on its seed, the order of its seed inputs and
# the coverage each input reaches, so -runs and -seed fix it, given that the coverage does not
# depend on addresses (fuzz/CMakeLists.txt, PLANEMESH_FUZZ_REPRODUCIBLE) and nothing else depends
# on time or on the file system:
# - no -max_total_time, which would end a slower machine's run after fewer inputs;
# - -reload=0: libFuzzer otherwise rereads its corpus folder every second and runs what it finds
#   there that its corpus lacks (such as seeds that added no coverage), a number of extra inputs
#   that depends on how many seconds have passed;
# - the seeds are named in a sorted list (-seed_inputs) and the corpus folder starts empty: files
#   read from a folder come in the file system's order, which libFuzzer keeps among inputs of the
#   same size, and which differs between file systems (ext4 hashes names with a per-disk seed);
# - the arguments have the same length everywhere (see run_target);
# - one process per target, no -jobs, -workers or -fork, which share findings as they come;
# - -len_control, the growth of the mutated length, counts inputs, not seconds: the default stays.
# The only time left is the per-input timeout, a safety net against a hang: generous, so that a
# slow but finite input passes on a slower or busier machine as it does here. (No input of the
# default counts takes a second in the sanitizer build.) The memory limit is one too, far above
# the few hundred megabytes a run reaches.
if [ "$mode" = count ]; then
  timeout=60
  seed=${seed:-1}
else
  timeout=10
fi

run_target() {
  local name=$1 max_len=$2 count=$3
  local dir=$scratch/$name
  mkdir -p "$dir/seeds/corpus" "$dir/seeds/regressions" "$dir/grown" "$dir/artifacts"
  cp fuzz/corpus/"$name"/* "$dir/seeds/corpus/"
  # Regression inputs are seeds too, so that a fixed bug stays fixed.
  if [ -d fuzz/regressions/"$name" ]; then
    cp fuzz/regressions/"$name"/* "$dir/seeds/regressions/"
  fi
  # -seed_inputs takes a comma-separated list: no file name may hold a comma.
  if find "$dir/seeds" -name '*,*' | grep -q .; then
    echo "fuzz.sh: a seed or regression file of $name has a comma in its name" >"$dir.log"
    echo 2 >"$dir.rc"
    echo 0 >"$dir.seconds"
    return
  fi
  (cd "$dir" && find seeds -type f | LC_ALL=C sort | paste -sd, - >seeds.txt)
  local mode_flags=(-max_total_time="$seconds")
  if [ "$mode" = count ]; then
    # -report_slow_units above the timeout: no slow-unit file written partway, whose name would
    # go through the instrumented string code at a time that depends on the machine.
    mode_flags=(-runs="$count" -reload=0 -report_slow_units=$((timeout + 1)))
  fi
  if [ -n "$seed" ]; then mode_flags+=(-seed="$seed"); fi
  local rc=0 began=$SECONDS
  # libFuzzer keeps the operands of the integer comparisons made in instrumented code to write
  # into inputs, and some of its own string handling runs the library's instrumented copies of
  # the std::string code, comparing the lengths of its arguments and paths. So it runs in the
  # scratch folder, named fuzz_<target>, with relative paths: arguments of the same length on
  # every machine, wherever the checkout, the build or the temporary folder is.
  (cd "$dir" && exec -a "fuzz_$name" "$build_dir/fuzz/fuzz_$name" "${mode_flags[@]}" \
    -timeout="$timeout" -max_len="$max_len" -rss_limit_mb=2048 -print_final_stats=1 \
    -artifact_prefix=artifacts/ -seed_inputs=@seeds.txt grown) >"$dir.log" 2>&1 || rc=$?
  echo "$rc" >"$dir.rc"
  echo "$((SECONDS - began))" >"$dir.seconds"
  mkdir -p "$artifacts/$name"
  find "$dir/artifacts" -type f -exec cp {} "$artifacts/$name/" \;
}

start=$SECONDS
# As many targets at once as there are cores.
for entry in "${targets[@]}"; do
  IFS=: read -r name max_len count <<<"$entry"
  while [ "$(jobs -rp | wc -l)" -ge "$jobs" ]; do wait -n || true; done
  run_target "$name" "$max_len" "${runs:-$count}" &
done
wait

if [ "$mode" = count ]; then
  echo "fuzz: fixed inputs from seed $seed, per-input timeout ${timeout} s"
else
  echo "fuzz: ${seconds} s per target, per-input timeout ${timeout} s"
fi
status=0
for entry in "${targets[@]}"; do
  name=${entry%%:*}
  log=$scratch/$name.log
  result=ok
  [ "$(cat "$scratch/$name.rc")" = 0 ] || result=FAILED
  executions=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -n 1)
  # Coverage at the end of the run: with --runs, the same on every run, like the executions.
  done_line=$(grep -E '^#[0-9]+[[:space:]]+DONE ' "$log" | tail -n 1 || true)
  cov=$(sed -n 's/.* cov: \([0-9]*\).*/\1/p' <<<"$done_line")
  ft=$(sed -n 's/.* ft: \([0-9]*\).*/\1/p' <<<"$done_line")
  corp=$(sed -n 's/.* corp: \([0-9]*\).*/\1/p' <<<"$done_line")
  printf '%-12s %8s executions  cov %5s  ft %6s  corpus %4s  %4s s  %s\n' "$name" \
    "${executions:-?}" "${cov:-?}" "${ft:-?}" "${corp:-?}" "$(cat "$scratch/$name.seconds")" \
    "$result"
  if [ "$result" != ok ]; then
    status=1
    grep -E 'ERROR|SUMMARY|Test unit written|#[0-9]+ 0x|fuzz.sh:' "$log" | head -n 40 >&2
    for kept in "$scratch/$name/artifacts"/*; do
      [ -e "$kept" ] && echo "kept: $artifacts/$name/$(basename "$kept")" >&2
    done
  fi
done
echo "fuzz: $((SECONDS - start)) s"
exit "$status"
