"""The examples run with a non-interactive matplotlib backend and write their files."""

from __future__ import annotations

import os
import pathlib
import subprocess
import sys

import pytest

from conftest import ROOT

pytest.importorskip("matplotlib")
EXAMPLES = ROOT / "bindings" / "python" / "examples"
PNG = b"\x89PNG\r\n\x1a\n"


def run_example(name: str, *args: str) -> subprocess.CompletedProcess[str]:
    env = {**os.environ, "MPLBACKEND": "Agg"}
    return subprocess.run([sys.executable, str(EXAMPLES / name), *args], capture_output=True, text=True, env=env, timeout=600)


def test_paper_figures(tmp_path: pathlib.Path) -> None:
    p = run_example("paper_figures.py", "--out", str(tmp_path))
    assert p.returncode == 0, p.stderr
    expected = ["fig02", "fig03", "fig04", "fig05", "fig08", "fig09", "fig10", "fig11", "fig12", "fig13"]
    files = sorted(f.name for f in tmp_path.glob("*.png"))
    for fig in expected:
        matching = [f for f in files if f.startswith(fig)]
        assert matching, f"no {fig}*.png in {files}"
        for f in matching:
            data = (tmp_path / f).read_bytes()
            assert data.startswith(PNG) and len(data) > 10_000, f
    for f in files:
        assert str(tmp_path / f) in p.stdout  # it says what it wrote


def test_stairs_map(tmp_path: pathlib.Path) -> None:
    p = run_example("stairs_map.py", "--out", str(tmp_path), "--quick")
    assert p.returncode == 0, p.stderr
    png = tmp_path / "stairs_map.png"
    assert png.read_bytes().startswith(PNG)
    table = (tmp_path / "stairs_map.csv").read_text().splitlines()
    assert table[0].startswith("c,k,") and len(table) > 4
