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
ANSWERS="$case_dir/analysis/answers.json" /usr/bin/python3 - <<'PY'
import json, os
answers = json.load(open(os.environ["ANSWERS"]))
rows = [("impact speed (km/s)", "impact_speed_km_s"), ("plate thickness (mm)", "thickness_mm"),
        ("simulated time (us)", "time_us"),
        ("front crater diameter (mm)", "crater_diameter_mm"), ("perforated", "perforated"),
        ("hole diameter (mm)", "hole_diameter_mm"),
        ("front ejecta mass (mg)", "front_ejecta_mass_mg"), ("rear ejecta mass (mg)", "rear_ejecta_mass_mg"),
        ("largest front witness-plate scar (mm)", "front_wp_largest_scar_mm"),
        ("largest rear witness-plate scar (mm)", "rear_wp_largest_scar_mm"),
        ("rear debris leading edge (km/s)", "rear_leading_edge_velocity_km_s"),
        ("rear debris mean axial velocity (km/s)", "rear_mean_axial_velocity_km_s")]
for name, key in rows:
    value = answers.get(key)
    if isinstance(value, bool):
        value = "yes" if value else "no"
    print(f"  {name:<38}  {value:.3g}" if isinstance(value, (int, float)) else f"  {name:<38}  {value}")
PY
echo "demo: analysis and pictures in $case_dir/analysis (debris cloud: $(ls "$case_dir"/analysis/*_cloud.png))"
