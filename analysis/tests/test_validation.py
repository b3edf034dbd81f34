"""analysis.references (the independent references) against numbers worked out by hand or given
in the sources, and analysis.validation (the report) on a synthetic matrix.

The hand numbers below were computed with a pocket calculator from the printed equations, in
their own units (cgs for the cratering equations: d in cm, V in km/s, depths in cm)."""
import json
import math

import pytest

from analysis.cli import main
from analysis.references import ballistic, crater_shape, hole, shock
from analysis.references.materials import (A2024_T3, A6061_T6, STEINBERG_2024,
                                           STEINBERG_6061_T6, Hugoniot)
from analysis.validation import HAND_BEGIN, HAND_END, read_cases, write_report


# --- Cour-Palais / Christiansen --------------------------------------------------------------

def test_cour_palais_depth_by_hand_in_cgs():
    # d = 0.1 cm, HB 95, rho 2.78 / 2.70 (study Table 1), C_t 5.05, V 3 km/s:
    # 5.24 * 0.1^(19/18) = 0.46107; * 95^-0.25 = 0.14769; * sqrt(1.02963) = 0.14986;
    # * (3/5.05)^(2/3) = 0.10589 cm
    p = ballistic.cour_palais_crater_depth_cm(0.1, 3.0, 95.0, 2.78, 2.70, 5.05)
    assert p == pytest.approx(0.10589, rel=1e-3)


def test_cour_palais_units_are_cgs():
    """The mm helper converts: a 1 mm sphere is d = 0.1 cm in the equation, and P_inf comes out
    about one projectile diameter at 3-5 km/s (the well-known rule for Al on Al). Feeding mm
    into the cgs equation would give 12 mm."""
    p_mm = float(ballistic.crater_depth_mm(3.0, d_mm=1.0))
    assert p_mm == pytest.approx(10.0 * ballistic.cour_palais_crater_depth_cm(
        0.1, 3.0, 95.0, 2.785, 2.703, A6061_T6.bar_sound_speed_km_s), rel=1e-12)
    assert 0.8 < p_mm < 1.3
    # d^(19/18) scaling: ten times the diameter is 10^(19/18) = 11.36 times the depth
    assert ballistic.crater_depth_mm(3.0, d_mm=10.0) / p_mm == pytest.approx(10 ** (19 / 18))


def test_target_sound_speed_is_sqrt_e_over_rho():
    # sqrt(68.9e9 / 2703) = 5048.7 m/s, VALIDATION.md: 5.05 km/s
    assert A6061_T6.bar_sound_speed_km_s == pytest.approx(5.0487, abs=2e-4)


def test_dense_projectile_is_refused():
    with pytest.raises(ValueError, match="density exponent"):
        ballistic.cour_palais_crater_depth_cm(0.1, 3.0, 95.0, 7.8, 2.7, 5.05)


@pytest.mark.parametrize("thickness, v_validation", [(1.0, 1.1), (2.0, 3.2), (4.0, 9.1)])
def test_ballistic_limits_of_validation_md(thickness, v_validation):
    """VALIDATION.md: perforation limits of about 1.1, 3.2 and 9.1 km/s for 1, 2, 4 mm; and the
    closed form of t = 1.8 P_inf, V = C_t (t / (1.8 A))^(3/2), A = P_inf at V = C_t (cm)."""
    v = ballistic.ballistic_limit_speed_km_s(thickness)
    assert v == pytest.approx(v_validation, abs=0.06)
    a_cm = 5.24 * 0.1 ** (19 / 18) * 95 ** -0.25 * math.sqrt(2.785 / 2.703)
    closed = A6061_T6.bar_sound_speed_km_s * (thickness / 10 / (1.8 * a_cm)) ** 1.5
    assert v == pytest.approx(closed, rel=1e-9)
    # at the limit speed the threshold thickness is the plate
    assert ballistic.threshold_thickness_mm(v) == pytest.approx(thickness, rel=1e-9)


@pytest.mark.parametrize("thickness, v, regime", [
    (1.0, 3.0, "perforation"),       # t/P_inf = 1 / 1.06 = 0.94 < 1.8
    (2.0, 3.0, "detached_spall"),    # 2 / 1.06 = 1.89: between 1.8 and 2.2
    (4.0, 5.0, "incipient_spall"),   # 4 / 1.489 = 2.69: between 2.2 and 3.0
    (4.0, 3.0, "none"),              # 4 / 1.06 = 3.77 > 3.0
])
def test_single_wall_regimes(thickness, v, regime):
    assert ballistic.predicted_regime(thickness, v) == regime


def test_rockwell_by_hand():
    # 1.38 * 0.1^1.1 = 0.10961; * 95^-0.25 = 0.035111; * sqrt(2.78) = 0.058541;
    # * 2.70^-0.167 = 0.049594; * 3^0.67 = 0.10354 cm
    p = ballistic.rockwell_crater_depth_cm(0.1, 3.0, 95.0, 2.78, 2.70)
    assert p == pytest.approx(0.10354, rel=1e-3)
    # a cross-check: within 5 % of Cour-Palais over the study's speeds
    for v in (1.0, 3.0, 5.0, 7.0, 10.0):
        assert ballistic.rockwell_crater_depth_mm(v) == pytest.approx(
            ballistic.crater_depth_mm(v), rel=0.05)


def test_fish_summers_by_hand():
    # m = 2.78 pi/6 0.1^3 = 1.4556e-3 g; m^0.352 = 0.10035; 3^0.875 = 2.6164;
    # 2.78^(1/6) = 1.1858; t = 0.57 * 0.10035 * 2.6164 * 1.1858 = 0.17747 cm
    m = ballistic.sphere_mass_g(1.0, 2.78)
    assert m == pytest.approx(1.4556e-3, rel=1e-4)
    assert ballistic.fish_summers_limit_thickness_cm(m, 3.0, 2.78) == pytest.approx(0.17747,
                                                                                    rel=1e-3)


# --- crater shape and hole -------------------------------------------------------------------

def test_ridge_diameter_band():
    # P = 1 mm: surface diameter 1/0.6 .. 1/0.5 = 1.667 .. 2; ridge 1.1 x 1.667 .. 1.3 x 2
    assert crater_shape.surface_diameter_range_mm(1.0) == pytest.approx((1.6667, 2.0), rel=1e-4)
    assert crater_shape.ridge_diameter_range_mm(1.0) == pytest.approx((1.8333, 2.6), rel=1e-4)


def test_maiden_hole_diameter_by_hand():
    # t = d = 1 mm, V = 3: 0.45 * 3 * 1 + 0.9 = 2.25 mm
    assert hole.maiden_hole_diameter_mm(3.0, 1.0, 1.0) == pytest.approx(2.25)
    # t/d = 0.5, V = 5, d = 2 mm: (0.45 * 5 * 0.5^(2/3) + 0.9) * 2 = (1.41741 + 0.9) * 2
    assert hole.maiden_hole_diameter_mm(5.0, 1.0, 2.0) == pytest.approx(4.63482, rel=1e-5)


@pytest.mark.parametrize("t, validity", [(0.3, "fit"), (0.5, "extrapolated"),
                                         (1.0, "extrapolated"), (2.0, "outside")])
def test_maiden_validity_range(t, validity):
    assert hole.maiden_validity(t, 1.0) == validity


def test_hole_bound():
    assert hole.hole_diameter_bounds_mm(1.0, 1.5) == pytest.approx((1.0, 3.6))


# --- shock physics ---------------------------------------------------------------------------

def test_symmetric_impact_state_by_hand():
    # 6061 at 5 km/s: up 2500, Us 5240 + 1.4 * 2500 = 8740, P = 2703 * 8740 * 2500 = 59.06 GPa
    p, us, up = shock.symmetric_impact_state(5000.0, STEINBERG_6061_T6)
    assert (up, us) == pytest.approx((2500.0, 8740.0))
    assert p == pytest.approx(59.0606e9, rel=1e-5)


def test_impedance_match():
    # identical materials: up = V/2 exactly
    p, up = shock.impedance_match(3000.0, STEINBERG_6061_T6, STEINBERG_6061_T6)
    assert up == pytest.approx(1500.0, abs=1e-6)
    # 2024 (the stiffer) on 6061: up in the target above V/2, equal pressures on both sides
    p, up = shock.impedance_match(5000.0, STEINBERG_2024, STEINBERG_6061_T6)
    u_p = 5000.0 - up
    assert up > 2500.0
    assert p == pytest.approx(2785 * (5328 + 1.338 * u_p) * u_p, rel=1e-9)
    assert p == pytest.approx(2703 * (5240 + 1.4 * up) * up, rel=1e-9)


def test_polynomial_state_is_the_linear_hugoniot_at_low_speed():
    """The polynomial coefficients are the third-order expansion of the Steinberg Hugoniot
    (NOTES.md section 4), so at 1 km/s (mu ~ 0.09) both give the same state within 0.5 %."""
    rho0, c, s, g = 2703.0, 5240.0, 1.4, 1.97
    c1 = rho0 * c**2
    coefficients = (c1, c1 * (2 * s - 1 - g / 2), c1 * (s - 1) * (3 * s - 1 - g), g)
    p_poly, us_poly, _ = shock.polynomial_symmetric_impact_state(1000.0, rho0, *coefficients)
    p_lin, us_lin, _ = shock.symmetric_impact_state(1000.0, STEINBERG_6061_T6)
    assert p_poly == pytest.approx(p_lin, rel=0.005)
    assert us_poly == pytest.approx(us_lin, rel=0.005)


def test_walsh_christian_temperature_weak_shock_limit():
    """Entropy grows as the third power of the compression: a weak shock is an isentrope,
    T = T0 exp(Gamma0 rho0 (V0 - V)) (Gamma rho constant). At 1 % compression: 298.98 K."""
    material = Hugoniot("6061", 2703.0, 5240.0, 1.4, 1.97, 0.0, "test")
    v = 0.99 / 2703.0
    t = shock.walsh_christian_temperature(v, material, cv=896.0, t_room=293.15)
    assert t == pytest.approx(293.15 * math.exp(1.97 * 0.01), abs=0.1)
    assert shock.walsh_christian_temperature(1 / 2703.0 * (1 - 1e-9), material, 896.0) == \
        pytest.approx(293.15, abs=1e-3)


def test_elastic_precursor_by_hand():
    # 6061: K = 2703 * 5240^2 = 74.218 GPa, G = 27.6 GPa;
    # C_L = sqrt((74.218 + 36.8) e9 / 2703) = 6408.8 m/s
    k = shock.bulk_modulus(STEINBERG_6061_T6)
    assert k == pytest.approx(74.2179e9, rel=1e-5)
    assert shock.longitudinal_wave_speed(k, 27.6e9, 2703.0) == pytest.approx(6408.8, abs=0.2)
    # nu = (222.65 - 55.2) / (2 (222.65 + 27.6)) = 0.33459; HEL = 324.1 * 0.66541 / 0.33082
    nu = shock.poisson_ratio(k, 27.6e9)
    assert nu == pytest.approx(0.33459, abs=1e-4)
    hel = shock.hugoniot_elastic_limit(A6061_T6.yield_strength, nu)
    assert hel == pytest.approx(0.6519e9, rel=1e-3)
    assert 0.6e9 <= hel <= 0.7e9            # VALIDATION.md: 6061-T6 about 0.6-0.7 GPa


def test_poisson_ratio_of_known_moduli():
    # nu = 0.25: K = 2 G (1 + nu) / (3 (1 - 2 nu)) = 5/3 G
    assert shock.poisson_ratio(5.0 / 3.0, 1.0) == pytest.approx(0.25)
    # nu = 1/3: HEL = 2 Y
    assert shock.hugoniot_elastic_limit(1.0, 1.0 / 3.0) == pytest.approx(2.0)


def test_spall_plane():
    assert shock.spall_plane_distance_from_rear(16) == 16


# --- the report ------------------------------------------------------------------------------

def _answers(name, perforated, hole_mm, rear_mg, depth=None, status=None, scar=1.0, crater=3.0,
             intact=None, surface=None):
    a = {"case": name, "time_us": 4.0, "dx_mm": 0.125, "symmetry": "none",
         "perforated": perforated, "hole_diameter_mm": hole_mm, "rear_ejecta_mass_mg": rear_mg,
         "crater_diameter_mm": crater, "crater_depth_mm": depth, "rear_bulge_height_mm": 0.1,
         "front_wp_largest_scar_mm": scar}
    if status is not None:
        a["crater_depth_status"] = status
    if surface is not None:
        a["crater_surface_diameter_mm"] = surface
    if intact is not None:
        a["crater_intact_depth_mm"] = intact
        a["crater_intact_depth_status"] = "measured"
    return a


def _matrix(tmp_path, cases):
    for name, answers in cases.items():
        folder = tmp_path / "m" / "quick" / name / "analysis"
        folder.mkdir(parents=True)
        (folder / "answers.json").write_text(json.dumps(answers))
    return tmp_path / "m"


def test_report_verdicts(tmp_path):
    matrix = _matrix(tmp_path, {
        # 1 mm at 3 km/s perforated (CP agrees); 2 mm at 5 km/s perforated (CP: t/t_perf 0.75)
        "v3_t1": _answers("v3_t1", True, 2.2, 5.0, scar=0.8),
        "v5_t2": _answers("v5_t2", True, 0.5, 2.0, scar=1.0),
        # 4 mm at 1 km/s: depth 0.5 mm measured (P_inf 0.51); at 3 km/s an older answer: no status
        "v1_t4": _answers("v1_t4", False, 0.0, 0.0, depth=0.5, status="measured", crater=1.1,
                          scar=0.7, intact=0.612, surface=0.95),
        "v3_t4": _answers("v3_t4", False, 0.0, 0.0, depth=3.0, scar=0.9, surface=3.0),
        # 4 mm at 10 km/s: not perforated, no rear ejecta (CP: perforation, margin 0.94)
        "v10_t4": _answers("v10_t4", False, 0.0, 0.0, depth=None, status="no_floor", scar=1.4),
    })
    out = tmp_path / "doc" / "validation.md"
    write_report(matrix, out, tmp_path / "doc" / "images")
    text = out.read_text()
    for name in ("ballistic_limit", "crater_depth", "crater_diameter", "hole_diameter",
                 "hugoniot"):
        assert (tmp_path / "doc" / "images" / f"validation_{name}.png").stat().st_size > 1000
    assert "](images/validation_ballistic_limit.png)" in text
    section1 = text[text.index("## 1."):text.index("## 2.")]
    lines = {l.split("|")[1].strip(): l for l in section1.splitlines() if l.startswith("| v")}
    # v3_t1: agrees (perforated both); v10_t4: not perforated at margin 0.94 -> within scatter
    assert "| perforated | perforated |" in lines["v3_t1"]
    assert "| perforated | no rear damage |" in lines["v10_t4"]
    beyond = text[text.index("Beyond the scatter"):text.index("Within the scatter")]
    within = text[text.index("Within the scatter"):]
    assert "v10_t4: perforation disagrees, within the scatter" in within
    # the study: the test did not perforate v5_t2, we did
    assert "disagrees with the test" in beyond
    # crater depth: the measured 0.5 mm agrees with 0.51, the status-less 3 mm is flagged as such
    assert "crater depth, v1_t4" not in beyond
    assert "no status (older analysis)" in text and "crater depth, v3_t4" in beyond
    # the intact floor stands beside the depth, and as a fraction of Cour-Palais' P_inf at 1 km/s
    section2 = text[text.index("## 2."):text.index("## 3.")]
    v1_line = next(l for l in section2.splitlines() if l.startswith("| v1_t4"))
    p_inf = float(ballistic.crater_depth_mm(1.0))
    assert "| 0.612 |" in v1_line and f"| {0.612 / p_inf:.4g} |" in v1_line
    # a depth with a status other than measured is not used, and nothing prints NaN
    assert "nan" not in text.lower()
    # v5_t2's 0.5 mm hole is below the projectile diameter: outside the physical bound
    assert "hole diameter, v5_t2: bound verdict outside the bound" in beyond
    # the surface-level diameter against P_inf / (0.5-0.6) of a semi-infinite plate: v1_t4's
    # 0.95 mm inside 0.51/0.6 .. 0.51/0.5, v3_t4's 3 mm beyond 1.06/0.5; v3_t1 has none
    section3 = text[text.index("## 3."):text.index("## 4.")]
    rows3 = {l.split("|")[1].strip(): l for l in section3.splitlines() if l.startswith("| v")}
    lo, hi = (float(ballistic.crater_depth_mm(1.0)) / r for r in (0.6, 0.5))
    assert f"| {lo:.2f}-{hi:.2f} | {0.5 / 0.95:.4g} | agrees |" in rows3["v1_t4"]
    assert "crater diameter, v1_t4: surface verdict" not in beyond
    assert "crater diameter, v3_t4: surface verdict disagrees beyond the scatter" in beyond
    assert rows3["v3_t1"].rstrip().endswith("| not checked |")


def test_report_keeps_the_hand_written_part(tmp_path):
    matrix = _matrix(tmp_path, {"v3_t1": _answers("v3_t1", True, 2.2, 5.0)})
    out = tmp_path / "validation.md"
    write_report(matrix, out, tmp_path / "images")
    text = out.read_text()
    assert HAND_BEGIN in text and "Nothing written yet" in text
    mine = "## Why\n\nBecause the plate is 8 mm wide.\n"
    out.write_text(text[:text.index(HAND_BEGIN) + len(HAND_BEGIN)] + "\n" + mine
                   + text[text.index(HAND_END):])
    write_report(matrix, out, tmp_path / "images")
    again = out.read_text()
    assert mine in again and "Nothing written yet" not in again
    assert again.count(HAND_BEGIN) == 1


def test_validate_command(tmp_path, capsys):
    matrix = _matrix(tmp_path, {"v3_t1": _answers("v3_t1", True, 2.2, 5.0)})
    out = tmp_path / "r" / "validation.md"
    assert main(["validate", str(matrix), "--out", str(out), "--images",
                 str(tmp_path / "r" / "img")]) == 0
    assert out.exists() and "validation report" in capsys.readouterr().out
    assert main(["validate", str(tmp_path / "nothing"), "--out", str(out)]) == 1
    assert "answers.json" in capsys.readouterr().err


def _repository_report():
    """The repository's report and plots: (path, bytes, mtime) of each."""
    from analysis.cli import REPO
    files = [REPO / "doc" / "validation.md", *sorted((REPO / "doc" / "images").glob("validation_*"))]
    return [(f, f.read_bytes(), f.stat().st_mtime_ns) for f in files if f.is_file()]


def test_validate_writes_into_the_run_folder_by_default(tmp_path, monkeypatch, capsys):
    """Without --out the report and its plots go into the matrix folder, never into the
    repository's doc/validation.md and doc/images (nor a doc/ of the working directory)."""
    matrix = _matrix(tmp_path, {"v3_t1": _answers("v3_t1", True, 2.2, 5.0)})
    before = _repository_report()
    monkeypatch.chdir(tmp_path)
    assert main(["validate", str(matrix), "--time-study", "none"]) == 0
    assert f"validation report {matrix / 'validation.md'}" in capsys.readouterr().out
    text = (matrix / "validation.md").read_text()
    assert (matrix / "images" / "validation_ballistic_limit.png").stat().st_size > 1000
    assert "](images/validation_ballistic_limit.png)" in text
    # the report names the command that wrote it, with its own --out and no --images
    assert f"analysis validate {matrix} --out {matrix / 'validation.md'} --time-study none`" in text
    assert not (tmp_path / "doc").exists()
    assert _repository_report() == before


def test_validate_out_is_a_report_or_a_folder(tmp_path, capsys):
    matrix = _matrix(tmp_path, {"v3_t1": _answers("v3_t1", True, 2.2, 5.0)})
    # a folder: <DIR>/validation.md and <DIR>/images
    assert main(["validate", str(matrix), "--out", str(tmp_path / "r"), "--time-study",
                 "none"]) == 0
    assert (tmp_path / "r" / "validation.md").is_file()
    assert (tmp_path / "r" / "images" / "validation_hole_diameter.png").is_file()
    # a report: its plots in images/ beside it, unless --images says otherwise
    assert main(["validate", str(matrix), "--out", str(tmp_path / "doc" / "report.md"),
                 "--time-study", "none"]) == 0
    assert (tmp_path / "doc" / "images" / "validation_hole_diameter.png").is_file()
    assert main(["validate", str(matrix), "--out", str(tmp_path / "x.md"), "--images",
                 str(tmp_path / "pictures"), "--time-study", "none"]) == 0
    text = (tmp_path / "x.md").read_text()
    assert "](pictures/validation_hole_diameter.png)" in text
    assert f"--images {tmp_path / 'pictures'}" in text
    capsys.readouterr()


def test_cases_from_folder_names(tmp_path):
    matrix = _matrix(tmp_path, {"v5_t2": _answers("v5_t2", True, 0.5, 2.0),
                                "v3_t1": _answers("v3_t1", True, 2.2, 5.0)})
    cases = read_cases(matrix)
    assert [(c.name, c.speed, c.thickness) for c in cases] == [("v3_t1", 3.0, 1.0),
                                                               ("v5_t2", 5.0, 2.0)]


def test_cases_from_a_kept_copy(tmp_path):
    # doc/data/quick_quarter/<case>/answers.json: the answers without their run
    for name in ("v5_t2", "v3_t1"):
        (tmp_path / "kept" / name).mkdir(parents=True)
        (tmp_path / "kept" / name / "answers.json").write_text(
            json.dumps(_answers(name, True, 0.5, 2.0)))
    assert [c.name for c in read_cases(tmp_path / "kept")] == ["v3_t1", "v5_t2"]


def test_limit_speed_verdict_uses_the_same_thickness_scatter_as_the_case_margin():
    # a 2 mm plate intact at 5 km/s and perforated at 7 km/s: the equation's limit is 3.22 km/s.
    # At 5 km/s t/t_perf = 2 / (1.8 P_inf(5)) = 0.746, inside +-30 % of 1, so the bracket (5, 7]
    # is a disagreement within the scatter too: (1 - 0.3)^(-3/2) x 3.22 = 5.50 km/s > 5
    from analysis.validation import WITHIN, Case, limit_rows
    cases = [Case("v5_t2", 5.0, 2.0, {"perforated": False}),
             Case("v7_t2", 7.0, 2.0, {"perforated": True})]
    (row,) = limit_rows(cases)
    assert row["ours: limit in (km/s)"] == "(5, 7]"
    assert row["verdict"] == WITHIN


@pytest.mark.parametrize("scars10, reproduced", [((1.35, 1.38, 1.45), False),
                                                 ((1.2, 1.6, 2.0), True)])
def test_front_dispersal_at_10_kms_needs_a_growth_beyond_the_lower_speeds(tmp_path, scars10,
                                                                          reproduced):
    # at 3 km/s the largest front scar grows with thickness by x1.08; at 10 km/s x1.07 is no
    # distinct effect, x1.67 is
    cases = {}
    for t, s3, s10 in zip((1, 2, 4), (0.84, 0.88, 0.91), scars10):
        cases[f"v3_t{t}"] = _answers(f"v3_t{t}", t == 1, 2.0 if t == 1 else 0.0, 1.0, scar=s3)
        cases[f"v10_t{t}"] = _answers(f"v10_t{t}", t < 4, 4.0 if t < 4 else 0.0, 5.0, scar=s10)
    out = tmp_path / "doc" / "validation.md"
    write_report(_matrix(tmp_path, cases), out, tmp_path / "doc" / "images")
    row = next(l for l in out.read_text().splitlines() if l.startswith("| at 10 km/s"))
    assert ("reproduced: the largest front ejecta grow" in row) == reproduced
    assert ("**not reproduced**" in row) == (not reproduced)


def test_late_section_reads_each_time_studys_last_answers(tmp_path):
    """Section 7: the time study's last answers against the same references, beside the preset
    matrix's verdict; a case that perforates late is a disagreement there, not in sections 1-4."""
    matrix = _matrix(tmp_path, {
        # 2 mm at 3 km/s: Cour-Palais detached spall (t/t_perf 1.05); at 4 us a scab only
        "v3_t2": _answers("v3_t2", False, 0.0, 0.2),
        "v3_t4": _answers("v3_t4", False, 0.0, 0.0, depth=1.0, status="measured"),
    })
    late = tmp_path / "time"
    for name, t, answers in (
            ("v3_t2", 4.0, _answers("v3_t2", False, 0.0, 0.2)),
            ("v3_t2", 12.0, _answers("v3_t2", True, 0.4, 17.0)),
            ("v3_t4", 4.0, _answers("v3_t4", False, 0.0, 0.0, depth=1.0, status="measured")),
            ("v3_t4", 9.0, _answers("v3_t4", False, 0.0, 0.0, depth=2.0, status="measured"))):
        (late / name).mkdir(parents=True, exist_ok=True)
        (late / name / f"t{t:g}us.json").write_text(json.dumps({**answers, "time_us": t}))
    out = tmp_path / "validation.md"
    write_report(matrix, out, tmp_path / "images", late_dir=late)
    text = out.read_text()
    early = text[text.index("## 1."):text.index("## 7.")]
    section7 = text[text.index("## 7."):text.index("\n## Disagreements")]
    rows = {}                                   # the first table of the section: ballistic
    for line in section7.splitlines():
        if line.startswith("| v"):
            rows.setdefault(line.split("|")[1].strip(), line)
    assert "| 12 |" in rows["v3_t2"] and "| perforated |" in rows["v3_t2"]
    assert rows["v3_t2"].rstrip().endswith("| detached spall |")  # the preset's verdict
    assert "v3_t2: perforation disagrees, within the scatter" in section7
    assert "v3_t2: perforation disagrees" not in early
    # the 4 mm depth read at 9 us: 2.0 mm against P_inf 1.06, beyond; 1.0 at 4 us beside it
    depth_line = next(l for l in section7.splitlines() if l.startswith("| v3_t4 | 9 |")
                      and "measured" in l)
    assert depth_line.rstrip().endswith("| 1 |")
    assert "crater depth (late), v3_t4: verdict disagrees beyond the scatter" in section7
    # the main list of disagreements is the preset's: 1.0 mm at 4 us agrees, nothing late
    main_list = text[text.index("\n## Disagreements"):]
    assert "crater depth, v3_t4" not in main_list and "(late)" not in main_list
    # no time study: no section 7
    write_report(matrix, out, tmp_path / "images", late_dir=None)
    assert "## 7." not in out.read_text() and "--time-study none" in out.read_text()
