# SPDX-License-Identifier: MIT
# Sourced by the install tests: `meson install` the build into a scratch
# DESTDIR (removed on exit) and name what landed there.
# In: src, build (absolute). Out: dest (the DESTDIR), root (dest + prefix),
# pc (rsr.pc), libdir (where librsr and rsr.pc's pkgconfig/ folder are).
# Defines fail().
fail() { echo "FAIL: $*"; exit 1; }
dest=$(mktemp -d)
trap 'rm -rf "$dest"' EXIT

# The build is current (meson test built it); only copy files.
meson install -C "$build" --no-rebuild --destdir "$dest" --quiet >"$dest.log" 2>&1 ||
    { cat "$dest.log"; rm -f "$dest.log"; fail "meson install"; }
rm -f "$dest.log"

prefix=$(meson introspect "$build" --buildoptions |
    python3 -c 'import json,sys; print(next(o["value"] for o in json.load(sys.stdin) if o["name"] == "prefix"))')
root=$dest$prefix
pc=$(find "$root" -name rsr.pc -path '*/pkgconfig/*' | head -n 1)
[ -n "$pc" ] || fail "rsr.pc not installed under $root"
libdir=$(dirname "$(dirname "$pc")")
