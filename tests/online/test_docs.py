"""docs/online.md works as written: its Python example prints what the page says."""

from __future__ import annotations

import re
import shutil
import subprocess
import sys

from tests.conftest import EXAMPLES, ROOT

PAGE = ROOT / "docs" / "online.md"


def test_the_mission_example_prints_what_the_page_says(tmp_path):
    text = PAGE.read_text(encoding="utf-8")
    code = re.search(r"```python\n(.*?)```", text, re.S).group(1)
    printed = re.search(r"prints\n\n```text\n(.*?)```", text, re.S).group(1)
    shutil.copytree(EXAMPLES, tmp_path / "examples")
    (tmp_path / "example.py").write_text(code, encoding="utf-8")
    run = subprocess.run(
        [sys.executable, "example.py"], cwd=tmp_path, capture_output=True, text=True, timeout=120
    )
    assert run.returncode == 0, run.stderr
    assert run.stdout == printed
