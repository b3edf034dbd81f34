"""The force pass's interacting pairs, found by the velocity-gradient pass of the same step
(pair sph/impact, doc/pair_sph_impact.md "Cutoff and neighbour lists"), change nothing: a short
5 km/s impact with failure ends bitwise the same as with the force pass walking the whole
neighbour list (SPH_IMPACT_PAIR_CANDIDATES=off), on one rank and with symmetry planes on two.
# ctest: mpi
"""
from deckrun import POTENTIALS, REPO, run_ok

IMPACT = REPO / "examples" / "impact" / "in.impact"
SMALL = {"potentials": POTENTIALS, "speed": 5, "thickness": 1, "side": 2, "time": 0.5,
         "digits": 17, "dumpevery": 0, "every": 50}


def final_frame(directory):
    text = (directory / "dump.impact").read_text()
    return text[text.rindex("ITEM: TIMESTEP"):]


def run_both(tmp_path, nprocs=1, **extra):
    variables = dict(SMALL, **extra)
    frames = []
    for mode in ("on", "off"):
        folder = tmp_path / mode
        run_ok(IMPACT.read_text(), folder, nprocs=nprocs, variables=variables,
               env={"SPH_IMPACT_PAIR_CANDIDATES": mode})
        frames.append(final_frame(folder))
    return frames


def first_difference(a, b):
    """None if the frames are equal, else the first line that differs (a plain == on the whole
    text would make pytest diff two megabytes)."""
    if a == b:
        return None
    for number, (line_a, line_b) in enumerate(zip(a.splitlines(), b.splitlines())):
        if line_a != line_b:
            return f"line {number}: {line_a!r} != {line_b!r}"
    return f"lengths {len(a)} != {len(b)}"


def failed_count(frame):
    # the particles with damage 1 (the deck's column `damage`, f_damage[1] of fix sph/damage)
    lines = frame.splitlines()
    header = next(n for n, line in enumerate(lines) if line.startswith("ITEM: ATOMS"))
    damage = lines[header].split()[2:].index("damage")
    rows = lines[header + 1:]
    return sum(float(row.split()[damage]) >= 1.0 for row in rows)


def test_candidates_change_nothing(tmp_path):
    with_candidates, whole_list = run_both(tmp_path)
    assert failed_count(whole_list) > 100    # the failed-pair terms are exercised
    difference = first_difference(with_candidates, whole_list)
    assert difference is None, difference


def test_candidates_change_nothing_quarter_two_ranks(tmp_path):
    with_candidates, whole_list = run_both(tmp_path, nprocs=2, symmetry="quarter")
    assert failed_count(whole_list) > 20
    difference = first_difference(with_candidates, whole_list)
    assert difference is None, difference
