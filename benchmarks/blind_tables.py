"""Print the tables of docs/simulator.md ("Facts, and what a blind description recovers")
from the recorded verdicts of every blind pass, docs/blind/passN/recovered.json: the latest
pass in full, with the number of facts each earlier pass recovered beside it. The verdicts
are recorded from the blind descriptions (docs/blind/passN/ENV.json); this only counts them
and lays them out.

    python benchmarks/blind_tables.py            # Markdown, as in docs/simulator.md
"""

from __future__ import annotations

import json
import re
import sys
from pathlib import Path

BLIND = Path(__file__).resolve().parent.parent / "docs" / "blind"
VERDICTS = ("recovered", "partly", "missed")


def passes(folder: Path = BLIND) -> list[tuple[int, dict]]:
    """Every recorded pass, ``(n, verdicts)``, first to last."""
    found = []
    for path in folder.glob("pass*/recovered.json"):
        m = re.fullmatch(r"pass(\d+)", path.parent.name)
        if m:
            found.append((int(m.group(1)), json.loads(path.read_text(encoding="utf-8"))))
    return sorted(found, key=lambda p: p[0])


def _recovered(facts: list[dict]) -> int:
    return sum(f["verdict"] == "recovered" for f in facts)


def tables(recorded: list[tuple[int, dict]]) -> str:
    """The totals table, then one table per environment, for the last of ``recorded``."""
    last_n, last = recorded[-1]
    earlier = recorded[:-1]
    head = " | ".join(f"recovered in pass {n}" for n, _ in earlier)
    lines = [
        f"| environment | facts | recovered | partly | missed |{' ' + head + ' |' if head else ''}",
        "|---|---|---|---|---|" + "---|" * len(earlier),
    ]
    grand = [0, 0, 0, 0] + [0] * len(earlier)
    for env, situations in last["environments"].items():
        facts = [f for s in situations.values() for f in s["facts"]]
        row = [len(facts)] + [sum(f["verdict"] == v for f in facts) for v in VERDICTS]
        row += [
            sum(_recovered(s["facts"]) for s in p["environments"].get(env, {}).values())
            for _, p in earlier
        ]
        grand = [a + b for a, b in zip(grand, row)]
        lines.append(f"| {env} | " + " | ".join(map(str, row)) + " |")
    lines.append("| all | " + " | ".join(map(str, grand)) + " |")
    for env, situations in last["environments"].items():
        cols = "".join(f" pass {n} |" for n, _ in earlier)
        lines += [
            "",
            f"**{env}**",
            "",
            f"| situation | facts listed | recovered (pass {last_n}) |{cols} not recovered (pass {last_n}) |",
            "|---|---|---|" + "---|" * len(earlier) + "---|",
        ]
        for name, s in situations.items():
            was = []
            for _, p in earlier:
                old = p["environments"].get(env, {}).get(name)
                was.append(f"{_recovered(old['facts'])} of {len(old['facts'])}" if old else "—")
            missing = (
                "; ".join(
                    f"{f['verdict']}: '{f['fact']}'"
                    for f in s["facts"]
                    if f["verdict"] != "recovered"
                )
                or "—"
            )
            listed = "; ".join(f["fact"] for f in s["facts"])
            cells = [
                f"`{name}`",
                listed,
                f"{_recovered(s['facts'])} of {len(s['facts'])}",
                *was,
                missing,
            ]
            lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines)


def demands_table(folder: Path = BLIND / "demands") -> str:
    """Per environment: the regions read, and the answers that agree with the scenario's
    reference demand, split by whether the region's situation has the same reference demand
    in every scenario it is in or one that depends on the scenario (docs/blind/demands/)."""
    lines = [
        "| environment | regions | agree | one demand in every scenario: agree / regions "
        "| demand depends on the scenario: agree / regions |",
        "|---|---|---|---|---|",
    ]
    grand = [
        0,
        0,
        0,
        0,
        0,
    ]  # regions, agree, agree (one demand), regions (one demand), agree (depends)
    paths = sorted(
        folder.glob("*.json"),
        key=lambda p: (ENV_ORDER.index(p.stem) if p.stem in ENV_ORDER else len(ENV_ORDER), p.stem),
    )
    for path in paths:
        areas = list(json.loads(path.read_text(encoding="utf-8"))["areas"].values())
        refs: dict[str, set[str]] = {}
        for a in areas:
            refs.setdefault(a["situation"], set()).add(a["reference"])
        single = [len(refs[a["situation"]]) == 1 for a in areas]
        agree = [a["answer"]["demands"] == a["reference"] for a in areas]
        row = [
            len(areas),
            sum(agree),
            sum(g for g, s in zip(agree, single) if s),
            sum(single),
            sum(g for g, s in zip(agree, single) if not s),
        ]
        grand = [x + y for x, y in zip(grand, row)]
        lines.append(
            f"| {path.stem} | {row[0]} | {row[1]} | {row[2]} / {row[3]} | {row[4]} / {row[0] - row[3]} |"
        )
    lines.append(
        f"| all | {grand[0]} | {grand[1]} | {grand[2]} / {grand[3]} | {grand[4]} / {grand[0] - grand[3]} |"
    )
    return "\n".join(lines)


ENV_ORDER = ["supermarket", "restaurant", "hospital"]


def main() -> int:
    recorded = passes()
    if not recorded:
        print(f"no blind pass recorded under {BLIND}", file=sys.stderr)
        return 1
    print(tables(recorded))
    if (BLIND / "demands").is_dir():
        print()
        print(demands_table())
    return 0


if __name__ == "__main__":
    sys.exit(main())
