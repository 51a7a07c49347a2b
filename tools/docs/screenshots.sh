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
# Records (issue #7): a patient with three wound visits four weeks apart, the ulcer shrinking;
# the sessions run through the wound pipeline and attached with pedis-cli records.
db=$work/records.sqlite
rec() { "$cli" records --db "$db" "$@"; }
rec patient add --identifier MRN-1001 --family Doe --given Jane --birth-date 1950-03-04 --sex F > /dev/null
n=0
for visit in "2026-01-05 44 30" "2026-02-02 36 25" "2026-03-02 26 18"; do
    read -r date length width <<< "$visit"
    n=$((n + 1))
    s=$work/wound-visit-$n
    "$cli" simulate wound --out "$s" --seed $((30 + n)) --set image_width_px=1600 --set image_height_px=1200 \
        --set focal_px=2000 --set wound_length_mm="$length" --set wound_width_mm="$width" > /dev/null 2>&1
    "$cli" run "$s" --out "$s/results" > /dev/null 2>&1
    v=$(rec visit add MRN-1001 --date "$date")
    rec scan add --visit "$v" --session "$s" --results "$s/results" --site "left shin" > /dev/null
done
rec note add MRN-1001 --visit "$v" --text "Dressing changed to foam; offloading boot." > /dev/null
shoot records records "$db"
