"""``python -m cors.cli``: the ``cors`` command."""

from cors.cli.root import main

main()
