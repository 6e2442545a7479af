"""The .pyi stub matches the compiled module (mypy's stubtest), and stubtest notices a stub that
does not."""

from __future__ import annotations

import os
import pathlib
import shutil
import subprocess
import sys

import pytest

import cpgwalk

pytest.importorskip("mypy")
PKG = pathlib.Path(cpgwalk.__file__).parent


@pytest.fixture(scope="module")
def cache(tmp_path_factory: pytest.TempPathFactory) -> pathlib.Path:
    """One mypy cache for the module's runs (numpy's stubs are read once)."""
    return tmp_path_factory.mktemp("mypy_cache")


def stubtest(tmp: pathlib.Path, cache: pathlib.Path, mypypath: pathlib.Path | None = None) -> subprocess.CompletedProcess[str]:
    """Strict stubtest: a runtime name missing from the stub is an error too."""
    config = tmp / "mypy.ini"
    config.write_text(f"[mypy]\ncache_dir = {cache}\n")
    env = {**os.environ, "MYPYPATH": str(mypypath)} if mypypath else None
    return subprocess.run(
        [sys.executable, "-m", "mypy.stubtest", "cpgwalk", "--mypy-config-file", str(config)],
        capture_output=True,
        text=True,
        env=env,
        cwd=tmp,
    )


def test_package_ships_stub_and_marker() -> None:
    assert (PKG / "_cpgwalk.pyi").is_file() and (PKG / "py.typed").is_file()


def test_stub_matches_module(tmp_path: pathlib.Path, cache: pathlib.Path) -> None:
    p = stubtest(tmp_path, cache)
    assert p.returncode == 0, p.stdout + p.stderr


@pytest.mark.parametrize(
    "old, new, name",
    [
        ("def step(self, n: int = 1) -> None: ...", "def step(self, n: int, dt: float) -> None: ...", "step"),  # wrong signature
        ("    def reset(self) -> None: ...\n", "", "reset"),  # a method missing from the stub
    ],
)
def test_stubtest_catches_a_wrong_stub(tmp_path: pathlib.Path, cache: pathlib.Path, old: str, new: str, name: str) -> None:
    # The same package with its stub changed: stubtest must fail and name the member.
    stubs = tmp_path / "stubs"
    fake = stubs / "cpgwalk"
    shutil.copytree(PKG, fake, ignore=shutil.ignore_patterns("*.so", "__pycache__"))
    stub = fake / "_cpgwalk.pyi"
    text = stub.read_text()
    assert old in text
    stub.write_text(text.replace(old, new))
    p = stubtest(tmp_path, cache, stubs)
    assert p.returncode != 0 and name in p.stdout, p.stdout + p.stderr


def test_stub_types_check_user_code(tmp_path: pathlib.Path, cache: pathlib.Path) -> None:
    code = tmp_path / "use.py"
    code.write_text(
        "import cpgwalk\n"
        "s = cpgwalk.Scenario.walker(c=1.0)\n"
        "r = cpgwalk.run(s)\n"
        "x: float = r.metrics['speed_mps']\n"
        "n: str = r.t\n"  # wrong on purpose: an ndarray is not a str
    )
    config = tmp_path / "mypy.ini"
    config.write_text(f"[mypy]\ncache_dir = {cache}\n")
    p = subprocess.run([sys.executable, "-m", "mypy", "--config-file", str(config), str(code)], capture_output=True, text=True, cwd=tmp_path)
    assert p.returncode == 1 and "use.py:5" in p.stdout and p.stdout.count("error:") == 1, p.stdout
