"""Readable column names (analysis/columns.py): the impact deck writes the names of the tables,
and a case written with the readable names gives the same answers as the same case written with
LAMMPS' old names (f_sph[k], c_ej[k], f_damage[k], c_pmax, c_epsmax), in the dump, in the log or
in both; the readers find a column under either name."""
import importlib.util
import json
import re
from pathlib import Path

import numpy as np
import pytest

import analysis
from analysis import columns
from analysis.case import load_case
from analysis.dumpio import DumpFormatError, read_frame, read_last_frame
from analysis.lammps_log import parse_thermo
from analysis.mda_reader import mdanalysis_problems
from analysis.pipeline import analyse
from analysis.readout import frame_answers
from analysis.summary import summarise
from synth_dumps import (DX, M1, M2, RZ_COLUMNS, first_frame, join, lattice_plate, particles,
                         rings, rz_first_frame, rz_plate, write_dump, write_log, write_rz_case)

REPO = Path(analysis.__file__).resolve().parent.parent
DECK = REPO / "examples" / "impact" / "in.impact"
STEP = 800
# the deck's dump columns in their old names
OLD_DUMP = ["id", "type", "x", "y", "z", "vx", "vy", "vz", "f_sph[1]", "f_sph[2]", "f_sph[3]",
            "f_sph[4]", "f_sph[6]", "f_sph[8]", "c_ej[1]", "c_ej[2]", "f_damage[1]"]


# ----------------------------------------------------------------------------- the deck's names

def _deck_text() -> str:
    """The deck with its continuation lines joined."""
    return re.sub(r"&\s*\n\s*", " ", DECK.read_text())


def test_the_deck_names_its_columns_as_the_tables():
    text = _deck_text()
    dnames = re.search(r'^variable dnames string "([^"]*)"', text, re.M).group(1)
    dump = re.findall(r"colname (\S+) (\S+)", dnames)
    assert dump == [(c.old, c.name) for c in columns.DUMP]
    thermo_modify = [line for line in text.splitlines()
                     if line.startswith("thermo_modify") and "colname" in line]
    assert len(thermo_modify) == 1
    thermo = re.findall(r"colname (\S+) (\S+)", thermo_modify[0])
    assert thermo == [(c.old, c.name) for c in columns.THERMO]
    # every fix/compute column of the dump and of the thermo line has its readable name, in order
    dcols = re.search(r'^variable dcols3d string "([^"]*)"', text, re.M).group(1).split()
    assert dcols == OLD_DUMP
    assert [c for c in dcols if c[:2] in ("f_", "c_")] == [c.old for c in columns.DUMP]
    style = re.search(r"^thermo_style\s+custom\s+(.*)$", text, re.M).group(1).split()
    assert style[:5] == ["step", "time", "dt", "atoms", "cpu"]
    assert style[5:] == [c.old for c in columns.THERMO]


def test_names_are_snake_case_and_unique():
    for table in (columns.DUMP, columns.THERMO):
        names = [c.name for c in table]
        assert len(set(names)) == len(names)
        assert all(re.fullmatch(r"[a-z][a-z_]*[a-z]", n) for n in names), names
        assert len({c.old for c in table}) == len(table)
    # LAMMPS' own names are not taken
    lammps = {"id", "type", "x", "y", "z", "vx", "vy", "vz", "mass", "Step", "Time", "Dt", "Atoms",
              "CPU"}
    assert not lammps & {c.name for c in columns.DUMP + columns.THERMO}
    assert columns.dump_alias("density") == "f_sph[1]"
    assert columns.dump_alias("f_sph[1]") == "density"
    assert columns.thermo_alias("f_sph[1]") == "internal_energy"
    assert columns.dump_alias("x") is None and columns.thermo_alias("Time") is None


# ----------------------------------------------------------------------------- synthetic cases

def _deck_columns(data: dict, damage: float = 0.0) -> dict:
    """The deck's other per-atom columns (old names) for particles() data."""
    n = len(data["x"])
    rng = np.random.default_rng(n)
    return dict(data, **{"f_sph[2]": rng.uniform(-1e8, 1e9, n),
                         "f_sph[3]": rng.uniform(300, 900, n),
                         "f_sph[4]": rng.uniform(0, 2, n), "f_sph[6]": rng.uniform(0, 3e8, n),
                         "f_sph[8]": np.full(n, 1.2 * DX),
                         "f_damage[1]": np.where(data["c_ej[2]"] > 0, 1.0, damage)})


def _last():
    x, y, z = lattice_plate(10, 4)
    target = particles(x, y, z - 6 * DX)
    front = join(particles(np.arange(7) * DX, np.zeros(7), np.full(7, 1e-3), cls=1,
                           v=(0, 0, 900.0), fragment=np.array([11, 11, 11, 12, 12, 13, 13])),
                 particles(np.zeros(2), np.ones(2) * DX, np.full(2, 1e-3), type_=2, cls=1,
                           v=(0, 0, 300.0), fragment=13))
    rear = join(particles(np.arange(5) * DX, np.zeros(5), np.full(5, -3e-3), cls=2,
                          v=(0, 0, -2000.0), fragment=21),
                particles(np.zeros(4), np.ones(4) * DX, np.full(4, -3e-3), type_=2, cls=2,
                          v=(0, 0, -1500.0), fragment=22))
    return join(target, front, rear), len(x)


def write_old_case(folder: Path) -> Path:
    """A 3D case as the deck wrote it before it named its columns: every dump column and every
    thermo column of the deck under LAMMPS' names."""
    folder.mkdir(parents=True)
    last, n_plate = _last()
    write_dump(folder / "dump.impact", [(0, 0.0, _deck_columns(first_frame(10, 4))),
                                        (STEP, 1e-6, _deck_columns(last, damage=0.3))],
               columns=OLD_DUMP)
    front, rear, target = 7 * M1 + 2 * M2, 5 * M1 + 4 * M2, n_plate * M1
    values = {"f_sph[1]": 1.5, "f_sph[2]": 2.5, "f_sph[3]": 4.0, "c_pmax": 3.2e10,
              "c_epsmax": 2.5, "f_damage": 21, "c_ej[1]": 3, "c_ej[2]": front, "c_ej[3]": 2,
              "c_ej[4]": rear, "c_ej[5]": 6, "c_ej[6]": 3 * M1, "c_ej[7]": 1.2e-4,
              "c_ej[8]": 1e-3, "c_ej[9]": 40.0, "c_ej[10]": 0.0, "c_ej[11]": target,
              "c_ej[12]": front + rear + target, "c_ej[13]": 0, "c_ej[14]": 0.0, "f_damage[2]": 4,
              "f_damage[3]": 0.02}
    write_log(folder / "log.lammps", STEP, values, surfaces=(-10 * DX, -7 * DX),
              initial_mass=front + rear + target)
    return folder


def renamed(folder: Path, to: Path, dump: bool = True, log: bool = True) -> Path:
    """A copy of a case folder with the readable names in the dump's ATOMS lines (dump) and in
    the log's thermo header (log); the numbers are the same text."""
    to.mkdir(parents=True)
    old_to_new_dump = {c.old: c.name for c in columns.DUMP}
    old_to_new_thermo = {c.old: c.name for c in columns.THERMO}
    for path in folder.iterdir():
        text = path.read_text()
        if path.name.startswith("dump") and dump:
            text = re.sub(r"^ITEM: ATOMS .*$", lambda m: " ".join(
                old_to_new_dump.get(w, w) for w in m.group(0).split()), text, flags=re.M)
        if path.name.startswith("log") and log:
            text = re.sub(r"^\s*Step\s.*$", lambda m: "   ".join(
                old_to_new_thermo.get(w, w) for w in m.group(0).split()), text, flags=re.M)
        (to / path.name).write_text(text)
    return to


def _same(a: dict, b: dict):
    assert json.dumps(a, sort_keys=True, default=str) == json.dumps(b, sort_keys=True, default=str)


@pytest.fixture(scope="module")
def cases(tmp_path_factory):
    """The same 3D case with old names, readable names, and each mixed with the other's log."""
    root = tmp_path_factory.mktemp("names")
    old = write_old_case(root / "old" / "v5_t1")
    return {"old": old,
            "new": renamed(old, root / "new" / "v5_t1"),
            "new dump, old log": renamed(old, root / "mixed1" / "v5_t1", log=False),
            "old dump, new log": renamed(old, root / "mixed2" / "v5_t1", dump=False)}


def test_the_renamed_case_has_the_readable_names(cases):
    header = read_last_frame(cases["new"] / "dump.impact").columns
    assert header == OLD_DUMP[:8] + [c.name for c in columns.DUMP]
    thermo = parse_thermo((cases["new"] / "log.lammps").read_text())[-1]
    assert thermo.columns == ["Step", "Time", "Atoms"] + [c.name for c in columns.THERMO]
    old = parse_thermo((cases["old"] / "log.lammps").read_text())[-1]
    assert "c_ej[2]" in old.columns and "front_ejecta_mass" not in old.columns


@pytest.mark.filterwarnings("ignore:divide by zero")    # the synthetic log's zero first row
@pytest.mark.parametrize("name", ["new", "new dump, old log", "old dump, new log"])
def test_identical_answers_with_either_names(cases, name):
    reference, other = load_case(cases["old"]), load_case(cases[name])
    assert reference.class_column == other.class_column == "ejecta_class"
    assert reference.fragment_column == other.fragment_column == "fragment_id"
    assert reference.damage_column == other.damage_column == "damage"
    assert np.array_equal(reference.damage, other.damage) and reference.damage.max() == 1.0
    answers = analyse(reference)
    assert answers["log_check_max_rel_diff"] < 1e-12, answers["log_check_worst"]
    assert answers["front_ejecta_mass_mg"] > 0 and answers["rear_ejecta_mass_mg"] > 0
    _same(answers, analyse(other))
    read_out = frame_answers(reference)
    assert read_out["largest_fragment_mass_mg"] == pytest.approx(3 * M1 * 1e6)
    _same(read_out, frame_answers(other))
    table = summarise(str(cases["old"] / "log.lammps"), str(cases["old"] / "dump.impact"))
    assert ("peak pressure (GPa)", "32.0") in table and ("max plastic strain", "2.50") in table
    assert ("internal energy at end (J)", "1.5") in table
    assert table == summarise(str(cases[name] / "log.lammps"), str(cases[name] / "dump.impact"))


@pytest.mark.filterwarnings("ignore:divide by zero")
def test_a_run_resumed_with_the_naming_deck(cases, tmp_path):
    """A run begun before the deck named its columns and resumed with it: its dump's first frame
    and first thermo table have the old names, the frames and tables it appended the new ones."""
    old, new = (cases[k] / "dump.impact" for k in ("old", "new"))
    first = old.read_text().split("ITEM: TIME\n")[1]
    last = new.read_text().split("ITEM: TIME\n")[2]
    folder = tmp_path / "v5_t1"
    folder.mkdir()
    (folder / "dump.impact").write_text("ITEM: TIME\n" + first + "ITEM: TIME\n" + last)
    log = (cases["new"] / "log.lammps").read_text()
    (folder / "log.lammps").write_text((cases["old"] / "log.lammps").read_text()
                                       + log[re.search(r"^\s*Step\s", log, re.M).start():])
    headers = [l.split()[2:] for l in (folder / "dump.impact").read_text().splitlines()
               if l.startswith("ITEM: ATOMS")]
    assert headers[0] == OLD_DUMP and headers[1][8:] == [c.name for c in columns.DUMP]
    assert len(parse_thermo((folder / "log.lammps").read_text())) == 2
    _same(analyse(load_case(cases["old"])), analyse(load_case(folder)))


def test_regression_collector_reads_either_names(cases, tmp_path):
    spec = importlib.util.spec_from_file_location("collect", REPO / "tests" / "regression" /
                                                  "collect.py")
    collect = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(collect)
    got = {}
    for name in ("old", "new"):
        folder = tmp_path / name
        folder.mkdir()
        (folder / "log.lammps").write_text((cases[name] / "log.lammps").read_text())
        (folder / "analysis").mkdir()
        (folder / "analysis" / "answers.json").write_text(json.dumps(
            {"crater_diameter_mm": 2.0, "perforated": False, "hole_diameter_mm": None}))
        got[name] = collect.answers(folder)
    assert got["old"] == got["new"]
    assert got["new"]["front_ejecta_mass_mg"] == pytest.approx((7 * M1 + 2 * M2) * 1e6)
    assert got["new"]["largest_fragment_mass_mg"] == pytest.approx(3 * M1 * 1e6)
    assert got["new"]["failed_particles"] == 21


def test_axisymmetric_case_with_either_names(tmp_path):
    """The RZ deck's dump (with the ring masses in `mass` and the damage) and log."""
    first = rz_first_frame()
    r, axial = rz_plate()
    keep = ~((r < 4 * DX) & (axial > -3 * DX))                 # a crater near the axis
    last = join(rings(r[keep], axial[keep], damage=0.2),
                rings(np.array([0.5, 1.5]) * DX, np.array([2e-3, 2e-3]), cls=1, v=(10.0, 700.0),
                      fragment=5, damage=1.0),
                rings(np.array([0.5, 2.5]) * DX, np.array([-2e-3, -2e-3]), type_=2, cls=2,
                      v=(0.0, -900.0), fragment=7, damage=1.0))
    old = write_rz_case(tmp_path / "old" / "v5_t1", first, last)
    assert read_last_frame(old / "dump.impact").columns == RZ_COLUMNS
    new = renamed(old, tmp_path / "new" / "v5_t1")
    assert "ejecta_class damage mass" in (new / "dump.impact").read_text()
    reference, other = load_case(old), load_case(new)
    assert reference.axisymmetric and other.axisymmetric
    answers = analyse(reference)
    assert answers["log_check_max_rel_diff"] < 1e-8, answers["log_check_worst"]   # %.10g log
    _same(answers, analyse(other))
    assert np.array_equal(reference.damage, other.damage)


# ----------------------------------------------------------------------------- the readers

def test_dump_reader_finds_a_column_under_either_name(cases):
    for name in ("old", "new"):
        dump = cases[name] / "dump.impact"
        frame = read_frame(dump, -1, ["id", "ejecta_class", "c_ej[1]", "density"], ["damage"])
        assert frame.columns == ["id", "ejecta_class", "c_ej[1]", "density", "damage"]
        whole = read_frame(dump, -1)
        for new in ("ejecta_class", "fragment_id", "density", "damage"):
            old = columns.dump_alias(new)
            assert np.array_equal(whole[new], whole[old]) and new in whole and old in whole
            assert np.array_equal(frame[old], frame[new])
        assert np.array_equal(frame["ejecta_class"], read_frame(cases["old"] / "dump.impact", -1,
                                                                 ["c_ej[2]"])["c_ej[2]"])
    with pytest.raises(DumpFormatError, match=r"no column ejecta_mass \(its columns"):
        read_frame(cases["new"] / "dump.impact", -1, ["ejecta_mass"])
    with pytest.raises(DumpFormatError, match=r"no column c_ej\[3\] \(its columns"):
        read_frame(cases["new"] / "dump.impact", -1, ["c_ej[3]"])


def test_missing_column_names_its_alias(tmp_path):
    data = particles(np.zeros(3), np.zeros(3), np.zeros(3))
    dump = write_dump(tmp_path / "dump.few", [(0, 0.0, data)],
                      columns=["id", "type", "x", "y", "z", "vx", "vy", "vz"])
    with pytest.raises(DumpFormatError, match=r"no column ejecta_class \(or c_ej\[2\]\)"):
        read_frame(dump, 0, ["id", "ejecta_class"])


def test_thermo_table_finds_a_column_under_either_name(cases):
    for name in ("old", "new"):
        run = parse_thermo((cases[name] / "log.lammps").read_text())[-1]
        for column in columns.THERMO:
            assert column.name in run and column.old in run
            assert np.array_equal(run[column.name], run[column.old])
        assert run.last("front_ejecta_mass") == run.last("c_ej[2]") > 0
        assert "c_ej[15]" not in run and "Step" in run
        with pytest.raises(KeyError):
            run["nope"]
        row = run.row(-1)
        assert row["failed_particles"] == row["f_damage"] == 21


def test_mdanalysis_loads_the_readable_dump_as_it_is(cases, tmp_path):
    """MDAnalysis 2.4 reads id, type, positions and velocities of a dump with the readable
    names (no ITEM: TIME), and --reader mdanalysis gives the numpy reader's frame."""
    import warnings
    old = write_old_case(tmp_path / "old")
    last = _deck_columns(_last()[0], damage=0.3)     # MDAnalysis needs one atom count
    write_dump(old / "dump.impact", [(0, 0.0, last), (STEP, 1e-6, last)], columns=OLD_DUMP,
               time=False)
    folder = renamed(old, tmp_path / "new")
    dump = folder / "dump.impact"
    assert mdanalysis_problems(dump) == []
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        import MDAnalysis
        universe = MDAnalysis.Universe(str(dump), format="LAMMPSDUMP")
    assert universe.trajectory.n_frames == 2
    ts = universe.trajectory[-1]
    mine = read_frame(dump, -1)
    order = np.argsort(mine["id"])
    assert ts.data["step"] == STEP and ts.has_velocities
    assert np.array_equal(universe.atoms.ids, mine["id"][order].astype(int))
    assert list(universe.atoms.types) == [str(int(t)) for t in mine["type"][order]]
    np.testing.assert_allclose(ts.velocities, np.column_stack([mine[c] for c in ("vx", "vy", "vz")])
                               [order], rtol=1e-6, atol=1e-3)
    numpy_case, mda_case = load_case(folder), load_case(folder, reader="mdanalysis")
    sort = np.argsort(numpy_case.frame["id"])
    for c in ("ejecta_class", "fragment_id", "damage", "type"):
        assert np.array_equal(mda_case.frame[c], numpy_case.frame[c][sort]), c
