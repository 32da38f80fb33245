"""Many robots at once against ``cors serve`` on loopback, over real HTTP.

    PYTHONPATH=. python benchmarks/serve_load.py [--missions 50] [--updates 5] [--latency 0.2]
        [--grid 100] [--mode scratch] [--kill-after 0.5] [--time-limit 300]

Starts the loopback fake model server of the tests (tests/models/fake_server.py: the
Anthropic wire protocol, answers from a deterministic script, never a model), each answer
held back ``--latency`` seconds; then ``cors serve`` in its own process with the cors
planner on that model; then ``--missions`` concurrent missions, each sending ``--updates``
observations one after another (the robot a few places further along its route, and one
region's text new, so that every update asks the model: WorthDetour, then a binary search
with Compare; ``--mode scratch`` sorts every region again instead). A warm-up mission
first asks the model about the map's own texts, so the
missions' first plans come from the cache and the figures are the updates'.

The map is ``examples/corridor.yaml`` (``--grid 0``) or a ``--grid`` × ``--grid`` grid of
places 1 m apart with 20 regions. ``--kill-after F`` sends ``SIGKILL`` to the server once a
fraction F of the updates is acknowledged, starts it again on the same journal and port, and
lets every client send what was not acknowledged again with the same idempotency key.

Prints the update latency (p50, p99), the server's overhead per update (its latency minus
the model's time: what the mission spent waiting for its judge, which it reports as the
update's ``model_seconds``: the model calls through the client and the SDK, or the cache),
the model time itself, updates per second, errors, lost
updates (acknowledged but not in the mission's history after the run) and updates applied
twice, the journal's count of each key, and the server's peak memory (VmHWM). The run is
bounded: ``--missions`` × ``--updates`` requests and ``--time-limit`` seconds. Figures, not
assertions: timing belongs here, never in a test.
"""

from __future__ import annotations

import argparse
import asyncio
import json
import os
import random
import signal
import socket
import sqlite3
import statistics
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass, field
from pathlib import Path

import httpx

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from tests.models.fake_server import FakeServer, Reply, Seen, anthropic_handler  # noqa: E402

KEY = "sk-load-planted-0123456789SECRET"
TOKEN = "load-token-0123456789abcdef"
INSTRUCTION = "Carry this full tray to the far corner."


def grid_map(side: int, path: Path, seed: int = 0) -> tuple[str, str, list[str]]:
    """A ``side`` × ``side`` grid map with 20 regions, written to ``path``; (start, goal,
    regions)."""
    rng = random.Random(seed)
    places = {f"p{i}": [float(i % side), float(i // side)] for i in range(side * side)}
    edges = [[f"p{i}", f"p{i + 1}"] for i in range(side * side) if i % side != side - 1]
    edges += [[f"p{i}", f"p{i + side}"] for i in range(side * (side - 1))]
    regions = {}
    for r in range(20):
        w, h = rng.uniform(0.03, 0.12) * side, rng.uniform(0.03, 0.12) * side
        x0, y0 = rng.uniform(0, side - 1 - w), rng.uniform(0, side - 1 - h)
        regions[f"r{r}"] = {
            "rect": [x0, y0, x0 + w, y0 + h],
            "text": f"Region r{r}: boxes stacked on the floor.",
        }
    path.write_text(
        json.dumps({"name": f"grid {side}", "places": places, "edges": edges, "regions": regions})
    )
    return "p0", f"p{side * side - 1}", sorted(regions)


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


class Server:
    """``cors serve`` in its own process."""

    def __init__(self, args: list[str], port: int, tmp: Path):
        self.args, self.port, self.tmp = args, port, tmp
        self.url = f"http://127.0.0.1:{port}"
        self.proc: subprocess.Popen[bytes] | None = None
        self.peak_kb = 0

    def start(self) -> None:
        env = {**os.environ, "PYTHONPATH": str(ROOT), "ANTHROPIC_API_KEY": KEY}
        env.pop("ANTHROPIC_BASE_URL", None)
        with (self.tmp / "server.log").open("ab") as log:
            self.proc = subprocess.Popen(
                [
                    sys.executable,
                    "-m",
                    "cors.cli",
                    "serve",
                    *self.args,
                    "--port",
                    str(self.port),
                    "--log-level",
                    "warning",
                ],
                cwd=self.tmp,
                env=env,
                stdout=subprocess.DEVNULL,
                stderr=log,
            )
        deadline = time.monotonic() + 120
        while time.monotonic() < deadline:
            if self.proc.poll() is not None:
                sys.exit(f"cors serve exited {self.proc.returncode}; see {self.tmp / 'server.log'}")
            try:
                if httpx.get(self.url + "/healthz", timeout=2).status_code == 200:
                    return
            except httpx.TransportError:
                time.sleep(0.1)
        sys.exit("cors serve did not answer in 120 s")

    def sample(self) -> None:
        """Keep the peak resident memory (VmHWM) seen so far."""
        if self.proc is None:
            return
        try:
            for line in Path(f"/proc/{self.proc.pid}/status").read_text().splitlines():
                if line.startswith("VmHWM:"):
                    self.peak_kb = max(self.peak_kb, int(line.split()[1]))
        except OSError:
            pass

    def kill(self) -> None:
        assert self.proc is not None
        self.sample()
        self.proc.send_signal(signal.SIGKILL)
        self.proc.wait()

    def stop(self) -> None:
        if self.proc is not None and self.proc.poll() is None:
            self.sample()
            self.proc.send_signal(signal.SIGINT)
            try:
                self.proc.wait(timeout=15)
            except subprocess.TimeoutExpired:
                self.proc.kill()


class ModelProcess:
    """The fake model server in a process of its own (so this process's clients do not slow
    its answers), answering after ``latency`` seconds."""

    def __init__(self, latency: float):
        self.proc = subprocess.Popen(
            [sys.executable, __file__, "--fake-model", str(latency)],
            stdout=subprocess.PIPE,
            stdin=subprocess.PIPE,
            stderr=subprocess.DEVNULL,
            env={**os.environ, "PYTHONPATH": str(ROOT)},
            text=True,
        )
        assert self.proc.stdout is not None
        self.url = self.proc.stdout.readline().strip()
        if not self.url.startswith("http://"):
            sys.exit("the fake model server did not start")

    def stop(self) -> None:
        self.proc.terminate()
        self.proc.wait()


def fake_model(latency: float) -> None:
    """``--fake-model``: serve until stdin closes."""

    def handler(seen: Seen) -> Reply:
        if not isinstance(seen.body, dict) or "messages" not in seen.body:
            return Reply(
                400,
                {
                    "type": "error",
                    "error": {"type": "invalid_request_error", "message": "no messages"},
                },
            )
        return Reply(**{**vars(anthropic_handler(seen)), "delay": latency})

    server = FakeServer()
    server.handler = handler
    server.start()
    print(server.url, flush=True)
    sys.stdin.read()
    server.stop()


@dataclass
class Tally:
    latencies: list[float] = field(default_factory=list)
    overheads: list[float] = field(default_factory=list)
    inside: list[float] = field(default_factory=list)
    calls: list[int] = field(default_factory=list)
    questions: list[int] = field(default_factory=list)
    errors: dict[str, int] = field(default_factory=dict)
    acked: dict[str, list[int]] = field(default_factory=dict)
    replayed: int = 0
    resent: int = 0

    def error(self, what: str) -> None:
        self.errors[what] = self.errors.get(what, 0) + 1


async def send(
    http: httpx.AsyncClient,
    url: str,
    body: dict,
    tally: Tally,
    deadline: float,
    down: asyncio.Event,
) -> httpx.Response | None:
    """POST ``body``; while the server is down (killed on purpose), wait and send it again
    with the same key. None when the time is up."""
    while time.monotonic() < deadline:
        if down.is_set():
            await asyncio.sleep(0.05)
            continue
        try:
            return await http.post(url, json=body)
        except httpx.TransportError:
            if not down.is_set():
                await asyncio.sleep(0.05)
                if not down.is_set():
                    tally.error("transport")
                    return None
            tally.resent += 1
    return None


async def robot(
    i: int,
    http: httpx.AsyncClient,
    server: Server,
    plan: dict,
    regions: list[str],
    args,
    tally: Tally,
    deadline: float,
    down: asyncio.Event,
    progress: asyncio.Queue,
) -> None:
    """One mission: made, then ``args.updates`` observations, each timed."""
    made = await send(http, server.url + "/v1/missions", plan, tally, deadline, down)
    if made is None or made.status_code != 201:
        tally.error(f"create {None if made is None else made.status_code}")
        return
    mid, route = made.json()["id"], made.json()["update"]["route"]
    tally.acked[mid] = []
    for k in range(args.updates):
        region = regions[(i + k) % len(regions)]
        at = route[min(args.step, len(route) - 1)] if route else None
        body = {
            "key": f"m{i}-u{k}",
            "at": at,
            "regions": {
                region: {"text": f"Mission {i}, update {k}: a new pallet blocks part of {region}."}
            },
        }
        t0 = time.perf_counter()
        r = await send(
            http, f"{server.url}/v1/missions/{mid}/observations", body, tally, deadline, down
        )
        seconds = time.perf_counter() - t0
        if r is None or r.status_code != 200:
            tally.error(f"update {None if r is None else r.status_code}")
            return
        answer = r.json()
        update = answer["update"]
        tally.replayed += bool(answer["replayed"])
        tally.acked[mid].append(update["seq"])
        tally.latencies.append(seconds)
        tally.calls.append(update["calls"])
        tally.questions.append(len(update["judgments"]))
        tally.overheads.append(seconds - update["model_seconds"])
        tally.inside.append(update["seconds"] - update["model_seconds"])
        route = update["route"] or route
        await progress.put(1)


async def killer(
    server: Server, total: int, args, down: asyncio.Event, progress: asyncio.Queue, report: dict
) -> None:
    """SIGKILL the server once ``args.kill_after`` of the updates are acknowledged, then
    start it again."""
    done = 0
    while done < args.kill_after * total:
        await progress.get()
        done += 1
        server.sample()
    if args.kill_after <= 0:
        return
    down.set()
    server.kill()
    report["killed_after"] = done
    t0 = time.perf_counter()
    await asyncio.to_thread(server.start)
    report["restart_s"] = time.perf_counter() - t0
    down.clear()


async def load(server: Server, plan: dict, regions: list[str], args) -> tuple[Tally, float, dict]:
    tally, report = Tally(), {}
    limits = httpx.Limits(
        max_connections=args.missions + 4, max_keepalive_connections=args.missions + 4
    )
    headers = {"authorization": f"Bearer {TOKEN}"}
    async with httpx.AsyncClient(limits=limits, headers=headers, timeout=args.time_limit) as http:
        warm = await http.post(
            server.url + "/v1/missions", json=plan
        )  # the map's texts into the cache
        if warm.status_code != 201:
            sys.exit(f"the warm-up mission failed: {warm.status_code} {warm.text[:300]}")
        await http.delete(server.url + warm.json()["links"]["self"])
        down, progress = asyncio.Event(), asyncio.Queue()
        deadline = time.monotonic() + args.time_limit
        t0 = time.perf_counter()
        kill = asyncio.create_task(
            killer(server, args.missions * args.updates, args, down, progress, report)
        )
        robots = [
            robot(i, http, server, plan, regions, args, tally, deadline, down, progress)
            for i in range(args.missions)
        ]
        try:
            await asyncio.wait_for(asyncio.gather(*robots), max(1.0, deadline - time.monotonic()))
        except TimeoutError:
            tally.error("time limit")
        wall = time.perf_counter() - t0
        kill.cancel()
        server.sample()
        report["model"] = await model_metrics(http, server)
        report["lost"], report["twice"] = await check(http, server, tally)
    return tally, wall, report


async def check(http: httpx.AsyncClient, server: Server, tally: Tally) -> tuple[int, int]:
    """(lost, applied twice): acknowledged updates missing from, or repeated in, each
    mission's history."""
    lost = twice = 0
    for mid, seqs in tally.acked.items():
        r = await http.get(f"{server.url}/v1/missions/{mid}")
        history = [h["seq"] for h in r.json()["history"]] if r.status_code == 200 else []
        lost += sum(1 for s in seqs if s not in history)
        twice += len(history) - len(set(history)) + max(0, len(history) - 1 - len(seqs))
    return lost, twice


async def model_metrics(http: httpx.AsyncClient, server: Server) -> str:
    """The judge's calls and cache hits as the server's /metrics counts them (since its
    last start)."""
    text = (await http.get(server.url + "/metrics")).text
    found = {}
    for line in text.splitlines():
        for name in (
            "cors_model_calls_total",
            "cors_model_cache_hits_total",
            "cors_model_failures_total",
        ):
            if line.startswith(name + "{") and 'role="judge"' in line:
                found[name[len("cors_model_") : -len("_total")]] = int(
                    float(line.rsplit(" ", 1)[1])
                )
    return ", ".join(f"{k} {v}" for k, v in found.items())


def journal_counts(path: Path) -> dict[int, int]:
    """How many keys the journal holds once, twice, …"""
    with sqlite3.connect(path) as db:
        rows = db.execute("SELECT COUNT(*) FROM observations GROUP BY mission, key").fetchall()
    out: dict[int, int] = {}
    for (n,) in rows:
        out[n] = out.get(n, 0) + 1
    return out


def pct(values: list[float], q: float) -> float:
    return (
        statistics.quantiles(values, n=100, method="inclusive")[q - 1]
        if len(values) > 1
        else values[0]
    )


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--missions", type=int, default=50, help="missions at once")
    parser.add_argument("--updates", type=int, default=5, help="observations per mission")
    parser.add_argument(
        "--latency", type=float, default=0.2, help="seconds the fake model takes per answer"
    )
    parser.add_argument(
        "--grid", type=int, default=0, help="a SIDE x SIDE grid map (0: examples/corridor.yaml)"
    )
    parser.add_argument(
        "--mode",
        choices=("incremental", "scratch"),
        default="incremental",
        help="the missions' ranking: updated region by region, or sorted again at each change",
    )
    parser.add_argument(
        "--step", type=int, default=3, help="places the robot moves along its route per update"
    )
    parser.add_argument(
        "--max-connections", type=int, default=64, help="the server's model requests in flight"
    )
    parser.add_argument(
        "--kill-after",
        type=float,
        default=0.0,
        help="SIGKILL the server when this fraction of updates is acknowledged, then restart it",
    )
    parser.add_argument(
        "--time-limit", type=float, default=300.0, help="seconds for the whole load"
    )
    parser.add_argument("--fake-model", type=float, default=None, help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.fake_model is not None:
        fake_model(args.fake_model)
        return

    model = ModelProcess(args.latency)
    with tempfile.TemporaryDirectory(prefix="cors-load-") as tmp_name:
        tmp = Path(tmp_name)
        if args.grid:
            start, goal, regions = grid_map(args.grid, tmp / "grid.json")
            map_file, map_id = tmp / "grid.json", "grid"
        else:
            start, goal, regions, map_file, map_id = (
                "entrance",
                "backroom",
                ["sticker", "wet"],
                ROOT / "examples" / "corridor.yaml",
                "corridor",
            )
        (tmp / "tokens.txt").write_text(f"load:{TOKEN}\n")
        journal = tmp / "journal.sqlite"
        serve_args = [
            "--map",
            f"{map_id}={map_file}",
            "--token-file",
            str(tmp / "tokens.txt"),
            "--journal",
            str(journal),
            "--cache",
            str(tmp / "models.sqlite"),
            "--model",
            "anthropic:claude-haiku-4-5",
            "--base-url",
            model.url,
            "--max-connections",
            str(args.max_connections),
            "--max-missions",
            str(args.missions + 1),
            "--retry-delay",
            "0.05",
        ]
        server = Server(serve_args, free_port(), tmp)
        server.start()
        plan = {
            "map": map_id,
            "start": start,
            "goal": goal,
            "planner": "cors",
            "instruction": INSTRUCTION,
            "mode": args.mode,
        }
        try:
            tally, wall, report = asyncio.run(load(server, plan, regions, args))
        finally:
            server.stop()
            model.stop()
        counts = journal_counts(journal)
        print_figures(args, map_id, tally, wall, report, counts, server.peak_kb)


def print_figures(
    args, map_id: str, tally: Tally, wall: float, report: dict, counts: dict[int, int], peak_kb: int
) -> None:
    n = len(tally.latencies)
    print(
        f"cors serve under load: {args.missions} {args.mode} missions x {args.updates} updates on "
        f"map {map_id}, "
        f"model latency {args.latency * 1000:.0f} ms (loopback fake), {os.cpu_count()} cores"
    )
    if n:
        ms = [1000 * s for s in tally.latencies]
        over = [1000 * s for s in tally.overheads]
        print(f"  updates acknowledged  {n} in {wall:.1f} s: {n / wall:.1f} updates/s")
        print(f"  update latency        p50 {pct(ms, 50):.0f} ms  p99 {pct(ms, 99):.0f} ms")
        print(
            f"  server overhead       p50 {pct(over, 50):.1f} ms  p99 {pct(over, 99):.1f} ms "
            "(latency minus the model's time)"
        )
        inside = [1000 * s for s in tally.inside]
        print(
            f"    of which in the mission p50 {pct(inside, 50):.1f} ms  p99 {pct(inside, 99):.1f} "
            "ms (re-ranking and re-planning; the rest is HTTP, checks and the journal)"
        )
        model = [1000 * (a - b) for a, b in zip(tally.latencies, tally.overheads, strict=True)]
        print(
            f"  model time            p50 {pct(model, 50):.0f} ms  p99 {pct(model, 99):.0f} ms "
            f"(the calls x {1000 * args.latency:.0f} ms of the fake model, and each call's own "
            "work in the client and the SDK)"
        )
        print(
            f"  model calls / update  mean {statistics.mean(tally.calls):.2f}  max "
            f"{max(tally.calls)}  "
            f"(questions asked: mean {statistics.mean(tally.questions):.2f}  max "
            f"{max(tally.questions)}; "
            "the rest answered from the cache)"
        )
    print(f"  model (from /metrics) {report.get('model', '?')}")
    print(f"  errors                {sum(tally.errors.values())} {tally.errors or ''}".rstrip())
    print(f"  lost updates          {report.get('lost')}   applied twice {report.get('twice')}")
    print("  journal keys          " + ", ".join(f"{k} x{n}" for n, k in sorted(counts.items())))
    if "killed_after" in report:
        print(
            f"  kill -9               after {report['killed_after']} updates; restart "
            f"{report['restart_s']:.1f} s; "
            f"{tally.resent} requests sent again, {tally.replayed} answered from the journal"
        )
    print(f"  server peak memory    {peak_kb / 1024:.0f} MiB (VmHWM)")


if __name__ == "__main__":
    main()
