#!/usr/bin/env bash
# `cmake --install` into a temporary prefix, as a user or a packager would: every file is where the desktop
# looks for it, the desktop entry, AppStream file and man pages are valid (with the validators this machine
# has), each man page names every option its program's --help does, and the installed programs run
# from there: the CLI on the installed example, the app's --version (which says where it found its data)
# and the app itself by its desktop entry's command.
# Usage: test_install.sh BUILD_DIR SOURCE_DIR VERSION
set -euo pipefail
build=$1 src=$2 version=$3
id=io.github.treeplate.Treeplate
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
# A text is searched as `grep -q PATTERN <<< "$text"`, never `echo "$text" | grep -q`: grep -q stops at the
# first match, echo then dies of SIGPIPE when the text is longer than the pipe holds, and pipefail makes
# that a failure (it made this test fail at random under load, on the 60 KB rendered man page).
has() { command -v "$1" > /dev/null; }

prefix=$tmp/usr
cmake --install "$build" --prefix "$prefix" > "$tmp/install.log" || { cat "$tmp/install.log"; fail "cmake --install"; }

for f in bin/treeplate bin/treeplate-cli \
         share/treeplate/examples/latch.yaml share/treeplate/templates/latch.yaml \
         share/applications/$id.desktop share/metainfo/$id.metainfo.xml \
         share/icons/hicolor/scalable/apps/$id.svg \
         share/man/man1/treeplate.1 share/man/man1/treeplate-cli.1; do
  [ -s "$prefix/$f" ] || fail "not installed: $f"
done
[ -x "$prefix/bin/treeplate" ] && [ -x "$prefix/bin/treeplate-cli" ] || fail "the programs are not executable"
# The data is the repository's, all of it.
diff -r "$src/resources/examples" "$prefix/share/treeplate/examples" || fail "share/treeplate/examples differs"
diff -r "$src/resources/templates" "$prefix/share/treeplate/templates" || fail "share/treeplate/templates differs"

# Icons: a PNG of each size, of that size.
for size in 16 22 24 32 48 64 128 256; do
  png=$prefix/share/icons/hicolor/${size}x${size}/apps/$id.png
  [ -s "$png" ] || fail "no ${size}x${size} icon"
  if has file; then
    file "$png" | grep -q "PNG image data, $size x $size," || fail "$png is not a ${size}x$size PNG: $(file "$png")"
  fi
done
grep -q "<svg" "$prefix/share/icons/hicolor/scalable/apps/$id.svg" || fail "the scalable icon is not SVG"

# The desktop entry: the command, the icon and the file types the issue asks for.
desktop=$prefix/share/applications/$id.desktop
grep -qx "Exec=treeplate %F" "$desktop" || fail "desktop entry: Exec"
grep -qx "Icon=$id" "$desktop" || fail "desktop entry: Icon"
grep -qx "MimeType=application/x-yaml;text/x-yaml;application/yaml;" "$desktop" || fail "desktop entry: MimeType"
grep -qx "Categories=Development;" "$desktop" || fail "desktop entry: Categories"
if has desktop-file-validate; then
  desktop-file-validate "$desktop" || fail "desktop-file-validate"
else
  echo "note: desktop-file-validate not installed, the desktop entry is not validated"
fi

# The AppStream file: valid, launches the desktop entry, shows the screenshot the repository has.
metainfo=$prefix/share/metainfo/$id.metainfo.xml
grep -q "<launchable type=\"desktop-id\">$id.desktop</launchable>" "$metainfo" || fail "metainfo: launchable"
grep -q "<release version=\"$version\"" "$metainfo" || fail "metainfo: release $version"
shot=$(sed -n 's|.*<image>.*/\(resources/screenshots/[^<]*\)</image>.*|\1|p' "$metainfo")
[ -n "$shot" ] && [ -s "$src/$shot" ] || fail "metainfo: the screenshot is not one of resources/screenshots/ ($shot)"
if has appstreamcli; then
  appstreamcli validate --no-net "$metainfo" || fail "appstreamcli validate"
else
  echo "note: appstreamcli not installed, the AppStream file is not validated"
fi

# Man pages: render without a warning, carry the version, and treeplate-cli's names every command and
# every option its --help texts do.
for page in treeplate treeplate-cli; do
  man1=$prefix/share/man/man1/$page.1
  if has groff; then
    warnings=$(groff -man -Tutf8 -ww -z "$man1" 2>&1)
    [ -z "$warnings" ] || fail "groff warns on $page.1: $warnings"
  fi
  grep -q "\"Treeplate $version\"" "$man1" || fail "$page.1 does not carry version $version"
done
if has man; then
  rendered=$(LC_ALL=C MANWIDTH=200 man -l "$prefix/share/man/man1/treeplate-cli.1" 2> "$tmp/man.err")
  [ ! -s "$tmp/man.err" ] || fail "man -l treeplate-cli.1: $(cat "$tmp/man.err")"
else
  rendered=$(cat "$prefix/share/man/man1/treeplate-cli.1" | sed 's/\\-/-/g')
fi
cli=$prefix/bin/treeplate-cli
for cmd in validate expand run dot format rename delete; do
  grep -q "treeplate-cli $cmd" <<< "$rendered" || fail "treeplate-cli.1 has no synopsis of $cmd"
  for opt in $( ("$cli" "$cmd" --help; "$cli" --help) | grep -o -- '--[a-z][a-z-]*' | sort -u); do
    grep -q -- "$opt" <<< "$rendered" || fail "treeplate-cli.1 does not mention $opt ($cmd --help does)"
  done
done

# The installed programs run from there, HOME and the XDG folders in the temporary tree.
export HOME=$tmp/home XDG_CONFIG_HOME=$tmp/home/.config XDG_DATA_HOME=$tmp/home/.local/share
export QT_QPA_PLATFORM=offscreen
mkdir -p "$HOME"
out=$("$cli" --version)
[ "$(head -1 <<< "$out")" = "treeplate-cli $version" ] || fail "treeplate-cli --version: $out"
grep -Eq "^yaml-cpp [0-9.]+, Graphviz [0-9.]+, Duktape [0-9.]+$" <<< "$out" || fail "treeplate-cli --version: $out"
run=$("$cli" run "$prefix/share/treeplate/examples/latch.yaml") || fail "treeplate-cli run latch.yaml: $run"
head -1 <<< "$run" | grep -q "^tick 1: " || fail "treeplate-cli run latch.yaml printed: $run"

# treeplate.1 names every option of the app's --help too.
app_page=$(sed 's/\\-/-/g' "$prefix/share/man/man1/treeplate.1")
for opt in $("$prefix/bin/treeplate" --help 2> /dev/null | grep -o -- '--[a-z][a-z-]*' | sort -u); do
  grep -q -- "$opt" <<< "$app_page" || fail "treeplate.1 does not mention $opt (treeplate --help does)"
done

out=$("$prefix/bin/treeplate" --version)
[ "$(head -1 <<< "$out")" = "treeplate $version" ] || fail "treeplate --version: $out"
grep -Eq "^Qt 6\.[0-9.]+, yaml-cpp [0-9.]+, Graphviz [0-9.]+, Duktape [0-9.]+$" <<< "$out" || fail "treeplate --version: $out"
# Installed, the app finds its data beside it, not in the source tree it was built from.
grep -qx "Examples and templates: $prefix/share/treeplate" <<< "$out" || fail "treeplate --version: $out"

# The desktop entry's command, as a launcher runs it with a file: the app starts and stays up.
exec_line=$(sed -n 's/^Exec=//p' "$desktop")
command=${exec_line/\%F/$prefix/share/treeplate/examples/latch.yaml}
PATH=$prefix/bin:$PATH $command > "$tmp/app.out" 2>&1 &
app=$!
sleep 3
kill -0 "$app" 2> /dev/null || { wait "$app" || true; fail "treeplate exited at once: $(cat "$tmp/app.out")"; }
kill "$app"
wait "$app" 2> /dev/null || true
echo "installed into $prefix: all files present and valid, the programs run"
