"""The ``cors`` command line: thin wrappers over the library, one module per group of commands.

* :mod:`~cors.cli.root` — the ``cors`` app, its sub-apps, and :func:`main`;
* :mod:`~cors.cli.maps` — ``cors plan``, ``cors check``, ``cors export``;
* :mod:`~cors.cli.bench` — ``cors bench build``, ``info``, ``plot``;
* :mod:`~cors.cli.bench_run` — ``cors bench run``, ``report``, ``view``, ``figure``,
  ``batch-import``;
* :mod:`~cors.cli.render` — ``cors render`` (the 2.5D simulator);
* :mod:`~cors.cli.options` — options several commands share.

Exit codes: 0 success; 1 no route; 2 bad input; 3 a run with failed problems.
"""

from cors.cli.root import app, main

__all__ = ["app", "main"]
