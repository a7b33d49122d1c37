"""The Python examples of docs/python.md run and print what their comments say (`print(x)  # expected`), in order.
The docs-examples test (scripts/check-doc-examples.py) checks `$ t2r` commands only, so the Python blocks are run here."""

import os
import re
import subprocess
import sys

import pytest

from conftest import SOURCE_DIR, T2R_BIN


def blocks():
    text = (SOURCE_DIR / "docs" / "python.md").read_text(encoding="utf-8")
    return re.findall(r"^```python\n(.*?)^```", text, flags=re.S | re.M)


def test_the_page_has_examples():
    assert len(blocks()) >= 2
    assert any("serve-oracle" in b and "t2r.feedback" in b for b in blocks())


@pytest.mark.parametrize("index", range(len(blocks())))
def test_example_runs_and_prints_what_it_says(index):
    code = blocks()[index]
    env = dict(os.environ, T2R_BIN=T2R_BIN)
    r = subprocess.run([sys.executable, "-c", code], cwd=SOURCE_DIR, env=env, capture_output=True, text=True,
                       timeout=300)
    assert r.returncode == 0, r.stdout + r.stderr
    expected = [m.group(1).strip() for m in re.finditer(r"^\s*print\(.*\)\s+# (.*)$", code, flags=re.M)]
    lines = r.stdout.splitlines()
    at = 0
    for want in expected:
        while at < len(lines) and lines[at].strip() != want:
            at += 1
        assert at < len(lines), f"expected {want!r} in order in:\n{r.stdout}"
        at += 1
