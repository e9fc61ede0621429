#!/usr/bin/env bash
# README command 1: set up, build, and run the main job on the project's own sample.
# Today the pipeline goes as far as making the sample, inspecting it and converting it;
# everything lands in out/.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
scripts/build.sh
bin=build/bin
out=out
rm -rf "$out" && mkdir -p "$out"

step() { printf '\n== %s\n' "$*"; }

step "make the sample: the creature Lop, four performers, paired examples"
$bin/puppet-make-sample "$out/sample"

step "inspect the creature"
$bin/puppet-train inspect "$out/sample/lop.glb"

step "convert its walk cycle to BVH (opens in Blender) and back to glTF"
$bin/puppet-train convert "$out/sample/lop.glb#Walk" "$out/lop-walk.bvh"
$bin/puppet-train convert "$out/lop-walk.bvh" "$out/lop-walk.gltf"
$bin/puppet-train inspect "$out/lop-walk.bvh" | head -n 3

step "inspect the held-out performer's recording and convert it to CSV"
$bin/puppet-train inspect "$out/sample/performers/p4.rec"
$bin/puppet-train convert "$out/sample/performers/p4.rec" "$out/p4.csv"

step "done: results in $out/"
ls -l "$out" "$out/sample"
