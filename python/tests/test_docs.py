"""The notebook of docs/python.md runs and prints what the page shows."""

import contextlib
import io
import os
import re

import pytest


def notebook_cells(page):
    """(code, expected output or None) of each python block in the notebook section."""
    section = page.split("## A notebook", 1)[1].split("\n## ", 1)[0]
    blocks = re.findall(r"```(\w*)\n(.*?)```", section, flags=re.S)
    cells = []
    for i, (language, text) in enumerate(blocks):
        if language == "python":
            follows = blocks[i + 1] if i + 1 < len(blocks) else None
            cells.append((text, follows[1] if follows and follows[0] == "" else None))
    return cells


def lines(text):
    return [line.rstrip() for line in text.strip().splitlines()]


def test_the_notebook_prints_what_the_page_shows(source_dir, tmp_path, monkeypatch):
    pytest.importorskip("matplotlib")
    monkeypatch.setenv("MPLBACKEND", "Agg")
    monkeypatch.chdir(tmp_path)
    cells = notebook_cells((source_dir / "docs" / "python.md").read_text())
    assert len(cells) >= 4
    namespace = {}
    for code, expected in cells:
        out = io.StringIO()
        with contextlib.redirect_stdout(out):
            exec(compile(code, "docs/python.md", "exec"), namespace)
        if expected is not None:
            assert lines(out.getvalue()) == lines(expected), code
    assert os.path.getsize(tmp_path / "completion.png") > 1000
