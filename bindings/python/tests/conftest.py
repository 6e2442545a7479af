"""Shared fixtures: the repository's scenario files and the CLI binary to compare against."""

from __future__ import annotations

import os
import pathlib
import shutil
import subprocess

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[3]
SCENARIOS = sorted((ROOT / "scenarios").glob("*/*.toml"))
WALKERS = [p for p in SCENARIOS if "[walker]" in p.read_text()]
NETWORKS = [p for p in SCENARIOS if p not in WALKERS]


def scenario_id(p: pathlib.Path) -> str:
    return f"{p.parent.name}/{p.stem}"


@pytest.fixture(scope="session")
def cli() -> str:
    """The `cpgwalk` binary: $CPGWALK_CLI, else target/{debug,release}/cpgwalk, else built now."""
    env = os.environ.get("CPGWALK_CLI")
    if env:
        assert pathlib.Path(env).is_file(), f"CPGWALK_CLI={env} does not exist"
        return env
    for profile in ("debug", "release"):
        p = ROOT / "target" / profile / "cpgwalk"
        if p.is_file():
            return str(p)
    cargo = shutil.which("cargo")
    assert cargo, "no cpgwalk binary and no cargo to build one"
    subprocess.run([cargo, "build", "-q", "-p", "cpgwalk-cli"], cwd=ROOT, check=True)
    return str(ROOT / "target" / "debug" / "cpgwalk")
