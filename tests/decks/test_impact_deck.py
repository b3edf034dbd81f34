"""examples/impact/in.impact (the study's matrix deck) on a tiny plate: it runs to the target
simulated time and prints the ejecta columns; its dump and thermo columns have the readable names
of analysis/columns.py and the dump loads in plain MDAnalysis; a run stopped after two restart
intervals and resumed from its restart file (-var resume yes) ends in the same state as the
uninterrupted run; and scripts/run_matrix.py --dry-run lists the 15 cases and skips a case marked
done."""
from __future__ import annotations

import csv
import json
import os
import re
import subprocess
import sys

import numpy as np
import pytest

from analysis import columns
from analysis.case import load_case
from analysis.dumpio import iter_dump, read_last_frame
from analysis.lammps_log import parse_thermo
from deckrun import LAUNCHER, POTENTIALS, REPO

DECK = REPO / "examples" / "impact" / "in.impact"
RUNNER = REPO / "scripts" / "run_matrix.py"
# quick resolution at dx 0.1 mm on a 2 mm plate: 4908 particles, about 160 steps
TINY = {"resolution": "quick", "dx": 0.1, "side": 2, "thickness": 1, "speed": 5, "time": 0.25,
        "every": 20, "dumpevery": 40, "restartevery": 40, "digits": 17, "potentials": POTENTIALS}
EJECTA = ["front_fragments", "front_ejecta_mass", "rear_fragments", "rear_ejecta_mass",
          "all_fragments", "largest_fragment_mass", "largest_fragment_diameter", "ejecta_momentum",
          "ejecta_kinetic_energy", "lost_mass", "target_mass", "initial_mass", "lodged_fragments",
          "lodged_mass"]
COLUMNS = ("id type x y z vx vy vz density pressure temperature plastic_strain von_mises_stress "
           "smoothing_length fragment_id ejecta_class damage").split()
THERMO = ("Step Time Dt Atoms CPU internal_energy kinetic_energy total_energy max_pressure "
          "max_plastic_strain failed_particles").split() + EJECTA + ["softening_particles",
                                                                    "fracture_energy"]
ENV = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")


def lmp(workdir, variables, *extra, log="log.lammps"):
    """Run the deck file itself (its `jump SELF` labels need a real file) in workdir."""
    workdir.mkdir(parents=True, exist_ok=True)
    command = [str(LAUNCHER), "-in", str(DECK), "-log", log, *extra]
    for name, value in variables.items():
        command += ["-var", name, str(value)]
    proc = subprocess.run(command, cwd=workdir, env=ENV, capture_output=True, text=True, timeout=300)
    output = proc.stdout + proc.stderr
    assert proc.returncode == 0, f"LAMMPS failed ({proc.returncode}):\n{output[-3000:]}"
    return output


@pytest.fixture(scope="module")
def uninterrupted(tmp_path_factory):
    workdir = tmp_path_factory.mktemp("uninterrupted")
    output = lmp(workdir, TINY)
    return workdir, output


def frame_steps(path):
    return [frame.timestep for frame in iter_dump(path)]


def test_tiny_case_reaches_its_time_and_prints_the_ejecta(uninterrupted):
    workdir, output = uninterrupted
    assert "impact: reached t = " in output
    thermo = parse_thermo((workdir / "log.lammps").read_text())
    run = thermo[-1]
    for column in ["Step", "Time", "Dt", "Atoms"] + EJECTA:
        assert column in run.columns, column
        assert np.isfinite(run[column]).all(), column
    first, last = thermo[0], thermo[-1]
    # stops at the first step past the target, whatever the (CFL) time steps were
    assert TINY["time"] * 1e-6 <= last.last("Time") < TINY["time"] * 1e-6 + 2 * last.last("Dt")
    assert (last["Atoms"] == 4908).all()
    # before contact the sphere is the one front-ejecta fragment; mass bookkeeping of the compute
    sphere = 498 * 2785.0 * 1e-12
    assert first["front_fragments"][0] == 1
    assert first["front_ejecta_mass"][0] == pytest.approx(sphere, rel=1e-9)
    total = (last["front_ejecta_mass"] + last["rear_ejecta_mass"] + last["lost_mass"]
             + last["target_mass"] + last["lodged_mass"])
    np.testing.assert_allclose(total, last["initial_mass"], rtol=1e-9)
    assert last["initial_mass"][0] == pytest.approx(4410 * 2703.0e-12 + sphere, rel=1e-9)
    assert last["lost_mass"].max() == 0.0
    # the compute got the geometry's surfaces and initial mass
    assert "plate surfaces -0.001 -0.0001" in (workdir / "log.lammps").read_text()
    # dumps: step 0, every 40 steps, and the final step; restart files; the done marker
    steps = frame_steps(workdir / "dump.impact")
    final = read_last_frame(workdir / "dump.impact")
    assert final.columns == COLUMNS
    assert steps[:-1] == list(range(0, steps[-1], 40)) and steps[-1] == int(last.last("Step"))
    # no ITEM: TIME in the dump (MDAnalysis reads it); the analysis takes the time from the log
    assert final.time is None
    assert load_case(workdir).frame.time == pytest.approx(last.last("Time"), rel=1e-9)
    assert (workdir / "restart.final").is_file()
    done = (workdir / "impact.done").read_text().split()
    assert done[0] == "step" and int(done[1]) == steps[-1]
    restarts = sorted(p.name for p in workdir.glob("restart.[0-9]*"))
    assert len(restarts) == 2            # the last two are kept


def atoms_headers(dump):
    """The column names of every frame's ITEM: ATOMS line, as the file has them."""
    return [line.split()[2:] for line in dump.read_text().splitlines()
            if line.startswith("ITEM: ATOMS")]


def thermo_headers(log):
    """The words of every thermo header line of the log, as LAMMPS printed them."""
    return [line.split() for line in log.read_text().splitlines()
            if line.split()[:2] == ["Step", "Time"]]


def test_dump_and_thermo_columns_have_readable_names(uninterrupted):
    """Every frame's header (the final frame's `dump fin` too) and every thermo table of the log
    have the names of analysis/columns.py, not LAMMPS' f_sph[k], c_ej[k], f_damage[k]."""
    workdir, _ = uninterrupted
    headers = atoms_headers(workdir / "dump.impact")
    assert len(headers) == len(frame_steps(workdir / "dump.impact")) >= 3
    assert all(h == COLUMNS for h in headers), headers[-1]
    assert COLUMNS[8:] == [c.name for c in columns.DUMP]
    tables = thermo_headers(workdir / "log.lammps")
    assert len(tables) >= 2 and all(t == THERMO for t in tables), tables[-1]
    assert THERMO[5:] == [c.name for c in columns.THERMO]
    assert not any("[" in word for t in tables for word in t)


def test_deck_dump_loads_in_mdanalysis(uninterrupted):
    """Debian's MDAnalysis 2.4 reads the deck's dump as it is, with no edit and no option but
    the format: every frame, atom IDs, types, positions as dumped (less the box's lower corner)
    and velocities."""
    import MDAnalysis
    workdir, _ = uninterrupted
    frames = list(iter_dump(workdir / "dump.impact"))
    universe = MDAnalysis.Universe(str(workdir / "dump.impact"), format="LAMMPSDUMP")
    assert universe.trajectory.n_frames == len(frames)
    ts = universe.trajectory[-1]
    last = frames[-1]
    assert ts.data["step"] == last.timestep and ts.n_atoms == last.natoms
    by_id = np.argsort(last["id"])
    assert np.array_equal(universe.atoms.ids, last["id"][by_id].astype(int))   # sorted by ID
    assert sorted(set(universe.atoms.types)) == ["1", "2"]
    assert list(universe.atoms.types) == [str(int(t)) for t in last["type"][by_id]]
    lower = last.box[:, 0]           # MDAnalysis 2.4 moves the box's lower corner to the origin
    expected = np.column_stack([last[c] for c in "xyz"])[by_id] - lower
    np.testing.assert_allclose(universe.atoms.positions, expected, rtol=1e-6, atol=1e-9)
    assert ts.has_velocities
    velocities = np.column_stack([last[c] for c in ("vx", "vy", "vz")])[by_id]
    np.testing.assert_allclose(ts.velocities, velocities, rtol=1e-6, atol=1e-3)
    assert np.abs(velocities).max() > 1000.0
    # and the analysis' MDAnalysis reader gives the numpy reader's answers' inputs
    mda, numpy_case = load_case(workdir, reader="mdanalysis"), load_case(workdir)
    order = np.argsort(numpy_case.frame["id"])
    for column in ("ejecta_class", "fragment_id", "damage"):
        assert np.array_equal(mda.frame[column], numpy_case.frame[column][order]), column


def test_axisymmetric_deck_names_its_columns_and_loads_in_mdanalysis(tmp_path):
    """A few steps of the axisymmetric model: its dump adds the ring masses as `mass` (LAMMPS'
    name, OVITO's Mass), and MDAnalysis reads it as it is (every mass guessed 1: it reads no
    mass column)."""
    import MDAnalysis
    lmp(tmp_path, {"symmetry": "axisymmetric", "time": 0.02, "every": 5, "dumpevery": 5,
                   "potentials": POTENTIALS})
    headers = atoms_headers(tmp_path / "dump.impact")
    assert len(headers) >= 2 and all(h == COLUMNS + ["mass"] for h in headers), headers[-1]
    assert all(t == THERMO for t in thermo_headers(tmp_path / "log.lammps"))
    last = read_last_frame(tmp_path / "dump.impact")
    universe = MDAnalysis.Universe(str(tmp_path / "dump.impact"), format="LAMMPSDUMP")
    ts = universe.trajectory[-1]
    assert ts.data["step"] == last.timestep and ts.n_atoms == last.natoms
    by_id = np.argsort(last["id"])
    np.testing.assert_allclose(ts.positions[:, 1], (last["y"] - last.box[1, 0])[by_id],
                               rtol=1e-6, atol=1e-9)
    np.testing.assert_allclose(ts.velocities[:, 1], last["vy"][by_id], rtol=1e-6, atol=1e-3)
    assert (universe.atoms.masses == 1.0).all() and last["mass"].std() > 0
    assert load_case(tmp_path).axisymmetric


def test_stopped_run_resumes_to_the_same_final_state(uninterrupted, tmp_path):
    reference, _ = uninterrupted
    # stop after two chunks of 40 steps, as a job that ran out of time would
    out = lmp(tmp_path, dict(TINY, chunks=2))
    assert "impact: stopped after 2 chunks at step 80" in out
    assert not (tmp_path / "impact.done").exists() and (tmp_path / "restart.80").is_file()
    # resume: -log none, the deck appends to log.lammps itself
    out = lmp(tmp_path, dict(TINY, resume="yes"), log="none")
    assert "impact: reached t = " in out
    a = read_last_frame(reference / "dump.impact")
    b = read_last_frame(tmp_path / "dump.impact")
    assert a.timestep == b.timestep
    assert (load_case(tmp_path).frame.time
            == pytest.approx(load_case(reference).frame.time, rel=1e-9))
    assert np.array_equal(a["id"], b["id"])
    xa = np.column_stack([a[c] for c in "xyz"])
    xb = np.column_stack([b[c] for c in "xyz"])
    assert np.abs(xa - xb).max() <= 1e-9 * np.abs(xa).max()
    for column in ("vx", "vy", "vz", "density", "plastic_strain", "damage"):
        scale = max(np.abs(a[column]).max(), 1e-30)
        assert np.abs(a[column] - b[column]).max() <= 1e-6 * scale, column
    # one dump with the same frames (none twice), one log with both parts
    assert frame_steps(tmp_path / "dump.impact") == frame_steps(reference / "dump.impact")
    log = (tmp_path / "log.lammps").read_text()
    assert "impact: stopped after 2 chunks" in log and "impact: reached t = " in log
    # the resumed part names its columns as the first one
    assert all(h == COLUMNS for h in atoms_headers(tmp_path / "dump.impact"))
    assert all(t == THERMO for t in thermo_headers(tmp_path / "log.lammps"))


def test_resume_with_other_geometry_is_refused(uninterrupted, tmp_path):
    reference, _ = uninterrupted
    (tmp_path / "restart.final").write_bytes((reference / "restart.final").read_bytes())
    command = [str(LAUNCHER), "-in", str(DECK), "-log", "none", "-var", "resume", "yes",
               "-var", "restart_file", "restart.final", "-var", "dx", "0.125",
               "-var", "potentials", str(POTENTIALS)]
    proc = subprocess.run(command, cwd=tmp_path, env=ENV, capture_output=True, text=True, timeout=120)
    assert proc.returncode != 0
    assert "other particle masses" in proc.stdout + proc.stderr


def load_runner():
    """scripts/run_matrix.py as a module (its settings and record checks)."""
    import importlib.util
    spec = importlib.util.spec_from_file_location("run_matrix", RUNNER)
    module = importlib.util.module_from_spec(spec)
    sys.modules["run_matrix"] = module          # its dataclasses look themselves up there
    spec.loader.exec_module(module)
    return module


def test_deck_writes_a_complete_run_record(tmp_path):
    """run.json at the start of a new run (state started) and at the target time (state done,
    after a resume): valid JSON with every setting the runner compares, the values given, and
    what the runner would ask for the same case (no difference)."""
    given = dict(TINY, dx=0.25, time=0.05, every=10, restartevery=10, diameter=0.75,
                 edges="free", softening="off", commit="abc1234", material_sha256="0" * 64)
    out = lmp(tmp_path, dict(given, chunks=1))
    assert "impact: stopped after 1 chunks" in out
    started = json.loads((tmp_path / "run.json").read_text())
    assert started["state"] == "started" and started["time"]["step"] == 0
    lmp(tmp_path, dict(given, resume="yes"), log="none")
    record = json.loads((tmp_path / "run.json").read_text())
    assert record["schema_version"] == 1 and record["state"] == "done"
    assert record["time"]["time_us"] >= record["time"]["target_time_us"] == 0.05
    assert record["time"]["step"] == int((tmp_path / "impact.done").read_text().split()[1])
    case, physics = record["case"], record["physics"]
    assert (case["dx_mm"], case["side_mm"], case["diameter_mm"], case["edges"]) == (0.25, 2, 0.75,
                                                                                     "free")
    assert physics == {"temperature": "thermal", "melt": "lindemann", "spall": "material",
                       "softening": "off", "friction": 0.0, "slab_speed_m_s": 0.0,
                       "lodged_speed_m_s": 100.0}
    assert case["material_file"] == f"{POTENTIALS}/Al_literature.sphimpact"
    assert case["material_sha256"] == "0" * 64 and record["software"]["commit"] == "abc1234"
    assert record["software"]["lammps_version"] > 20200000
    assert record["particles"]["total"] == record["particles"]["plate"] + record["particles"]["sphere"]
    run_matrix = load_runner()
    assert set(run_matrix.recorded_settings(record)) == {k for k, _, _ in run_matrix.SETTINGS}
    args = run_matrix.parse_args(["--speeds", "5", "--thicknesses", "1", "--time", "0.05"]
                                 + [f"--var={k}={given[k]}" for k in
                                    ("dx", "side", "diameter", "edges", "softening")])
    asked = run_matrix.Case(run_matrix.asked_settings(5.0, 1.0, args), tmp_path,
                            material_sha256="0" * 64)
    assert run_matrix.record_mismatch(asked, record) is None
    assert run_matrix.case_state(asked, 0.05).kind == "done"
    asked.settings["diameter_mm"] = 1.0
    assert run_matrix.record_mismatch(asked, record) == "diameter_mm 0.75 instead of 1"


def runner(*args, timeout=60):
    proc = subprocess.run([sys.executable, str(RUNNER), *map(str, args)], capture_output=True,
                          text=True, timeout=timeout)
    return proc.returncode, proc.stdout + proc.stderr


def test_matrix_dry_run_lists_15_cases_and_skips_done(tmp_path):
    out = tmp_path / "runs"
    done = out / "quick" / "v5_t2"
    done.mkdir(parents=True)
    (done / "impact.done").write_text("step 4000 time_us 10.0001 target_us 10 particles 131718\n")
    # the deck's run record of the finished case (analysis/tests/synth_dumps.py writes the same)
    sys.path.insert(0, str(REPO / "analysis" / "tests"))
    from synth_dumps import write_run_record
    write_run_record(done, time_us=10.0, step=4000, particles=131718, speed_km_s=5.0,
                     thickness_mm=2.0)
    stopped = out / "quick" / "v7_t4"
    stopped.mkdir()
    (stopped / "restart.1000").write_bytes(b"")
    (stopped / "restart.2000").write_bytes(b"")
    before = sorted(p.relative_to(out) for p in out.rglob("*"))
    rc, text = runner("--dry-run", "--resolution", "quick", "--out", out)
    assert rc == 0, text
    lines = [l for l in text.splitlines() if l.startswith("[")]
    assert len(lines) == 15
    names = {f"v{v}_t{t}" for v in (1, 3, 5, 7, 10) for t in (1, 2, 4)}
    row = {re.search(r"\] (\S+)", l).group(1): l for l in lines}
    assert set(row) == names
    assert "skipped (done" in row["v5_t2"]
    assert "would resume from restart.2000" in row["v7_t4"]
    assert "would run" in row["v1_t1"] and "34,056 particles" in row["v1_t1"]
    assert "135,456 particles" in row["v10_t4"]
    assert sum("would run" in l for l in lines) == 13
    # a longer --time makes the done case one to extend; the dry run touches nothing
    rc, text = runner("--dry-run", "--out", out, "--time", 20, "--speeds", "5", "--thicknesses", "2")
    assert "would extend from restart.final" in text
    assert sorted(p.relative_to(out) for p in out.rglob("*")) == before
    rc, text = runner("--dry-run", "--resolution", "paper", "--out", out, "--thicknesses", "1,4",
                      "--speeds", "10")
    assert "3,220,160 particles" in text and "12,868,220 particles" in text


# ----------------------------------------------------------------------------- symmetric models

def deck_error(workdir, variables):
    workdir.mkdir(parents=True, exist_ok=True)
    command = [str(LAUNCHER), "-in", str(DECK), "-log", "none"]
    for name, value in variables.items():
        command += ["-var", name, str(value)]
    proc = subprocess.run(command, cwd=workdir, env=ENV, capture_output=True, text=True, timeout=120)
    return proc.returncode, proc.stdout + proc.stderr


def test_quarter_and_half_models_are_the_full_model_on_their_lattice(tmp_path):
    """The tiny case as a quarter, a half and a full model on the quarter's lattice (sites at
    half-spacings from x = 0 and y = 0): a quarter (half) of the particles, the same full-model
    ejecta, target and initial masses, and a quarter (half) of the energies, to round-off."""
    short = dict(TINY, time=0.15, every=10, dumpevery=0)
    runs = {}
    for name, extra in (("full", dict(symmetry="none", xshift=0.5, yshift=0.5, zshift=-0.5)),
                        ("half", dict(symmetry="half", xshift=0.5, zshift=-0.5)),
                        ("quarter", dict(symmetry="quarter"))):
        output = lmp(tmp_path / name, dict(short, **extra))
        runs[name] = (parse_thermo((tmp_path / name / "log.lammps").read_text())[-1], output)
    full = runs["full"][0]
    for name, parts in (("half", 2), ("quarter", 4)):
        run, output = runs[name]
        assert run.last("Atoms") * parts == full.last("Atoms")
        assert f"symmetry {name}" in (tmp_path / name / "impact.done").read_text()
        assert f"sph/ejecta: symmetry {name}" in output
        for column in ("front_ejecta_mass", "rear_ejecta_mass", "target_mass", "initial_mass",
                       "lodged_mass"):
            np.testing.assert_allclose(run[column], full[column], rtol=1e-9,
                                       atol=1e-9 * full.last("initial_mass"),
                                       err_msg=f"{name} {column}")
        for column in ("front_fragments", "rear_fragments", "all_fragments"):
            np.testing.assert_array_equal(run[column], full[column], err_msg=f"{name} {column}")
        np.testing.assert_allclose(parts * run["total_energy"], full["total_energy"], rtol=1e-9)
        np.testing.assert_allclose(parts * run["failed_particles"], full["failed_particles"],
                                   rtol=0)
        total = (run["front_ejecta_mass"] + run["rear_ejecta_mass"] + run["lost_mass"]
                 + run["target_mass"] + run["lodged_mass"])
        np.testing.assert_allclose(total, run["initial_mass"], rtol=1e-12)
    # the projectile has hit: there is damage and ejecta to compare
    assert full.last("failed_particles") > 0


@pytest.mark.parametrize("variables, message", [
    (dict(symmetry="quarter", x0=0.3), "symmetry quarter needs the sphere on the axis: x0 0.3 y0 0 mm is off-axis"),
    (dict(symmetry="quarter", y0=-0.2), "symmetry quarter needs the sphere on the axis: x0 0 y0 -0.2 mm is off-axis"),
    (dict(symmetry="half", y0=0.1), "symmetry half needs the impact point in the plane y = 0: y0 0.1 mm"),
    (dict(symmetry="eighth"), "symmetry eighth is not none, half, quarter or axisymmetric"),
    (dict(symmetry="quarter", xshift=0), "particle(s) lie exactly on the plane and would coincide"),
    (dict(balance="rcb"), "balance rcb is not shift or none"),
    (dict(angle=90), "angle 90 is not in [0, 90) degrees"),
    (dict(angle=-5), "angle -5 is not in [0, 90) degrees"),
    (dict(symmetry="quarter", angle=30), "an oblique impact (angle 30) is not symmetric about "
     "x = 0: symmetry quarter cannot model it"),
    (dict(symmetry="axisymmetric", angle=30), "an oblique impact (angle 30) is not symmetric "
     "about x = 0: symmetry axisymmetric cannot model it"),
])
def test_bad_symmetric_decks(tmp_path, variables, message):
    rc, output = deck_error(tmp_path, dict(TINY, **variables))
    assert rc != 0 or "ERROR" in output
    assert message in output, output[-2000:]


@pytest.mark.parametrize("symmetry", ["half", "none"])
def test_oblique_impact_starts_on_a_trajectory_through_the_impact_point(tmp_path, symmetry):
    """-var angle: the sphere moves at the impact speed, at the angle from the plate normal in the
    x-z plane, and its centre's trajectory brings the sphere (radius diameter/2) to the plate's
    front face (half a spacing above the front row of sites) at the impact point x0. Computed
    here from the particles of the first frame, not with the deck's formula."""
    angle, x0, speed = 30.0, 0.2e-3, 5000.0
    given = dict(TINY, symmetry=symmetry, angle=angle, x0=x0 * 1e3, time=0.005, dumpevery=0)
    lmp(tmp_path / symmetry, given)
    frame = next(iter_dump(tmp_path / symmetry / "dump.impact"))
    ball = frame["type"] == 2
    dx = TINY["dx"] * 1e-3
    theta = np.radians(angle)
    for column, expected in (("vx", speed * np.sin(theta)), ("vy", 0.0),
                             ("vz", -speed * np.cos(theta))):
        np.testing.assert_allclose(frame[column][ball], expected, rtol=1e-12, atol=1e-9,
                                   err_msg=column)
    record = json.loads((tmp_path / symmetry / "run.json").read_text())
    assert record["case"]["angle_deg"] == angle
    plate = frame["type"] == 1
    face = frame["z"][plate].max() + 0.5 * dx
    xc, zc = frame["x"][ball].mean(), frame["z"][ball].mean()
    t_contact = (zc - 0.5 * TINY.get("diameter", 1) * 1e-3 - face) / (speed * np.cos(theta))
    assert t_contact > 0
    x_contact = xc + speed * np.sin(theta) * t_contact
    assert abs(x_contact - x0) < 0.25 * dx, (x_contact, x0)


def test_friction_reaches_fix_sph_damage_and_needs_the_crack_band(tmp_path):
    """-var friction: fix sph/damage's friction with the crack band (its log line), in the run
    record; with softening off the fix's own error, not a silently frictionless run."""
    given = dict(TINY, dx=0.25, time=0.02, friction=0.6)
    out = lmp(tmp_path / "with", given)
    assert "friction 0.6" in out
    assert json.loads((tmp_path / "with" / "run.json").read_text())["physics"]["friction"] == 0.6
    rc, output = deck_error(tmp_path / "off", dict(given, softening="off"))
    assert rc != 0 or "ERROR" in output
    assert "Fix sph/damage friction needs softening crack_band" in output, output[-2000:]


def test_matrix_runner_symmetry(tmp_path):
    out = tmp_path / "runs"
    rc, text = runner("--dry-run", "--out", out, "--speeds", "5", "--thicknesses", "1",
                      "--symmetry", "quarter")
    assert rc == 0, text
    # the counts the deck's check prints: 8192 plate + 67 sphere sites
    assert "8,259 particles" in text and str(out / "quick_quarter" / "v5_t1") in text
    rc, text = runner("--dry-run", "--out", out, "--speeds", "5", "--thicknesses", "1",
                      "--symmetry", "half")
    assert "16,774 particles" in text and "quick_half" in text
    # a done full-model case is not taken for a quarter one
    done = out / "quick_quarter" / "v5_t1"
    done.mkdir(parents=True)
    (done / "impact.done").write_text("step 400 time_us 4.0001 target_us 4 particles 34056 "
                                      "speed_km_s 5 thickness_mm 1 dx_mm 0.125 side_mm 8 "
                                      "materials literature symmetry none\n")
    (done / "restart.final").write_bytes(b"")
    rc, text = runner("--dry-run", "--out", out, "--speeds", "5", "--thicknesses", "1",
                      "--symmetry", "quarter")
    assert "symmetry none instead of quarter" in text
    rc, text = runner("--dry-run", "--symmetry", "eighth")
    assert rc != 0 and "invalid choice: 'eighth'" in text


def test_stopped_quarter_model_resumes_to_the_same_final_state(tmp_path):
    """The resume path of a quarter model (the plate count check and the planes again after
    read_restart): the same final state as the uninterrupted run."""
    quarter = dict(TINY, symmetry="quarter")
    lmp(tmp_path / "whole", quarter)
    out = lmp(tmp_path / "split", dict(quarter, chunks=2))
    assert "impact: stopped after 2 chunks at step 80" in out
    out = lmp(tmp_path / "split", dict(quarter, resume="yes"), log="none")
    assert "impact: reached t = " in out
    a = read_last_frame(tmp_path / "whole" / "dump.impact")
    b = read_last_frame(tmp_path / "split" / "dump.impact")
    assert a.timestep == b.timestep and np.array_equal(a["id"], b["id"])
    xa = np.column_stack([a[c] for c in "xyz"])
    xb = np.column_stack([b[c] for c in "xyz"])
    assert np.abs(xa - xb).max() <= 1e-9 * np.abs(xa).max()
    assert (xa[:, :2] > 0).all()      # nothing crossed the planes
    assert "symmetry quarter" in (tmp_path / "split" / "impact.done").read_text()


def test_matrix_runner_extends_a_case_until_converged_or_the_cap(tmp_path):
    """--converge: a case that is not converged at --time is extended by --growth up to --cap,
    each judgment recorded; a second invocation judges from the cache and runs nothing."""
    out = tmp_path / "runs"
    args = ("--out", out, "--speeds", "5", "--thicknesses", "1", "--var", "dx=0.25",
            "--var", "side=4", "--time", "0.6", "--converge", "0.02", "--cap", "1.4",
            "--growth", "1.5", "--every", "20")
    rc, text = runner(*args, timeout=600)
    assert rc == 0, text
    folder = out / "quick" / "v5_t1_dx0.25_side4"       # the case's folder names its settings
    record = json.loads((folder / "run_matrix.json").read_text())
    judged = record["readouts"]
    # the crater and the hole of a 5 km/s impact still grow at 0.6 us: extended to 0.9, then 1.35
    assert not judged[0]["converged"] and judged[0]["time_us"] == pytest.approx(0.6, abs=0.02)
    assert [r["kind"] for r in record["runs"]][:2] == ["new", "extend"]
    last = judged[-1]
    assert last["converged"] or last["time_us"] == pytest.approx(1.4, abs=0.02)
    assert last["time_us"] <= 1.4 + 0.02
    assert all(b["time_us"] > a["time_us"] for a, b in zip(judged, judged[1:]))
    # every frame of the window judged: one dump frame per thermo row
    readout = json.loads((folder / "analysis" / "readout.json").read_text())
    assert readout["frames_in_window"] >= 3
    rows = {r["case"]: r for r in csv.DictReader(open(out / "quick" / "summary.csv"))}
    assert rows[folder.name]["converged"] == ("yes" if last["converged"] else "no")
    assert float(rows[folder.name]["readout_us"]) == pytest.approx(last["time_us"], rel=1e-3)
    rc, text = runner(*args)
    assert rc == 0 and "skipped (done" in text and "running" not in text
    assert len(json.loads((folder / "run_matrix.json").read_text())["readouts"]) == len(judged)
    rc, text = runner(*args, "--growth", "1")
    assert rc != 0 and "--growth 1: expected a factor > 1" in text


def test_iso11227_preset_takes_the_standard_target_and_refuses_other_cases(tmp_path):
    """-var test iso11227: the plate of ISO 11227's reference test (50 mm side unless given, here
    in the axisymmetric model, a disc of radius 25 mm: 100 rings of 0.25 mm) and a clear error for
    a case outside the test's conditions, each naming the value."""
    base = dict(TINY, dx=0.25, symmetry="axisymmetric", check="yes", test="iso11227")
    del base["side"]
    output = lmp(tmp_path / "iso", base)
    assert re.search(r"plate 100 x 1 x 4 sites", output), output[-2000:]
    output = lmp(tmp_path / "wide", dict(base, side=60))
    assert re.search(r"plate 120 x 1 x 4 sites", output), output[-2000:]
    for variables, message in (
            (dict(speed=3), "test iso11227 needs an impact speed of 5 km/s or more, not speed 3"),
            (dict(diameter=2), "test iso11227 needs a sphere of diameter 1 +- 0.1 mm, not diameter 2"),
            (dict(side=20), "test iso11227 needs a target of at least 50 x 50 mm, not side 20"),
            (dict(edges="free"), "test iso11227 holds the target by its edges, not edges free"),
            (dict(test="astm"), "test astm is not none or iso11227")):
        rc, output = deck_error(tmp_path / "bad", dict(base, **variables))
        assert rc != 0 or "ERROR" in output
        assert message in output, output[-2000:]
