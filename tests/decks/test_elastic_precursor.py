"""The elastic precursor of a planar impact and its amplitude, the Hugoniot elastic limit (HEL).

A 6061-T6 flyer at V = 300 m/s hits a 6061-T6 target in a laterally periodic column (uniaxial
strain), with the literature material of potentials/Al_literature.sphimpact (polynomial EOS,
Johnson-Cook strength). The symmetric impact drives a stress of about 2.5 GPa, above the HEL, so
the wave splits in two: an elastic precursor at the longitudinal speed carrying the stress at
which the material yields, and the slower plastic wave behind it. In uniaxial strain the lateral
strain is zero; the material yields when the stress difference |sigma_zz - sigma_xx| = 2 G eps
reaches the yield stress Y, at a longitudinal stress

    sigma_HEL = (K + 4 G / 3) eps = Y (1 - nu) / (1 - 2 nu),    nu = (3 K - 2 G) / (6 K + 2 G)

(e.g. Meyers, Dynamic Behavior of Materials, 1994, section 7.2; shared/reference/VALIDATION.md
expects 0.6-0.7 GPa for 6061-T6). Y is the Johnson-Cook A of the material (no plastic strain
yet, room temperature), K = rho0 C^2 = C1 of the polynomial EOS (its bulk modulus at mu = 0),
G the shear modulus: all from analysis/references (shock.hugoniot_elastic_limit,
poisson_ratio, and the constants of materials.A6061_T6), not from the code under test. Where
the precursor makes the SPH target yield (the onset of plastic strain, 25 mm into the target
at 4 us) the column must show: -sigma_zz within 5 % of sigma_HEL (Johnson-Cook's rate
term, C ln(eps_dot), raises the yield stress by up to 3 % at the front's strain rates), the von
Mises stress at the yield stress A within 5 %, the particle velocity within 5 % of the acoustic
sigma_HEL / (rho0 c_L); and the plastic wave well behind. (The precursor's front is a ramp of
about 3 mm there, not a step: the artificial viscosity and the lattice smear it; the stress at
yield does not depend on how steep it is.)
"""
import numpy as np

from analysis.dumpio import iter_dump
from analysis.references import shock
from analysis.references.materials import A6061_T6
from deckrun import LITERATURE, planar_column, run_ok

SPACING = 1.0e-4
TARGET_LAYERS, FLYER_LAYERS, LATERAL = 400, 200, 4
V = 300.0                       # m/s, the flyer; the shocked state moves at V / 2
T_READ = 4.0e-6                 # s: the precursor is 25 mm deep, 3 mm ahead of the plastic wave
# Pa: the bulk modulus, rho0 C^2 of Steinberg's Hugoniot, which is C1 of the literature
# polynomial EOS (74.2179 GPa in potentials/Al_literature.sphimpact)
K = shock.bulk_modulus(A6061_T6.hugoniot)


def deck() -> str:
    return planar_column(SPACING, TARGET_LAYERS, FLYER_LAYERS, V, A6061_T6.hugoniot.rho0,
                         LATERAL) + f"""pair_style sph/impact
pair_coeff * * {LITERATURE} Al6061-T6 Al6061-T6
fix sph all sph/impact h0 {1.2 * SPACING}
neighbor {0.2 * SPACING} bin
neigh_modify every 1 delay 0 check yes
timestep 1e-9
variable left equal {T_READ}-time
fix halt all halt 10 v_left < 0.0 error continue
thermo 100
thermo_style custom step time dt f_sph[3]
run 1000000
write_dump all custom final.dump id type z vz f_sph[4] f_sph[6] f_sph[13] modify sort id time yes
"""


def reference():
    """(sigma_HEL, Y, u_HEL): the HEL, the yield stress and the acoustic particle velocity."""
    G, Y, rho0 = A6061_T6.shear_modulus, A6061_T6.yield_strength, A6061_T6.hugoniot.rho0
    sigma = shock.hugoniot_elastic_limit(Y, shock.poisson_ratio(K, G))
    c_l = shock.longitudinal_wave_speed(K, G, rho0)
    return sigma, Y, sigma / (rho0 * c_l)


def yield_point(path):
    """Mean -sigma_zz, von Mises stress and -v_z of the target layers where the precursor has
    just made it yield: from the deepest layer with plastic strain (eps_p > 1e-6, the onset of
    plastic flow, which defines the HEL) to 3 layers behind it. Also how far behind the onset
    the plastic wave is (its front: the deepest layer above 1.5 GPa, between the HEL and the
    peak), in layers, and the peak stress."""
    frame = next(iter(iter_dump(path)))
    target = frame["type"] == 1
    layers = np.round(frame["z"][target] / SPACING).astype(int)
    depth = np.unique(layers)
    mean = {key: np.array([frame[column][target][layers == k].mean() for k in depth]) * sign
            for key, column, sign in (("s", "f_sph[13]", -1.0), ("vm", "f_sph[6]", 1.0),
                                      ("v", "vz", -1.0), ("eps", "f_sph[4]", 1.0))}
    onset = depth[mean["eps"] > 1.0e-6].min()
    plastic_front = depth[mean["s"] > 1.5e9].min()
    at_yield = (depth >= onset) & (depth <= onset + 3)
    return ({key: float(mean[key][at_yield].mean()) for key in ("s", "vm", "v")}
            | {"separation": int(plastic_front - onset), "peak": float(mean["s"].max())})


def test_precursor_carries_the_hugoniot_elastic_limit(tmp_path):
    run_ok(deck(), tmp_path)
    sigma_hel, Y, u_hel = reference()
    point = yield_point(tmp_path / "final.dump")
    print(f"HEL: measured {point['s']:.4e} Pa vs {sigma_hel:.4e} Pa "
          f"({point['s'] / sigma_hel - 1:+.2%}), von Mises {point['vm']:.4e} vs Y {Y:.4e} Pa "
          f"({point['vm'] / Y - 1:+.2%}), u {point['v']:.2f} vs {u_hel:.2f} m/s "
          f"({point['v'] / u_hel - 1:+.2%}); plastic wave {point['separation']} layers behind, "
          f"peak {point['peak']:.3e} Pa")
    assert 0.6e9 < sigma_hel < 0.7e9                       # VALIDATION.md's range, by hand
    assert point["peak"] > 2.0 * sigma_hel, "the impact did not drive a two-wave structure"
    assert point["separation"] >= 15, "the plastic wave has not fallen behind the precursor"
    assert abs(point["s"] / sigma_hel - 1.0) < 0.05
    assert abs(point["vm"] / Y - 1.0) < 0.05
    assert abs(point["v"] / u_hel - 1.0) < 0.05
