#!/usr/bin/env bash
# Regenerates every benchmark plot from the CSVs of `rsr-bench --out DIR`
# (and --scaling / --updates with the same --out).
# usage: bench/plot/all.sh RESULTS_DIR [OUT_DIR]   (OUT_DIR defaults to doc/images/)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
results=${1:?usage: bench/plot/all.sh RESULTS_DIR [OUT_DIR]}
out=${2:-$here/../../doc/images}
py=/usr/bin/python3 # Debian's, which has matplotlib and numpy
run() { # script, input file
    if [ -f "$results/$2" ]; then
        "$py" "$here/$1" "$results" "$out"
    else
        echo "plot: no $results/$2, skipping $1"
    fi
}
run speedup_length.py instances.csv
run nodes.py instances.csv
run preprocess.py maps.csv
run scaling.py scaling.csv
run updates.py updates.csv
