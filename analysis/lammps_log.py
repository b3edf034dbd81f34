"""Read the thermo output of a LAMMPS log file.

LAMMPS prints one table per `run`: a header line that starts with `Step` (or any thermo_style
custom columns), rows of numbers, and a line `Loop time of ...` that closes the table. Warnings
and other messages can appear between rows; they are skipped.

Column names: a column is found by its readable name (`front_ejecta_mass`, `total_energy`, ...;
module `analysis.columns`) in a log of a run made before the impact deck named its thermo columns
(`c_ej[2]`, `f_sph[3]`), and the other way round: `run[name]`, `run.last(name)`, `name in run`.
`columns` lists the names as the log has them.
"""
from __future__ import annotations

import math
import re
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from analysis.columns import find_thermo, thermo_alias

_LOOP = re.compile(r"^Loop time of ")


@dataclass
class ThermoRun:
    """One thermo table: column names and their values (one numpy array per column)."""

    columns: list[str]
    data: dict[str, np.ndarray] = field(default_factory=dict)

    def column(self, name: str) -> str | None:
        """The log's name of the column `name` (itself or its alias), None if it has neither."""
        return find_thermo(name, self.data)

    def __contains__(self, name: str) -> bool:
        return self.column(name) is not None

    def __getitem__(self, name: str) -> np.ndarray:
        found = self.column(name)
        if found is None:
            raise KeyError(name)
        return self.data[found]

    def last(self, name: str) -> float:
        return float(self[name][-1])

    def row(self, index: int) -> dict[str, float]:
        """The values of row `index` by column name, each under its alias too (analysis.columns)."""
        values = {c: float(self.data[c][index]) for c in self.columns}
        for c in self.columns:
            other = thermo_alias(c)
            if other is not None and other not in values:
                values[other] = values[c]
        return values


def _parse_number(word: str) -> float:
    try:
        return float(word)
    except ValueError:
        if word.lower() in ("nan", "-nan"):
            return math.nan
        raise


def parse_thermo(text: str) -> list[ThermoRun]:
    """Return the thermo tables of a LAMMPS log, in order."""
    runs: list[ThermoRun] = []
    columns: list[str] | None = None
    rows: list[list[float]] = []

    def close() -> None:
        if columns is not None:
            array = np.array(rows, dtype=float).reshape(len(rows), len(columns))
            runs.append(ThermoRun(columns, {c: array[:, k] for k, c in enumerate(columns)}))

    for line in text.splitlines():
        words = line.split()
        if not words:
            continue
        if columns is None:
            if words[0] == "Step" or (len(words) > 1 and "Step" in words and not _is_row(words)):
                columns, rows = words, []
            continue
        if _LOOP.match(line):
            close()
            columns = None
            continue
        if len(words) == len(columns) and _is_row(words):
            rows.append([_parse_number(w) for w in words])
    if columns is not None:    # a run that stopped without its Loop line (error, crash)
        close()
    return runs


def _is_row(words: list[str]) -> bool:
    try:
        for w in words:
            _parse_number(w)
        return True
    except ValueError:
        return False


def read_thermo(path: str | Path) -> list[ThermoRun]:
    """Thermo tables of the LAMMPS log file at `path`."""
    path = Path(path)
    if not path.is_file():
        raise FileNotFoundError(f"LAMMPS log file {path} does not exist")
    return parse_thermo(path.read_text(errors="replace"))
