#!/usr/bin/env bash
# Builds the default skeleton tracker on this machine and scores it (docs/tracker.md):
#   scripts/tracker.sh              models/tracker/kinect-v1.toml (real MSR Action3D depth from
#                                   ../shared/data and synthetic depth), scored on s09-s10;
#                                   without ../shared/data, the synthetic-only recipe, unscored
#   scripts/tracker.sh RECIPE.toml  that recipe instead
# The trainer is built without sanitizers (build-release/): training is several times faster
# than in the tests' build. Leaves out/tracker/: the tracker file, the fit's and the score's
# output (text and JSON), pictures of a few frames per scored file.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
scripts/build-release.sh puppet-train puppet-run >/dev/null
bin=build-release/bin
out=out/tracker
mkdir -p "$out"
data=../shared/data
recipe=${1:-}
if [ -z "$recipe" ]; then
  recipe=models/tracker/kinect-v1.toml
  [ -d "$data/depth/msr-action3d-full" ] || recipe=models/tracker/kinect-v1-synthetic.toml
fi
name=$(basename "$recipe" .toml)
tracker=$out/$name.ptk

echo "== train $recipe (both cores)"
start=$SECONDS
$bin/puppet-train tracker fit "$recipe" -o "$tracker" | tee "$out/$name-fit.txt"
echo "tracker fit took $((SECONDS - start)) s" | tee -a "$out/$name-fit.txt"

depth_dir=$data/depth/msr-action3d-full
skeleton_dir=$data/kinect-skeleton/msr-action3d-full
if [ ! -d "$depth_dir" ] || [ ! -d "$skeleton_dir" ]; then
  echo "no $depth_dir: the tracker is not scored (docs/tracker.md has the figures)"
  exit 0
fi
echo "== score it on s09 and s10 (people the default recipe never trains on)"
depths=() references=()
for f in "$depth_dir"/*_s09_*_sdepth.mat "$depth_dir"/*_s10_*_sdepth.mat; do
  stem=$(basename "$f" _sdepth.mat)
  [ -f "$skeleton_dir/${stem}_skeleton3D.txt" ] || continue
  depths+=("$f")
  references+=("$skeleton_dir/${stem}_skeleton3D.txt")
done
rm -rf "$out/$name-pictures"
$bin/puppet-train tracker eval "$tracker" "${depths[@]}" --reference "${references[@]}" \
  --picture "$out/$name-pictures" >"$out/$name-eval.txt"
$bin/puppet-train tracker eval "$tracker" "${depths[@]}" --reference "${references[@]}" \
  --json >"$out/$name-eval.json"
sed -n '/^all /,$p' "$out/$name-eval.txt"
echo "== $out/: $name.ptk ($(stat -c %s "$tracker") bytes), $name-fit.txt, $name-eval.txt, .json, $name-pictures/"
