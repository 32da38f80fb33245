"""A whole environment through ``cors bench run`` against a faulty loopback provider.

    PYTHONPATH=. python benchmarks/fault_soak.py [--env restaurant] [--rate 0.3] [--truncate-every 7]

The loopback server of the tests (tests/models/fake_server.py) speaks the Anthropic Messages
wire protocol to the official SDK and answers from a test's deterministic script — never a
model. It answers a fraction ``--rate`` of requests with 429/529/500 (and ``retry-after-ms``),
cuts every ``--truncate-every``-th answer off at max_tokens and makes every
``--non-json-every``-th answer prose. The soak runs the same ``cors bench run`` command
(a separate process each time) until it exits 0 and prints, per invocation, the fraction of
the environment's records completed, the requests it sent and the faults it met; then the
cache entries that are not a usable answer (the target is 0), a rerun into a new directory
(the target: 0 requests), and two runs started 0.3 s apart on one ``--out`` (the target:
the second stops at once, 0 duplicate records). Figures, not assertions.
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from tests.models.fake_server import FakeServer, Faults, anthropic_handler, request_schema

KEY = "sk-soak-planted-0123456789SECRET"


def command(args, server, cache: Path, out: Path) -> list[str]:
    return [
        sys.executable,
        "-m",
        "cors.cli",
        "bench",
        "run",
        "--planners",
        args.planners,
        "--envs",
        args.env,
        "-q",
        "--model",
        "anthropic:claude-haiku-4-5",
        "--base-url",
        server.url,
        "--cache",
        str(cache),
        "--out",
        str(out),
        "--retry-delay",
        str(args.retry_delay),
        "--retry-pause",
        str(args.retry_pause),
        "--jobs",
        str(args.jobs),
    ]


def run(cmd: list[str]) -> subprocess.CompletedProcess:
    env = {**os.environ, "ANTHROPIC_API_KEY": KEY, "PYTHONPATH": str(ROOT)}
    return subprocess.run(cmd, env=env, capture_output=True, text=True, cwd=ROOT, check=False)


def records(out: Path) -> list[dict]:
    path = out / "results.jsonl"
    return [json.loads(x) for x in path.read_text().splitlines()] if path.exists() else []


def unusable(cache: Path, schemas: list[dict]) -> tuple[int, int]:
    """(unusable entries, all entries) of the cache: not JSON, cut off, or in none of the schemas."""
    import sqlite3

    import jsonschema

    validators = [
        jsonschema.Draft202012Validator(s)
        for s in {json.dumps(s, sort_keys=True): s for s in schemas}.values()
    ]
    db = sqlite3.connect(cache)
    rows = [json.loads(r[0]) for r in db.execute("SELECT response FROM responses")]
    db.close()
    bad = 0
    for entry in rows:
        try:
            value = json.loads(entry["text"])
        except ValueError:
            bad += 1
            continue
        bad += entry["stop_reason"] != "end" or not any(v.is_valid(value) for v in validators)
    return bad, len(rows)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--env", default="restaurant")
    parser.add_argument("--planners", default="cors,absolute,direct,candidates")
    parser.add_argument(
        "--rate", type=float, default=0.3, help="fraction of requests answered 429/529/500"
    )
    parser.add_argument("--truncate-every", type=int, default=7)
    parser.add_argument("--non-json-every", type=int, default=0)
    parser.add_argument("--retry-after-ms", type=int, default=1)
    parser.add_argument(
        "--retry-delay",
        type=float,
        default=0.05,
        help="backoff base seconds (cors bench run --retry-delay)",
    )
    parser.add_argument(
        "--retry-pause", type=float, default=1.0, help="cors bench run --retry-pause"
    )
    parser.add_argument("--jobs", type=int, default=8)
    parser.add_argument("--max-invocations", type=int, default=5)
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args()

    from cors.benchmark import load_problem_set

    ps = load_problem_set()
    per_planner = sum(p.env == args.env for p in ps.problems)
    total = per_planner * len(args.planners.split(","))
    server = FakeServer().start()
    server.handler = anthropic_handler
    server.faults = Faults(
        rate=args.rate,
        retry_after_ms=args.retry_after_ms,
        truncate_every=args.truncate_every,
        non_json_every=args.non_json_every,
        seed=args.seed,
    )
    tmp = Path(tempfile.mkdtemp(prefix="cors-fault-soak-"))
    cache, out = tmp / "cache.sqlite", tmp / "run"
    print(
        f"fault soak: {args.env}, {args.planners} ({total} records), {args.rate:.0%} of requests 429/529/500, "
        f"every {args.truncate_every}th answer truncated"
        + (f", every {args.non_json_every}th not JSON" if args.non_json_every else "")
    )
    for i in range(1, args.max_invocations + 1):
        before, injected = len(server.requests), dict(server.faults.injected)
        t0 = time.perf_counter()
        result = run(command(args, server, cache, out))
        seconds = time.perf_counter() - t0
        current = {(r["planner"], r["id"]): r for r in records(out)}
        done = sum(r["status"] != "error" for r in current.values())
        met = {k: server.faults.injected[k] - injected[k] for k in injected}
        print(
            f"  invocation {i}: exit {result.returncode}, completed {done}/{total} = {done / total:.2%} "
            f"in {seconds:.0f} s; {len(server.requests) - before} requests sent, faults met: "
            f"{met['status']} statuses, {met['truncated']} truncated, {met['non_json']} not JSON"
        )
        if result.returncode not in (0, 3):
            print("    " + (result.stderr.strip().splitlines() or ["(no message)"])[-1])
            break
        if result.returncode == 0:
            break
    schemas = [
        request_schema(s.body)
        for s in server.requests
        if isinstance(s.body, dict) and s.body.get("messages")
    ]
    bad, entries = unusable(cache, schemas)
    print(f"  cache: {bad} unusable entries of {entries}")
    lines = records(out)
    keys = [(r["planner"], r["id"]) for r in lines if r["status"] != "error"]
    print(f"  results.jsonl: {len(lines)} lines, {len(keys) - len(set(keys))} duplicate results")
    secret = sum(KEY.encode() in p.read_bytes() for p in [*out.iterdir(), cache])
    print(f"  files holding the planted key: {secret}")

    server.faults = None
    before = len(server.requests)
    again = run(command(args, server, cache, tmp / "again"))
    print(
        f"  rerun into a new --out on the same cache: exit {again.returncode}, "
        f"{len(server.requests) - before} requests sent (the questions whose answers stayed unusable "
        "through every ask: a fallback for that run only, asked again now)"
    )

    # two identical runs 0.3 s apart on one new --out
    both = tmp / "both"
    env = {**os.environ, "ANTHROPIC_API_KEY": KEY, "PYTHONPATH": str(ROOT)}
    first = subprocess.Popen(
        command(args, server, cache, both),
        env=env,
        cwd=ROOT,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )
    time.sleep(0.3)
    t0 = time.perf_counter()
    second = run(command(args, server, cache, both))
    stopped = time.perf_counter() - t0
    first.communicate()
    keys = [(r["planner"], r["id"]) for r in records(both)]
    print(
        f"  two runs 0.3 s apart on one --out: first exit {first.returncode}, second exit {second.returncode} "
        f"after {stopped:.1f} s ({(second.stderr.strip().splitlines() or [''])[-1][:120]}); "
        f"{len(keys)} lines, {len(keys) - len(set(keys))} duplicates"
    )
    server.stop()


if __name__ == "__main__":
    main()
