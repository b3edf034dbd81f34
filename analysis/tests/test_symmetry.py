"""A half or quarter model (compute sph/ejecta's symmetry line in the log) is analysed as the full
model: the synthetic full case below, symmetric about x = 0 and y = 0 with its sites at half
spacings from the planes, and its quarter x, y > 0 give the same crater, hole, ejecta, witness
plates and debris cloud; fragments on a plane are one with their images, the others are copies."""
import numpy as np
import pytest

from analysis.case import load_case, mirror_frame, parse_log, symmetry_of
from analysis.ejecta import cross_check, ejecta_masses
from analysis.pipeline import Options, analyse
from synth_dumps import DX, M1, M2, join, particles, write_dump, write_log

STEP = 500
H = 0.5 * DX


def half_site_plate(half=12, layers=6, bowl_radius=0.0, bowl_depth=0.0, rim_height=0.0,
                    ridge_radius=0.6e-3, rim_width=0.3e-3, hole_radius=0.0):
    """crater_plate's target (synth_dumps) on the lattice x, y = (i + 1/2) dx, |x|, |y| < half dx,
    symmetric about x = 0 and y = 0."""
    i = (np.arange(-half, half) + 0.5) * DX
    k = np.arange(1, layers + 1)
    X, Y, Z = np.meshgrid(i, i, -k * DX, indexing="ij")
    x, y, z = X.ravel(), Y.ravel(), Z.ravel()
    z_front = -DX
    r = np.hypot(x, y)
    keep = np.ones(len(x), bool)
    if bowl_radius > 0:
        keep &= ~((r < bowl_radius) & (z > z_front - bowl_depth * (1 - r ** 2 / bowl_radius ** 2)))
    if hole_radius > 0:
        keep &= ~(r < hole_radius)
    x, y, z = [list(a[keep]) for a in (x, y, z)]
    gx, gy = np.meshgrid(i, i, indexing="ij")
    gx, gy = gx.ravel(), gy.ravel()
    height = rim_height * np.clip(1 - np.abs(np.hypot(gx, gy) - ridge_radius) / rim_width, 0, None)
    for m in range(1, int(rim_height / DX + 1e-9) + 1):
        pick = height >= m * DX - 1e-12
        x += list(gx[pick]); y += list(gy[pick]); z += [z_front + m * DX] * int(pick.sum())
    return particles(np.array(x), np.array(y), np.array(z))


def full_case():
    """(first frame, last frame) of a symmetric full model, fragment IDs as the full model's."""
    first_plate = half_site_plate()
    i = np.array([-1.5, -0.5, 0.5, 1.5]) * DX
    bx, by, bz = np.meshgrid(i, i, np.array([2, 3, 4]) * DX, indexing="ij")
    ball = particles(bx.ravel(), by.ravel(), bz.ravel(), type_=2, cls=1, v=(0, 0, -5000.0),
                     fragment=2)
    first = join(first_plate, ball)
    plate = half_site_plate(bowl_radius=0.5e-3, bowl_depth=0.45e-3, rim_height=0.3e-3,
                            hole_radius=0.25e-3)
    groups = [plate]
    # a front jet across both planes (one fragment), rear debris across x = 0 only (one per y side),
    # and four separate rear pieces off both planes
    jx, jy = np.meshgrid(np.array([-0.5, 0.5]) * DX, np.array([-0.5, 0.5]) * DX, indexing="ij")
    groups.append(particles(jx.ravel(), jy.ravel(), np.full(4, 1.5e-3), type_=2, cls=1,
                            v=(0, 0, 2000.0), fragment=9001))
    for sy, fid in ((1, 9002), (-1, 9003)):
        groups.append(particles(np.array([-0.5, 0.5]) * DX, np.full(2, sy * 5.5 * DX),
                                np.full(2, -2e-3), cls=2, v=(0, sy * 300.0, -1500.0), fragment=fid))
    for sx in (1, -1):
        for sy in (1, -1):
            fid = 9100 + (sx > 0) + 2 * (sy > 0)
            groups.append(particles(np.array([sx * 4.5 * DX]), np.array([sy * 3.5 * DX]),
                                    np.array([-3e-3]), type_=2, cls=2,
                                    v=(sx * 200.0, sy * 100.0, -1000.0), fragment=fid))
    return first, join(*groups)


def quarter(group):
    keep = (group["x"] > 0) & (group["y"] > 0)
    return {k: v[keep] for k, v in group.items()}


def write_case(folder, first, last, symmetry_line=None):
    folder.mkdir()
    write_dump(folder / "dump.impact", [(0, 0.0, first), (STEP, 1e-6, last)])
    cls = last["c_ej[2]"]
    mass = np.where(last["type"] == 1, M1, M2)
    factor = 4 if symmetry_line else 1
    values = {"c_ej[2]": factor * mass[cls == 1].sum(), "c_ej[4]": factor * mass[cls == 2].sum(),
              "c_ej[10]": 0.0, "c_ej[11]": factor * mass[cls == 0].sum()}
    log = write_log(folder / "log.lammps", STEP, values, surfaces=(-6 * DX, -DX),
                    initial_mass=mass.sum())
    if symmetry_line:
        text = log.read_text().replace("LAMMPS (4 Jul 2026)\n", "LAMMPS (4 Jul 2026)\n"
                                       f"lattice         sc {DX:g} origin 0.5 0.5 0\n")
        log.write_text(text.replace("   Step", symmetry_line + "\n   Step", 1))
    return folder


LINE = ("compute ej sph/ejecta: symmetry quarter (planes x 0 y 0), outputs full-model "
        "equivalents (x4)")


def test_log_symmetry_line_is_read(tmp_path):
    first, last = full_case()
    folder = write_case(tmp_path / "q", quarter(first), quarter(last), LINE)
    info = parse_log(folder / "log.lammps")
    assert info.planes == [(0, 0.0), (1, 0.0)] and info.symmetry == "quarter" and info.full_reading
    assert info.dx == pytest.approx(DX)
    assert parse_log(write_case(tmp_path / "f", first, last) / "log.lammps").planes == []


def test_mirror_frame_reflects_positions_velocities_and_fragments():
    _, last = full_case()
    q = quarter(last)
    q["id"] = np.arange(1, len(q["x"]) + 1, dtype=float)
    from analysis.dumpio import DumpFrame
    frame = DumpFrame(STEP, 1e-6, np.zeros((3, 2)), list(q), q)
    full = mirror_frame(frame, [(0, 0.0), (1, 0.0)], 1.5 * DX, "c_ej[1]")
    assert full.natoms == 4 * len(q["x"]) == len(last["x"])
    assert len(np.unique(full["id"])) == full.natoms
    # the same particle set as the full model (positions and velocities)
    def rows(d):
        return np.unique(np.round(np.column_stack([d[c] for c in ("x", "y", "z", "vx", "vy", "vz")])
                                  / np.array([DX] * 3 + [1.0] * 3), 6), axis=0)
    np.testing.assert_array_equal(rows(full.data), rows(last))
    # fragments: as many distinct IDs per class as the full model has
    for cls in (1, 2):
        a = len(np.unique(full["c_ej[1]"][full["c_ej[2]"] == cls]))
        b = len(np.unique(last["c_ej[1]"][last["c_ej[2]"] == cls]))
        assert a == b, cls


def test_quarter_case_gives_the_full_cases_answers(tmp_path):
    first, last = full_case()
    full = load_case(write_case(tmp_path / "full", first, last))
    part = load_case(write_case(tmp_path / "quarter", quarter(first), quarter(last), LINE))
    assert symmetry_of(part) == ("quarter", 4) and symmetry_of(full) == ("none", 1)
    assert part.frame.natoms == full.frame.natoms
    assert part.geometry.axis == pytest.approx((0.0, 0.0), abs=1e-12)
    a = analyse(full, Options(plots=False))
    b = analyse(part, Options(plots=False))
    assert b["symmetry"] == "quarter" and b["model_particles"] == a["particles"] // 4
    for key in ("crater_diameter_mm", "hole_diameter_mm", "ridge_height_mm", "perforated",
                "front_ejecta_mass_mg", "rear_ejecta_mass_mg", "target_mass_mg",
                "front_fragments", "rear_fragments", "front_wp_particles",
                "front_wp_largest_scar_mm", "rear_wp_particles", "rear_wp_largest_scar_mm",
                "rear_leading_edge_velocity_km_s", "rear_mean_axial_velocity_km_s"):
        assert b[key] == pytest.approx(a[key], rel=1e-9), key
    assert a["perforated"] and a["crater_found"]
    assert a["front_fragments"] == 1 and a["rear_fragments"] == 2 + 4
    # the log's full-model equivalents agree with the mirrored dump
    assert max(abs(r.relative) for r in cross_check(part, ejecta_masses(part))) < 1e-12


def test_images_keep_their_ids_when_atoms_were_lost():
    """Two frames of one run mirrored with the first frame's ID offset: an atom's images have
    the same IDs in both, although the atom of the largest ID was lost in between."""
    from analysis.dumpio import DumpFrame
    def frame(ids):
        x = np.asarray(ids, float) * DX
        data = {"id": np.asarray(ids, float), "x": x, "y": x, "z": np.zeros(len(ids))}
        return DumpFrame(STEP, 1e-6, np.zeros((3, 2)), list(data), data)
    planes = [(0, 0.0), (1, 0.0)]
    first, later = frame([1, 2, 3, 4]), frame([1, 2, 3])       # atom 4 lost
    offset = int(first["id"].max()) + 1
    full_first = mirror_frame(first, planes, None, id_offset=offset)
    full_later = mirror_frame(later, planes, None, id_offset=offset)
    for image in range(4):
        assert full_later["id"][image * 3 + 1] == full_first["id"][image * 4 + 1]   # atom 2
        assert full_later["x"][image * 3 + 1] == full_first["x"][image * 4 + 1]
    assert len(np.unique(full_later["id"])) == full_later.natoms
