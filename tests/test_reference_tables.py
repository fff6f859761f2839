"""docs/reference.md's environment tables are the code's: observation fields, control entries, reward terms."""

from __future__ import annotations

import pytest

from learn.sim import spec_tables
from learn.sim.observations import ObservationLayout


def test_the_reference_tables_are_current():
    text = spec_tables.REFERENCE.read_text()
    assert spec_tables.refreshed(text) == text, "run python -m learn.sim.spec_tables"
    assert spec_tables.main([str(spec_tables.REFERENCE), "--check"]) == 0


def test_every_observation_field_is_in_the_table_with_its_size():
    table = spec_tables.observation_table()
    for field in ObservationLayout(2, 1, 3).sizes():
        assert f"| `{field}` |" in table
    assert "| `finger_contacts` | 2 (Panda) or 3 (Barrett) |" in table
    assert "21 + d values with the Panda hand, 22 + d values with the Barrett hand" in table


def test_a_stale_table_is_found_and_rewritten(tmp_path, capsys):
    page = tmp_path / "reference.md"
    page.write_text(spec_tables.REFERENCE.read_text().replace("x 0.04 m per step", "x 0.05 m per step"))
    assert spec_tables.main([str(page), "--check"]) == 1
    assert "not current" in capsys.readouterr().err
    assert spec_tables.main([str(page)]) == 0
    assert page.read_text() == spec_tables.REFERENCE.read_text()


def test_a_page_without_the_blocks_is_refused(tmp_path, capsys):
    page = tmp_path / "reference.md"
    page.write_text("# Reference\n")
    assert spec_tables.main([str(page), "--check"]) == 1
    assert "expected the blocks" in capsys.readouterr().err
    with pytest.raises(KeyError, match="no table named"):
        spec_tables.refreshed("<!-- spec_tables:nope -->\n<!-- /spec_tables -->")
