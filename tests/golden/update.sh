#!/bin/sh
# make golden-update: re-render the golden references. Run it only on
# purpose, after checking the new images, and say why in the commit.
set -e
ROOT=$(pwd)
tmp=$(mktemp -d)
(cd "$tmp" && "$ROOT/$BIN/rendrib" "$ROOT/tests/scenes/golden_ao.rib")
cp "$tmp/golden_ao.exr" "$tmp/golden_ao_bent.exr" "$ROOT/tests/golden/"
rm -rf "$tmp"
echo "updated tests/golden/golden_ao.exr and golden_ao_bent.exr"
