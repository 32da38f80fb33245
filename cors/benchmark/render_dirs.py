"""Where rendered images are: a ``cors render`` directory (its ``index.json``), or a folder
holding several of them, one per environment say (``renders/supermarket``,
``renders/hospital``, …), as ``--images`` takes for ``bench run``, ``view`` and
``figure case``."""

from __future__ import annotations

from pathlib import Path

INDEX = "index.json"


def render_dirs(folder: str | Path) -> list[Path]:
    """The render directories of ``folder``: itself if it holds an ``index.json``, then each
    folder inside it that does, by name; empty when there is none."""
    folder = Path(folder)
    found = [folder] if (folder / INDEX).is_file() else []
    try:
        inside = sorted(d for d in folder.iterdir() if d.is_dir() and (d / INDEX).is_file())
    except OSError:  # not a folder, or unreadable: only what was found above
        inside = []
    return found + inside
