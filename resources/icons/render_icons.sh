#!/usr/bin/env bash
# Renders treeplate.svg to the PNG sizes installed in share/icons/hicolor/ (and used by the window).
# The PNGs are committed; run this after changing the SVG (needs rsvg-convert: apt-get install librsvg2-bin).
set -euo pipefail
cd "$(dirname "$0")"
for size in 16 22 24 32 48 64 128 256; do
  rsvg-convert --width "$size" --height "$size" treeplate.svg --output "treeplate-$size.png"
done
