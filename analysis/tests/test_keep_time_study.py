"""scripts/keep_time_study.py: which finished cases it keeps."""
import json
import subprocess
from pathlib import Path

SCRIPT = Path(__file__).resolve().parents[2] / "scripts" / "keep_time_study.py"


def finished_case(matrix: Path, name: str, time_us: float) -> None:
    folder = matrix / name
    folder.mkdir(parents=True)
    (folder / "impact.done").write_text(f"step 100 time_us {time_us}\n")


def keep(matrix: Path, kept: Path, *options: str) -> subprocess.CompletedProcess:
    return subprocess.run(["/usr/bin/python3", str(SCRIPT), str(matrix), str(kept), *options],
                          capture_output=True, text=True)


def test_cases_keeps_only_the_named_case(tmp_path):
    matrix, kept = tmp_path / "matrix", tmp_path / "kept"
    finished_case(matrix, "v3_t4_dx0.025", 6.0)
    finished_case(matrix, "v5_t4_dx0.025", 9.0)     # no dump: analysing it would fail
    (kept / "v3_t4_dx0.025").mkdir(parents=True)
    (kept / "v3_t4_dx0.025" / "readout.json").write_text(json.dumps({"time_us": 6.0}))
    named = keep(matrix, kept, "--cases", "v3_t4_dx0.025")
    assert named.returncode == 0, named.stderr
    assert "v3_t4_dx0.025: kept already at 6 us" in named.stderr
    assert "v5_t4" not in named.stderr
    assert not (kept / "v5_t4_dx0.025").exists()
    every = keep(matrix, kept)                      # without --cases it takes v5_t4 as well
    assert every.returncode != 0 and "v5_t4_dx0.025" in every.stderr


def test_cases_naming_no_finished_case_is_an_error(tmp_path):
    matrix, kept = tmp_path / "matrix", tmp_path / "kept"
    finished_case(matrix, "v3_t4_dx0.025", 6.0)
    (matrix / "v5_t4_dx0.025").mkdir()              # still running: no impact.done
    result = keep(matrix, kept, "--cases", "v3_t4_dx0.025,v5_t4_dx0.025")
    assert result.returncode == 2
    assert "--cases: no finished case v5_t4_dx0.025" in result.stderr
    assert not kept.exists()
