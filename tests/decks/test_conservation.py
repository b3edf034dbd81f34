"""A closed impact without failure (free plate, no fixed edges): kinetic + internal energy is
conserved to 3e-4 relative (5 x the measured drift) and momentum to 1e-10 relative. Both are exact
properties of the symmetric pair forces and of the heating terms (physics/sph_interaction.h), so
the bounds are round-off and time-integration error, not physics.
"""
import numpy as np
import pytest

from deckrun import POTENTIALS, REPO, run_ok

DECK = (REPO / "examples" / "sphere_plate" / "in.sphere_plate").read_text()
CLOSED = {"speed": 5, "side": 3, "thickness": 1, "steps": 300, "every": 20, "hold": "no",
          "potentials": POTENTIALS}


def test_closed_impact_conserves_energy_and_momentum(tmp_path):
    result = run_ok(DECK, tmp_path, variables=CLOSED)
    thermo = result.thermo[-1]
    total, internal, pz = thermo["f_sph[3]"], thermo["f_sph[1]"], thermo["v_pz"]
    # the impact really happened: a good part of the kinetic energy became internal energy
    assert internal[-1] > 0.2 * total[0]
    drift = abs(total - total[0]).max() / total[0]
    # time-integration error: measured 6.4e-5 (plugin of commit eb1f769; the test prints it with
    # `pytest -s test_conservation.py`); bound 5 x that
    print(f"energy drift {drift:.3e}")
    assert drift <= 3e-4
    assert abs(pz - pz[0]).max() <= 1e-10 * abs(pz[0])


def symmetric(deck, planes="x y"):
    """The same impact as a quarter (planes "x y") or half ("y") model: the lattice at half
    spacings from the planes, the plate and sphere cut at x = 0 and/or y = 0."""
    sx = "0.5" if "x" in planes else "0"
    sy = "0.5" if "y" in planes else "0"
    deck = deck.replace("lattice         sc ${a}\n", f"lattice         sc ${{a}} origin {sx} {sy} 0\n")
    xlo = "0" if "x" in planes else "-${half}"
    ylo = "0" if "y" in planes else "-${half}"
    for name in ("box", "plate"):
        deck = deck.replace(f"region          {name} block -${{half}} ${{half}} -${{half}} ${{half}}",
                            f"region          {name} block {xlo} ${{half}} {ylo} ${{half}}")
    fix = " ".join(f"symmetry {a} 0.0" for a in planes.split())
    return deck.replace("fix             sph all sph/impact h0 ${h0}",
                        f"fix             sph all sph/impact h0 ${{h0}} {fix}")


def test_quarter_model_conserves_energy_as_the_full_model(tmp_path):
    """The closed impact as a quarter model and as the full model on the quarter's lattice: the
    total energy drifts by the same amount (the planes do no work), the quarter holds a quarter of
    the energy and of the particles; the momentum along z, which the planes do not take, is
    conserved to 1e-10."""
    full_deck = symmetric(DECK, planes="")
    full_deck = full_deck.replace("lattice         sc ${a} origin 0 0 0", "lattice         sc ${a} origin 0.5 0.5 0")
    runs = {}
    for name, deck in (("full", full_deck), ("quarter", symmetric(DECK))):
        runs[name] = run_ok(deck, tmp_path / name, variables=CLOSED).thermo[-1]
    full, quarter = runs["full"], runs["quarter"]
    assert quarter.last("Atoms") * 4 == full.last("Atoms")
    total_f, total_q = full["f_sph[3]"], 4 * quarter["f_sph[3]"]
    assert total_q[0] == pytest.approx(total_f[0], rel=1e-12)
    assert quarter["f_sph[1]"][-1] > 0.2 * quarter["f_sph[3]"][0]
    drift_f = abs(total_f - total_f[0]).max() / total_f[0]
    drift_q = abs(total_q - total_q[0]).max() / total_q[0]
    print(f"energy drift: full {drift_f:.3e}, quarter {drift_q:.3e}")
    # measured 5.9e-5 for both (commit eb1f769, `pytest -s`); bound 5 x that
    assert drift_q <= 3e-4
    assert drift_q <= 1.01 * drift_f + 1e-9
    pz = quarter["v_pz"]
    assert abs(pz - pz[0]).max() <= 1e-10 * abs(pz[0])
    # the quarter is the full model: the same energies (x4) at every thermo step
    np.testing.assert_allclose(total_q, total_f, rtol=1e-9)
