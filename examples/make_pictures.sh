#!/bin/sh
# Regenerates the pictures of README.md with the command-line tool: every docs/images/*.svg comes
# from one command below. Run from anywhere after a build:
#
#   examples/make_pictures.sh [OUTDIR]
#
# OUTDIR defaults to docs/images; PLANEMESH names the tool (default build/cli/planemesh in the
# checkout). Each command is echoed as README.md shows it.
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
if [ $# -ge 1 ]; then
  mkdir -p "$1"
  out=$(cd "$1" && pwd)
else
  out=docs/images
fi
pm=${PLANEMESH:-$root/build/cli/planemesh}
cd "$root"
mkdir -p "$out"

run() {
  echo "planemesh $*"
  "$pm" "$@" --quiet
}

# The domains README.md opens with; the first one with the pictures of its stages (Fig. 33).
run mesh examples/fig1_complex_domain.json --dump-stages "$out/fig33" -o "$out/fig1.svg"
run mesh examples/curved_domain.json --min-angle 33 -o "$out/curved.svg"
run triangulate examples/points/sunflower.node -o "$out/sunflower.svg"

# Fig. 3: the same domain with uniform and with variable vertex weights.
run mesh examples/fig3_uniform_weights.json -o "$out/fig3a_uniform_weights.svg"
run mesh examples/fig3_variable_weights.json -o "$out/fig3b_variable_weights.svg"

# Fig. 34: the paper's refinement loop with three criteria, nodes at circumcentres; Fig. 35: the
# weighted criterion with the three placements (the circumcentre is Fig. 34a). No improvement,
# so that the pictures show what the refinement made; coloured by quality.
for criterion in weighted alpha size; do
  run mesh examples/fig34_35_domain.json --criterion "$criterion" --placement circumcentre \
    --improve 0 --svg-colour quality -o "$out/fig34_$criterion.svg"
done
for placement in midpoint centroid; do
  run mesh examples/fig34_35_domain.json --criterion weighted --placement "$placement" \
    --improve 0 --svg-colour quality -o "$out/fig35_$placement.svg"
done

# A NACA 0012 profile in a circular far field: the whole domain, and the profile's surroundings
# coloured by quality.
run mesh examples/naca0012_far_field.json --size 0.5 --max-turn 4 -o "$out/naca0012.svg"
run mesh examples/naca0012_far_field.json --size 0.5 --max-turn 4 --svg-colour quality \
  --svg-window -0.25,-0.35,1.25,0.35 -o "$out/naca0012_profile.svg"

# Three sub-domains with area bounds 0.4, 0.05 and 0.01, a hole in the middle one.
run mesh examples/multi_region.json -o "$out/multi_region.svg"
