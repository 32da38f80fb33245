"""CoRS: commonsense-grounded path planning.

The planner core: maps (:class:`TopologicalMap`, :func:`load_map`, :func:`load_regions`
for a separate regions file), the commonsense
ranking (:class:`Ranking`), lexicographic search (:func:`search`), the commonsense sort
(:func:`commonsense_sort`), judges and planners. The core does no I/O beyond reading map
files and imports nothing from models, simulator or benchmark.
"""

from cors.core.ranking import LEN, Ranking, as_ranking
from cors.core.search import Route, search
from cors.core.sort import Judgment, SortResult, commonsense_sort
from cors.errors import CorsError, JudgeError, MapError, ModelError, NoRoute, RankingError
from cors.judges import Judge, ReferenceJudge, Verdict
from cors.maps.files import load_map, load_regions, map_from_data, map_to_data
from cors.maps.topological import Region, TopologicalMap
from cors.planners import (
    CoRS,
    OracleRanking,
    Planner,
    PlanResult,
    Problem,
    ReferenceCoRS,
    ShortestPath,
    UniformCaution,
    make_planner,
)

__version__ = "0.1.0"

__all__ = [
    "LEN",
    "CoRS",
    "CorsError",
    "Judge",
    "JudgeError",
    "Judgment",
    "MapError",
    "ModelError",
    "NoRoute",
    "OracleRanking",
    "PlanResult",
    "Planner",
    "Problem",
    "Ranking",
    "RankingError",
    "ReferenceCoRS",
    "ReferenceJudge",
    "Region",
    "Route",
    "ShortestPath",
    "SortResult",
    "TopologicalMap",
    "UniformCaution",
    "Verdict",
    "as_ranking",
    "commonsense_sort",
    "load_map",
    "load_regions",
    "make_planner",
    "map_from_data",
    "map_to_data",
    "search",
]
