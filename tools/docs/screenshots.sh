#!/usr/bin/env bash
# The README's screenshots: each workflow of the workstation on a simulated capture, drawn under
# Xvfb (no display needed). Usage: screenshots.sh BUILD_DIR OUT_DIR   (make screenshots)
# One picture per workflow (pedis --screenshot PNG --screenshot-page PAGE [SESSION]): the main
# window (1200 x 800) once the workflow's pipeline has finished, or the live previews, or the
# calibration wizard's results; then optipng (lossless) keeps them small.
set -euo pipefail
build=$(realpath "$1")
out=$(realpath -m "$2")
cli=$build/app/pedis-cli gui=$build/app/pedis
mkdir -p "$out"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
export HOME=$work  # fresh settings: default layout, English
shoot() {  # shoot NAME PAGE [SESSION]
    local name=$1 page=$2
    shift 2
    xvfb-run -a -s "-screen 0 1600x1000x24" "$gui" --screenshot "$out/screenshot-$name.png" \
        --screenshot-page "$page" "$@" > "$work/$name.log" 2>&1 ||
        { cat "$work/$name.log"; echo "screenshots: $name failed" >&2; exit 1; }
    grep -q "screenshot written" "$work/$name.log" || { cat "$work/$name.log"; exit 1; }
    if command -v optipng > /dev/null; then optipng -quiet -o2 "$out/screenshot-$name.png"; fi
    echo "screenshots: $out/screenshot-$name.png"
}
shoot acquisition acquisition
shoot calibration calibration-wizard
"$cli" simulate foot-rgbd --out "$work/foot-rgbd" --seed 1 > /dev/null 2>&1
shoot foot foot-review "$work/foot-rgbd"
"$cli" simulate foot-color --out "$work/foot-color" --seed 1 > /dev/null 2>&1
shoot colour colour "$work/foot-color"
"$cli" simulate wound --out "$work/wound" --seed 21 > /dev/null 2>&1
shoot wound wound-review "$work/wound"
