#!/usr/bin/env bash
# The classifier's held-out proxies (docs/classifier.md, "Held-out proxies"), measured now:
# each project is written here at run time from ../shared/data (nothing of the data ships),
# trained on its training examples and scored by `puppet-train eval` on its test examples and
# on their mirror image, beside the 1-nearest-neighbour and linear SVM baselines.
#   msr     MSR Action3D, 20 actions (and idle): train s01-s04, s07, s08; test s09, s10
#   bandai  Bandai Namco: train take 001 of each dataset-2 action, test take 002 and
#           dataset-1_walk_tired_001 as walk (mirror classes: left and right hand)
# Usage: scripts/classifier-eval.sh [msr] [bandai] [--set 'KEY = VALUE']... [--out DIR]
#                                   [--no-baselines]
#   --set adds a line to each project's [classifier] (augment_mirror = true, ...).
# Needs a Release build in build-release/ (built here when missing). Figures go to stdout
# and DIR/NAME.txt, reports to DIR/NAME/report.html (DIR: out/classifier-eval).
set -euo pipefail
cd "$(dirname "$0")/.."
data=$(cd .. && pwd)/shared/data
[ -d "$data" ] || { echo "classifier-eval: no ../shared/data" >&2; exit 1; }
proxies=() sets=() out=out/classifier-eval flags=()
while [ $# -gt 0 ]; do
  case "$1" in
    msr|bandai) proxies+=("$1") ;;
    --set) sets+=("$2"); shift ;;
    --out) out=$2; shift ;;
    --no-baselines) flags+=(--no-baselines) ;;
    *) echo "classifier-eval: unknown argument $1" >&2; exit 2 ;;
  esac
  shift
done
[ ${#proxies[@]} -gt 0 ] || proxies=(msr bandai)
build=build-release
if [ ! -x "$build/bin/puppet-train" ]; then
  cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release -DPUPPET_SANITIZE=OFF >/dev/null
  cmake --build "$build" -j"$(nproc)" --target puppet-train >/dev/null
fi
mkdir -p "$out"
husky=$data/characters/glb/Husky.glb

header() {  # NAME
  printf 'format = "puppet-project"\nversion = 1\nname = "%s"\n\n' "$1"
}
classifier() {
  printf '[classifier]\n'
  for s in "${sets[@]+"${sets[@]}"}"; do printf '%s\n' "$s"; done
  printf '\n'
}
files() {  # quoted, comma-separated list of the files matching the globs given
  local list="" f
  for f in "$@"; do [ -e "$f" ] && list+="${list:+, }\"$f\""; done
  printf '%s' "$list"
}

msr_project() {
  local dir=$data/kinect-skeleton/msr-action3d-full
  local names=("high arm wave" "horizontal arm wave" "hammer" "hand catch" "forward punch"
    "high throw" "draw x" "draw tick" "draw circle" "hand clap" "two hand wave" "side-boxing"
    "bend" "forward kick" "side kick" "jogging" "tennis swing" "tennis serve" "golf swing"
    "pick up & throw")
  header "MSR Action3D proxy: 20 actions, train s01-s04 s07 s08, test s09 s10"
  printf '[character]\nfile = "%s"\n\n' "$husky"
  classifier
  printf '[[class]]\nname = "idle"\nidle = true\n\n'
  local a
  for a in $(seq 1 20); do
    local id
    id=$(printf 'a%02d' "$a")
    printf '[[class]]\nname = "%s"\n' "${names[$((a - 1))]}"
    printf 'examples = [%s]\n' "$(files "$dir/${id}"_s0[1-478]_e0?_skeleton3D.txt)"
    printf 'test = [%s]\n\n' "$(files "$dir/${id}"_s09_e0?_skeleton3D.txt "$dir/${id}"_s10_e0?_skeleton3D.txt)"
  done
}

bandai_project() {
  local dir=$data/bvh/bandai-namco
  header "Bandai Namco proxy: take 001 of each dataset-2 action, test take 002 and a tired walk"
  printf '[user]\nscale_to_mm = 10\n\n[character]\nfile = "%s"\n\n' "$husky"
  classifier
  printf '[[class]]\nname = "idle"\nidle = true\n\n'
  local action mirror
  for action in walk run wave-both-hands wave-left-hand wave-right-hand raise-up-both-hands \
    raise-up-left-hand raise-up-right-hand; do
    printf '[[class]]\nname = "%s"\n' "$action"
    mirror=""
    case "$action" in
      *-left-hand) mirror=${action/-left-/-right-} ;;
    esac
    [ -n "$mirror" ] && printf 'mirror = "%s"\n' "$mirror"
    printf 'examples = ["%s"]\n' "$dir/dataset-2_${action}_normal_001.bvh"
    local tests
    tests=$(files "$dir/dataset-2_${action}_normal_002.bvh")
    [ "$action" = walk ] && tests+=", \"$dir/dataset-1_walk_tired_001.bvh\""
    printf 'test = [%s]\n\n' "$tests"
  done
}

for p in "${proxies[@]}"; do
  "${p}_project" >"$out/$p.toml"
  start=$(date +%s)
  "$build/bin/puppet-train" eval "$out/$p.toml" --report "$out/$p" ${flags[@]+"${flags[@]}"} \
    >"$out/$p.txt"
  echo "== $p ($(($(date +%s) - start)) s; ${sets[*]+"${sets[*]}"}) =="
  grep -E '^== held-out|^(RBF|1-nearest|linear)' "$out/$p.txt"
done
echo "commit $(git rev-parse --short HEAD)$(git diff --quiet HEAD -- trainer formats || echo '+changes')"
