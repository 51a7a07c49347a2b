#!/usr/bin/env bash
# Builds the .deb with CPack into a scratch folder, unpacks it and checks what an install gets:
# binaries that run, the desktop entry, AppStream metainfo, the icon and the runtime dependencies.
set -euo pipefail
build_dir=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
(cd "$build_dir" && cpack -G DEB -B "$work/out" >/dev/null)
deb=$(ls "$work"/out/pedis_*_amd64.deb)
dpkg-deb -x "$deb" "$work/root"
fail=0
for f in usr/bin/pedis usr/bin/pedis-cli usr/share/applications/org.pedis.Pedis.desktop \
         usr/share/metainfo/org.pedis.Pedis.metainfo.xml \
         usr/share/icons/hicolor/scalable/apps/org.pedis.Pedis.svg; do
  if [ -e "$work/root/$f" ]; then echo "ok: $f"; else echo "FAIL: $f missing from $deb"; fail=1; fi
done
depends=$(dpkg-deb -f "$deb" Depends)
for lib in libqt6widgets6 libqt6gui6 libqt6core6 libvtk9.1 libosmesa6 libdcmtk17 libqt6sql6-sqlite; do
  if grep -q "$lib" <<<"$depends"; then echo "ok: depends on $lib"; else echo "FAIL: Depends lacks $lib: $depends"; fail=1; fi
done
# The installed files alone (clean environment, no build tree on any path) run.
if env -i PATH=/usr/bin:/bin HOME="$work" "$work/root/usr/bin/pedis-cli" --version | grep -q '^pedis '; then
  echo "ok: packaged pedis-cli runs"; else echo "FAIL: packaged pedis-cli does not run"; fail=1; fi
for cmd in report export; do
  if env -i PATH=/usr/bin:/bin HOME="$work" "$work/root/usr/bin/pedis-cli" "$cmd" --help | grep -q "^Usage: pedis-cli $cmd"; then
    echo "ok: packaged pedis-cli $cmd"; else echo "FAIL: packaged pedis-cli lacks '$cmd'"; fail=1; fi
done
grep -q '^Exec=pedis' "$work/root/usr/share/applications/org.pedis.Pedis.desktop" || { echo "FAIL: desktop Exec"; fail=1; }
if command -v desktop-file-validate >/dev/null; then
  desktop-file-validate "$work/root/usr/share/applications/org.pedis.Pedis.desktop" && echo "ok: desktop entry valid" || fail=1
fi
if command -v appstreamcli >/dev/null; then
  appstreamcli validate --no-net --pedantic "$work/root/usr/share/metainfo/org.pedis.Pedis.metainfo.xml" >/dev/null && echo "ok: metainfo valid" || { appstreamcli validate --no-net "$work/root/usr/share/metainfo/org.pedis.Pedis.metainfo.xml"; fail=1; }
fi
exit $fail
