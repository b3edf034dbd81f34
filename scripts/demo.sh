#!/usr/bin/env bash
# Set everything up (cached) and run the demo: one `quick` case of the study's matrix end to end,
# the 1 mm A2024-T3 sphere at 3 km/s on the 1 mm A6061-T6 plate (the study's Fig. 4 and 5 case;
# examples/impact/in.impact, 0.125 mm spacing, 8 mm plate, 4 us, the quarter model with its two
# symmetry planes, as the quick matrix; a minute or two on 2 cores), then analyse it and print its
# answers; the analysis (crater section, witness plates, a picture of the debris cloud, the quarter
# model mirrored) goes to build/demo/quick_quarter/v3_t1/analysis/.
# Environment: SPH_IMPACT_DEMO_RANKS (MPI ranks, default: all cores), SPH_IMPACT_DEMO_SPEED (km/s,
# default 3), SPH_IMPACT_DEMO_THICKNESS (mm, default 1), SPH_IMPACT_DEMO_SYMMETRY (quarter, half or
# none: the full model; default quarter). A finished case is not run again.
set -euo pipefail
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build_dir="${SPH_IMPACT_BUILD_DIR:-$repo/build}"
"$repo/scripts/setup.sh"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
nprocs="${SPH_IMPACT_DEMO_RANKS:-$(nproc)}"
speed="${SPH_IMPACT_DEMO_SPEED:-3}"
thickness="${SPH_IMPACT_DEMO_THICKNESS:-1}"
symmetry="${SPH_IMPACT_DEMO_SYMMETRY:-quarter}"
folder=quick
[ "$symmetry" = none ] || folder="quick_$symmetry"
/usr/bin/python3 "$repo/scripts/run_matrix.py" --resolution quick --speeds "$speed" \
  --thicknesses "$thickness" --ranks "$nprocs" --symmetry "$symmetry" --out "$build_dir/demo" --analyse
case_dir=$(ls -d "$build_dir"/demo/"$folder"/v*_t* | grep -E "/v${speed}(\.0)?_t${thickness}(\.0)?$" | head -n 1)
PYTHONPATH="$repo${PYTHONPATH:+:$PYTHONPATH}" /usr/bin/python3 -m analysis answers "$case_dir"
echo "demo: analysis and pictures in $case_dir/analysis (debris cloud: $(ls "$case_dir"/analysis/*_cloud.png))"
