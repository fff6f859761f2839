"""The one atomic writer: the old file or the new one, never half of one, and no temporary left."""

from __future__ import annotations

import json

import pytest

from learn.common.atomic_files import replace_into, replacing_all, write_json_atomic


def test_a_failed_write_keeps_the_old_file_and_leaves_no_temporary(tmp_path):
    path = tmp_path / "a.json"
    write_json_atomic(path, {"x": 1})

    def half_write(tmp):
        tmp.write_text('{"x": ')
        raise RuntimeError("killed")

    with pytest.raises(RuntimeError):
        replace_into(path, half_write)
    assert json.loads(path.read_text()) == {"x": 1}
    assert sorted(p.name for p in tmp_path.iterdir()) == ["a.json"]
    with pytest.raises(ValueError):
        write_json_atomic(path, {"x": float("nan")})  # strict JSON: refused before anything is written
    assert json.loads(path.read_text()) == {"x": 1}


def test_replacing_all_writes_every_file_or_none(tmp_path):
    names = [tmp_path / "out" / "a.gcode", tmp_path / "out" / "b.gcode"]
    with pytest.raises(RuntimeError):
        with replacing_all(names, suffix=".gcode") as staged:
            assert all(t.name.endswith(".gcode") and t.name.startswith(".") for t in staged)
            staged[0].write_text("first")
            raise RuntimeError("the second piece failed")
    assert list((tmp_path / "out").iterdir()) == []
    with replacing_all(names, suffix=".gcode") as staged:
        for tmp, text in zip(staged, ("first", "second"), strict=True):
            tmp.write_text(text)
        assert not any(p.exists() for p in names)  # nothing appears before the block ends
    assert [p.read_text() for p in names] == ["first", "second"]
    assert sorted(p.name for p in (tmp_path / "out").iterdir()) == ["a.gcode", "b.gcode"]
