"""Maps: the topological map, its geometry, and the files it is read from and written to.

* :mod:`~cors.maps.topological` — :class:`TopologicalMap` (places, edges, regions, ``e_r``);
* :mod:`~cors.maps.geometry` — polygons and lengths inside them;
* :mod:`~cors.maps.files` — the YAML/JSON map format (:func:`load_map`, :func:`map_to_data`);
* :mod:`~cors.maps.nav2` — Nav2 Route Server GeoJSON route graphs in and out;
* :mod:`~cors.maps.datafile` — bounded reading of YAML/JSON data files;
* :mod:`~cors.maps.images` — observation images kept inside their map's folder.
"""

from cors.maps.files import load_map, load_regions, map_from_data, map_to_data
from cors.maps.topological import Place, Region, TopologicalMap

__all__ = [
    "Place",
    "Region",
    "TopologicalMap",
    "load_map",
    "load_regions",
    "map_from_data",
    "map_to_data",
]
