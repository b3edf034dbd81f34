"""The same short impact on 1, 2 and 4 MPI ranks agrees (positions to 1e-9 relative), also when
fix balance moves the ranks' cuts during the run, and a run continued from write_restart /
read_restart is the run continued in the same process.
# ctest: mpi
"""
import re

import numpy as np
import pytest

from analysis.dumpio import read_last_frame
from deckrun import POTENTIALS, REPO, run_ok

DECK = (REPO / "examples" / "sphere_plate" / "in.sphere_plate").read_text()
SMALL = {"speed": 5, "side": 2, "thickness": 1, "steps": 120, "every": 40, "potentials": POTENTIALS}
FINAL = "write_dump all custom final.dump id type x y z vx vy vz f_sph[1] f_sph[2] f_sph[4] f_sph[6] f_damage[2] modify sort id format float %.17g\n"


INITIAL = "write_dump all custom initial.dump id x y z modify sort id format float %.17g\n"


def with_initial_dump(deck):
    # atom IDs depend on how create_atoms splits the box over the ranks: compare atoms by their
    # initial lattice site instead
    return deck.replace("run             ${steps}", INITIAL + "run ${steps}")


def final_state(directory):
    return read_last_frame(directory / "final.dump")


def by_initial_site(directory):
    """Final frame with its rows ordered by the atoms' initial positions."""
    initial = read_last_frame(directory / "initial.dump")
    final = final_state(directory)
    assert np.array_equal(initial["id"], final["id"])
    sites = np.round(np.column_stack([initial[c] for c in "xyz"]) / 1e-6).astype(np.int64)
    order = np.lexsort(sites.T[::-1])
    final.data = {c: v[order] for c, v in final.data.items()}
    return final


def relative_difference(a, b, columns=("x", "y", "z")):
    xa = np.column_stack([a[c] for c in columns])
    xb = np.column_stack([b[c] for c in columns])
    return np.abs(xa - xb).max() / np.abs(xa).max()


@pytest.fixture(scope="module")
def one_rank(tmp_path_factory):
    """The final frame of the short impact on one rank, by initial lattice site."""
    directory = tmp_path_factory.mktemp("np1")
    run_ok(with_initial_dump(DECK) + FINAL, directory, variables=SMALL)
    return by_initial_site(directory)


def test_same_answer_on_1_2_and_4_ranks(tmp_path, one_rank):
    frames = {}
    for n in (2, 4):
        run_ok(with_initial_dump(DECK) + FINAL, tmp_path / f"np{n}", nprocs=n, variables=SMALL)
        frames[n] = by_initial_site(tmp_path / f"np{n}")
    reference = one_rank
    assert reference.natoms > 1000
    # the projectile has moved and deformed the plate, and material has failed next to intact
    # material (the failure rules, and the flags the ranks exchange for them, are exercised)
    assert reference["f_sph[2]"].max() > 1e9
    assert reference["f_damage[2]"].sum() >= 20
    for n in (2, 4):
        assert relative_difference(frames[n], reference) < 1e-9, f"{n} ranks"
        assert relative_difference(frames[n], reference, ("vx", "vy", "vz")) < 1e-6, f"{n} ranks"
        assert np.array_equal(frames[n]["f_damage[2]"], reference["f_damage[2]"]), f"{n} ranks"


def test_rebalanced_ranks_give_the_one_rank_answer(tmp_path, one_rank):
    # thresh 1.0: the cuts move at every check (every 20 steps), not only when uneven; the deck
    # examples/impact/in.impact uses the same fix with thresh 1.1
    balanced = with_initial_dump(DECK).replace(
        "run ${steps}", "fix bal all balance 20 1.0 shift xyz 10 1.0\nrun ${steps}") + FINAL + \
        'print "balance: iterations $(f_bal[2]:%.0f) imbalance before $(f_bal[3]:%.4f) after $(f_bal:%.4f)"\n'
    result = run_ok(balanced, tmp_path / "balanced", nprocs=2, variables=SMALL)
    iterations = re.search(r"balance: iterations (\d+) imbalance before ([0-9.]+)", result.output)
    assert iterations and int(iterations.group(1)) > 0, result.output[-2000:]
    reference, frame = one_rank, by_initial_site(tmp_path / "balanced")
    assert relative_difference(frame, reference) < 1e-9
    assert relative_difference(frame, reference, ("vx", "vy", "vz")) < 1e-6
    assert np.array_equal(frame["f_damage[2]"], reference["f_damage[2]"])


@pytest.mark.parametrize("nprocs, steps", [(1, 120), (2, 40)])
def test_restart_continues_the_run(tmp_path, nprocs, steps):
    """On 1 rank the restarted run is the continued one to the last bit. On 2 ranks read_restart
    distributes the atoms in another order, so the pair sums round differently (positions 1.9e-22
    relative after one step, the same before and after the contact rule of failed pairs), and the
    failure decisions (a failed neighbour kept or left out, the renormalised gradient or the plain
    sum) amplify that: 1.2e-16 after 40 steps, 7.7e-6 after 80, when one decision flips. So on 2
    ranks the restart is compared over 40 steps."""
    variables = dict(SMALL, steps=steps)
    # A: run, write_restart, run again in the same process
    first = DECK + "write_restart state.restart\nrun ${steps}\n" + FINAL
    run_ok(first, tmp_path / "continuous", variables=variables, nprocs=nprocs)
    # B: a new process reads the restart file and runs the same number of steps
    pair_and_fix = "\n".join(line for line in DECK.splitlines()
                             if line.startswith(("pair_style", "pair_coeff", "fix ", "neighbor",
                                                 "neigh_modify", "variable", "compute",
                                                 "thermo", "if", "sph_material")) and not line.endswith("&"))
    second = ("variable restart_dir string ../continuous\n"
              "read_restart ${restart_dir}/state.restart\n" + pair_and_fix +
              "\nrun ${steps}\n" + FINAL)
    # (groups, masses, atoms, velocities and the fix's per-atom state come from the restart file)
    run_ok(second, tmp_path / "restarted", variables=variables, nprocs=nprocs)
    a = final_state(tmp_path / "continuous")
    b = final_state(tmp_path / "restarted")
    assert np.array_equal(a["id"], b["id"])
    assert relative_difference(a, b) < 1e-9
    assert a["f_damage[2]"].sum() >= (20 if steps >= 120 else 0)
    assert np.array_equal(a["f_damage[2]"], b["f_damage[2]"])
    for column in ("f_sph[1]", "f_sph[2]", "f_sph[4]", "f_sph[6]"):
        scale = np.abs(a[column]).max()
        assert np.abs(a[column] - b[column]).max() <= 1e-6 * scale, column
