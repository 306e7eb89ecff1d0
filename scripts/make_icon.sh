#!/usr/bin/env bash
# Renders the icon's PNGs (48 and 256 px, for the desktop's icon theme) from assets/icon/eurosim.svg.
# Needs rsvg-convert (Debian package librsvg2-bin); run after editing the SVG and commit the PNGs.
set -euo pipefail
cd "$(dirname "$0")/.."
command -v rsvg-convert >/dev/null || { echo "needs rsvg-convert: apt-get install librsvg2-bin" >&2; exit 1; }
for size in 48 256; do
  rsvg-convert -w "$size" -h "$size" assets/icon/eurosim.svg -o assets/icon/eurosim-"$size".png
done
ls -l assets/icon
