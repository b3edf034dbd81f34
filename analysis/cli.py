"""Command line of the post-processing: `python3 -m analysis <subcommand> ...`.

    crater   front crater diameter (ridge to ridge) and depth, perforation, rear crater or bulge
    ejecta   front / rear ejecta mass from the dump, cross-checked with the log's compute output
    witness  ejecta landing on witness plates, fragments, scars, the largest scar per plate
    cloud    debris-cloud velocities and a side view coloured by speed
    iso11227 the outputs of ISO 11227: ejecta over projectile mass, fragment size distribution
    whipple  a Whipple shield case: the rear wall's verdict and the debris cloud at the wall
    all      all of the above for one case
    matrix   all of the above for every case folder of a glob: table and trend plots
    readout  are the answers converged in simulated time (over the last frames of the dump)?
    resolution  one case at several spacings: per answer its extrapolation or spread
    uncertainty a preset's answers with their uncertainty (spacing, plate edges, round-off)
    validate a run matrix against independent references: <matrix_dir>/validation.md
    answers  an analysed case's answers, one per line (scripts/demo.sh)

A CASE is a folder with log.lammps and a dump (dump.sphere_plate or the only dump* file), or a
dump file. The command line takes lengths in mm, times in us and speeds in km/s, as the results
are printed (mm, mg, km/s; the unit is in each name); the analysis works in SI (the deck's and
the dump's units), and `_to_si` converts the length flags once, after parsing. Exit code 0 on
success, 1 on an error (missing or malformed file, missing column, ...) with a message that names
the file, 2 on a usage error (also a length that is implausible in mm, e.g. a metre value).
"""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

from analysis.case import AnalysisError, load_case
from analysis.dumpio import DumpFormatError
from analysis.table import key_values, to_json, write_markdown

REPO = Path(__file__).resolve().parents[1]
DESCRIPTION = ("Post-processing of sph-impact runs (crater, ejecta, witness plates, debris cloud). "
               "Lengths on the command line are in mm, times in us, speeds in km/s.")
MM = 1.0e-3          # m per mm: the command line's lengths are mm, the analysis' are m
KM_S = 1.0e3         # m/s per km/s
# dest -> (default in the flag's unit, SI per unit) of the flags in mm and km/s; _to_si converts
# them once, after parsing (times stay in us: analysis.readout.frame_at_time takes us)
SI_FLAGS: dict[str, tuple[float | None, float]] = {}


class UsageError(ValueError):
    """A value the command line cannot mean (exit code 2, as argparse's usage errors)."""


class _Renamed(argparse.Action):
    """An old spelling of a renamed flag: a usage error that names the new one."""

    def __init__(self, option_strings, dest, use: str = "", **kwargs):
        kwargs.update(nargs="?", default=argparse.SUPPRESS, help=argparse.SUPPRESS)
        super().__init__(option_strings, dest, **kwargs)
        self.use = use

    def __call__(self, parser, namespace, values, option_string=None):
        parser.error(f"{option_string} has been renamed: use {self.use}")


def _renamed(parser, old: str, use: str) -> None:
    """`old` errors with 'use <use>' (e.g. '--at US (the frame's simulated time)')."""
    parser.add_argument(old, action=_Renamed, use=use, dest="renamed_" + old.strip("-"))


def _length(parser, flag: str, help: str, default: float | None = None, **kwargs) -> None:
    """A length flag, in mm (metavar MM; its default, in mm, applied by _to_si)."""
    SI_FLAGS[flag.lstrip("-").replace("-", "_")] = (default, MM)
    kwargs.setdefault("metavar", "MM")
    kwargs.setdefault("type", float)
    parser.add_argument(flag, default=None, help=help, **kwargs)


def _type_value(text: str) -> tuple[int, float]:
    try:
        left, right = text.split("=")
        return int(left), float(right)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected TYPE=VALUE (e.g. 1=2.703e-9), got {text!r}")


def _percentile(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a number between 0 and 100, got {text!r}")
    if not 0.0 <= value <= 100.0:
        raise argparse.ArgumentTypeError(f"{value:g} is not a percentile: expected a number "
                                         f"between 0 and 100 (99: the leading edge)")
    return value


def _common(parser: argparse.ArgumentParser, case: bool = True) -> None:
    if case:
        parser.add_argument("case", help="case folder (log.lammps + dump) or dump file")
        parser.add_argument("--dump", help="dump file (default: found in the case folder)")
        parser.add_argument("--log", help="LAMMPS log file (default: log.lammps of the case)")
        parser.add_argument("--frame", type=int, default=-1,
                            help="frame to analyse: 0 first, -1 last (default), -2 ...")
        parser.add_argument("--at", type=float, metavar="US",
                            help="analyse the frame nearest this simulated time, us (instead of "
                            "--frame; an error when no frame lies within 2 %% of it)")
        _renamed(parser, "--time", "--at US (the simulated time of the frame to analyse)")
        parser.add_argument("--out", default=".", help="folder for plots and tables (default .)")
        parser.add_argument("--json", action="store_true", help="print the results as JSON")
        parser.add_argument("--no-plot", action="store_true", help="do not write PNG plots")
    _length(parser, "--dx", "particle spacing, mm (default: from the log 'lattice sc', else "
            "from the first frame)")
    _length(parser, "--z-front", "original front surface z, mm (default: compute sph/ejecta's "
            "log line, else the first frame)")
    _length(parser, "--z-rear", "original rear surface z, mm")
    _length(parser, "--axis", "impact axis x y, mm (default: the projectile's x, y in the first "
            "frame)", nargs=2, metavar=("X_MM", "Y_MM"))
    parser.add_argument("--mass", type=_type_value, action="append", metavar="TYPE=KG",
                        help="particle mass of an atom type (default: the log's mass commands)")
    parser.add_argument("--density", type=_type_value, action="append", metavar="TYPE=KG_M3",
                        help="reference density of a type, for mass = density x dx^3 "
                        "(default: the run record's, which the deck takes from the material file)")
    parser.add_argument("--class-column", help="ejecta class column (default: ejecta_class, "
                        "c_ej[2] in older dumps, or the only c_<ID>[2])")
    parser.add_argument("--reader", choices=("numpy", "mdanalysis"), default="numpy",
                        help="reader of positions/velocities (default numpy; mdanalysis only "
                        "for dumps without ITEM: TIME, see doc/analysis.md)")
    parser.add_argument("--progress", action="store_true", default=None,
                        help="show read progress on stderr (default: only on a terminal)")


def _crater_options(parser):
    g = parser.add_argument_group("crater")
    _length(g, "--ring-width", "radial bin width, mm (default dx)")
    g.add_argument("--sectors", type=int, default=16, help="azimuthal sectors per ring (16)")
    _length(g, "--slab", "half-width of the cross-section slab, mm (default dx)")
    g.add_argument("--material", choices=("plate", "body"), default="plate",
                   help="target particles: plate material of the target body (default) or the "
                   "whole target body")
    g.add_argument("--body-speed", type=float, default=0.25,
                   help="for the perforation test, the crater depth and the rear crater, target "
                   "particles faster than this fraction of the impact speed are debris, not plate "
                   "(0.25)")


def _speed(text: str) -> float:
    value = float(text)
    if not value >= 0.0:
        raise argparse.ArgumentTypeError(f"{text}: expected a speed >= 0 (km/s)")
    return value


def _ejecta_options(parser):
    SI_FLAGS["fast_speed"] = (0.1, KM_S)
    parser.add_argument("--fast-speed", type=_speed, default=None, metavar="KM_S",
                        help="the ejecta's fast part: particles faster than this, km/s (0.1)")


def _witness_options(parser):
    g = parser.add_argument_group("witness plates")
    _length(g, "--distance", "distance of the witness plates from the target surfaces, mm "
            "(50)", default=50.0)
    _length(g, "--radius", "aggregation radius of landing points into fragments, mm (5)",
            default=5.0)
    g.add_argument("--scar-factor", type=float, default=2.0,
                   help="scar diameter / fragment diameter (2)")
    g.add_argument("--clustering", choices=("disk", "fof"), default="disk",
                   help="aggregation rule: disk (the study's circles, default) or fof")
    _length(g, "--plate-size", "side of the square witness plates, mm (default: unbounded)")


def _cloud_options(parser):
    g = parser.add_argument_group("debris cloud")
    g.add_argument("--percentile", type=_percentile, default=99.0,
                   help="percentile of the axial velocity taken as the leading edge (99)")
    _length(g, "--cloud-slab", "plot only the slab |y - y_c| < this, mm (default: all "
            "particles)")
    g.add_argument("--max-points", type=int, default=300000, help="particles drawn at most")


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="python3 -m analysis", description=DESCRIPTION,
                                     epilog="Definitions: doc/analysis.md")
    sub = parser.add_subparsers(dest="command", metavar="SUBCOMMAND")
    sub.required = True
    p = sub.add_parser("crater", help="front crater diameter and depth, perforation, rear crater "
                       "or bulge",
                       description="Front crater diameter (ridge to ridge, azimuthal profile and "
                       "x-z / y-z sections) and depth (with its status), perforation and hole, "
                       "rear crater (exit lip) or rear bulge; PNG of the section.")
    _common(p)
    _crater_options(p)
    p = sub.add_parser("ejecta", help="front and rear ejecta mass, cross-checked with the log",
                       description="Ejecta mass from the dump's class column and the particle "
                       "masses, compared with compute sph/ejecta's thermo output.")
    _common(p)
    _ejecta_options(p)
    p.add_argument("--no-check", action="store_true", help="skip the cross-check with the log")
    p = sub.add_parser("witness", help="witness plates: fragments and scars",
                       description="Ejecta extrapolated to witness plates, aggregated into "
                       "fragments; scar map PNG, fragment CSVs, the largest scar per plate.")
    _common(p)
    _witness_options(p)
    p = sub.add_parser("whipple", help="Whipple shield: the rear wall's verdict, the cloud at "
                       "the wall",
                       description="A case of examples/whipple/in.whipple: the rear wall's "
                       "verdict (perforated, detached spall, attached spall, no damage; "
                       "doc/whipple.md) and the debris cloud's mass and speed just before it "
                       "reaches the wall.")
    _common(p)
    p = sub.add_parser("cloud", help="debris cloud velocities and picture",
                       description="Leading-edge and mean velocity of the ejecta; side view PNG "
                       "coloured by speed.")
    _common(p)
    _cloud_options(p)
    p = sub.add_parser("iso11227", help="ISO 11227 outputs: ejecta over projectile mass, "
                       "fragment size distribution",
                       description="Front and rear ejecta mass over the projectile's mass, and in "
                       "3D the cumulative size distribution N(>= L) of the ejecta fragments "
                       "(<name>_size_distribution.csv) with its fitted power-law slope beside "
                       "the NASA breakup model's -1.71 (analysis/iso11227.py).")
    _common(p)
    p.add_argument("--min-particles", type=int, default=8,
                   help="fragments of at least this many particles enter the slope (8)")
    p = sub.add_parser("all", help="every measure of one case",
                       description="Crater, ejecta, witness plates and cloud of one case; plots, "
                       "fragment tables, <name>_summary.md.")
    _common(p)
    _crater_options(p)
    _ejecta_options(p)
    _witness_options(p)
    _cloud_options(p)
    p = sub.add_parser("readout", help="are the answers converged in simulated time?",
                       description="Crater, hole, front and rear ejecta mass and largest fragment "
                       "at every dump frame of the last WINDOW of the simulated time: converged "
                       "when none moves by more than TOLERANCE of its last value (or a resolution "
                       "floor); the trend of each over the window. Exit code 0 either way.")
    p.add_argument("case", help="case folder (log.lammps + dump)")
    p.add_argument("--window", type=float, default=0.25,
                   help="fraction of the simulated time at the end that is judged (0.25)")
    p.add_argument("--tolerance", type=float, default=0.02,
                   help="largest relative change allowed over the window (0.02)")
    p.add_argument("--json", action="store_true", help="print the results as JSON")
    p = sub.add_parser("resolution", help="one case at several spacings: converged or its spread",
                       description="Read analysis/answers.json of each folder (one case at "
                       "several dx): per answer the extrapolation to dx = 0 where the three finest "
                       "spacings move monotonically, else their spread, whether the last refinement "
                       "moved it by less than TOLERANCE, and the bias of the preset spacing.")
    p.add_argument("folders", nargs="+", help="case folders (or answers.json files)")
    p.add_argument("--tolerance", type=float, default=0.02,
                   help="largest relative change of the last refinement called converged (0.02)")
    p.add_argument("--preset-dx", type=float, default=0.125, metavar="MM",
                   help="spacing, mm, whose bias is reported (0.125, the quick preset)")
    p.add_argument("--json", action="store_true", help="print the results as JSON")
    p = sub.add_parser("uncertainty", help="a preset's answers with their uncertainty: spacing, "
                       "plate edges, round-off",
                       description="Read analysis/answers.json of each case (or answers files): "
                       "per answer the estimate of the converged value and its combined "
                       "uncertainty from the resolution study (the case's own, else the biases "
                       "of the studied cases transferred), the plate-size study's edge bias and "
                       "the regression's round-off spread (doc/analysis.md, section Uncertainty). "
                       "A study counts only for a case alike to its own (the same settings, from "
                       "the answers' run records, but those the study varies): otherwise 'no "
                       "estimate', with the reason.")
    p.add_argument("cases", nargs="+", help="case folders or answers files of one preset")
    p.add_argument("--resolution-study", default=str(REPO / "doc" / "data" / "resolution"),
                   metavar="DIR", help="resolution study: <case>/dx<dx>.json (the repository's "
                   "doc/data/resolution)")
    p.add_argument("--plate-study", default=str(REPO / "doc" / "data" / "plate"), metavar="DIR",
                   help="plate-size study: <case>/side<side>_<held|free>.json (doc/data/plate; "
                   "'none': no edge bias, e.g. for a preset on the study's plate)")
    p.add_argument("--reference", default=str(REPO / "tests" / "regression" / "quick_reference.json"),
                   help="regression tolerances, 3 x the measured round-off spread "
                   "(tests/regression/quick_reference.json)")
    p.add_argument("--preset-dx", type=float, default=0.125, metavar="MM",
                   help="the preset's spacing, mm, in the resolution study (0.125, quick)")
    p.add_argument("--time-study", default=str(REPO / "doc" / "data" / "time20"), metavar="DIR",
                   help="read-out time study: <case>/<name>.json answers of one run at several "
                   "times (`analysis all --at T --json`) and <case>/readout.json, its judgment "
                   "at the last; carries each studied case's answers to that time (the "
                   "repository's doc/data/time20; DIR,DIR,...: several, a case in more than one "
                   "takes the one that ran longest; 'none': the answers at the preset's read-out "
                   "time)")
    p.add_argument("--time-edges", default=str(REPO / "doc" / "data" / "time20_free"),
                   metavar="DIR", help="free-edge runs of time-study cases, <case>/<name>.json "
                   "as in --time-study: the study plate's own edge bias at the last time (the "
                   "repository's doc/data/time20_free; 'none': not counted)")
    _renamed(p, "--resolution", "--resolution-study DIR (the resolution study's folder)")
    _renamed(p, "--plate", "--plate-study DIR (the plate-size study's folder)")
    _renamed(p, "--time", "--time-study DIR (the read-out time study's folder)")
    p.add_argument("--json", action="store_true", help="print the results as JSON")
    p = sub.add_parser("answers", help="a case's answers, one per line (what scripts/demo.sh "
                       "prints)",
                       description="Print the summary answers (analysis/answers.py, SUMMARY) of an "
                       "analysed case: <case>/analysis/answers.json (scripts/run_matrix.py "
                       "--analyse), <case>/answers.json or an answers file.")
    p.add_argument("case", help="case folder or answers file")
    p = sub.add_parser("matrix", help="every case folder of a glob: table and trend plots",
                       description="Analyse every case folder matching the patterns (quote them: "
                       "'runs/v*_t*'); write matrix.csv, matrix.md and the trend plots of crater "
                       "diameter, ejecta mass and largest front scar vs impact speed.")
    p.add_argument("patterns", nargs="+", help="glob(s) of case folders")
    p.add_argument("--out", default="matrix", help="output folder (default ./matrix)")
    p.add_argument("--name-pattern", default=None,
                   help=r"regex with groups speed (km/s) and thickness (mm) matched in the "
                   r"folder name (default v(?P<speed>..)_t(?P<thickness>..))")
    p.add_argument("--no-plot", action="store_true", help="no per-case plots")
    _common(p, case=False)
    _crater_options(p)
    _witness_options(p)
    _cloud_options(p)
    p = sub.add_parser("validate", help="a run matrix against independent references: report",
                       description="Read <matrix_dir>/<resolution>/<case>/analysis/answers.json "
                       "(scripts/run_matrix.py --analyse) and write the validation report "
                       "(Markdown) and its plots validation_*.png, by default into the run "
                       "folder (<matrix_dir>/validation.md, <matrix_dir>/images): ballistic limit, "
                       "crater depth and diameter, hole diameter, the study's gas-gun findings, "
                       "planar shock references. The hand-written part of an existing report is "
                       "kept.")
    p.add_argument("matrix_dir", help="folder given to scripts/run_matrix.py --out")
    p.add_argument("--resolution", default="quick",
                   help="the preset's folder in matrix_dir, as scripts/run_matrix.py names it: "
                   "<resolution>[_<symmetry>] (default quick)")
    p.add_argument("--out", metavar="REPORT.md|DIR",
                   help="the report: a .md file, or a folder for <DIR>/validation.md (default: "
                   "<matrix_dir>/validation.md, in the run folder; the repository's report is "
                   "--out doc/validation.md)")
    p.add_argument("--images", metavar="DIR",
                   help="folder of the plots (default: images/ beside the report)")
    p.add_argument("--time-study", default=str(REPO / "doc" / "data" / "time20"), metavar="DIR",
                   help="read-out time study (<DIR>/<case>/t<T>us.json): its last answers get "
                   "section 7, the same comparisons read later (the repository's "
                   "doc/data/time20; 'none': no section)")
    _renamed(p, "--late", "--time-study DIR (the read-out time study's folder)")
    p.add_argument("--planar", action="store_true",
                   help="also run the planar deck tests of tests/decks (bin/sph-lmp and a built "
                   "plugin needed; a few minutes on one core) and report their measured values")
    return parser


def _to_si(args) -> None:
    """The flags in mm and km/s in m and m/s, the analysis' units, once: every later use of args
    is SI. args.given_mm keeps the lengths given (mm), for the plausibility checks' messages."""
    args.given_mm = {}
    for dest, (default, factor) in SI_FLAGS.items():
        if not hasattr(args, dest):
            continue
        value = getattr(args, dest)
        if value is not None and factor == MM:
            args.given_mm[dest] = value
        if value is None:
            value = default
        if value is not None:
            value = [v * factor for v in value] if isinstance(value, list) else value * factor
        setattr(args, dest, value)


def _flag(dest: str) -> str:
    return "--" + dest.replace("_", "-")


def check_lengths(given_mm: dict, case) -> None:
    """UsageError for a length flag whose value cannot be meant in mm: what a value in metres
    gives (0.05 for 50 mm is 1000 times too small), where the case shows it safely:

    * --dx: more than 10000 spacings across the plate's half-width (the study's finest model has
      400), or a plate's front below its rear (--z-front, --z-rear);
    * --ring-width, --slab, --cloud-slab: below a hundredth of the spacing;
    * --distance, --plate-size: below the plate's thickness (a witness plate closer than that, or
      smaller).

    --axis, --radius and a surface given alone are not checked: a position near the axis or a
    small aggregation radius may be meant."""
    g = case.geometry
    dx_mm, thickness_mm, half_mm = g.dx / MM, g.thickness / MM, g.r_edge / MM
    why = []
    if "dx" in given_mm and half_mm > 1.0e4 * given_mm["dx"]:
        why.append(f"--dx {given_mm['dx']:g} mm makes the plate, {half_mm:.3g} mm from the axis "
                   f"to its edge, {half_mm / given_mm['dx']:.3g} spacings wide there")
    if ("z_front" in given_mm or "z_rear" in given_mm) and g.z_front < g.z_rear:
        why.append(f"the plate's front, z = {g.z_front / MM:g} mm, is below its rear, z = "
                   f"{g.z_rear / MM:g} mm (--z-front, --z-rear)")
    for dest in ("ring_width", "slab", "cloud_slab"):
        if dest in given_mm and given_mm[dest] < 0.01 * dx_mm:
            why.append(f"{_flag(dest)} {given_mm[dest]:g} mm is less than a hundredth of the "
                       f"particle spacing ({dx_mm:.4g} mm)")
    for dest in ("distance", "plate_size"):
        if dest in given_mm and given_mm[dest] < thickness_mm:
            why.append(f"{_flag(dest)} {given_mm[dest]:g} mm is less than the plate's thickness "
                       f"({thickness_mm:.4g} mm)")
    if why:
        raise UsageError("; ".join(why) + ": lengths on the command line are in mm (a value in "
                         "metres is 1000 times too small: the witness plates' 0.05 m is "
                         "--distance 50)")


def _check(args, case) -> None:
    check_lengths(getattr(args, "given_mm", {}), case)


def _load_options(args) -> dict:
    return {"dx": args.dx, "z_front": args.z_front, "z_rear": args.z_rear,
            "axis": tuple(args.axis) if args.axis else None,
            "masses": dict(args.mass) if args.mass else None,
            "densities": dict(args.density) if args.density else None,
            "class_column": args.class_column, "reader": args.reader}


_LOADED = []    # the cases of this command, for their warnings


def _frame_index(args) -> int:
    """--frame, or the frame nearest --at."""
    if getattr(args, "at", None) is None:
        return args.frame
    if args.frame != -1:
        raise ValueError(f"--frame {args.frame} and --at {args.at:g}: give one of them")
    from analysis.readout import case_frame_at_time
    return case_frame_at_time(args.case, args.at, dump=args.dump, log=args.log)


def _load(args):
    case = load_case(args.case, dump=args.dump, log=args.log, index=_frame_index(args),
                     progress=args.progress, **_load_options(args))
    _LOADED.append(case)
    _check(args, case)
    return case


def _warn(command: str) -> None:
    for case in _LOADED:
        for text in case.warnings:
            print(f"analysis {command}: warning: {text}", file=sys.stderr)
        # where the answers' metadata came from: `all` writes the answers that carry the record
        for text in case.notes if command == "all" else []:
            print(f"analysis {command}: note: {text}", file=sys.stderr)
    _LOADED.clear()


def _pipeline_options(args):
    from analysis.pipeline import Options
    a = lambda name, default=None: getattr(args, name, default)  # noqa: E731
    return Options(crater={"ring_width": a("ring_width"), "sectors": a("sectors", 16),
                           "slab": a("slab"), "material": a("material", "plate"),
                           "body_speed": a("body_speed", 0.25)},
                   witness={"distance": a("distance", 0.05), "radius": a("radius", 0.005),
                            "scar_factor": a("scar_factor", 2.0),
                            "method": a("clustering", "disk"), "plate_size": a("plate_size")},
                   cloud={"percentile": a("percentile", 99.0)},
                   cloud_plot={"slab": a("cloud_slab"), "max_points": a("max_points", 300000)},
                   fast_speed=a("fast_speed", 0.1 * KM_S),
                   plots=not a("no_plot", False))


def _print(args, result: dict) -> None:
    print(to_json(result) if args.json else key_values(result), end="\n" if args.json else "")


def _crater(args) -> dict:
    from analysis.crater import measure_crater, plot_crater, ridge_warning
    case = _load(args)
    opts = _pipeline_options(args).crater
    result = measure_crater(case, **opts)
    if warning := ridge_warning(case, result):
        case.warnings.append(warning)
    summary = {"case": case.name, **result.summary()}
    if not args.no_plot:
        summary["plot"] = str(plot_crater(case, result, Path(args.out) / f"{case.name}_crater.png",
                                          slab=args.slab))
    return summary


def _ejecta(args) -> dict:
    from analysis.ejecta import cross_check, ejecta_masses
    from analysis.pipeline import add_reasons
    case = _load(args)
    result = ejecta_masses(case, args.fast_speed)
    summary = add_reasons({"case": case.name, **result.summary()})
    if not args.no_check:
        if case.log_info is None:
            summary["log_check"] = "no log file"
        else:
            from analysis.pipeline import check_warning
            rows = cross_check(case, result)
            for row in rows:
                summary[f"check {row.quantity}"] = (f"dump {row.dump:.10g}, log {row.log:.10g}, "
                                                    f"relative difference {row.relative:.2g}")
            warning = check_warning(case, rows)
            if warning:
                case.warnings.append(warning)
    return summary


def _iso11227(args) -> dict:
    from analysis.iso11227 import iso11227, write_distribution_csv
    from analysis.pipeline import add_reasons
    if args.min_particles < 1:
        raise UsageError(f"--min-particles {args.min_particles}: expected an integer >= 1")
    case = _load(args)
    result = iso11227(case, args.min_particles)
    summary = add_reasons({"case": case.name, **result.summary()})
    if result.distributions:
        summary["size_distribution_csv"] = str(write_distribution_csv(
            result, Path(args.out) / f"{case.name}_size_distribution.csv"))
    return summary


def _witness(args) -> dict:
    from analysis.pipeline import add_reasons
    from analysis.witness import (SIDES, plot_scar_map, refused_summary, witness_plate,
                                  write_fragments_csv)
    case = _load(args)
    if case.axisymmetric:
        # no plates, no fragment tables, no map: every answer "needs 3D" with its reason
        summary = {"case": case.name}
        for side in SIDES:
            summary.update(refused_summary(side))
        return add_reasons(summary)
    opts = _pipeline_options(args).witness
    plates = [witness_plate(case, side, **opts) for side in SIDES]
    summary = {"case": case.name}
    out = Path(args.out)
    for plate in plates:
        summary.update(plate.summary())
        summary[f"{plate.side}_fragments_csv"] = str(
            write_fragments_csv(plate, out / f"{case.name}_{plate.side}_fragments.csv"))
    if not args.no_plot:
        summary["plot"] = str(plot_scar_map(plates, out / f"{case.name}_scars.png", case.label))
    return summary


def _cloud(args) -> dict:
    from analysis.cloud import debris_cloud, plot_cloud
    case = _load(args)
    result = debris_cloud(case, percentile=args.percentile)
    summary = {"case": case.name, **result.summary()}
    if not args.no_plot:
        summary["plot"] = str(plot_cloud(case, Path(args.out) / f"{case.name}_cloud.png",
                                         slab=args.cloud_slab, max_points=args.max_points,
                                         result=result))
    return summary


def _whipple(args) -> dict:
    from analysis.whipple import analyse, earlier_case
    case = _load(args)
    return analyse(case, earlier_case(case, progress=args.progress, **_load_options(args)))


def _all(args) -> dict:
    from analysis.pipeline import analyse
    case = _load(args)
    summary = analyse(case, _pipeline_options(args), Path(args.out))
    write_markdown([{"quantity": k, "value": v} for k, v in summary.items()],
                   Path(args.out) / f"{case.name}_summary.md", f"Case {case.name}")
    return summary


def _matrix(args) -> int:
    from analysis.matrix import NAME_PATTERN, case_folders, run_matrix
    if args.given_mm:
        # the lengths given are checked once, on the first case, before the matrix runs
        folders = case_folders(args.patterns)
        if folders:
            _check(args, load_case(folders[0], index=0, progress=args.progress,
                                   **_load_options(args)))
    rows, failures = run_matrix(args.patterns, args.out, args.name_pattern or NAME_PATTERN,
                                _pipeline_options(args), _load_options(args), args.progress)
    print(f"{len(rows)} case(s), {failures} failed: {Path(args.out) / 'matrix.csv'}, "
          f"{Path(args.out) / 'matrix.md'}, trend plots in {args.out}")
    return 1 if failures else 0


def _readout(args) -> dict:
    from analysis.readout import readout
    result = readout(args.case, window=args.window, relative=args.tolerance).summary()
    if args.json:
        return result
    # one line per quantity for the terminal
    flat = {k: v for k, v in result.items() if k not in ("quantities", "needs_3d")}
    for name, q in result["quantities"].items():
        trend = f", trend {q['trend_per_us']:+.3g}/us" if q["trend_per_us"] is not None else ""
        value = f"{q['value']:.4g}" if q["value"] is not None else "none"
        flat[name] = (f"{value} {'converged' if q['converged'] else 'NOT converged'}"
                      f"{': ' + q['reason'] if q['reason'] else ''}{trend}")
    for name, reason in result.get("needs_3d", {}).items():
        flat[name] = f"not judged, needs 3D (axisymmetric model): {reason}"
    return flat


def _validate(args) -> int:
    from analysis.validation import report_paths, run_planar_decks, write_report
    planar = None
    if args.planar:
        planar = run_planar_decks(Path(__file__).resolve().parents[1])
    out = write_report(args.matrix_dir, args.out, args.images, args.resolution, planar,
                       None if args.time_study == "none" else args.time_study)
    images = report_paths(args.matrix_dir, args.out, args.images)[1]
    print(f"validation report {out}, plots {images / 'validation_*.png'}")
    return 1 if planar and planar[0] != 0 else 0


def _answers(args) -> int:
    from analysis.answers import summary_lines
    from analysis.uncertainty import load_case_answers
    answers, _ = load_case_answers(args.case)
    print(summary_lines(answers), end="")
    return 0


def _resolution(args) -> int:
    from analysis.resolution import markdown, resolution
    result = resolution(args.folders, tolerance=args.tolerance, preset_dx_mm=args.preset_dx)
    print(to_json(result) if args.json else f"case {result['case']}\n" + markdown(result), end="")
    return 0


def _uncertainty(args) -> int:
    from analysis.uncertainty import markdown, uncertainty
    result = uncertainty(args.cases, args.resolution_study,
                         None if args.plate_study == "none" else args.plate_study, args.reference,
                         args.preset_dx, None if args.time_study == "none" else args.time_study,
                         None if args.time_edges == "none" else args.time_edges)
    for text in result.get("notes", []):
        print(f"analysis uncertainty: note: {text}", file=sys.stderr)
    print(to_json(result) if args.json else markdown(result), end="")
    return 0


COMMANDS = {"crater": _crater, "ejecta": _ejecta, "witness": _witness, "cloud": _cloud,
            "iso11227": _iso11227, "whipple": _whipple, "all": _all, "readout": _readout}


def main(argv=None) -> int:
    args = build_parser().parse_args(argv)
    _to_si(args)
    try:
        if args.command == "matrix":
            return _matrix(args)
        if args.command == "validate":
            return _validate(args)
        if args.command == "resolution":
            return _resolution(args)
        if args.command == "uncertainty":
            return _uncertainty(args)
        if args.command == "answers":
            return _answers(args)
        _print(args, COMMANDS[args.command](args))
    except (DumpFormatError, AnalysisError, OSError, ValueError) as err:
        _warn(args.command)
        print(f"analysis {args.command}: error: {err}", file=sys.stderr)
        return 2 if isinstance(err, UsageError) else 1
    _warn(args.command)
    return 0
