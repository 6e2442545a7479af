"""The Python part of the bad-input catalogue (issue 16; the TOML and command-line part is
crates/cpgwalk-cli/tests/catalogue.rs): each malformed value raises cpgwalk.ScenarioError
naming its key, never another exception, never a silent conversion."""

from __future__ import annotations

import datetime
import pathlib
from typing import Any

import numpy as np
import pytest

import cpgwalk

CASES: list[tuple[str, dict[str, Any], str, str]] = [
    # (name, keywords of Scenario.walker, key the error must name, text the message must contain)
    ("complex128", {"c": np.complex128(1 + 2j)}, "walker.c", "complex"),
    ("complex64", {"k": np.complex64(5 + 0j)}, "walker.k", "complex"),
    ("python-complex", {"b": 1j}, "walker.b", "complex"),
    # The terrain keyword takes a list of segments: the path names that argument.
    ("complex-array", {"terrain": [{"flat": np.array([1 + 1j])[0]}]}, "terrain[0].flat", "complex"),
    ("complex-in-list", {"schedule": [{"at": 1.0, "target": "hips", "set": {"c": np.complex128(1.5)}}]}, "schedule[0].set.c", "complex"),
    ("bytes", {"control": b"auto"}, "walker.control", "bytes"),
    ("set", {"c": {1.0}}, "walker.c", "set"),
    ("datetime", {"c": datetime.datetime(2020, 1, 1)}, "walker.c", "datetime"),
    ("numpy-nan", {"c": np.float64("nan")}, "walker.c", "NaN"),
    ("numpy-inf", {"k": np.float32("inf")}, "walker.k", "inf"),
    ("numpy-2d", {"c": np.zeros((2, 2))}, "walker.c", ""),
    ("bool-for-number", {"c": True}, "walker.c", "bool"),
    ("str-for-number", {"M": "heavy"}, "walker.M", "string"),
    ("nested-unknown", {"gait": {"zz": 1.0}}, "walker.gait.zz", "unknown field"),
]


@pytest.mark.parametrize("name, kwargs, key, text", CASES, ids=[c[0] for c in CASES])
def test_catalogue_of_bad_python_values(name: str, kwargs: dict[str, Any], key: str, text: str) -> None:
    with pytest.raises(cpgwalk.ScenarioError) as e:
        cpgwalk.Scenario.walker(**kwargs)
    assert e.value.key == key, str(e.value)
    assert f"`{key}`" in str(e.value) and text in str(e.value), str(e.value)


def test_numpy_complex128_is_refused_not_taken_as_its_real_part() -> None:
    with pytest.raises(cpgwalk.ScenarioError, match="complex number"):
        cpgwalk.Scenario.walker(c=np.complex128(1 + 2j))
    # Even with a zero imaginary part: a complex is not a real.
    with pytest.raises(cpgwalk.ScenarioError, match="complex number"):
        cpgwalk.Scenario.walker(c=np.complex128(1.0))
    # Real numpy scalars still are numbers.
    assert cpgwalk.Scenario.walker(c=np.float64(1.0)) == cpgwalk.Scenario.walker(c=1.0)


def test_invalid_utf8_file_names_line_and_byte(tmp_path: pathlib.Path) -> None:
    p = tmp_path / "bad.toml"
    p.write_bytes(b"duration = 2.0\n\nname = \"ab\xff\"\n")
    with pytest.raises(cpgwalk.ScenarioError) as e:
        cpgwalk.Scenario.from_file(p)
    assert str(e.value) == f"{p}: line 3: invalid UTF-8 at byte 26 (column 11 of the line, counted in bytes): byte 0xff; scenario files must be UTF-8 text"
    assert e.value.line == 3


def test_too_big_file_and_text_are_refused(tmp_path: pathlib.Path) -> None:
    p = tmp_path / "big.toml"
    p.write_bytes(b"duration = 2.0\n[walker]\n" + b" " * (64 << 20))
    with pytest.raises(cpgwalk.ScenarioError, match="at most 67108864 bytes"):
        cpgwalk.Scenario.from_file(p)
    with pytest.raises(cpgwalk.ScenarioError, match="at most 67108864 bytes"):
        cpgwalk.Scenario.from_toml("duration = 2.0\n[walker]\n" + " " * (64 << 20))


def test_dotted_paths_in_toml_type_errors() -> None:
    with pytest.raises(cpgwalk.ScenarioError) as e:
        cpgwalk.Scenario.from_toml("duration = 2.0\n[walker]\nc = true\n")
    assert e.value.key == "walker.c" and e.value.line == 3
