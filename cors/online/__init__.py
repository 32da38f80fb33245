"""CoRS online: a robot's mission, re-ranked incrementally as it sees the way change.

* :mod:`~cors.online.mission` — :class:`Mission`: plan once, then :meth:`~Mission.observe`
  what the robot sees (regions new, changed or cleared; where it is) and plan again from
  there; :meth:`~Mission.state` / :meth:`~Mission.restore` for a mission that outlives
  its process;
* :mod:`~cors.online.reranking` — :class:`IncrementalRanking`: WorthDetour for the side of
  ``len``, then binary insertion by Compare;
* :mod:`~cors.online.position` — a point ``(x, y)`` snapped to the nearest edge.

No web code here: the service (``cors serve``) is a thin layer over it.
"""

from cors.online.mission import Mission, MissionError, Seen, Update
from cors.online.position import Position, locate
from cors.online.reranking import IncrementalRanking, max_calls

__all__ = [
    "IncrementalRanking",
    "Mission",
    "MissionError",
    "Position",
    "Seen",
    "Update",
    "locate",
    "max_calls",
]
