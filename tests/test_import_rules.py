"""The import rules docs/architecture.md states, checked on the source and in a fresh process.

* The planner core (``cors.core``, ``cors.maps``, ``cors.planners``, the judge protocols and
  the reference judge, ``cors.errors``, ``cors.kinds``) imports nothing from the model
  layer, the simulator, the benchmark, the online layer, the service or the command line.
* The online layer (``cors.online``) imports only the core: no web code, no models.
* The simulator imports nothing from the benchmark.

Every import counts, at the top of a module or inside a function (a lazy import is still a
dependency).
"""

from __future__ import annotations

import ast
import subprocess
import sys

import pytest

from tests.conftest import ROOT

PACKAGE = ROOT / "cors"

CORE = (
    "cors.core",
    "cors.maps",
    "cors.planners",
    "cors.judges.base",
    "cors.judges.reference",
    "cors.judges.testing",
    "cors.judges.prompts",
    "cors.errors",
    "cors.kinds",
)
OUTSIDE_CORE = (
    "cors.models",
    "cors.sim",
    "cors.benchmark",
    "cors.online",
    "cors.serve",
    "cors.cli",
    "cors.judges.llm",
    "cors.judges.lineup",
)
RULES = [
    (CORE, OUTSIDE_CORE),
    (
        ("cors.online",),
        (
            "cors.models",
            "cors.sim",
            "cors.benchmark",
            "cors.serve",
            "cors.cli",
            "cors.judges.llm",
            "cors.judges.lineup",
        ),
    ),
    (("cors.sim",), ("cors.benchmark",)),
]


def module_name(path) -> str:
    parts = path.relative_to(ROOT).with_suffix("").parts
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


def imports_of(path, name: str) -> set[str]:
    """Every module ``path`` (the module ``name``) imports, absolute (``from . import x``
    resolved)."""
    tree = ast.parse(path.read_text(encoding="utf-8"))
    here = name.split(".")
    if path.name != "__init__.py":
        here = here[:-1]
    out = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            out.update(a.name for a in node.names)
        elif isinstance(node, ast.ImportFrom):
            base = node.module or ""
            if node.level:
                base = ".".join(here[: len(here) - node.level + 1] + ([base] if base else []))
            out.add(base)
            out.update(f"{base}.{a.name}" for a in node.names)
    return out


def within(name: str, prefixes) -> bool:
    return any(name == p or name.startswith(p + ".") for p in prefixes)


def test_the_packages_keep_their_import_rules():
    broken = []
    for path in sorted(PACKAGE.rglob("*.py")):
        name = module_name(path)
        for layer, forbidden in RULES:
            if not within(name, layer):
                continue
            for imported in sorted(imports_of(path, name)):
                if within(imported, forbidden):
                    broken.append(f"{name} imports {imported}")
    assert not broken, "\n".join(broken)


def test_the_checker_sees_lazy_and_relative_imports(tmp_path):
    module = tmp_path / "mod.py"
    module.write_text(
        "import cors.sim.render\n"
        "from .. import benchmark\n"
        "def f():\n    from cors.models import ModelClient\n"
    )
    found = imports_of(module, "cors.core.mod")
    assert {"cors.sim.render", "cors.benchmark", "cors.models.ModelClient"} <= found


@pytest.mark.parametrize(
    "entry, forbidden",
    [
        ("cors", ("cors.models", "cors.sim", "cors.benchmark", "cors.online", "cors.serve")),
        ("cors.online", ("cors.models", "cors.sim", "cors.benchmark", "cors.serve", "fastapi")),
        ("cors.sim", ("cors.benchmark",)),
    ],
)
def test_a_fresh_process_loads_no_more_than_the_layer_needs(entry, forbidden):
    code = f"import sys, {entry}\nprint('\\n'.join(sorted(sys.modules)))\n"
    run = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, cwd=ROOT, timeout=120
    )
    assert run.returncode == 0, run.stderr
    loaded = run.stdout.split()
    assert not [m for m in loaded if within(m, forbidden)]
