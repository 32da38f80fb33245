"""Observation image files: where a map's image paths may lead, and which files are images.

A region's ``images`` are paths relative to the map's folder (or an images root given
explicitly). They must stay inside that folder once resolved (``..`` and symbolic links
cannot lead out of it) and must be PNG or JPEG files by their bytes, so that no other
file is ever read for a model request (docs/map-format.md, "Images").
"""

from __future__ import annotations

from pathlib import Path

from cors.errors import clip, clip_text

MEDIA_TYPES = {b"\x89PNG\r\n\x1a\n": "image/png", b"\xff\xd8\xff": "image/jpeg"}
"""The file signature (first bytes) of each accepted image format, and its media type."""


def media_type(data: bytes) -> str | None:
    """``image/png`` or ``image/jpeg`` by the first bytes of ``data``, or None for anything else."""
    for magic, kind in MEDIA_TYPES.items():
        if data.startswith(magic):
            return kind
    return None


def resolve_image(
    name: object, root: str | Path, base: str | Path | None = None
) -> tuple[Path | None, str | None]:
    """The path of image ``name`` (relative to ``base``, default ``root``; or absolute), or
    None with the reason.

    The path is resolved (``..``, symbolic links) and must lie inside ``root``; the file
    must exist and start with a PNG or JPEG signature. Only its first bytes are read.
    """
    if not isinstance(name, str) or not name or not name.isprintable():
        return None, f"image path {clip(name, 80)} must be non-empty printable text"
    root = Path(root).resolve()
    given = Path(name)
    path = given if given.is_absolute() else Path(base if base is not None else root) / given
    try:
        real = path.resolve()
    except (OSError, RuntimeError) as exc:  # a symlink loop
        return None, f"image {clip(name, 80)} cannot be resolved ({exc.__class__.__name__})"
    if not real.is_relative_to(root):
        return (
            None,
            f"image {clip(name, 80)} leads outside the images folder {clip_text(str(root), 120)}",
        )
    if not real.is_file():
        return None, f"no image file {clip(name, 80)} (looked for {clip_text(str(path), 160)})"
    try:
        with real.open("rb") as f:
            head = f.read(8)
    except OSError as exc:
        return (
            None,
            f"image {clip(name, 80)} cannot be read ({exc.strerror or exc.__class__.__name__})",
        )
    if media_type(head) is None:
        return None, f"image {clip(name, 80)} is not a PNG or JPEG file (by its first bytes)"
    return path, None


def read_image(name: object, root: str | Path) -> bytes:
    """The bytes of image ``name`` under ``root`` (see :func:`resolve_image`); ``ValueError``
    with the reason if it leads outside ``root`` or is not a PNG or JPEG file."""
    path, problem = resolve_image(name, root)
    if path is None:
        raise ValueError(problem)
    data = path.resolve().read_bytes()
    if media_type(data) is None:  # changed since it was checked
        raise ValueError(f"image {clip(name, 80)} is not a PNG or JPEG file (by its first bytes)")
    return data
