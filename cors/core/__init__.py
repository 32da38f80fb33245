"""The planner core's algorithms: exact costs (:mod:`~cors.core.cost`), the commonsense
ranking (:mod:`~cors.core.ranking`), lexicographic search (:mod:`~cors.core.search`) and
the commonsense sort (:mod:`~cors.core.sort`).

No I/O, and nothing from the model layer, the simulator or the benchmark: usable on your
own map with your own judge.
"""
