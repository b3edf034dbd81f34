"""scripts/rz_sections.py: the window of the r-z plane, and its drawing on a real frame layout."""
import importlib.util
from pathlib import Path

import numpy as np
import pytest

SCRIPT = Path(__file__).resolve().parents[2] / "scripts" / "rz_sections.py"
spec = importlib.util.spec_from_file_location("rz_sections", SCRIPT)
rz_sections = importlib.util.module_from_spec(spec)
spec.loader.exec_module(rz_sections)


def test_the_window_holds_its_edges_and_nothing_outside():
    r = np.array([0.0, 1.0, 4.0, 4.1, 2.0, 2.0])
    z = np.array([0.0, -2.5, 0.5, 0.0, -2.6, 0.6])
    inside = rz_sections.window_mask(r, z, (0.0, 4.0, -2.5, 0.5))
    assert inside.tolist() == [True, True, True, False, False, False]


@pytest.mark.parametrize("text", ["0:4:-2.5", "4:0:-2.5:0.5", "0:4:0.5:-2.5", "a:b:c:d"])
def test_a_window_that_is_not_four_increasing_pairs_is_refused(text):
    with pytest.raises(ValueError):
        rz_sections.parse_window(text)


def test_section_grid_draws_one_panel_a_case_and_time(tmp_path):
    from analysis.plotting import section_grid
    panel = {"title": "a", "x": np.array([0.0, 1.0]), "y": np.array([0.0, -1.0]),
             "c": np.array([0, 3])}
    path = section_grid([[panel, panel], [panel, panel]], tmp_path / "s.png", "class", -0.5, 3.5)
    assert path.is_file() and path.stat().st_size > 1000
