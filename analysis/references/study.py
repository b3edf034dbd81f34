"""The reference study's own findings against its two-stage light-gas-gun tests (ISAS/JAXA and
Kobe University), quoted from its text (shared/reference/000_8026a3bf42c06eb8.txt, sections 3
and 4). The tests: 1 mm A2024-T3 spheres on 50 x 50 x t mm A6061-T6 plates (t = 1, 2, 4 mm) at
1, 3, 5 and 7 km/s, copper witness plates 50 mm in front of and behind the target. The study's
simulation (LS-DYNA SPH, 0.05 mm spacing) had a 20 x 20 mm plate with held edges.

The test values themselves are only in the study's figures (6 to 8), which our copy of the text
does not contain: only what the text states can be compared.
"""
from __future__ import annotations

from dataclasses import dataclass

from analysis.references import Source

STUDY = Source(
    name="the study's gas-gun findings",
    citation="\"Numerical analysis modeling for quantitative prediction of ejecta dispersal "
             "behavior due to hyper-velocity impact\" (shared/reference/000_8026a3bf42c06eb8.txt), "
             "sections 3-4, Figs. 5-9",
    confidence="as stated by the study; the test values are in figures we do not have",
    scatter="the study's own: front crater about 6 %, front scar 10-20 %")


@dataclass(frozen=True)
class Finding:
    key: str
    statement: str          # what the study found, in our words
    quote: str              # the study's words
    cases: tuple[str, ...]  # matrix cases the finding concerns ("" when it is a trend)


FINDINGS = (
    Finding("front_crater",
            "the simulated front crater diameter (ridge to ridge) is within about 6 % of the tests",
            "we define the crater diameter \u03c6 as the distance between the ridges of the "
            "craters on the front side. [...] The diameters of the frontal craters agree with a "
            "high degree of accuracy, with the average relative error between the experiment and "
            "the numerical analysis being about 6 %.",
            ()),
    Finding("front_scar",
            "the largest front witness-plate scar of the simulation is 10-20 % larger than in the "
            "tests; the trends with thickness and speed agree",
            "The error is larger than the crater diameter, and overall, the analysis is 10~20% "
            "larger than the experiment. However, the trends with respect to plate thickness and "
            "impact velocity are generally consistent.",
            ()),
    Finding("perforated_v3_t1",
            "the 1 mm plate is perforated at 3 km/s, in the test and in the simulation",
            "The target after testing at V = 3 km/s and t = 1 mm is shown in Fig. 5. Under these "
            "conditions, the projectile penetrated the target in both the test and analysis.",
            ("v3_t1",)),
    Finding("not_perforated_v5_t2",
            "the 2 mm plate is not perforated at 5 km/s in the test (the study's simulation "
            "perforated it)",
            "The analytical value of V = 5 km/s and t = 2mm is much larger than the experimental "
            "value because a large number of particles are generated on the rear side due to "
            "penetration while the experimental value is non-penetrating.",
            ("v5_t2",)),
    Finding("front_dispersal_v10",
            "at 10 km/s (simulation only) the front side peels off as large ejecta, and the "
            "largest front ejecta grow with the plate thickness, which they do not below 7 km/s",
            "The target is observed to be broken off near the base as a result of the high stress "
            "applied near the uplifted area, and the target is dispersed as a large ejecta as if "
            "it were peeled off. [...] Below 7 km/s, the maximum ejecta diameter did not change "
            "with target thickness, whereas at 10 km/s, the larger the target thickness, the "
            "larger the ejecta. This is due to the front spall-like dispersal behavior shown in "
            "Fig. 9.",
            ("v10_t1", "v10_t2", "v10_t4")),
)
