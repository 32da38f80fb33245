"""The maps a service plans on: those of ``--map`` (shared by every token) and those put
with ``PUT /v1/maps/{id}`` (their token's own), each loaded once and shared by its missions.

A map's ``source`` is its id, never its file's path, so that no message about it names a
path. A map put over HTTP is kept as its data in the journal; it cannot carry region images
(a map's images are files beside it, which a client may not name): a robot sends what it sees
with an observation. A map id is put once: the same document again is a no-op, another one
is a conflict (start a mission on a new id instead).
"""

from __future__ import annotations

import hashlib
import json
import re
import tempfile
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from cors.errors import CorsError, MapError, clip
from cors.maps.files import load_map, map_from_data
from cors.maps.nav2 import is_geojson, map_from_geojson, map_to_geojson
from cors.maps.topological import TopologicalMap

MAP_ID = re.compile(r"^[A-Za-z0-9._-]{1,64}$")
SERVER = ""
"""The owner of the maps given with ``--map``: every token sees them."""


@dataclass
class ServedMap:
    """One map: its id, owner (a token digest, or :data:`SERVER`), the digest of what it was
    built from (missions remember it, so that a changed file is never taken for the one a
    mission was planned on), whether it came as a Nav2 route graph, and the map."""

    id: str
    owner: str
    digest: str
    nav2: bool
    map: TopologicalMap

    def summary(self) -> dict[str, Any]:
        return {
            "id": self.id,
            "shared": self.owner == SERVER,
            "format": "nav2" if self.nav2 else "cors",
            "places": len(self.map.places),
            "edges": self.map.number_of_edges(),
            "regions": self.map.region_ids,
        }

    def geojson(self) -> dict[str, Any]:
        """The map as a Nav2 route graph, without image paths (the live page draws it)."""
        data = map_to_geojson(self.map)
        for f in data["features"]:
            (f.get("properties") or {}).pop("images", None)
        return data


def map_spec(text: str) -> tuple[str, Path]:
    """``--map [ID=]FILE`` as ``(id, path)``; the id defaults to the file's stem."""
    ident, sep, path = text.partition("=")
    if not sep or not MAP_ID.match(ident):
        ident, path = "", text
    p = Path(path)
    ident = ident or p.stem
    if not MAP_ID.match(ident):
        raise CorsError(
            f"--map {clip(text, 80)}: the map id {clip(ident, 80)} must be letters, digits, '.', "
            "'_' "
            "or '-' (give it as ID=FILE)"
        )
    return ident, p


def load_file(ident: str, path: Path) -> ServedMap:
    """A ``--map`` file, loaded once; its source is its id."""
    raw = path.read_bytes()
    tmap = load_map(path)
    tmap.source = f"map {ident}"
    try:
        nav2 = is_geojson(json.loads(raw))
    except ValueError:
        nav2 = False
    return ServedMap(ident, SERVER, hashlib.sha256(raw).hexdigest(), nav2, tmap)


def data_digest(data: Any) -> str:
    return hashlib.sha256(
        json.dumps(data, sort_keys=True, separators=(",", ":")).encode()
    ).hexdigest()


def images_named(data: Any) -> list[str]:
    """The regions of map data that name image files (refused over HTTP)."""
    found = []
    if is_geojson(data):
        for i, f in enumerate(data.get("features") or []):
            props = f.get("properties") if isinstance(f, Mapping) else None
            if isinstance(props, Mapping) and props.get("images"):
                found.append(str(props.get("region", f"feature {i}")))
    elif isinstance(data, Mapping) and isinstance(data.get("regions"), Mapping):
        found = [
            str(r)
            for r, spec in data["regions"].items()
            if isinstance(spec, Mapping) and spec.get("images")
        ]
    return found


_NO_IMAGES = tempfile.mkdtemp(prefix="cors-serve-no-images-")
"""An empty folder given as the images root of maps put over HTTP: nothing resolves inside it."""


def from_data(ident: str, owner: str, data: Any) -> ServedMap:
    """A map put over HTTP; :class:`MapError` naming what is wrong with it."""
    named = images_named(data)
    if named:
        raise MapError(
            f"region {clip(named[0], 80)} names image files; a map put over HTTP carries no "
            "images (send them with an observation)",
            f"map {ident}",
        )
    source = f"map {ident}"
    if is_geojson(data):
        tmap = map_from_geojson(data, source=source, base_dir=_NO_IMAGES, images_root=_NO_IMAGES)
        nav2 = True
    else:
        tmap = map_from_data(data, source=source, base_dir=_NO_IMAGES, images_root=_NO_IMAGES)
        nav2 = False
    return ServedMap(ident, owner, data_digest(data), nav2, tmap)


class MapStore:
    """Every map by owner and id; a token sees the server's maps and its own."""

    def __init__(self) -> None:
        self._maps: dict[tuple[str, str], ServedMap] = {}

    def add(self, served: ServedMap) -> None:
        self._maps[served.owner, served.id] = served

    def get(self, owner: str, ident: str) -> ServedMap | None:
        """The map ``ident`` as ``owner`` sees it: its own first, else the server's."""
        return self._maps.get((owner, ident)) or self._maps.get((SERVER, ident))

    def exact(self, owner: str, ident: str) -> ServedMap | None:
        return self._maps.get((owner, ident))

    def visible(self, owner: str) -> list[ServedMap]:
        own = [m for (o, _), m in self._maps.items() if o == owner]
        shared = [
            m for (o, i), m in self._maps.items() if o == SERVER and (owner, i) not in self._maps
        ]
        return sorted(shared + own, key=lambda m: m.id)

    def count(self, owner: str) -> int:
        return sum(1 for o, _ in self._maps if o == owner)


__all__ = [
    "MAP_ID",
    "SERVER",
    "MapStore",
    "ServedMap",
    "data_digest",
    "from_data",
    "images_named",
    "load_file",
    "map_spec",
]
