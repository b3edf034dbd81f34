"""compute sph/ejecta on constructed configurations (read_data with fixed atom IDs, `run 0`) and on
a short sphere-on-plate impact: fragment counts and sizes, the per-atom fragment IDs against a
friends-of-friends reference and LAMMPS' compute cluster/atom, the same answer on 1, 2 and 4 MPI
ranks, the front/rear/target classification, and the mass bookkeeping
target + front + rear + lost = initial.
# ctest: mpi
"""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import connected_components
from scipy.spatial import cKDTree

from analysis.dumpio import read_last_frame
from deckrun import LITERATURE, POTENTIALS, REPO, run_deck, run_ok

A = 1.0e-4                       # particle spacing (m)
RHO = {1: 2703.0, 2: 2785.0}     # reference densities of Al6061-T6 (type 1), Al2024-T3 (type 2)
MASS = {t: rho * A**3 for t, rho in RHO.items()}
CUT = 1.5 * A                    # the default linking length for these masses
VECTOR = ["front_count", "front_mass", "rear_count", "rear_mass", "fragments", "largest_mass",
          "largest_diameter", "momentum", "kinetic", "lost", "target_mass", "initial_mass",
          "lodged_count", "lodged_mass"]


# ----------------------------------------------------------------------------- configurations

class Atoms:
    """Atoms of a constructed configuration: positions in units of A, types, velocities (m/s)."""

    def __init__(self):
        self.pos, self.types, self.vel = [], [], []

    def add(self, points, atom_type, velocity=(0.0, 0.0, 0.0)):
        for p in np.atleast_2d(np.asarray(points, dtype=float)):
            self.pos.append(p)
            self.types.append(atom_type)
            self.vel.append(velocity)
        return self

    def block(self, lo, hi, atom_type, velocity=(0.0, 0.0, 0.0)):
        axes = [np.arange(l, h + 1) for l, h in zip(lo, hi)]
        grid = np.stack(np.meshgrid(*axes, indexing="ij"), axis=-1).reshape(-1, 3)
        return self.add(grid, atom_type, velocity)

    def arrays(self, seed=1):
        """Positions (m), types, velocities and shuffled atom IDs 1..N."""
        n = len(self.types)
        ids = np.random.default_rng(seed).permutation(n) + 1
        return (np.array(self.pos) * A, np.array(self.types), np.array(self.vel, dtype=float),
                ids)


def write_data(path: Path, atoms: Atoms, box, seed=1):
    pos, types, vel, ids = atoms.arrays(seed)
    lines = ["sph/ejecta test configuration", "", f"{len(ids)} atoms", "2 atom types", ""]
    for (lo, hi), name in zip(box, "xyz"):
        lines.append(f"{lo * A:.17g} {hi * A:.17g} {name}lo {name}hi")
    lines += ["", "Atoms # atomic", ""]
    lines += [f"{i} {t} {x:.17g} {y:.17g} {z:.17g}" for i, t, (x, y, z) in zip(ids, types, pos)]
    lines += ["", "Velocities", ""]
    lines += [f"{i} {vx:.17g} {vy:.17g} {vz:.17g}" for i, (vx, vy, vz) in zip(ids, vel)]
    path.write_text("\n".join(lines) + "\n")
    return pos, types, vel, ids


def constructed_deck(compute="compute ej all sph/ejecta", extra="", processors="* * *",
                     cluster_cut=CUT):
    return f"""units si
atom_style atomic
atom_modify map array
boundary f f f
newton on
processors {processors}
read_data config.data
mass 1 {MASS[1]!r}
mass 2 {MASS[2]!r}
pair_style sph/impact
pair_coeff * * {LITERATURE} Al6061-T6 Al2024-T3
fix sph all sph/impact h0 {1.2 * A}
neighbor {0.2 * A} bin
neigh_modify every 1 delay 0 check yes
timestep 1e-9
{compute}
compute cl all cluster/atom {cluster_cut!r}
compute lmax all reduce max c_ej[1] inputs local
compute lsum all reduce sum c_ej[2] inputs local
{extra}
thermo_style custom step atoms c_ej[*] c_lmax c_lsum
thermo_modify format float %.17g
dump d all custom 1 atoms.dump id type c_ej[1] c_ej[2] c_cl
dump_modify d sort id format float %.17g
run 0
"""


def run_constructed(tmp_path: Path, atoms: Atoms, box, nprocs=1, seed=1, **deck):
    tmp_path.mkdir(parents=True, exist_ok=True)
    arrays = write_data(tmp_path / "config.data", atoms, box, seed)
    result = run_ok(constructed_deck(**deck), tmp_path, nprocs=nprocs)
    row = result.thermo[-1]
    vector = {name: row.last(f"c_ej[{k + 1}]") for k, name in enumerate(VECTOR)}
    vector["local_max_mass"] = row.last("c_lmax")
    vector["local_atoms"] = row.last("c_lsum")
    return vector, read_last_frame(tmp_path / "atoms.dump"), arrays, result


# ----------------------------------------------------------------------------- reference

def fof_labels(pos, ids, cut):
    """Friends-of-friends fragment ID (smallest atom ID) of every atom, with scipy."""
    pairs = np.array(sorted(cKDTree(pos).query_pairs(cut)), dtype=np.int64).reshape(-1, 2)
    if len(pairs):
        d = np.linalg.norm(pos[pairs[:, 0]] - pos[pairs[:, 1]], axis=1)
        pairs = pairs[d < cut]
    n = len(pos)
    graph = coo_matrix((np.ones(len(pairs)), (pairs[:, 0], pairs[:, 1])), shape=(n, n))
    _, component = connected_components(graph, directed=False)
    smallest = np.full(component.max() + 1, np.iinfo(np.int64).max)
    np.minimum.at(smallest, component, ids)
    return smallest[component]


def reference_classes(pos, types, vel, ids, cut, target_type=1):
    """Fragment ID and class (0 target, 1 front, 2 rear) of every atom, as doc/compute_sph_ejecta.md
    defines them, and the fragment sums."""
    labels = fof_labels(pos, ids, cut)
    mass = np.array([MASS[t] for t in types])
    target = types == target_type
    rear, front = pos[target, 2].min(), pos[target, 2].max()
    fragments = {}
    for f in np.unique(labels):
        members = labels == f
        m = mass[members].sum()
        fragments[f] = dict(mass=m, target_mass=mass[members & target].sum(),
                            count=members.sum(), com=(mass[members] * pos[members, 2]).sum() / m,
                            vz=(mass[members] * vel[members, 2]).sum() / m)
    target_id = max(fragments, key=lambda f: (fragments[f]["target_mass"], -f))
    classes = {}
    for f, frag in fragments.items():
        if f == target_id:
            classes[f] = 0
        elif frag["com"] > front:
            classes[f] = 1
        elif frag["com"] < rear:
            classes[f] = 2
        elif frag["vz"] != 0.0:
            classes[f] = 1 if frag["vz"] > 0 else 2
        else:
            classes[f] = 1 if frag["com"] >= 0.5 * (rear + front) else 2
    return labels, np.array([classes[f] for f in labels]), fragments, classes


def by_id(frame, column):
    order = np.argsort(frame["id"])
    return frame[column][order]


def assert_bookkeeping(vector, rtol=1e-12):
    total = (vector["target_mass"] + vector["front_mass"] + vector["rear_mass"] + vector["lost"]
             + vector["lodged_mass"])
    assert abs(total - vector["initial_mass"]) <= rtol * vector["initial_mass"], vector


# ----------------------------------------------------------------------------- fragments

def test_two_separated_blobs(tmp_path):
    atoms = Atoms().block((0, 0, 0), (4, 3, 3), 1).block((10, 0, 0), (13, 2, 2), 2)
    total = 80 * MASS[1] + 36 * MASS[2]
    # a second compute: plate normal along x, an initial mass twice the group's
    extra = (f"compute ej3 all sph/ejecta axis x initial_mass {2 * total!r}\n"
             "fix at all ave/time 1 1 1 c_ej3[*] file ej3.txt format \" %.17g\"\n")
    vector, frame, (pos, types, vel, ids), result = run_constructed(
        tmp_path, atoms, ((-1, 15), (-1, 5), (-1, 5)), extra=extra)
    assert vector["fragments"] == 2
    # the plate blob (type 1, 80 atoms) is the target; the other (36 atoms) is ejecta
    assert vector["target_mass"] == pytest.approx(80 * MASS[1], rel=1e-12)
    assert vector["front_count"] + vector["rear_count"] == 1
    assert vector["front_mass"] + vector["rear_mass"] == pytest.approx(36 * MASS[2], rel=1e-12)
    assert vector["local_atoms"] == 36
    labels = by_id(frame, "c_ej[1]")
    sizes = sorted(np.unique(labels, return_counts=True)[1])
    assert sizes == [36, 80]
    order = np.argsort(ids)
    assert np.array_equal(labels, fof_labels(pos, ids, CUT)[order])
    # along z the blob (centre z = 1 spacing) is inside the plate's slab [0, 3], at rest, nearer
    # the rear; along x it is beyond the front surface x = 4
    assert vector["rear_count"] == 1
    along_x = [float(w) for w in (tmp_path / "ej3.txt").read_text().splitlines()[-1].split()[1:]]
    assert along_x[0] == 1 and along_x[2] == 0
    assert along_x[9] == pytest.approx(total, rel=1e-12)     # lost = given initial - present
    assert along_x[11] == 2 * total
    # default linking length: 1.5 x the mean (m/rho0)^(1/3), logged at the first init
    assert "linking length 0.00015" in result.output


@pytest.mark.parametrize("factor,fragments", [(0.99, 1), (1.01, 12)])
@pytest.mark.parametrize("cutoff", ["default", "given", "beyond_pair"])
def test_chain_just_inside_and_outside_the_linking_length(tmp_path, factor, fragments, cutoff):
    # 12 atoms on a line at spacing factor x the linking length, plus a plate far away. The
    # default and a given linking length within the pair's cutoff (2 hmax h0 = 3 A) link through
    # the pair's neighbour list; one beyond it (3.5 A, with the ghost range to match) through the
    # compute's own list
    cut = {"default": CUT, "given": 2.0 * A, "beyond_pair": 3.5 * A}[cutoff]
    chain = np.column_stack([np.arange(12) * factor * cut / A, np.zeros(12), np.full(12, 10.0)])
    atoms = Atoms().block((0, 0, 0), (2, 2, 1), 1).add(chain, 1)
    compute = "compute ej all sph/ejecta" + ("" if cutoff == "default" else f" cutoff {cut!r}")
    extra = f"comm_modify cutoff {4.0 * A!r}" if cutoff == "beyond_pair" else ""
    # (compute cluster/atom refuses a cutoff beyond the pair's: there the reference is scipy's)
    cluster_cut = min(cut, 3.0 * A)
    vector, frame, (pos, _, _, ids), _ = run_constructed(
        tmp_path / "run", atoms, ((-1, 12 * cut / A + 2), (-2, 4), (-1, 12)), compute=compute,
        cluster_cut=cluster_cut, extra=extra)
    assert vector["fragments"] == fragments + 1
    assert vector["front_count"] == fragments
    assert vector["front_mass"] == pytest.approx(12 * MASS[1], rel=1e-12)
    assert np.array_equal(by_id(frame, "c_ej[1]"), fof_labels(pos, ids, cut)[np.argsort(ids)])
    if cluster_cut == cut:
        assert np.array_equal(frame["c_ej[1]"], frame["c_cl"])


def snake_and_blobs():
    """Fragments that cross the rank boundaries of a 1, 2 and 4 x 1 x 1 processor grid on the box
    x in [-1, 41]: a 6^3 blob across x = 20, a serpentine chain that crosses every boundary five
    times, a 2^3 blob across x = 30.5 and one lone atom."""
    atoms = Atoms().block((17, 0, 0), (22, 5, 0 + 5), 1)
    snake = []
    for row in range(5):
        xs = range(0, 41) if row % 2 == 0 else range(40, -1, -1)
        snake += [(x, 2 * row, 8) for x in xs]
        if row < 4:
            snake.append((xs[-1], 2 * row + 1, 8))
    atoms.add(snake, 2)
    atoms.block((30, 10, 0), (31, 11, 1), 2)
    atoms.add([(5, 10, 0)], 2)
    return atoms, len(snake)


def test_fragments_across_rank_boundaries_on_1_2_and_4_ranks(tmp_path):
    atoms, nsnake = snake_and_blobs()
    box = ((-1, 41), (-1, 12), (-1, 10))
    results = {}
    for n in (1, 2, 4):
        results[n] = run_constructed(tmp_path / f"np{n}", atoms, box, nprocs=n,
                                     processors="* 1 1")
    vector1, frame1, (pos, types, vel, ids), _ = results[1]
    assert "4 by 1 by 1 MPI processor grid" in results[4][3].output
    labels = by_id(frame1, "c_ej[1]")
    sizes = sorted(np.unique(labels, return_counts=True)[1])
    assert sizes == sorted([216, nsnake, 8, 1])
    # the snake's fragment ID is its smallest atom ID, wherever that atom is
    snake_ids = ids[types == 2][:nsnake]
    assert set(labels[np.isin(np.sort(ids), snake_ids)]) == {snake_ids.min()}
    for n in (2, 4):
        vector, frame, _, _ = results[n]
        assert np.array_equal(by_id(frame, "c_ej[1]"), labels), f"{n} ranks"
        assert np.array_equal(by_id(frame, "c_ej[2]"), by_id(frame1, "c_ej[2]")), f"{n} ranks"
        for name in ("fragments", "front_count", "rear_count"):
            assert vector[name] == vector1[name], (n, name)
        for name in ("front_mass", "rear_mass", "target_mass", "largest_mass", "local_max_mass"):
            assert vector[name] == pytest.approx(vector1[name], rel=1e-12), (n, name)
        assert vector["local_atoms"] == vector1["local_atoms"]
        assert_bookkeeping(vector)


def two_blocks(tmp_path, moved=0):
    """Two blocks 10 spacings apart along y (two fragments), the second one moved by `moved`
    spacings along y."""
    atoms = Atoms().block((0, 0, 0), (3, 3, 2), 1).block((0, 10 + moved, 3), (3, 13 + moved, 4), 2)
    tmp_path.mkdir(parents=True, exist_ok=True)
    write_data(tmp_path / "config.data", atoms, ((-1, 5), (-1, 15), (-1, 6)))


def after_run_deck(tail):
    return constructed_deck(extra="compute after all sph/ejecta", processors="* 1 1") + tail


@pytest.mark.parametrize("nprocs", [1, 2])
def test_after_a_run_the_fragments_are_those_of_the_run(tmp_path, nprocs):
    """write_dump after the run (outside it) gives the fragments that the run's dump gave, from a
    compute that the run did not invoke."""
    two_blocks(tmp_path)
    run_ok(after_run_deck("write_dump all custom after.dump id c_after[1] modify sort id"),
           tmp_path, nprocs=nprocs)
    during, after = read_last_frame(tmp_path / "atoms.dump"), read_last_frame(tmp_path / "after.dump")
    assert len(np.unique(during["c_ej[1]"])) == 2
    assert np.array_equal(during["id"], after["id"])
    assert np.array_equal(during["c_ej[1]"], after["c_after[1]"])


def test_between_runs_on_2_ranks_after_the_ghosts_were_dropped(tmp_path):
    # displace_atoms moves atoms between ranks and drops the ghost atoms: an error, not a crash
    two_blocks(tmp_path)
    result = run_deck(after_run_deck(f"""group upper type 2
displace_atoms upper move 0 {-10 * A!r} 0 units box
write_dump all custom after.dump id c_after[1]
"""), tmp_path, nprocs=2)
    assert result.returncode != 0
    assert ("Compute sph/ejecta after invoked outside a run after the ghost atoms were dropped"
            in result.output)
    assert "use run 0 before it" in result.output


@pytest.mark.parametrize("nprocs", [1, 4])
def test_random_clusters_match_cluster_atom_and_the_reference(tmp_path, nprocs):
    # 700 atoms at random in a 20^3 box: a few hundred fragments of all sizes (above, inside and
    # below the "plate" of type 1 atoms in 4 < z < 8)
    rng = np.random.default_rng(5)
    pos = rng.uniform(0.0, 20.0, size=(700, 3))
    types = np.where((pos[:, 2] > 4) & (pos[:, 2] < 8), 1, 2)
    atoms = Atoms()
    for p, t in zip(pos, types):
        atoms.add([p], int(t), tuple(rng.normal(0.0, 100.0, size=3)))
    vector, frame, (pos, types, vel, ids), _ = run_constructed(
        tmp_path, atoms, ((-1, 21), (-1, 21), (-1, 21)), nprocs=nprocs,
        compute=f"compute ej all sph/ejecta cutoff {CUT!r}")
    labels, classes, fragments, fragment_class = reference_classes(pos, types, vel, ids, CUT)
    order = np.argsort(ids)
    assert np.array_equal(frame["c_ej[1]"], frame["c_cl"])
    assert np.array_equal(by_id(frame, "c_ej[1]"), labels[order])
    assert np.array_equal(by_id(frame, "c_ej[2]"), classes[order])
    assert 100 < vector["fragments"] == len(fragments)
    front = [f for f, c in fragment_class.items() if c == 1]
    rear = [f for f, c in fragment_class.items() if c == 2]
    assert vector["front_count"] == len(front) > 10
    assert vector["rear_count"] == len(rear) > 10
    assert vector["front_mass"] == pytest.approx(sum(fragments[f]["mass"] for f in front), rel=1e-12)
    assert vector["rear_mass"] == pytest.approx(sum(fragments[f]["mass"] for f in rear), rel=1e-12)
    assert vector["largest_mass"] == pytest.approx(
        max(fragments[f]["mass"] for f in front + rear), rel=1e-12)
    assert vector["local_atoms"] == sum(fragments[f]["count"] for f in front + rear)
    assert_bookkeeping(vector)


# ----------------------------------------------------------------------------- classification

def classified_configuration():
    """A plate (type 1, z in [-3, 0]) and ejecta (type 2: type 1 atoms would widen the plate's
    default surfaces, its z extent) of every class."""
    atoms = Atoms().block((0, 0, -3), (7, 7, 0), 1)                 # 256: the target body
    atoms.block((2, 2, 3), (4, 4, 5), 2, (0.0, 0.0, -100.0))        # 27 above, falling: front
    atoms.block((2, 2, -7), (3, 3, -6), 2, (0.0, 0.0, -300.0))      # 8 below: rear
    atoms.add([(11, 0, -1)], 2, (0.0, 0.0, 50.0))                   # inside, moving up: front
    atoms.add([(11, 4, -2)], 2, (0.0, 0.0, -50.0))                  # inside, moving down: rear
    atoms.add([(11, 7, -2.5)], 2)                                   # inside, at rest, rear half
    return atoms


def test_front_rear_and_target_classes(tmp_path):
    extra = ("group proj type 2\n"
             f"compute ej2 all sph/ejecta target proj surfaces {-3 * A!r} 0.0\n"
             "dump d2 all custom 1 classes2.dump id c_ej2[1] c_ej2[2]\n"
             "dump_modify d2 sort id\n"
             "dump dl all local 1 ejecta.local " + " ".join(f"c_ej[{k}]" for k in range(1, 8)) +
             "\ndump_modify dl format float %.17g\nfix histo all ave/histo 1 1 1 0.0 1.0e-7 10 c_ej[1] mode vector kind local "
             "file histo.txt\n")
    vector, frame, (pos, types, vel, ids), _ = run_constructed(
        tmp_path, classified_configuration(), ((-1, 13), (-1, 9), (-9, 7)), extra=extra, nprocs=2)
    m1, m2 = MASS[1], MASS[2]
    assert vector["fragments"] == 6
    assert vector["front_count"] == 2
    assert vector["front_mass"] == pytest.approx(28 * m2, rel=1e-12)
    assert vector["rear_count"] == 3
    assert vector["rear_mass"] == pytest.approx(10 * m2, rel=1e-12)
    assert vector["target_mass"] == pytest.approx(256 * m1, rel=1e-12)
    assert vector["largest_mass"] == pytest.approx(27 * m2, rel=1e-12)
    assert vector["largest_diameter"] == pytest.approx((6 * 27 * A**3 / np.pi) ** (1 / 3), rel=1e-12)
    momentum = m2 * (27 * -100 + 8 * -300 + 50 - 50)
    assert vector["momentum"] == pytest.approx(momentum, rel=1e-12)
    kinetic = 0.5 * m2 * (27 * 100**2 + 8 * 300**2 + 2 * 50**2)
    assert vector["kinetic"] == pytest.approx(kinetic, rel=1e-12)
    assert vector["lost"] == 0.0
    assert vector["initial_mass"] == pytest.approx(256 * m1 + 38 * m2, rel=1e-12)
    assert_bookkeeping(vector)
    assert vector["local_max_mass"] == pytest.approx(27 * m2, rel=1e-12)
    assert vector["local_atoms"] == 27 + 8 + 3

    labels, classes, _, _ = reference_classes(pos, types, vel, ids, CUT)
    order = np.argsort(ids)
    assert np.array_equal(by_id(frame, "c_ej[1]"), labels[order])
    assert np.array_equal(by_id(frame, "c_ej[2]"), classes[order])
    assert np.array_equal(frame["c_ej[1]"], frame["c_cl"])

    # local output: one row per ejecta fragment (mass, count, diameter, class, com z, vz, ID)
    text = (tmp_path / "ejecta.local").read_text().split("ITEM: ENTRIES")[1].splitlines()[1:]
    rows = sorted((tuple(float(w) for w in line.split()) for line in text if line.strip()),
                  key=lambda row: (row[1], row[4]))
    expected = sorted([(m2, 1, -1 * A, 50.0), (m2, 1, -2 * A, -50.0), (m2, 1, -2.5 * A, 0.0),
                       (8 * m2, 8, -6.5 * A, -300.0), (27 * m2, 27, 4 * A, -100.0)],
                      key=lambda e: (e[1], e[2]))
    assert len(rows) == 5
    for row, (m, n, com, vz) in zip(rows, expected):
        assert row[0] == pytest.approx(m, rel=1e-12) and row[1] == n
        assert row[2] == pytest.approx((6 * n * A**3 / np.pi) ** (1 / 3), rel=1e-12)
        assert row[3] == (1 if com > 0 or vz > 0 else 2)
        assert row[4] == pytest.approx(com, rel=1e-12, abs=1e-18)
        assert row[5] == pytest.approx(vz, rel=1e-12, abs=1e-12)
        assert row[6] in set(labels)
    histo = (tmp_path / "histo.txt").read_text().splitlines()
    assert histo[3].split()[1:3] == ["10", "5"]    # 10 bins, 5 fragments counted

    # target = the projectile material: the 27-atom blob is now the target body, the plate
    # (centre of mass at the midplane of the given surfaces, at rest) is front ejecta
    second = read_last_frame(tmp_path / "classes2.dump")
    cls = by_id(second, "c_ej2[2]")
    sorted_types = types[order]
    blob = (sorted_types == 2) & (pos[order, 2] > 2 * A)
    assert blob.sum() == 27 and np.all(cls[blob] == 0)
    plate = (pos[order, 2] >= -3 * A - 1e-12) & (pos[order, 2] <= 1e-12) & (pos[order, 0] < 8 * A)
    assert plate.sum() == 256 and np.all(cls[plate] == 1)


def test_slab_speed_puts_slow_fragments_in_the_slab_by_position(tmp_path):
    """Debris lodged in the hole rattles at a fraction of a m/s: with slab_speed 1 a fragment
    inside the slab (z in [-3, 0] spacings, mid-plane -1.5) slower than 1 m/s along z is put by
    its position, |v_z| = 1 m/s included; a faster one by its sign. The default compute (ej0)
    keeps the sign rule; front + rear is the same in both, on 2 ranks."""
    atoms = Atoms().block((0, 0, -3), (7, 7, 0), 1)           # the target body
    atoms.add([(11, 0, -1)], 2, (0.0, 0.0, -0.2))             # front half, rattling down
    atoms.add([(11, 4, -2)], 2, (0.0, 0.0, 0.3))              # rear half, rattling up
    atoms.add([(11, 2, -2.5)], 2, (0.0, 0.0, 1.0))            # rear half, at the slab speed
    atoms.add([(11, 7, -1)], 2, (0.0, 0.0, -5.0))             # front half, leaving at 5 m/s
    extra = ("compute ej0 all sph/ejecta\n"
             "fix at all ave/time 1 1 1 c_ej0[*] file ej0.txt format \" %.17g\"\n"
             "dump d0 all custom 1 classes0.dump id c_ej0[2]\n"
             "dump_modify d0 sort id\n")
    vector, frame, (pos, types, vel, ids), result = run_constructed(
        tmp_path, atoms, ((-1, 13), (-1, 9), (-5, 2)), nprocs=2,
        compute="compute ej all sph/ejecta slab_speed 1.0", extra=extra)
    m2 = MASS[2]
    assert vector["fragments"] == 5
    assert (vector["front_count"], vector["rear_count"]) == (1, 3)
    assert vector["front_mass"] == pytest.approx(m2, rel=1e-12)
    assert vector["rear_mass"] == pytest.approx(3 * m2, rel=1e-12)
    assert_bookkeeping(vector)
    sign_rule = [float(w) for w in (tmp_path / "ej0.txt").read_text().splitlines()[-1].split()[1:]]
    assert (sign_rule[0], sign_rule[2]) == (2, 2)
    assert sign_rule[1] + sign_rule[3] == pytest.approx(vector["front_mass"] + vector["rear_mass"],
                                                        rel=1e-12)
    # per atom: the four single atoms, by their (z, v_z)
    order = np.argsort(ids)
    z, vz = pos[order, 2] / A, vel[order, 2]
    with_speed = by_id(frame, "c_ej[2]")
    without = by_id(read_last_frame(tmp_path / "classes0.dump"), "c_ej0[2]")
    expected = {(-1.0, -0.2): (1, 2), (-2.0, 0.3): (2, 1), (-2.5, 1.0): (2, 1), (-1.0, -5.0): (2, 2)}
    single = by_id(frame, "type") == 2
    assert single.sum() == 4
    for k in np.flatnonzero(single):
        assert (with_speed[k], without[k]) == expected[(round(z[k], 6), vz[k])], (z[k], vz[k])
    assert "compute ej sph/ejecta: slab speed 1: fragments inside the plate's slab" in result.output
    assert "compute ej0 sph/ejecta: slab speed" not in result.output


def test_lodged_speed_counts_slow_fragments_in_the_slab_apart(tmp_path):
    """Debris lodged in a hole moves back and forth at a few m/s (the axisymmetric v5_t2 lump:
    +7.7 to -2.6 m/s) and sits anywhere in the slab: with lodged_speed 100 a fragment inside the
    slab (z in [-3, 0] spacings) slower than 100 m/s along z is lodged
    debris (class 3): neither front nor rear ejecta, not in the ejecta's momentum, energy,
    largest fragment or local rows; a faster one and any fragment outside the slab are ejecta as
    before. On 2 ranks; the same configuration without the keyword has no lodged debris."""
    atoms = Atoms().block((0, 0, -3), (7, 7, 0), 1)           # the target body
    atoms.add([(11, 0, -1)], 2, (0.0, 0.0, -7.7))             # front half, moving down slowly
    atoms.add([(11, 4, -1.5)], 2, (0.0, 0.0, 2.6))            # the mid-plane, moving up slowly
    atoms.add([(11, 2, -2.5)], 2, (0.0, 0.0, 99.0))           # rear half, just below the speed
    atoms.add([(11, 7, -1)], 2, (0.0, 0.0, -450.0))           # front half, leaving at 450 m/s
    atoms.add([(11, 7, -4)], 2, (0.0, 0.0, 3.0))              # below the rear surface, slow
    atoms.block((14, 0, 3), (15, 1, 4), 2, (0.0, 0.0, 2.0))   # 8 atoms above the front, slow
    extra = ("compute ej0 all sph/ejecta\n"
             "fix at all ave/time 1 1 1 c_ej0[*] file ej0.txt format \" %.17g\"\n")
    vector, frame, (pos, types, vel, ids), result = run_constructed(
        tmp_path, atoms, ((-1, 17), (-1, 9), (-6, 6)), nprocs=2,
        compute="compute ej all sph/ejecta lodged_speed 100", extra=extra)
    m2 = MASS[2]
    assert vector["fragments"] == 7
    assert (vector["lodged_count"], vector["front_count"], vector["rear_count"]) == (3, 1, 2)
    assert vector["lodged_mass"] == pytest.approx(3 * m2, rel=1e-12)
    assert vector["front_mass"] == pytest.approx(8 * m2, rel=1e-12)
    assert vector["rear_mass"] == pytest.approx(2 * m2, rel=1e-12)
    assert vector["momentum"] == pytest.approx(m2 * (8 * 2.0 - 450.0 + 3.0), rel=1e-12)
    assert vector["kinetic"] == pytest.approx(0.5 * m2 * (8 * 4.0 + 450.0 ** 2 + 9.0), rel=1e-12)
    assert vector["largest_mass"] == pytest.approx(8 * m2, rel=1e-12)
    assert vector["local_atoms"] == 10 and vector["local_max_mass"] == pytest.approx(8 * m2)
    assert_bookkeeping(vector)
    # without the keyword every fragment is front or rear ejecta
    plain = [float(w) for w in (tmp_path / "ej0.txt").read_text().splitlines()[-1].split()[1:]]
    assert plain[12:14] == [0.0, 0.0]
    assert plain[1] + plain[3] == pytest.approx(13 * m2, rel=1e-12)
    # per atom: the single atoms, by their (z, v_z)
    order = np.argsort(ids)
    z, vz = pos[order, 2] / A, vel[order, 2]
    classes = by_id(frame, "c_ej[2]")
    expected = {(-1.0, -7.7): 3, (-1.5, 2.6): 3, (-2.5, 99.0): 3, (-1.0, -450.0): 2, (-4.0, 3.0): 2}
    single = (by_id(frame, "type") == 2) & (z < 0)
    assert single.sum() == 5
    for k in np.flatnonzero(single):
        assert classes[k] == expected[(round(z[k], 6), vz[k])], (z[k], vz[k])
    assert "compute ej sph/ejecta: lodged speed 100: fragments inside the plate's slab" in result.output
    assert "compute ej0 sph/ejecta: lodged speed" not in result.output


def test_atoms_that_leave_the_box_are_lost_mass(tmp_path):
    # a 2^3 projectile blob flies out of the fixed box through +x; thermo_modify lost ignore
    atoms = Atoms().block((0, 0, 0), (5, 5, 2), 1).block((9, 0, 0), (10, 1, 1), 2, (2000.0, 0, 0))
    deck = constructed_deck().replace("run 0", "thermo 10\nthermo_modify lost ignore\nrun 80")
    deck = deck.replace("dump d all custom 1", "dump d all custom 80")
    write_data(tmp_path / "config.data", atoms, ((-1, 12), (-1, 7), (-1, 4)))
    result = run_ok(deck, tmp_path)
    thermo = result.thermo[-1]
    assert thermo.last("Atoms") == 116 - 8
    lost = thermo["c_ej[10]"]
    assert lost[0] == 0.0
    assert lost[-1] == pytest.approx(8 * MASS[2], rel=1e-12)
    for k in range(len(lost)):
        vector = {name: thermo[f"c_ej[{j + 1}]"][k] for j, name in enumerate(VECTOR)}
        assert_bookkeeping(vector)


# ----------------------------------------------------------------------------- impact

IMPACT = (REPO / "examples" / "sphere_plate" / "in.sphere_plate").read_text()
SHORT = {"speed": 5, "side": 3, "steps": 200, "every": 20, "potentials": POTENTIALS}
EJECTA = f"""uncompute ej
compute ej all sph/ejecta cutoff {CUT!r}
compute cl all cluster/atom {CUT!r}
thermo_style custom step time atoms c_ej[*]
thermo_modify format float %.17g lost ignore
dump ej all custom ${{steps}} ejecta.dump id type c_ej[1] c_ej[2] c_cl
dump_modify ej sort id format float %.17g
"""


def test_short_impact_mass_bookkeeping(tmp_path):
    deck = IMPACT.replace("run             ${steps}", EJECTA + "run ${steps}")
    assert deck != IMPACT
    result = run_ok(deck, tmp_path, nprocs=2, variables=SHORT)
    thermo = result.thermo[-1]
    assert len(thermo["Step"]) == 11
    for k in range(len(thermo["Step"])):
        vector = {name: thermo[f"c_ej[{j + 1}]"][k] for j, name in enumerate(VECTOR)}
        assert_bookkeeping(vector)
    # before contact the projectile is the one front fragment; by the end the impact has thrown
    # particles off the front of the plate
    assert thermo["c_ej[1]"][0] == 1 and thermo["c_ej[5]"][0] == 2
    assert thermo["c_ej[1]"][-1] >= 1
    assert thermo["c_ej[11]"][-1] > 0.9 * thermo["c_ej[12]"][-1]
    frame = read_last_frame(tmp_path / "ejecta.dump")
    assert frame.timestep == 200
    assert np.array_equal(frame["c_ej[1]"], frame["c_cl"])
    assert len(np.unique(frame["c_ej[1]"])) == thermo["c_ej[5]"][-1]


# ----------------------------------------------------------------------------- bad input

def assert_clear_error(result, *expected):
    tail = result.output[-3000:]
    assert result.returncode != 0, f"LAMMPS exited 0 on a bad input:\n{tail}"
    assert "Segmentation" not in result.output, f"LAMMPS crashed:\n{tail}"
    errors = "\n".join(result.error_lines())
    for text in expected:
        assert text in errors, f"{text!r} not in the ERROR line(s):\n{errors}\n--- output:\n{tail}"


def run_bad(tmp_path, compute, deck=None):
    atoms = Atoms().block((0, 0, 0), (2, 2, 2), 1).block((0, 0, 5), (1, 1, 6), 2)
    write_data(tmp_path / "config.data", atoms, ((-1, 4), (-1, 4), (-1, 8)))
    deck = deck or constructed_deck()
    return run_deck(deck.replace("compute ej all sph/ejecta", compute), tmp_path)


@pytest.mark.parametrize("compute,expected", [
    ("compute ej all sph/ejecta linking 1e-4",
     ["Unknown compute sph/ejecta keyword linking",
      "expected cutoff, target, surfaces, axis, initial_mass, symmetry, slab_speed or lodged_speed"]),
    ("compute ej all sph/ejecta slab_speed -1",
     ["Compute sph/ejecta slab_speed -1 must be >= 0", "a speed"]),
    ("compute ej all sph/ejecta slab_speed -0.5 cutoff 1.5e-4",
     ["Compute sph/ejecta slab_speed -0.5 must be >= 0"]),
    ("compute ej all sph/ejecta slab_speed", ["compute sph/ejecta",
                                              "keyword slab_speed needs 1 value"]),
    ("compute ej all sph/ejecta lodged_speed 0",
     ["Compute sph/ejecta lodged_speed 0 must be > 0", "lodged debris"]),
    ("compute ej all sph/ejecta slab_speed 1 lodged_speed 100",
     ["Compute sph/ejecta slab_speed 1 and lodged_speed 100: give one of them"]),
    ("compute ej all sph/ejecta slab_speed fast",
     ["Expected floating point parameter instead of 'fast'"]),
    ("compute ej all sph/ejecta cutoff 0", ["Compute sph/ejecta cutoff 0 must be > 0"]),
    ("compute ej all sph/ejecta cutoff -1e-4", ["Compute sph/ejecta cutoff -0.0001 must be > 0"]),
    ("compute ej all sph/ejecta cutoff", ["compute sph/ejecta", "keyword cutoff needs 1 value"]),
    ("compute ej all sph/ejecta target plate",
     ["Compute sph/ejecta target group plate does not exist"]),
    ("compute ej all sph/ejecta surfaces 0 -1e-3",
     ["Compute sph/ejecta surfaces 0 -0.001", "expected z_rear < z_front"]),
    ("compute ej all sph/ejecta axis r", ["Compute sph/ejecta axis r is unknown",
                                          "expected x, y or z"]),
    ("compute ej all sph/ejecta initial_mass 0", ["Compute sph/ejecta initial_mass 0 must be > 0"]),
    ("compute ej all sph/ejecta cutoff 1e-3",
     ["Compute sph/ejecta cutoff 0.001 plus skin", "exceeds the ghost atom range",
      "comm_modify cutoff"]),
])
def test_bad_keywords(tmp_path, compute, expected):
    assert_clear_error(run_bad(tmp_path, compute), *expected)


def test_group_without_atoms(tmp_path):
    result = run_bad(tmp_path, "group nothing empty\ncompute ej nothing sph/ejecta")
    assert_clear_error(result, "Compute sph/ejecta group nothing has no atoms",
                       "expected the SPH particles")


def test_no_target_atoms_without_surfaces(tmp_path):
    result = run_bad(tmp_path, "group proj type 2\ncompute ej proj sph/ejecta")
    assert_clear_error(result, "Compute sph/ejecta: the target (atom type 1) has no atoms in "
                       "group proj", "surfaces <z_rear> <z_front>")


def test_without_pair_sph_impact(tmp_path):
    deck = constructed_deck()
    deck = deck.replace("pair_style sph/impact", "pair_style zero 5e-4")
    deck = deck.replace(f"pair_coeff * * {LITERATURE} Al6061-T6 Al2024-T3", "pair_coeff * *")
    deck = deck.replace(f"fix sph all sph/impact h0 {1.2 * A}", "fix nve all nve")
    assert "sph/impact" not in deck
    result = run_bad(tmp_path, "compute ej all sph/ejecta", deck)
    assert_clear_error(result, "Compute sph/ejecta requires pair_style sph/impact (got zero)")
