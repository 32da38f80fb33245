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
    lines = [f"| environment | facts | recovered | partly | missed |{' ' + head + ' |' if head else ''}",
             "|---|---|---|---|---|" + "---|" * len(earlier)]
    grand = [0, 0, 0, 0] + [0] * len(earlier)
    for env, situations in last["environments"].items():
        facts = [f for s in situations.values() for f in s["facts"]]
        row = [len(facts)] + [sum(f["verdict"] == v for f in facts) for v in VERDICTS]
        row += [sum(_recovered(s["facts"]) for s in p["environments"].get(env, {}).values())
                for _, p in earlier]
        grand = [a + b for a, b in zip(grand, row)]
        lines.append(f"| {env} | " + " | ".join(map(str, row)) + " |")
    lines.append("| all | " + " | ".join(map(str, grand)) + " |")
    for env, situations in last["environments"].items():
        cols = "".join(f" pass {n} |" for n, _ in earlier)
        lines += ["", f"**{env}**", "",
                  f"| situation | facts listed | recovered (pass {last_n}) |{cols} not recovered (pass {last_n}) |",
                  "|---|---|---|" + "---|" * len(earlier) + "---|"]
        for name, s in situations.items():
            was = []
            for _, p in earlier:
                old = p["environments"].get(env, {}).get(name)
                was.append(f"{_recovered(old['facts'])} of {len(old['facts'])}" if old else "—")
            missing = "; ".join(f"{f['verdict']}: '{f['fact']}'" for f in s["facts"]
                                if f["verdict"] != "recovered") or "—"
            listed = "; ".join(f["fact"] for f in s["facts"])
            cells = [f"`{name}`", listed, f"{_recovered(s['facts'])} of {len(s['facts'])}", *was, missing]
            lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines)


def main() -> int:
    recorded = passes()
    if not recorded:
        print(f"no blind pass recorded under {BLIND}", file=sys.stderr)
        return 1
    print(tables(recorded))
    return 0


if __name__ == "__main__":
    sys.exit(main())
