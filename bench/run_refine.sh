#!/usr/bin/env bash
# The refinement benchmark: guaranteed-quality meshes of a square with four circular holes
# (bench/domains/square_four_holes.*) by planemesh, by CGAL's 2-D Delaunay mesher and, at 30
# degrees, by Gmsh's Delaunay and Frontal-Delaunay algorithms, all at about 1M triangles; then
# planemesh's scaling from about 250k to 4M triangles. Installs what is missing, builds
# (Release), runs everything and prints the tables on stdout; progress goes to stderr.
#
#   bench/run_refine.sh          about 13 minutes on two busy shared cores
#   bench/run_refine.sh quick    a tenth of the triangles, about a minute and a half
#
# Environment: RUNS (runs behind each median, default 3), BUILD (build folder, default
# build-bench), OUT (folder for the meshes, default out/bench-refine, which git ignores).
# shellcheck disable=SC2034  # compare reads the cmd_ and mesh_ variables by indirection
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${BUILD:-$root/build-bench}
out=${OUT:-$root/out/bench-refine}
runs=${RUNS:-3}
domain=$root/bench/domains/square_four_holes

# The area bound that gives planemesh about 1M triangles at 30 degrees (1.00M; found once by
# hand), and Gmsh's mesh size that gives it about as many (1.10M triangles by Delaunay, 0.97M by
# Frontal-Delaunay). Quick mode divides the triangle counts by ten.
case "${1:-full}" in
  full) area=1.14e-4 gmsh_size=0.01315 ;;
  quick) area=1.14e-3 gmsh_size=0.04158 ;;
  *) echo "usage: bench/run_refine.sh [quick]" >&2; exit 2 ;;
esac

missing=()
dpkg -s libcgal-dev >/dev/null 2>&1 || missing+=(libcgal-dev)
command -v gmsh >/dev/null || missing+=(gmsh)
if ((${#missing[@]} > 0)); then
  echo "installing ${missing[*]}" >&2
  apt-get update -qq >&2
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "${missing[@]}" >&2
fi
for tool in cmake ninja /usr/bin/time; do
  command -v "$tool" >/dev/null || { echo "run_refine.sh: $tool is needed" >&2; exit 1; }
done

echo "building in $build" >&2
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DPLANEMESH_BUILD_BENCH=ON \
  -DPLANEMESH_BUILD_TESTS=OFF >&2
cmake --build "$build" -j2 --target planemesh_cli cgal_refine_file mesh_quality >&2
planemesh=$build/cli/planemesh
cgal=$build/bench/cgal_refine_file
quality=$build/bench/mesh_quality
mkdir -p "$out"

# The boundary edge length of every run is the side of the equilateral triangle of the area
# bound, the size the refinement makes near the boundary anyway, so that CGAL's chords of the
# holes are as close to the circles as planemesh's nodes on them.
side_of() { awk -v a="$1" 'BEGIN { printf "%.6g", sqrt(4 * a / sqrt(3)) }'; }

# CGAL gets planemesh's boundary nodes: the constrained triangulation's .poly, whose writer
# records a point in each hole.
boundary=$out/boundary.poly
"$planemesh" mesh --quiet "$domain.json" --refine none --size "$(side_of "$area")" \
  -o "$boundary"
echo "boundary: $(head -n 1 "$boundary" | awk '{ print $1 }') nodes" >&2

# Runs COMMAND under GNU time, its output kept in FILE.log, and writes "cpu-seconds peak-KiB"
# to FILE.cpu.
measure() {  # FILE COMMAND...
  if ! /usr/bin/time -f "%U %S %M" -o "$1.time" "${@:2}" >"$1.log" 2>&1 ||
    grep -q '^Error' "$1.log"; then  # Gmsh reports errors in .geo files and exits with 0
    echo "run_refine.sh: ${2##*/} failed, see $1.log" >&2
    exit 1
  fi
  awk '{ printf "%.3f %d\n", $1 + $2, $3 }' "$1.time" >"$1.cpu"
}
median() {  # NUMBERS...
  printf '%s\n' "$@" | sort -g | awk '{ v[NR] = $1 } END { print v[int((NR + 1) / 2)] }'
}
# The mesher's own clock, from its log: planemesh's refinement stage, CGAL's refinement, Gmsh's
# 2-D meshing; all wall seconds, the one figure all three print.
stage_seconds() {  # TOOL LOG
  case "$1" in
    planemesh) awk '$1 == "refinement" && $3 == "s" { print $2 }' "$2" ;;
    planemesh_improved) awk '$1 == "improvement" && $3 == "s" { print $2 }' "$2" ;;
    cgal) sed -n 's/.*refinement [0-9.]* s CPU \([0-9.]*\) s wall.*/\1/p' "$2" ;;
    gmsh*) sed -n 's/.*Done meshing 2D (Wall \([0-9.e-]*\)s.*/\1/p' "$2" ;;
  esac
}

results=$out/results.txt
stages=$out/stages.txt
improved_stages=$out/improved_stages.txt
: >"$results"
: >"$stages"
: >"$improved_stages"
# Runs the commands of the named tools in turn, RUNS times, and appends to the results one line
# per tool: tool angle cpu stage-wall peak-KiB, then mesh_quality's pairs of its last mesh.
compare() {  # ANGLE NAME...  (commands in the arrays cmd_NAME, meshes in mesh_NAME)
  local angle=$1 name r c m command mesh
  shift
  declare -A cpu=() wall=() peak=()
  for ((r = 0; r < runs; ++r)); do
    for name in "$@"; do
      command="cmd_${name}[@]"
      measure "$out/$name-$angle" "${!command}"
      read -r c m <"$out/$name-$angle.cpu"
      cpu[$name]+=" $c"
      peak[$name]+=" $m"
      wall[$name]+=" $(stage_seconds "$name" "$out/$name-$angle.log")"
      if [[ $name == planemesh_improved ]]; then
        awk -v run="$r" '
          / \(cpu [0-9.]+ s/ {
            for (i = 1; i <= NF; ++i) if ($i == "(cpu") cpu[$1] = $(i + 1)
          }
          END { print run, cpu["refinement"], cpu["improvement"], cpu["renumbering"] }
        ' "$out/$name-$angle.log" >>"$improved_stages"
      fi
      if [[ $name == planemesh ]]; then
        sed -n -e 's/^  \(.*[^ ]\) \+\([0-9.]\+\) s .*/\1|\2/p' \
          -e 's/^[0-9]* vertices, [0-9]* triangles in \([0-9.]*\) s$/total|\1/p' \
          "$out/$name-$angle.log" | sed "s/^/$angle|$r|/" >>"$stages"
      fi
    done
  done
  for name in "$@"; do
    mesh="mesh_$name"
    # shellcheck disable=SC2086  # the lists split into their numbers
    echo "$name $angle $(median ${cpu[$name]}) $(median ${wall[$name]}) $(median ${peak[$name]})" \
      "$("$quality" "${!mesh}")" | tee -a "$results" >&2
  done
}

side=$(side_of "$area")
for angle in 20 30 33; do
  echo "min angle $angle, max area $area, $runs runs" >&2
  cmd_planemesh=("$planemesh" mesh "$domain.json" --size "$side" --min-angle "$angle"
    --max-area "$area" --improve 0 --renumber none --verbose -o "$out/planemesh-$angle.ele")
  mesh_planemesh=$out/planemesh-$angle.ele
  cmd_cgal=("$cgal" "$boundary" --min-angle "$angle" --max-area "$area" -o "$out/cgal-$angle.ele")
  mesh_cgal=$out/cgal-$angle.ele
  compare "$angle" planemesh cgal
done

echo "planemesh with its default improvement and renumbering, $runs runs" >&2
cmd_planemesh_improved=("$planemesh" mesh "$domain.json" --size "$side" --min-angle 30
  --max-area "$area" --verbose -o "$out/planemesh-improved.ele")
mesh_planemesh_improved=$out/planemesh-improved.ele
compare 30 planemesh_improved

echo "Gmsh at mesh size $gmsh_size, $runs runs" >&2
gmsh_command=(gmsh -2 -nt 1 "$domain.geo" -setnumber h "$gmsh_size" -format msh41)
mesh_gmsh5=$out/gmsh5.msh
mesh_gmsh6=$out/gmsh6.msh
cmd_gmsh5=("${gmsh_command[@]}" -setnumber Mesh.Algorithm 5 -o "$mesh_gmsh5")
cmd_gmsh6=("${gmsh_command[@]}" -setnumber Mesh.Algorithm 6 -o "$mesh_gmsh6")
compare 30 gmsh5 gmsh6

echo "planemesh scaling at 30 degrees, $runs runs" >&2
scaling=$out/scaling.txt
: >"$scaling"
for factor in 4 1 0.25; do
  a=$(awk -v a="$area" -v f="$factor" 'BEGIN { printf "%.6g", a * f }')
  if [[ $factor == 1 ]]; then
    sed -n "s/^planemesh 30 /planemesh $a /p" "$results" >>"$scaling"
    continue
  fi
  cmd_planemesh=("$planemesh" mesh "$domain.json" --size "$(side_of "$a")" --min-angle 30
    --max-area "$a" --improve 0 --renumber none --verbose -o "$out/scaling.ele")
  mesh_planemesh=$out/scaling.ele
  compare "scaling-$a" planemesh
  sed -n "s/^planemesh scaling-$a /planemesh $a /p" "$results" >>"$scaling"
  sed -i "/^planemesh scaling-/d" "$results"
done
sed -i '/^scaling-/d' "$stages"

# mesh_quality's line is "triangles N vertices V min_angle D mean_alpha Q min_alpha Q
# below_30_percent P": fields 6 to 17 of a results line.
awk -v runs="$runs" -v area="$area" -v gmsh_size="$gmsh_size" '
  function value(key,   i) { for (i = 6; i < NF; i += 2) if ($i == key) return $(i + 1) }
  FILENAME ~ /results.txt$/ {
    row[++rows] = $0
    next
  }
  FILENAME ~ /\/stages.txt$/ {
    split($0, f, "|")  # angle, run, stage, seconds
    if (!((f[1], f[3]) in seen)) { seen[f[1], f[3]] = 1; order[f[1], ++count[f[1]]] = f[3] }
    times[f[1], f[3]] = times[f[1], f[3]] " " f[4]
    next
  }
  FILENAME ~ /scaling.txt$/ { scale[++scales] = $0 }
  FILENAME ~ /improved_stages.txt$/ {
    refinement = refinement " " $2; improvement = improvement " " $3
    renumbering = renumbering " " $4
    improvement_ratio = improvement_ratio " " $3 / $2; renumbering_ratio = renumbering_ratio " " $4 / $2
    next
  }
  function median(list,   n, v, i, j, t) {
    n = split(list, v, " ")
    for (i = 1; i <= n; ++i) {
      for (j = i + 1; j <= n; ++j) if (v[j] < v[i]) { t = v[i]; v[i] = v[j]; v[j] = t }
    }
    return v[int((n + 1) / 2)]
  }
  END {
    name["planemesh"] = "planemesh"; name["cgal"] = "CGAL"
    name["planemesh_improved"] = "planemesh improved"
    name["gmsh5"] = "Gmsh Delaunay"; name["gmsh6"] = "Gmsh Frontal-Delaunay"
    format = "%-22s %5s %7s %7s %9s %8s %9s %8s %6s %6s %6s %7s\n"
    printf format, "tool", "angle", "CPU s", "mesh s", "triangles", "vertices", "min angle",
           "mean a", "min a", "<30 %", "us/tri", "MiB"
    for (r = 1; r <= rows; ++r) {
      $0 = row[r]
      printf format, name[$1], $2, $3, sprintf("%.3f", $4), value("triangles"),
             value("vertices"), value("min_angle"), value("mean_alpha"), value("min_alpha"),
             value("below_30_percent"), sprintf("%.2f", 1e6 * $3 / value("triangles")),
             sprintf("%.0f", $5 / 1024)
    }
    print ""
    print "CPU s: user + system seconds of the whole process (read, mesh, write the mesh), median"
    print "   of " runs " runs; us/tri: that per triangle. mesh s: the meshing alone, wall seconds"
    print "   by the clock of the program itself (planemesh: refinement stage, improved:"
    print "   improvement stage; planemesh rows without improvement and renumbering; CGAL:"
    print "   refine_Delaunay_mesh_2; Gmsh: 2-D meshing), median. a: alpha quality, 1 for the"
    print "   equilateral triangle. MiB: peak resident set, median."
    print "planemesh and CGAL: max area " area ", CGAL with B = sin^2(angle) and the longest"
    print "   edge at most the side of the equilateral triangle of that area."
    print "Gmsh: mesh size " gmsh_size "."
    print ""
    printf "%-28s %8s %8s %8s %8s\n", "planemesh stage (wall s)", "20", "30", "33", "share 30"
    split("20 30 33", angles, " ")
    for (k = 1; k <= 3; ++k) {
      a = angles[k]
      rest = median(times[a, "total"])
      for (i = 1; i <= count[a]; ++i) {
        if (order[a, i] != "total") rest -= median(times[a, order[a, i]])
      }
      times[a, "rest: reading, writing"] = rest
    }
    order[30, count[30]] = "rest: reading, writing"
    order[30, ++count[30]] = "total"
    for (i = 1; i <= count[30]; ++i) {
      s = order[30, i]
      printf "%-28s %8.3f %8.3f %8.3f %7.1f%%\n", s, median(times[20, s]), median(times[30, s]),
             median(times[33, s]), 100 * median(times[30, s]) / median(times[30, "total"])
    }
    print "The stages by the steady clock of planemesh mesh, medians; total: its whole run."
    print ""
    print ""
    printf "%-34s %8s %8s\n", "planemesh improved (CPU s)", "median", "/ refine"
    printf "%-34s %8.3f\n", "refinement", median(refinement)
    printf "%-34s %8.3f %8.2f\n", "improvement (3 passes)", median(improvement),
           median(improvement_ratio)
    printf "%-34s %8.3f %8.2f\n", "renumbering (bfs)", median(renumbering),
           median(renumbering_ratio)
    print "Processor seconds of each stage in the improved runs; the ratios are medians of the"
    print "   ratio of each run to its own refinement."
    print ""
    printf "%-12s %10s %9s %8s %8s %9s\n", "planemesh 30", "triangles", "CPU s", "mesh s",
           "us/tri", "min angle"
    for (i = 1; i <= scales; ++i) {
      $0 = scale[i]
      printf "%-12s %10s %9s %8.3f %8.2f %9s\n", "A " $2, value("triangles"), $3, $4,
             1e6 * $3 / value("triangles"), value("min_angle")
    }
  }
' "$results" "$stages" "$improved_stages" "$scaling"
