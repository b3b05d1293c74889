#!/usr/bin/env bash
# The layer rule holds for the source tree, and the check refuses a tree in which a lower
# layer includes a higher one (so a back edge cannot slip in unnoticed).
#   check_layer_rule.sh SOURCE_DIR "LAYERS"
set -euo pipefail
src=$1; layers=$2
cmake -DROOT="$src" "-DLAYERS=$layers" -P "$src/cmake/LayerCheck.cmake"
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
mkdir -p "$tmp/include/wheelset/model" "$tmp/include/wheelset/results" "$tmp/src/model"
printf '#pragma once\n' > "$tmp/include/wheelset/results/writer.hpp"
printf '#include "wheelset/model/m.hpp"\n' > "$tmp/include/wheelset/results/ok.hpp"
printf '#include "wheelset/results/writer.hpp"\n' > "$tmp/src/model/m.cpp"
if out=$(cmake -DROOT="$tmp" "-DLAYERS=$layers" -P "$src/cmake/LayerCheck.cmake" 2>&1); then
  echo "the layer check accepted model -> results"; exit 1
fi
grep -q "layer 'model' includes the higher layer 'results'" <<<"$out" || { echo "unexpected message: $out"; exit 1; }
rm "$tmp/src/model/m.cpp"
cmake -DROOT="$tmp" "-DLAYERS=$layers" -P "$src/cmake/LayerCheck.cmake" >/dev/null
echo "layer rule: ok"
