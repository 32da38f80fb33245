"""The planner registry: every planner by name, with its label and capabilities, in one table.

The command line's choices and help (``cors plan --planner``, ``cors bench run
--planners``), the report's row labels and order, the viewer's filter and the dry run all
read :data:`REGISTRY`; adding a planner is one :class:`PlannerSpec` given to
:func:`register` (or shipped by another package under the ``cors.planners`` entry point
group, see :func:`load_entry_points`).

A spec's ``factory`` builds the planner: ``factory(judge, seed=..., **options)``. ``judge``
is ``None`` for a planner that needs no model; for one that does (``needs_model``) it is
the run's judge, a :class:`~cors.judges.llm.LLMJudge` or any object that answers the
planner's questions. The registry itself builds no judge and imports no model layer.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable
from dataclasses import dataclass
from importlib import metadata
from typing import Any

from cors.planners.absolute import AbsoluteScoring
from cors.planners.base import Planner
from cors.planners.candidates import CandidateSelection
from cors.planners.classical import OracleRanking, ShortestPath, UniformCaution
from cors.planners.cors import CoRS, ReferenceCoRS
from cors.planners.direct import DirectPlanning
from cors.planners.dry_run import DryRunCoRS

Factory = Callable[..., Planner]
"""``factory(judge, *, seed, **options) -> Planner``."""

ENTRY_POINT_GROUP = "cors.planners"


@dataclass(frozen=True)
class PlannerSpec:
    """One planner: its name (the key in results), the label its row carries in reports,
    its place among the rows, what it needs, and how it is built.

    ``summary`` is the line ``--help`` shows. ``dry_run`` builds the planner a dry run
    uses in its place, for a planner whose later questions depend on earlier answers
    (CoRS's sort); by default the planner itself.
    """

    name: str
    label: str
    order: int
    needs_model: bool
    reads_instruction: bool
    factory: Factory
    summary: str = ""
    dry_run: Factory | None = None

    def make(
        self, judge: Any = None, *, seed: int = 0, dry_run: bool = False, **options: Any
    ) -> Planner:
        """The planner, over ``judge`` when it needs one (``ValueError`` if it is missing)."""
        if self.needs_model and judge is None:
            raise ValueError(f"the {self.name} planner needs a judge (a model); none was given")
        factory = self.dry_run if dry_run and self.dry_run is not None else self.factory
        return factory(judge, seed=seed, **options)


REGISTRY: dict[str, PlannerSpec] = {}
"""Every planner by name, in the order :func:`register` was called (see :func:`ordered`)."""


def register(spec: PlannerSpec, *, replace: bool = False) -> PlannerSpec:
    """Add ``spec`` to :data:`REGISTRY`; ``ValueError`` for a name taken (unless ``replace``)
    or one that cannot be a planner's name."""
    if not spec.name or not spec.name.replace("_", "").replace("-", "").isalnum():
        raise ValueError(f"planner name {spec.name!r} must be letters, digits, '_' and '-'")
    if spec.name in REGISTRY and not replace:
        raise ValueError(f"a planner named {spec.name!r} is registered already")
    REGISTRY[spec.name] = spec
    return spec


def planner_spec(name: str) -> PlannerSpec:
    """The spec of ``name``; ``ValueError`` listing every planner otherwise."""
    try:
        return REGISTRY[name]
    except KeyError:
        raise ValueError(
            f"unknown planner {name!r}; choose one of: {', '.join(planner_names())}"
        ) from None


def planner_names(*, needs_model: bool | None = None) -> list[str]:
    """The registered names in row order, all of them or those that do (not) need a model."""
    return [s.name for s in _by_order() if needs_model is None or s.needs_model == needs_model]


def labels() -> dict[str, str]:
    """Every registered planner's row label, by name."""
    return {s.name: s.label for s in REGISTRY.values()}


def ordered(names: Iterable[str]) -> list[str]:
    """``names`` in row order: registered planners by their ``order``, others after, by name."""
    order = {s.name: i for i, s in enumerate(_by_order())}
    return sorted(
        dict.fromkeys(names), key=lambda n: (order.get(n, len(order)), n if n not in order else "")
    )


def make_planner(name: str, judge: Any = None, *, seed: int = 0, **options: Any) -> Planner:
    """A planner by name (:data:`REGISTRY`), over ``judge`` when it needs a model.

    ``options`` go to the planner (``m`` for ``candidates``). ``ValueError`` names an
    unknown planner, or a model planner given no judge.
    """
    return planner_spec(name).make(judge, seed=seed, **options)


def help_line() -> str:
    """``shortest, uniform, oracle, reference (no model); cors, … (need --model)`` for --help."""
    free, model = planner_names(needs_model=False), planner_names(needs_model=True)
    return f"{', '.join(free)} (no model); {', '.join(model)} (need --model)"


def _by_order() -> list[PlannerSpec]:
    return sorted(REGISTRY.values(), key=lambda s: s.order)


def load_entry_points() -> list[str]:
    """Register the planners other installed packages declare (entry point group
    ``cors.planners``, each a :class:`PlannerSpec` or a callable returning one); their names.

    A package that cannot be loaded is skipped with a warning on stderr, never the cause
    of a failing command.
    """
    import sys

    added = []
    for ep in metadata.entry_points(group=ENTRY_POINT_GROUP):
        try:
            obj = ep.load()
            spec = obj() if callable(obj) and not isinstance(obj, PlannerSpec) else obj
            if not isinstance(spec, PlannerSpec):
                raise TypeError(f"{ep.value} is not a PlannerSpec")
            if spec.name not in REGISTRY:
                register(spec)
                added.append(spec.name)
        except Exception as exc:  # noqa: BLE001 - another package's bug must not break cors
            print(
                f"warning: planner entry point {ep.name!r} ({ep.value}) not loaded: {exc}",
                file=sys.stderr,
            )
    return added


for _spec in (
    PlannerSpec(
        "shortest",
        "Shortest path",
        10,
        False,
        False,
        lambda judge, seed=0: ShortestPath(),
        "length alone",
    ),
    PlannerSpec(
        "uniform",
        "Uniform caution",
        20,
        False,
        False,
        lambda judge, seed=0: UniformCaution(),
        "every region one level above len, no text read",
    ),
    PlannerSpec(
        "oracle",
        "Oracle ranking",
        30,
        False,
        False,
        lambda judge, seed=0: OracleRanking(),
        "the reference order, every region above len",
    ),
    PlannerSpec(
        "direct",
        "Direct planning",
        40,
        True,
        True,
        lambda judge, seed=0: DirectPlanning(judge),
        "the model writes the route",
    ),
    PlannerSpec(
        "candidates",
        "Candidate selection",
        50,
        True,
        True,
        lambda judge, seed=0, m=3: CandidateSelection(judge, m=m),
        "the model picks one of m routes",
    ),
    PlannerSpec(
        "absolute",
        "Absolute scoring",
        60,
        True,
        True,
        lambda judge, seed=0: AbsoluteScoring(judge),
        "each region scored 1-5, length scaled by 6**z",
    ),
    PlannerSpec(
        "cors",
        "CoRS",
        70,
        True,
        True,
        lambda judge, seed=0: CoRS(judge, seed=seed),
        "WorthDetour and Compare into a commonsense ranking, then search",
        dry_run=lambda judge, seed=0: DryRunCoRS(judge, seed=seed),
    ),
    PlannerSpec(
        "reference",
        "CoRS, reference judge (upper bound)",
        80,
        False,
        True,
        lambda judge, seed=0: ReferenceCoRS(),
        "CoRS with the reference judge (upper bound: ground-truth answers)",
    ),
):
    register(_spec)
load_entry_points()


__all__ = [
    "ENTRY_POINT_GROUP",
    "REGISTRY",
    "PlannerSpec",
    "help_line",
    "labels",
    "load_entry_points",
    "make_planner",
    "ordered",
    "planner_names",
    "planner_spec",
    "register",
]
