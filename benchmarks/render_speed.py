"""How fast the simulator renders every region image of the benchmark (prints the figure).

With the benchmark package installed it renders all three environments' scenarios; without
it, a stand-in workload of the same size on the test shop (27 scenarios x 3 regions).
Usage: python benchmarks/render_speed.py [--workers N] [--out DIR] [--data cors/benchmark/data]
"""

from __future__ import annotations

import argparse
import os
import sys
import tempfile
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parent))

from cors.benchmark.renders import BENCHMARK_ENVS, from_benchmark
from cors.sim.batch import RegionJob, render_jobs
from cors.sim.sources import from_files


def workloads(data: Path | None = None) -> list[tuple[str, dict, list[RegionJob]]]:
    if data is not None:  # folders <env>/{floorplan,situations,scenarios}.yaml
        out = []
        for env in sorted(p for p in data.iterdir() if (p / "floorplan.yaml").is_file()):
            source = from_files(
                env / "floorplan.yaml", [env / "situations.yaml", env / "scenarios.yaml"]
            )
            out.append((source.env_id, dict(source.floorplan), list(source.jobs)))
        return out
    try:
        import cors.benchmark  # noqa: F401
    except ImportError:
        shop = HERE.parent / "tests" / "sim"
        source = from_files(shop / "shop.yaml", [shop / "situations.yaml"])
        regions = [j for j in source.jobs]
        jobs = []
        for k in range(27):  # as many scenarios as the benchmark, three regions each
            for r in range(3):
                j = regions[(k * 3 + r) % len(regions)]
                jobs.append(
                    RegionJob(f"s{k}", f"{j.region_id}{r}", j.situation_id, j.rect, j.props)
                )
        return [("test-shop (stand-in for the benchmark)", dict(source.floorplan), jobs)]
    out = []
    for env in BENCHMARK_ENVS:
        source = from_benchmark(env)
        out.append((source.env_id, dict(source.floorplan), list(source.jobs)))
    return out


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--workers", type=int, default=os.cpu_count() or 1)
    parser.add_argument("--out", type=Path, default=None)
    parser.add_argument(
        "--data",
        type=Path,
        default=None,
        help="render the environments in these folders instead (floorplan/situations/scenarios.yaml)",
    )
    args = parser.parse_args()
    total_images = total_regions = 0
    start = time.perf_counter()
    with tempfile.TemporaryDirectory() as tmp:
        for name, floorplan, jobs in workloads(args.data):
            t0 = time.perf_counter()
            out = (args.out or Path(tmp)) / name.split(" ")[0]
            index = render_jobs(floorplan, jobs, out, workers=args.workers)
            images = sum(
                len(r["images"]) for sc in index["scenarios"].values() for r in sc.values()
            )
            total_images += images
            total_regions += len(jobs)
            print(
                f"{name}: {len(jobs)} regions, {images} images in {time.perf_counter() - t0:.1f} s"
            )
    elapsed = time.perf_counter() - start
    print(
        f"total: {total_regions} regions, {total_images} images in {elapsed:.1f} s "
        f"with {args.workers} workers ({total_images / elapsed:.2f} images/s)"
    )


if __name__ == "__main__":
    main()
