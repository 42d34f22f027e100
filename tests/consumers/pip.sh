#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# pip consumer: `pip install --no-build-isolation .` of this source tree
# into a fresh virtual environment, offline (meson-python and NumPy from
# Debian, seen through --system-site-packages), then `import librsr` with
# no environment variables set answers queries, list and NumPy forms, from
# the library inside the installed package. meson-python keeps its build
# directory in BUILD_DIR/consumer-wheel, so a second run only relinks.
# Skips (77) without python3-mesonpy or python3-venv.
# Usage: pip.sh SOURCE_ROOT BUILD_DIR
set -euo pipefail
src=$(cd "$1" && pwd) build=$(cd "$2" && pwd)
py=/usr/bin/python3
fail() { echo "FAIL: $*"; exit 1; }
for mod in mesonpy venv ensurepip numpy; do
    if ! "$py" -c "import $mod" 2>/dev/null; then
        echo "SKIP: $py cannot import $mod (apt-get install python3-mesonpy python3-venv python3-numpy)"
        exit 77
    fi
done
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

"$py" -m venv --system-site-packages "$work/venv" || fail "python3 -m venv"
# --no-index: nothing from the network; --no-cache-dir: a wheel from an
# earlier run must not stand in for this build.
PIP_CONFIG_FILE=/dev/null "$work/venv/bin/pip" install --no-build-isolation --no-index --no-deps \
    --no-cache-dir --disable-pip-version-check \
    --config-settings=builddir="$build/consumer-wheel" "$src" >"$work/pip.log" 2>&1 ||
    { cat "$work/pip.log"; fail "pip install"; }

cd "$work"
env -u RSR_LIBRARY -u LD_LIBRARY_PATH -u PYTHONPATH "$work/venv/bin/python" - "$work/venv" "$src/data/maps/arena2.map" <<'PY' ||
import os, sys
import numpy
import librsr
venv, map_file = sys.argv[1], sys.argv[2]
assert os.path.realpath(librsr.__file__).startswith(os.path.realpath(venv)), librsr.__file__
where = librsr._lib.lib()._name
assert os.path.realpath(where).startswith(os.path.realpath(os.path.dirname(librsr.__file__))), where
with librsr.Map.from_file(map_file) as m:
    m.preprocess()
    path = m.find_path((91, 2), (279, 207))
    points, cost = m.find_path_array((91, 2), (279, 207))
    assert points.shape == (len(path), 2) and cost == path.cost
    costs, statuses = m.find_paths_array(numpy.array([[91, 2, 279, 207], [279, 207, 91, 2]]))
    assert (statuses == 0).all() and abs(costs - path.cost).max() < 1e-9, (costs, statuses)
print("librsr %s from %s: cost %.4f over %d cells" % (librsr.version(), where, cost, len(points)))
PY
    fail "import librsr in the virtual environment"
echo "ok: pip install --no-build-isolation . into a fresh venv, import librsr works with no environment"
