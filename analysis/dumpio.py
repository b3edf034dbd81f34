"""The frames of a LAMMPS text dump (`dump custom` / `write_dump custom`), streamed for large dumps
(the study's 13 million particles). This is the one dump reader of the analysis: the frame and
error classes (`DumpFrame`, `DumpFormatError`), `iter_frames` / `read_frame` and the two calls
most code needs, `iter_dump(path)` (every frame, all columns) and `read_last_frame(path)`.
Each frame gives the timestep, the simulated time (with `dump_modify time yes`), the box and one
numpy array per column, in the dump's atom order.

* one frame at a time, and only the columns asked for, parsed by numpy's C reader in chunks of
  `CHUNK_LINES` atom lines, so that memory holds one frame's selected columns, never a frame's
  text nor several frames;
* `read_frame(path, -1)` finds the last frame by searching backwards from the end of the file
  for its `ITEM: TIMESTEP` line, so the earlier frames are not parsed (`-k`: the k-th frame from
  the end; gzip-compressed dumps, `*.gz`, are read forwards);
* a progress line on stderr (`analysis.progress`) when stderr is a terminal or `progress=True`.

Frame layout (LAMMPS `dump custom`, optionally with `dump_modify time yes` / `units yes`):

    [ITEM: UNITS / <style>] [ITEM: TIME / <t>] ITEM: TIMESTEP / <n> ITEM: NUMBER OF ATOMS / <N>
    ITEM: BOX BOUNDS ... / 3 lines ITEM: ATOMS <names...> / N lines of numbers

Column names: a column asked for by its readable name (`ejecta_class`, `density`, ...; module
`analysis.columns`) is found under its old LAMMPS name (`c_ej[2]`, `f_sph[1]`) in a dump of a run
made before the deck named its columns, and the other way round; the frame holds it under the name
asked for, and `frame[name]` finds a column under either name.

Every problem (missing file, header out of order, a frame cut short, a value that is not a
number, a row with too few values) raises `DumpFormatError` with the file name and the line (or
byte offset) of the problem.
"""
from __future__ import annotations

import gzip
from dataclasses import dataclass
import itertools
import re
from collections import deque
from pathlib import Path
from typing import BinaryIO, Iterable, Iterator

import numpy as np

from analysis.columns import dump_alias, find_dump
from analysis.progress import Progress

__all__ = ["DumpFormatError", "DumpFrame", "iter_frames", "read_frame", "read_columns_header",
           "iter_dump", "read_last_frame", "CHUNK_LINES"]

CHUNK_LINES = 262144          # atom lines parsed per numpy call
TRUNCATED_HINT = (" (a run that stopped while writing this frame leaves it incomplete: the frame "
                  "before it, --frame -2, is complete)")
_TAIL_BLOCK = 1 << 20         # bytes read per step of the backward search


class DumpFormatError(ValueError):
    """The file is not a LAMMPS text dump, or a frame is cut short."""


@dataclass
class DumpFrame:
    timestep: int
    time: float | None
    box: np.ndarray              # 3 x 2 (lo, hi) for x, y, z
    columns: list[str]
    data: dict[str, np.ndarray]

    def __getitem__(self, name: str) -> np.ndarray:
        """The column `name`, or the same column under its other name (analysis.columns)."""
        found = find_dump(name, self.data)
        if found is None:
            raise KeyError(name)
        return self.data[found]

    def __contains__(self, name: str) -> bool:
        return find_dump(name, self.data) is not None

    @property
    def natoms(self) -> int:
        return len(next(iter(self.data.values()))) if self.data else 0


def _open(path: Path) -> BinaryIO:
    if not path.exists():
        raise DumpFormatError(f"dump file {path} does not exist")
    if not path.is_file():
        raise DumpFormatError(f"dump file {path} is not a file")
    if path.suffix == ".gz":
        return gzip.open(path, "rb")
    return path.open("rb")


class _Reader:
    """Frame parser on a binary stream positioned at the start of a frame."""

    def __init__(self, path: Path, stream: BinaryIO, columns, optional, progress: Progress | None,
                 lineno: int | None):
        self.path, self.stream = path, stream
        self.columns = None if columns is None else list(columns)
        self.optional = list(optional or [])
        self.progress = progress
        self.lineno = lineno          # line number of the last line read (None: unknown)
        self.base = 0                 # file position where the progress count starts

    def where(self) -> str:
        if self.lineno is not None:
            return f"line {self.lineno}"
        return f"byte {self.stream.tell()}"

    def _line(self) -> bytes:
        text = self.stream.readline()
        if self.lineno is not None:
            self.lineno += 1
        return text

    def _need(self, what: str, timestep=None) -> str:
        text = self._line()
        if not text:
            frame = f" (timestep {timestep})" if timestep is not None else ""
            raise DumpFormatError(f"{self.path}: frame{frame} cut short: file ends where {what} "
                                  f"was expected ({self.where()}){TRUNCATED_HINT}")
        return text.decode("ascii", errors="replace")

    def _number(self, text: str, kind, what: str):
        try:
            return kind(text.split()[0])
        except (ValueError, IndexError):
            raise DumpFormatError(f"{self.path}: {self.where()}: expected {what}, got "
                                  f"{text.strip()!r}") from None

    def next_frame(self) -> DumpFrame | None:
        """Parse the frame at the stream position; None at the end of the file."""
        first = self._line()
        while first and not first.strip():
            first = self._line()
        if not first:
            return None
        first = first.decode("ascii", errors="replace")
        time = None
        while first.strip() in ("ITEM: UNITS", "ITEM: TIME"):
            value = self._need("the value of " + first.strip())
            if first.strip() == "ITEM: TIME":
                time = self._number(value, float, "the simulated time")
            first = self._need("ITEM: TIMESTEP")
        if not first.startswith("ITEM: TIMESTEP"):
            raise DumpFormatError(f"{self.path}: {self.where()}: expected 'ITEM: TIMESTEP', got "
                                  f"{first.strip()[:60]!r} (not a LAMMPS text dump?)")
        timestep = self._number(self._need("the timestep"), int, "the timestep (an integer)")
        text = self._need("ITEM: NUMBER OF ATOMS", timestep)
        if not text.startswith("ITEM: NUMBER OF ATOMS"):
            raise DumpFormatError(f"{self.path}: {self.where()}: expected 'ITEM: NUMBER OF ATOMS', "
                                  f"got {text.strip()[:60]!r}")
        natoms = self._number(self._need("the number of atoms", timestep), int,
                              "the number of atoms (an integer)")
        text = self._need("ITEM: BOX BOUNDS", timestep)
        if not text.startswith("ITEM: BOX BOUNDS"):
            raise DumpFormatError(f"{self.path}: {self.where()}: expected 'ITEM: BOX BOUNDS', got "
                                  f"{text.strip()[:60]!r}")
        box = np.empty((3, 2))
        for k in range(3):
            words = self._need("a box bounds line", timestep).split()
            try:
                box[k] = [float(words[0]), float(words[1])]
            except (ValueError, IndexError):
                raise DumpFormatError(f"{self.path}: {self.where()}: malformed box bounds line "
                                      f"{' '.join(words)!r}") from None
        header = self._need("ITEM: ATOMS", timestep)
        if not header.startswith("ITEM: ATOMS"):
            raise DumpFormatError(f"{self.path}: {self.where()}: expected 'ITEM: ATOMS', got "
                                  f"{header.strip()[:60]!r}")
        names = header.split()[2:]
        wanted = names if self.columns is None else self.columns
        # each column asked for, found under its name or its alias (old or readable)
        found = {c: find_dump(c, names) for c in wanted}
        missing = [c + (f" (or {dump_alias(c)})" if dump_alias(c) else "")
                   for c, f in found.items() if f is None]
        if missing:
            raise DumpFormatError(f"{self.path}: the dump has no column {', '.join(missing)} "
                                  f"(its columns: {' '.join(names)})")
        for c in self.optional:
            if c not in found and (column := find_dump(c, names)) is not None:
                found[c] = column
        selected = list(found)
        data = self._atoms(natoms, timestep, names, list(dict.fromkeys(found.values())))
        return DumpFrame(timestep, time, box, selected, {c: data[f] for c, f in found.items()})

    def _atoms(self, natoms: int, timestep: int, names: list[str], selected: list[str]):
        ncol = len(names)
        index = [names.index(c) for c in selected]
        # the first and last columns are always parsed: a row with too few values is an error
        # and a header line ('ITEM: ...') in the atom lines is recognised
        usecols = sorted(set(index) | {0, ncol - 1})
        out = np.empty((natoms, len(usecols)))
        start_line = self.lineno
        done = 0
        while done < natoms:
            count = min(CHUNK_LINES, natoms - done)
            if done == 0:
                first = self.stream.readline()
                if not first:
                    self._short(timestep, natoms, 0)
                if len(first.split()) != ncol:
                    where = f"line {start_line + 1}" if start_line is not None else "first atom line"
                    raise DumpFormatError(f"{self.path}: {where} (timestep {timestep}): "
                                          f"{len(first.split())} values but {ncol} columns named "
                                          f"in 'ITEM: ATOMS'")
                source = itertools.chain([first], itertools.islice(self.stream, count - 1))
            else:
                source = itertools.islice(self.stream, count)
            try:
                block = np.loadtxt(source, usecols=usecols, ndmin=2, comments=None)
            except ValueError as err:
                row = _row_of(str(err))
                where = (f"line {start_line + done + row}" if start_line is not None and row
                         else f"atom line {done + row}" if row else "atom lines")
                if "ITEM:" in str(err):
                    raise DumpFormatError(f"{self.path}: frame at timestep {timestep} cut short: "
                                          f"{natoms} atoms announced, a new 'ITEM:' header at "
                                          f"{where}") from None
                raise DumpFormatError(f"{self.path}: {where} (timestep {timestep}): malformed "
                                      f"atom data: {err}{TRUNCATED_HINT}") from None
            if len(block) < count:
                self._short(timestep, natoms, done + len(block))
            out[done:done + count] = block
            done += count
            if self.progress is not None:
                self.progress.update(_raw_position(self.stream) - self.base)
        if self.lineno is not None:
            self.lineno += natoms
        return {c: out[:, usecols.index(names.index(c))] for c in selected}

    def _short(self, timestep: int, natoms: int, found: int):
        raise DumpFormatError(f"{self.path}: frame at timestep {timestep} cut short: "
                              f"{natoms} atoms announced, the file ends after {found}"
                              f"{TRUNCATED_HINT}")


def _row_of(message: str) -> int:
    """1-based row of numpy's loadtxt error message, or 0 if it has none.

    numpy 1.24 counts rows from 0 in "could not convert string ... at row R" and from 1 in
    "invalid column index ... at row R".
    """
    match = re.search(r"at row (\d+)", message)
    if not match:
        return 0
    return int(match.group(1)) + (1 if "could not convert" in message else 0)


def _raw_position(stream) -> int:
    """Position in the file on disk (for a gzip stream: in the compressed file)."""
    raw = getattr(stream, "fileobj", None)
    return (raw if raw is not None else stream).tell()


def _progress(path: Path, total: int, enabled: bool | None, what: str = "") -> Progress:
    return Progress(total, f"reading {path.name}{what}", enabled)


def iter_frames(path: str | Path, columns: Iterable[str] | None = None,
                optional: Iterable[str] = (), progress: bool | None = None) -> Iterator[DumpFrame]:
    """Yield the frames of the dump at `path`, first to last, one at a time.

    columns: the per-atom columns to keep (all when None); a missing one is a DumpFormatError.
    optional: columns kept when the dump has them.
    progress: True/False to show/hide the progress line, None: shown when stderr is a terminal.
    """
    path = Path(path)
    with _open(path) as stream:
        total = path.stat().st_size
        bar = _progress(path, total, progress)
        reader = _Reader(path, stream, columns, optional, bar, lineno=0)
        try:
            while True:
                frame = reader.next_frame()
                if frame is None:
                    return
                yield frame
        finally:
            bar.close()


def _frame_starts_from_end(stream: BinaryIO, size: int, count: int) -> list[int]:
    """Byte offsets of the starts of the last `count` frames (last first), searching backwards.

    A frame starts at its `ITEM: TIMESTEP` line, or at the `ITEM: TIME` / `ITEM: UNITS` items
    just before it.
    """
    key = b"ITEM: TIMESTEP"
    found: list[int] = []
    end = size
    carry = b""
    while end > 0 and len(found) < count:
        begin = max(0, end - _TAIL_BLOCK)
        stream.seek(begin)
        block = stream.read(end - begin) + carry
        pos = len(block)
        while len(found) < count:
            pos = block.rfind(key, 0, pos)
            if pos < 0:
                break
            if pos == 0 and begin == 0 or pos > 0 and block[pos - 1:pos] == b"\n":
                found.append(begin + pos)
        carry = block[:len(key)]   # a key split across two blocks is found with the next block
        end = begin
    starts = []
    for offset in found:
        stream.seek(max(0, offset - 4096))
        before = stream.read(offset - max(0, offset - 4096)).split(b"\n")[:-1]
        start = offset
        while len(before) >= 2 and before[-2].strip() in (b"ITEM: TIME", b"ITEM: UNITS"):
            start -= len(before[-1]) + len(before[-2]) + 2
            before = before[:-2]
        starts.append(start)
    return starts


def read_frame(path: str | Path, index: int = -1, columns: Iterable[str] | None = None,
               optional: Iterable[str] = (), progress: bool | None = None) -> DumpFrame:
    """Frame number `index` of the dump (0 first, -1 last, -2 the one before, ...).

    A negative index of an uncompressed dump is found by searching backwards from the end, so
    the frames before it are not read; the frame must be complete and, for -1, be followed by
    nothing but blank lines (a run that stopped while writing a frame gives a DumpFormatError:
    use -2 for the last complete frame).
    """
    path = Path(path)
    if path.is_file() and path.stat().st_size == 0:
        raise DumpFormatError(f"dump file {path} is empty (0 bytes): the run wrote no frame "
                              f"(yet?)")
    if index >= 0 or path.suffix == ".gz":
        keep: deque[DumpFrame] = deque(maxlen=max(1, -index))
        count = 0
        for frame in iter_frames(path, columns, optional, progress):
            if count == index:
                return frame
            keep.append(frame)
            count += 1
        if index < 0 and len(keep) == -index:
            return keep[0]
        raise DumpFormatError(f"dump file {path} has {count} frame(s), no frame {index}")
    with _open(path) as stream:
        size = path.stat().st_size
        starts = _frame_starts_from_end(stream, size, -index)
        if len(starts) < -index:
            if not starts and size and not stream.seek(0) and stream.read(4096).strip():
                raise DumpFormatError(f"{path}: no 'ITEM: TIMESTEP' line: not a LAMMPS text dump")
            raise DumpFormatError(f"dump file {path} has {len(starts)} frame(s), no frame {index}")
        start = starts[-1]
        stream.seek(start)
        bar = _progress(path, size - start, progress, f" (frame {index})")
        try:
            reader = _Reader(path, stream, columns, optional, bar, lineno=None)
            reader.base = start
            frame = reader.next_frame()
            if frame is None:
                raise DumpFormatError(f"dump file {path} has no frame")
            if index == -1:
                rest = stream.read(4096)
                if rest.strip():
                    raise DumpFormatError(f"{path}: the file ends with an incomplete frame after "
                                          f"the frame at timestep {frame.timestep} (use frame -2 "
                                          f"for the last complete one)")
        finally:
            bar.close()
        return frame


def read_columns_header(path: str | Path) -> list[str]:
    """Column names of the first frame (reads the header only)."""
    path = Path(path)
    with _open(path) as stream:
        for _ in range(64):
            text = stream.readline()
            if not text:
                break
            if text.startswith(b"ITEM: ATOMS"):
                return text.decode("ascii", errors="replace").split()[2:]
    raise DumpFormatError(f"{path}: no 'ITEM: ATOMS' line in the first frame's header "
                          f"(not a LAMMPS text dump?)")



def iter_dump(path: str | Path) -> Iterator[DumpFrame]:
    """Yield the frames of the dump at `path` one by one (all columns)."""
    return iter_frames(path)


def read_last_frame(path: str | Path) -> DumpFrame:
    """The last frame, found from the end of the file without parsing the earlier ones."""
    return read_frame(path, -1)
