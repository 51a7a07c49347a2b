#!/usr/bin/env bash
# Every user-visible string (tr) of app/, widgets/ and pipeline/ is translated in each catalogue
# (issue #6: French, Italian, Simplified Chinese). Runs lupdate on copies of the catalogues, as
# the update_translations target does, and fails on any new or unfinished entry, naming it.
# Usage: check_translations.sh SOURCE_DIR LUPDATE
set -euo pipefail
src=$1 lupdate=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mapfile -t sources < <(find "$src/app" "$src/widgets" "$src/pipeline" -name '*.cpp' | sort)
status=0
for ts in "$src"/translations/pedis_*.ts; do
    copy=$work/$(basename "$ts")
    cp "$ts" "$copy"
    "$lupdate" -silent -no-obsolete -locations none -I "$src/app" -I "$src/widgets" -I "$src/pipeline" \
        "${sources[@]}" -ts "$copy" > "$work/log" 2>&1 ||
        { cat "$work/log"; exit 1; }
    missing=$(grep -B2 'type="unfinished"' "$copy" | sed -n 's:.*<source>\(.*\)</source>.*:\1:p' || true)
    if [ -n "$missing" ]; then
        echo "$(basename "$ts"): not translated:"
        echo "$missing" | sed 's/^/    /'
        status=1
    fi
done
[ $status -eq 0 ] && echo "every string is translated in $(ls "$src"/translations/pedis_*.ts | wc -l) catalogues"
if [ $status -ne 0 ]; then
    echo "Run: cmake --build build --target update_translations, then translate the entries above."
fi
exit $status
