"""Missions expire when idle: past ``idle_seconds`` with no request a mission is gone for
its token (404) and the sweep deletes it from the journal; a mission in use does not expire,
and the idle clock survives a restart. The clock is the test's, so no test waits."""

from __future__ import annotations

import asyncio

import pytest

from tests.serve.conftest import CORRIDOR, corridor_mission

pytest.importorskip("fastapi", reason="the service's tests need the serve extra")


class Clock:
    def __init__(self) -> None:
        self.now = 1000.0

    def __call__(self) -> float:
        return self.now


def missions_on(journal, clock):
    from cors.serve.backends import Backends
    from cors.serve.journal import Journal
    from cors.serve.limits import Limits
    from cors.serve.maps import MapStore, load_file
    from cors.serve.missions import Missions

    maps = MapStore()
    maps.add(load_file("corridor", CORRIDOR))
    return Missions(maps, Backends(), Journal(journal), Limits(idle_seconds=60), clock=clock)


def test_an_idle_mission_expires_and_one_in_use_does_not(tmp_path):
    from cors.serve.problems import Problem

    clock = Clock()

    async def run() -> None:
        missions = missions_on(tmp_path / "journal.sqlite", clock)
        idle = (await missions.create("owner", corridor_mission()))["id"]
        busy = (await missions.create("owner", corridor_mission()))["id"]
        clock.now += 50
        await missions.observe("owner", busy, {"key": "k1", "at": "front_left"})
        clock.now += 20  # idle 70 s, busy 20 s
        with pytest.raises(Problem) as gone:
            await missions.get("owner", idle)
        assert gone.value.status == 404
        assert [m.id for m in missions.owned("owner")] == [busy]
        assert await missions.expire() == 1
        assert [row.id for row in missions.journal.missions()] == [busy]
        missions.journal.close()

        # a restart: the busy mission's idle clock goes on from when it was last used
        again = missions_on(tmp_path / "journal.sqlite", clock)
        assert await again.resume_all() == (1, 0)
        clock.now += 45  # 65 s since its last observation
        assert await again.expire() == 1 and len(again) == 0
        again.journal.close()

    asyncio.run(run())
