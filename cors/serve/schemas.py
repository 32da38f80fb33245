"""The request and response bodies of ``cors serve`` as pydantic models, built from the
:class:`~cors.serve.limits.Limits` in force so that the OpenAPI document states them.

What a schema can say — lengths, counts, ranges, names of planners, the idempotency key's
alphabet — it says here, and pydantic refuses the rest (422, problem+json). What it cannot
say (an image's signature, a polygon that crosses itself, a place not on the map) the
handlers check.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Annotated, Any, Literal

from pydantic import BaseModel, ConfigDict, Field, StringConstraints

from cors.maps.topological import MAX_COORD
from cors.serve.limits import Limits

Coordinate = Annotated[float, Field(ge=-MAX_COORD, le=MAX_COORD, allow_inf_nan=False)]
Point = Annotated[
    list[Coordinate], Field(min_length=2, max_length=2, description="[x, y] in metres")
]
Name = Annotated[str, StringConstraints(min_length=1, max_length=200)]
Key = Annotated[str, StringConstraints(pattern=r"^[A-Za-z0-9._:~-]{1,128}$")]


class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid")


@dataclass(frozen=True)
class Schemas:
    """The models of one app (see :func:`build`)."""

    PlanRequest: type[BaseModel]
    SeenRegion: type[BaseModel]
    Observation: type[BaseModel]
    MapDocument: type[BaseModel]


def build(limits: Limits, planners: list[str]) -> Schemas:
    """The request models for ``limits``, with ``planners`` the names a request may give."""
    Text = Annotated[str, StringConstraints(min_length=1, max_length=limits.max_text)]
    Instruction = Annotated[str, StringConstraints(max_length=limits.max_text)]
    Image = Annotated[
        str,
        StringConstraints(min_length=4, max_length=limits.max_image_base64),
        Field(description="a PNG or JPEG image, base64"),
    ]
    Polygon = Annotated[list[Point], Field(min_length=3, max_length=limits.max_polygon_points)]
    PlannerName = Literal[tuple(planners)]  # type: ignore[valid-type]  # built from the registry at run time
    RankingGroups = Annotated[
        list[Annotated[list[Name], Field(min_length=1, max_length=limits.max_regions + 1)]],
        Field(min_length=1, max_length=limits.max_regions + 1),
    ]
    RankingText = Annotated[str, StringConstraints(min_length=1, max_length=limits.max_text)]

    class PlanRequest(_Strict):
        """A route to plan (``POST /v1/plan``) or a mission to start (``POST /v1/missions``)."""

        map: Name = Field(description="the id of a map (--map or PUT /v1/maps/{id})")
        start: Name = Field(description="the start place id")
        goal: Name = Field(description="the goal place id")
        instruction: Instruction = ""
        planner: PlannerName = Field(  # type: ignore[valid-type]  # a Literal of the registry's names
            "cors",
            description="cors (the incremental ranking with the model), reference (CoRS "
            "answering from `ranking`: an upper bound), or any planner of `cors plan`",
        )
        mode: Literal["incremental", "scratch"] = Field(
            "incremental",
            description="cors and reference: update the ranking region by region, "
            "or sort every region again at each change",
        )
        ranking: RankingText | RankingGroups | None = Field(
            None,
            description=(
                "reference and oracle: the ranking, 'wet > len > sticker' or [['wet'], ['len']]"
            ),
        )
        seed: Annotated[int, Field(ge=0, le=2**31 - 1)] = 0
        texts: Annotated[dict[Name, Text], Field(max_length=limits.max_regions)] = Field(
            default_factory=dict,
            description="region id → text, where the map's are missing or stale",
        )

    class SeenRegion(_Strict):
        """What the robot sees of one region: its text or images, and a polygon for a new one."""

        text: Text | None = None
        images: Annotated[list[Image], Field(max_length=limits.max_images)] = Field(
            default_factory=list
        )
        polygon: Polygon | None = None

    class Observation(_Strict):
        """What the robot sees now (``POST /v1/missions/{id}/observations``)."""

        key: Key = Field(
            description="idempotency key: an observation sent again with it is applied once"
        )
        at: Name | Point | None = Field(
            None, description="where the robot is: a place id or [x, y]"
        )
        regions: Annotated[dict[Name, SeenRegion], Field(max_length=limits.max_regions)] = Field(
            default_factory=dict
        )
        cleared: Annotated[list[Name], Field(max_length=limits.max_regions)] = Field(
            default_factory=list
        )

    class MapDocument(BaseModel):
        """A map: a CoRS map (``places``, ``edges``, ``regions``) or a Nav2 route graph (a
        GeoJSON FeatureCollection). Region images are not taken here: send them with an
        observation."""

        model_config = ConfigDict(extra="allow", json_schema_extra={"additionalProperties": True})

    return Schemas(PlanRequest, SeenRegion, Observation, MapDocument)


def dump(model: BaseModel) -> dict[str, Any]:
    """A request as plain JSON data (for the journal and the idempotency digest)."""
    return model.model_dump(mode="json")


__all__ = ["Schemas", "build", "dump"]
