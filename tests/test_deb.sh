#!/usr/bin/env bash
# `cpack -G DEB` of the build: the package has the programs, the desktop entry, the icons, the man pages and
# the data, its Depends name the Debian packages of the libraries the programs are linked against (every
# one a real package, installed here since the build used it), and the CLI runs from the unpacked package.
# Usage: test_deb.sh BUILD_DIR VERSION
set -euo pipefail
build=$1 version=$2
id=io.github.treeplate.Treeplate
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
command -v dpkg-deb > /dev/null || { echo "dpkg-deb not installed: skipped"; exit 0; }

cpack -G DEB --config "$build/CPackConfig.cmake" -B "$tmp/out" > "$tmp/cpack.log" 2>&1 ||
  { cat "$tmp/cpack.log"; fail "cpack -G DEB"; }
deb=$(ls "$tmp"/out/treeplate_"$version"_*.deb 2> /dev/null | head -1)
[ -n "$deb" ] || { cat "$tmp/cpack.log"; fail "no treeplate_${version}_*.deb made"; }

info=$(dpkg-deb -I "$deb")
grep -qx " Package: treeplate" <<< "$info" || fail "Package: $info"
grep -qx " Version: $version" <<< "$info" || fail "Version: $info"
depends=$(dpkg-deb -f "$deb" Depends)
echo "Depends: $depends"
names=$(echo "$depends" | tr ',|' '\n\n' | sed 's/(.*)//; s/ //g' | grep -v '^$')
for p in libc6 libstdc++6 libqt6core6 libqt6gui6 libqt6widgets6 libyaml-cpp0.7 libgvc6 libcgraph6 qt6-qpa-plugins; do
  grep -qxF "$p" <<< "$names" || fail "Depends lacks $p: $depends"
done
# Every package named is a Debian package this machine has.
for p in $names; do
  dpkg-query -W -f='${Status}' "$p" 2> /dev/null | grep -q "install ok installed" || fail "Depends names $p, which is not installed"
done

contents=$(dpkg-deb -c "$deb" | awk '{print $NF}')
for f in ./usr/bin/treeplate ./usr/bin/treeplate-cli ./usr/share/applications/$id.desktop \
         ./usr/share/metainfo/$id.metainfo.xml ./usr/share/icons/hicolor/scalable/apps/$id.svg \
         ./usr/share/icons/hicolor/48x48/apps/$id.png ./usr/share/icons/hicolor/256x256/apps/$id.png \
         ./usr/share/man/man1/treeplate.1 ./usr/share/man/man1/treeplate-cli.1 \
         ./usr/share/treeplate/examples/latch.yaml ./usr/share/treeplate/templates/latch.yaml; do
  grep -qx -- "$f" <<< "$contents" || fail "the package lacks $f"
done
# Nothing outside /usr (no build paths, no /usr/local).
bad=$(grep -v '^\./usr/' <<< "$contents" | grep -v '^\./$' || true)
[ -z "$bad" ] || fail "files outside /usr: $bad"
grep -q '^\./usr/local' <<< "$contents" && fail "files under /usr/local"

dpkg-deb -x "$deb" "$tmp/root"
cli=$tmp/root/usr/bin/treeplate-cli
[ "$("$cli" --version | head -1)" = "treeplate-cli $version" ] || fail "unpacked treeplate-cli --version"
"$cli" run "$tmp/root/usr/share/treeplate/examples/latch.yaml" | head -1 | grep -q "^tick 1: " ||
  fail "unpacked treeplate-cli run latch.yaml"
HOME=$tmp "$tmp/root/usr/bin/treeplate" --version | grep -qx "Examples and templates: $tmp/root/usr/share/treeplate" ||
  fail "the unpacked app does not find its data beside it: $("$tmp/root/usr/bin/treeplate" --version)"
echo "$(basename "$deb"): $(stat -c %s "$deb") bytes, contents and Depends as expected"
