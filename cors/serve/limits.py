"""The bounds of ``cors serve``: how big a body, a text, an image or a polygon may be, how many
missions a token may hold and how long an idle one lives.

Every bound has a default here and a ``cors serve`` flag of the same name; the request
schemas (:mod:`cors.serve.schemas`) are built from them, so ``/openapi.json`` states the
bounds in force.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, fields

MiB = 1024 * 1024


@dataclass(frozen=True)
class Limits:
    """The bounds in force (see docs/service.md, "Limits")."""

    max_body_bytes: int = 8 * MiB
    """A request body larger than this is refused with 413 before it is parsed."""
    max_regions: int = 64
    """Regions in one observation (seen and cleared), or texts in a mission request."""
    max_text: int = 4000
    """Characters of a region's text or of an instruction."""
    max_images: int = 4
    """Images of one region in one observation."""
    max_image_bytes: int = 2 * MiB
    """Bytes of one image (PNG or JPEG by its signature), before base64."""
    max_polygon_points: int = 256
    """Corners of a region's polygon."""
    max_missions: int = 16
    """Missions one token holds at once (429 beyond)."""
    max_maps: int = 16
    """Maps one token has put (429 beyond)."""
    idle_seconds: float = 3600.0
    """A mission with no request for this long is deleted."""
    max_subscribers: int = 8
    """Event streams open on one mission at once (429 beyond)."""

    def __post_init__(self) -> None:
        for f in fields(self):
            value = getattr(self, f.name)
            if not (isinstance(value, (int, float)) and math.isfinite(value) and value > 0):
                raise ValueError(f"limit {f.name} must be a positive number, got {value!r}")

    @property
    def max_image_base64(self) -> int:
        """Characters of one image in base64 (what the request carries)."""
        return 4 * math.ceil(self.max_image_bytes / 3)


__all__ = ["Limits", "MiB"]
