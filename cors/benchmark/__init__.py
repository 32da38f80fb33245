"""The commonsense planning benchmark: environments, scenarios, problems and their ground truth.

``load_problem_set()`` returns the shipped problem set (1350 problems in three
environments; version v2, or ``version="v1"``; ``data=DIR`` for a user's data folder);
``build_problem_set()`` builds it from the data files under ``cors/benchmark/data/`` and
checks every condition of its version. The specification: docs/benchmark.md.
"""

from cors.benchmark.catalogue import Situation
from cors.benchmark.errors import BenchmarkError
from cors.benchmark.problems import (
    BenchProblem,
    Environment,
    ProblemSet,
    build_problem_set,
    default_path,
    load_environment,
    load_problem_set,
)
from cors.benchmark.scenarios import Instruction, Scenario, ScenarioRegion

__all__ = [
    "BenchProblem",
    "BenchmarkError",
    "Environment",
    "Instruction",
    "ProblemSet",
    "Scenario",
    "ScenarioRegion",
    "Situation",
    "build_problem_set",
    "default_path",
    "load_environment",
    "load_problem_set",
]
