#!/usr/bin/env bash
# The small-angle benchmark: several hundred random star-shaped polygons with many small input
# angles and a circular hole (bench/star_polygons.hpp, written by make_star_polygons), a new
# seed each run, meshed by `planemesh mesh --min-angle 30` and checked by the independent mesh
# checker (../shared/tools/meshcheck.py --min-angle 30): counts of failures by kind, times and
# triangle counts. Where a `triangle` executable is on the PATH, Triangle's `-pq30` meshes and
# is checked the same way, and the two are compared polygon by polygon.
#
#   bench/run_small_angles.sh [COUNT]      COUNT polygons, default 300 (about 20 minutes with
#                                          Triangle on a shared 2-core machine, the checker
#                                          taking most of it)
#
# Environment: SEED (the first polygon's seed; default: drawn at random and printed, so that a
# run can be repeated), BUILD (build folder, default build-bench), OUT (folder for polygons,
# meshes and reports, default out/bench-small-angles, which git ignores), TIME_LIMIT (seconds
# per planemesh run, default 60; Triangle gets the same through `timeout`), CHECKER (default
# ../shared/tools/meshcheck.py beside the checkout), PLANEMESH_OPTIONS (more options for
# `planemesh mesh`, e.g. --no-size-field, which refines by angles only, as Triangle's -q does).
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${BUILD:-$root/build-bench}
out=${OUT:-$root/out/bench-small-angles}
count=${1:-300}
time_limit=${TIME_LIMIT:-60}
read -r -a extra <<<"${PLANEMESH_OPTIONS:-}"
checker=${CHECKER:-$root/../shared/tools/meshcheck.py}
seed=${SEED:-$(( $(od -An -N4 -tu4 /dev/urandom | tr -d ' ') % 1000000000 + 1 ))}

for tool in cmake ninja python3 /usr/bin/time timeout; do
  command -v "$tool" >/dev/null || { echo "run_small_angles.sh: $tool is needed" >&2; exit 1; }
done
[[ -f $checker ]] || { echo "run_small_angles.sh: no checker at $checker" >&2; exit 1; }

echo "building in $build" >&2
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DPLANEMESH_BUILD_BENCH=ON \
  -DPLANEMESH_BUILD_TESTS=OFF >&2
cmake --build "$build" -j2 --target planemesh_cli make_star_polygons >&2
planemesh=$build/cli/planemesh
triangle=$(command -v triangle || true)

rm -rf "$out"
mkdir -p "$out"
echo "seed $seed: polygons $seed to $((seed + count - 1)) in $out" >&2
echo "planemesh mesh --min-angle 30 ${extra[*]}" >&2
"$build/bench/make_star_polygons" --stats "$seed" "$count" "$out" >"$out/polygons.txt"

# One line per polygon and mesher: seed, mesher, exit status, user + system seconds, peak
# resident set (KiB), triangles, then the checker's verdict (exit status, e1 failures, triangles
# below the bound, names of the other failing checks).
results=$out/results.tsv
: >"$results"
check() {  # check NAME MESH.ele POLY -> "status e1 below others"
  local json
  json=$(python3 "$checker" --json --min-angle 30 --poly "$3" "$2" 2>/dev/null) || true
  python3 - "$json" <<'EOF'
import json, sys
try:
    d = json.loads(sys.argv[1])
except ValueError:
    print("2\t-\t-\tunreadable")
    sys.exit()
checks = d.get("checks", {})
e1 = checks.get("e1_min_angle", {})
others = [k for k, v in checks.items() if not v.get("pass", True) and k != "e1_min_angle"]
print("%s\t%s\t%s\t%s" % (d.get("exit_code", 1), e1.get("count", "-"), e1.get("below_bound", "-"),
                          ",".join(others) or "-"))
EOF
}
n=0
while read -r s _; do
  poly=$out/star-$s.poly
  n=$((n + 1))
  printf '\r%d/%d' "$n" "$count" >&2
  # planemesh
  base=$out/star-$s.pm
  status=0
  /usr/bin/time -f '%U %S %M' -o "$base.time" "$planemesh" mesh --quiet "$poly" -o "$base.ele" \
    -o "$base.node" --min-angle 30 --time-limit "$time_limit" "${extra[@]}" 2>"$base.err" \
    || status=$?
  read -r user sys rss <"$base.time" || true
  if [[ $status == 0 ]]; then
    tris=$(head -1 "$base.ele" | awk '{print $1}')
    verdict=$(check planemesh "$base.ele" "$poly")
  else
    tris=-; verdict=$(printf '%s\t-\t-\t%s' "-" "exit-$status")
  fi
  printf '%s\tplanemesh\t%s\t%s\t%s\t%s\t%s\n' "$s" "$status" \
    "$(awk -v u="${user:-0}" -v s="${sys:-0}" 'BEGIN{printf "%.3f", u + s}')" "${rss:--}" "$tris" \
    "$verdict" >>"$results"
  # Triangle
  if [[ -n $triangle ]]; then
    cp "$poly" "$out/star-$s.tr.poly"
    status=0
    /usr/bin/time -f '%U %S %M' -o "$out/star-$s.tr.time" timeout "$time_limit" "$triangle" -pq30Q \
      "$out/star-$s.tr.poly" >/dev/null 2>&1 || status=$?
    read -r user sys rss <"$out/star-$s.tr.time" || true
    if [[ $status == 0 ]]; then
      tris=$(head -1 "$out/star-$s.tr.1.ele" | awk '{print $1}')
      verdict=$(check triangle "$out/star-$s.tr.1.ele" "$poly")
    else
      tris=-; verdict=$(printf '%s\t-\t-\t%s' "-" "exit-$status")
    fi
    printf '%s\ttriangle\t%s\t%s\t%s\t%s\t%s\n' "$s" "$status" \
      "$(awk -v u="${user:-0}" -v s="${sys:-0}" 'BEGIN{printf "%.3f", u + s}')" "${rss:--}" \
      "$tris" "$verdict" >>"$results"
  fi
done <"$out/polygons.txt"
echo >&2

python3 - "$results" "$out/polygons.txt" "$seed" "$count" "${extra[*]}" <<'EOF'
import statistics, sys
results, polygons, seed, count = sys.argv[1], sys.argv[2], sys.argv[3], int(sys.argv[4])
options = sys.argv[5]
angles = [line.split() for line in open(polygons)]
below30 = [int(a[3]) for a in angles]
below5 = [int(a[5]) for a in angles]
print("small-angle benchmark, seed %s: %d star polygons (seeds %s to %d)" %
      (seed, count, seed, int(seed) + count - 1))
print("planemesh mesh --min-angle 30 %s; triangle -pq30; checker --min-angle 30" % options)
print("outer vertices %d to %d; angles below 30 degrees per polygon %d to %d (median %d), "
      "below 5 degrees %d to %d" % (min(int(a[1]) for a in angles), max(int(a[1]) for a in angles),
      min(below30), max(below30), statistics.median(below30), min(below5), max(below5)))
rows = {}
for line in open(results):
    f = line.rstrip("\n").split("\t")
    rows.setdefault(f[1], {})[f[0]] = f
print()
print("%-10s %6s %6s %6s %6s %6s %9s %9s %9s %11s %11s" % (
    "mesher", "runs", "ok", "e1", "other", "error", "s median", "s total", "s max",
    "tris median", "KiB median"))
for mesher, by_seed in rows.items():
    rs = list(by_seed.values())
    ok = [r for r in rs if r[2] == "0" and r[6] == "0"]
    e1 = [r for r in rs if r[2] == "0" and r[7] not in ("-", "0")]
    other = [r for r in rs if r[2] == "0" and r[9] != "-"]
    err = [r for r in rs if r[2] != "0"]
    secs = [float(r[3]) for r in rs]
    tris = [int(r[5]) for r in rs if r[5] != "-"]
    rss = [int(r[4]) for r in rs if r[4] not in ("-", "")]
    print("%-10s %6d %6d %6d %6d %6d %9.3f %9.1f %9.3f %11s %11s" % (
        mesher, len(rs), len(ok), len(e1), len(other), len(err), statistics.median(secs),
        sum(secs), max(secs), int(statistics.median(tris)) if tris else "-",
        int(statistics.median(rss)) if rss else "-"))
    if e1:
        print("  %s: e1_min_angle fails on %d polygons, %d triangles in all; seeds %s" % (
            mesher, len(e1), sum(int(r[7]) for r in e1), " ".join(r[0] for r in e1[:40])))
    if other:
        print("  %s: other checks fail: %s" % (mesher, "; ".join("%s %s" % (r[0], r[9]) for r in other[:20])))
    if err:
        print("  %s: no mesh: %s" % (mesher, "; ".join("%s exit %s" % (r[0], r[2]) for r in err[:20])))
if "planemesh" in rows and "triangle" in rows:
    pm, tr = rows["planemesh"], rows["triangle"]
    common = [s for s in pm if s in tr and pm[s][5] != "-" and tr[s][5] != "-"]
    pm_only = [s for s in pm if s in tr and pm[s][6] != "0" and tr[s][6] == "0"]
    tr_only = [s for s in pm if s in tr and tr[s][6] != "0" and pm[s][6] == "0"]
    print()
    print("planemesh fails the checker where Triangle passes: %d polygons %s" % (
        len(pm_only), " ".join(pm_only[:40])))
    print("Triangle fails the checker where planemesh passes: %d polygons %s" % (
        len(tr_only), " ".join(tr_only[:40])))
    if common:
        ratios = [int(pm[s][5]) / int(tr[s][5]) for s in common]
        print("triangles planemesh / Triangle: median %.2f (%.2f to %.2f)" % (
              statistics.median(ratios), min(ratios), max(ratios)))
        # GNU time counts in hundredths of a second: compare sums, and per triangle.
        pm_s = sum(float(pm[s][3]) for s in common)
        tr_s = sum(float(tr[s][3]) for s in common)
        pm_t = sum(int(pm[s][5]) for s in common)
        tr_t = sum(int(tr[s][5]) for s in common)
        print("user + system seconds in all: planemesh %.2f, Triangle %.2f; microseconds per "
              "triangle: planemesh %.2f, Triangle %s" % (
              pm_s, tr_s, 1e6 * pm_s / pm_t, "%.2f" % (1e6 * tr_s / tr_t) if tr_s > 0 else "-"))
EOF
echo "per-polygon results: $results" >&2
