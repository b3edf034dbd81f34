"""The computed tables of doc/results_3d.md are those of doc/data (scripts/doc_tables.py)."""
import importlib.util
import subprocess
import sys
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]
SCRIPT = REPO / "scripts" / "doc_tables.py"
spec = importlib.util.spec_from_file_location("doc_tables", SCRIPT)
doc_tables = importlib.util.module_from_spec(spec)
spec.loader.exec_module(doc_tables)


def test_replace_swaps_only_the_marked_body():
    text = "a\n<!-- table: x -->\nold\nrows\n<!-- end table -->\nb\n<!-- end table -->\n"
    assert doc_tables.replace(text, "x", "new\n") == \
        "a\n<!-- table: x -->\nnew\n<!-- end table -->\nb\n<!-- end table -->\n"


def test_replace_refuses_a_missing_or_repeated_marker():
    with pytest.raises(SystemExit, match="0 markers"):
        doc_tables.replace("no table here\n", "x", "new\n")
    twice = "<!-- table: x -->\n<!-- end table -->\n" * 2
    with pytest.raises(SystemExit, match="2 markers"):
        doc_tables.replace(twice, "x", "new\n")
    with pytest.raises(SystemExit, match="no '<!-- end table -->'"):
        doc_tables.replace("<!-- table: x -->\nrows\n", "x", "new\n")


def test_the_doc_tables_match_the_kept_data():
    done = subprocess.run([sys.executable, str(SCRIPT), "--check"], capture_output=True, text=True)
    assert done.returncode == 0, done.stdout + done.stderr
