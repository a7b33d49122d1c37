"""Shared helpers of the Python module's tests: where the sources and the `t2r` binary are, and running the command
line for the same question. ctest sets T2R_SOURCE_DIR, T2R_BIN and PYTHONPATH (python/CMakeLists.txt)."""

import json
import os
import pathlib
import subprocess

import pytest

SOURCE_DIR = pathlib.Path(os.environ.get("T2R_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))
T2R_BIN = os.environ.get("T2R_BIN", str(SOURCE_DIR / "build" / "tools" / "t2r"))

KITCHEN = "tasks/domains/kitchen.t2r"


def cli_json(*args: str):
    """Runs `t2r ARGS --json` in the source folder: (exit code, the JSON document)."""
    r = subprocess.run([T2R_BIN, *args, "--json"], cwd=SOURCE_DIR, capture_output=True, text=True, timeout=300)
    return r.returncode, json.loads(r.stdout)


@pytest.fixture(autouse=True)
def in_source_dir(monkeypatch):
    """Relative paths mean what they mean to the command line run from the source folder."""
    monkeypatch.chdir(SOURCE_DIR)


@pytest.fixture
def wash():
    import t2r

    return t2r.load(KITCHEN, "tasks/kitchen/wash_lettuce.task")


@pytest.fixture
def apple_fridge():
    import t2r

    return t2r.load(KITCHEN, "tasks/alfred20/apple_fridge.task")
