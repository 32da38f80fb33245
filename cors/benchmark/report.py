"""Tables from stored results — the paper's Table I and Table II layouts — in markdown,
LaTeX or CSV, each rate with a 95 % cluster bootstrap interval (:mod:`.bootstrap`).

Reports read ``results.jsonl`` (and ``run.json`` for labels) only, so a new table never
needs a rerun. Under a table, a line says which intervals rest on fewer resamples than
asked for (marked †: resamples with an empty denominator are dropped), and Table I's note
says how many problems of each planner failed (``status: "error"``: no result, in no cell).
"""

from __future__ import annotations

import csv
import dataclasses
import io
import json
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any

from cors.benchmark.bootstrap import Interval, cluster_interval, outcome_fraction, pairs_fraction
from cors.benchmark.metrics import LEVELS, TYPE_LABELS, TYPES, scores, type_level_scores
from cors.benchmark.record import SOURCE, Record
from cors.benchmark.runner import RESULTS, RUN, RunError, load_results
from cors.benchmark.selection import partial_note
from cors.planners import registry

ENV_LABELS = {"supermarket": "Supermarket", "restaurant": "Restaurant", "hospital": "Hospital"}
ENV_ORDER = ("supermarket", "restaurant", "hospital")
FORMATS = ("md", "latex", "csv")
DAGGER = "†"
RATES = {
    "behavior_match": ("Behavior match", "↑", outcome_fraction("behavior_match")),
    "critical_violation": ("Critical violation", "↓", outcome_fraction("critical_violation")),
    "over_conservatism": ("Over-conservatism", "↓", outcome_fraction("over_conservatism")),
    "pair_agreement": ("Pair agreement", "↑", pairs_fraction),
}


@dataclass(frozen=True)
class Cell:
    value: float | int | None
    interval: tuple[float, float] | None = None
    fmt: str = "{:.1f}"
    n: int | None = None  # records behind the value, shown for partial runs

    @property
    def dropped(self) -> int:
        """Bootstrap resamples dropped for an empty denominator (0 without an :class:`Interval`)."""
        return self.interval.dropped if isinstance(self.interval, Interval) else 0

    def text(self, with_ci: bool = True) -> str:
        if self.value is None:
            return "–"
        body = self.fmt.format(self.value)
        if with_ci and self.interval is not None:
            body += f" [{self.interval[0]:.1f}, {self.interval[1]:.1f}]" + (
                DAGGER if self.dropped else ""
            )
        if self.n is not None:
            body += f" (n={self.n})"
        return body


@dataclass(frozen=True)
class Table:
    title: str
    header: tuple[str, ...]
    rows: tuple[tuple[str, tuple[Cell, ...]], ...]
    note: str = ""
    csv_rows: tuple[dict[str, Any], ...] = ()


def _split_key(name: str) -> tuple[str, int]:
    base, _, run = name.rpartition("#")
    return (base, int(run)) if base and run.isdigit() else (name, 0)


def row_planner(key: str) -> str:
    """The planner of a row key: ``candidates`` for ``candidates#2`` (the row of run 2 beside
    another row of the planner, see :func:`merge`); what the CSV's ``planner`` column holds,
    its ``label`` column telling such rows apart."""
    return _split_key(key)[0]


def ordered_planners(names: Sequence[str]) -> list[str]:
    """The registry's row order (the paper's); a row of run ``i`` (``name#i``, see
    :func:`merge_runs`) goes with its planner, by run."""
    rank = {base: i for i, base in enumerate(registry.ordered(_split_key(n)[0] for n in names))}
    return sorted(dict.fromkeys(names), key=lambda n: (rank[_split_key(n)[0]], _split_key(n)[1]))


def envs_in(records: Sequence[Record]) -> list[str]:
    """The environments of ``records``, the shipped ones in the paper's order first."""
    seen = {r.env for r in records}
    return [e for e in ENV_ORDER if e in seen] + sorted(seen - set(ENV_ORDER))


def _group(records: Sequence[Record], key: str) -> dict[str, list[Record]]:
    out: dict[str, list[Record]] = {}
    for r in records:
        out.setdefault(getattr(r, key), []).append(r)
    return out


def table_one(
    records: Sequence[Record],
    labels: Mapping[str, str] | None = None,
    *,
    ci: bool = True,
    reps: int = 2000,
    seed: int = 0,
    show_n: bool = False,
    partial: str = "",
    failed: str = "",
) -> Table:
    """Table I: behaviour match, critical violation, over-conservatism per planner and env.

    ``show_n`` prints each cell's number of records (for partial runs, whose cells are
    small); ``partial`` is a sentence for the note saying which runs are partial.
    ``failed`` is a sentence for the note saying how many problems of each planner failed
    (:func:`failed_note`), since those rows are over fewer problems."""
    envs = envs_in(records)
    names = {**registry.labels(), **(labels or {})}
    metrics = ["behavior_match", "critical_violation", "over_conservatism"]
    header = ["Planner"] + [
        f"{RATES[m][0]} {RATES[m][1]} — {ENV_LABELS.get(e, e)}" for m in metrics for e in envs
    ]
    rows, flat = [], []
    by_planner = _group(records, "planner")
    for planner in ordered_planners(list(by_planner)):
        by_env = _group(by_planner[planner], "env")
        cells = []
        for m in metrics:
            for e in envs:
                recs = by_env.get(e, [])
                value = scores(recs)[m] if recs else None
                interval = (
                    cluster_interval(recs, RATES[m][2], reps=reps, seed=seed)
                    if ci and recs
                    else None
                )
                cells.append(Cell(value, interval, n=len(recs) if show_n and recs else None))
                flat.append(
                    {
                        **_flat(planner, e, m, value, interval, len(recs)),
                        "label": names.get(planner, planner),
                    }
                )
        rows.append((names.get(planner, planner), tuple(cells)))
    counts = ", ".join(
        f"{names.get(p, p)} n={len(by_planner[p])}" for p in ordered_planners(list(by_planner))
    )
    note = (
        "All values in %"
        + (
            ", with 95 % cluster bootstrap intervals (scenarios and endpoint pairs resampled)"
            if ci
            else ""
        )
        + f". Records: {counts}. Planners that read no "
        "instruction solve each scenario and endpoint pair once; the others solve all five "
        "instructions." + (f" {failed}" if failed else "") + (f" {partial}" if partial else "")
    )
    return Table(
        "Table I: benchmark results by environment", tuple(header), tuple(rows), note, tuple(flat)
    )


def failure_counts(runs: Sequence[Run]) -> list[dict[str, Any]]:
    """One row per run and planner with failed problems: how many failed, of how many given."""
    rows = []
    for run in runs:
        names = {**registry.labels(), **run.labels()}
        done = _group(run.records, "planner")
        for planner in ordered_planners(list(run.failed)):
            k = len(run.failed[planner])
            rows.append(
                {
                    "table": "failed",
                    "run": str(run.path),
                    "planner": planner,
                    "label": names.get(planner, planner),
                    "value": k,
                    "n": k + len(done.get(planner, ())),
                }
            )
    return rows


def failed_note(runs: Sequence[Run]) -> str:
    """``Failed problems (…): CoRS 3 of 250.`` — per planner (and run, for several), or ``""``."""
    rows = failure_counts(runs)
    if not rows:
        return ""
    parts = ", ".join(
        (f"{r['run']}: " if len(runs) > 1 else "") + f"{r['label']} {r['value']} of {r['n']}"
        for r in rows
    )
    return (
        'Failed problems (status "error", e.g. a model request that failed after its retries: no '
        f"result and in no cell, so these rows are over fewer problems; run again to retry them): {parts}."
    )


def model_table(records: Sequence[Record], labels: Mapping[str, str] | None = None) -> Table | None:
    """Model use per planner: calls, tokens, cost, fallbacks and invalid routes (only where used)."""
    names = {**registry.labels(), **(labels or {})}
    by_planner = _group(records, "planner")
    rows, flat = [], []
    for planner in ordered_planners(list(by_planner)):
        s = scores(by_planner[planner])
        if not (s["calls"] or s["input_tokens"] or s["fallbacks"] or s["fallback_shortest"]):
            continue
        n = max(1, s["n"])
        invalid = 100.0 * s["fallback_shortest"] / n
        cells = (
            Cell(s["calls"], fmt="{:d}"),
            Cell(s["calls"] / n, fmt="{:.2f}"),
            Cell(s["input_tokens"], fmt="{:d}"),
            Cell(s["output_tokens"], fmt="{:d}"),
            Cell(s["cost"], fmt="{:.4f}"),
            Cell(s["fallbacks"], fmt="{:d}"),
            Cell(invalid),
        )
        rows.append((names.get(planner, planner), cells))
        used = (
            "calls",
            "input_tokens",
            "output_tokens",
            "cost",
            "fallbacks",
            "fallback_shortest",
            "n",
        )
        flat.append(
            {
                "table": "model",
                "planner": row_planner(planner),
                "label": names.get(planner, planner),
                **{k: s[k] for k in used},
            }
        )
    if not rows:
        return None
    header = (
        "Planner",
        "Calls",
        "Calls / problem",
        "Input tokens",
        "Output tokens",
        "Cost (USD)",
        "Fallbacks",
        "Invalid route (%)",
    )
    note = "Calls count requests sent (cache hits are free); invalid route: the planner's answer was replaced by the shortest path."
    return Table("Model use", header, tuple(rows), note, tuple(flat))


def type_table(records: Sequence[Record], labels: Mapping[str, str] | None = None) -> Table:
    """Behaviour match by problem type and level, pooled over environments (Fig. 4 as a
    table); at base the mean of the three phrasings."""

    names = {**registry.labels(), **(labels or {})}
    data = type_level_scores(records)
    types = [t for t in TYPES if any((t, lv) in data[p] for p in data for lv in LEVELS)]
    header = ["Planner"] + [f"{TYPE_LABELS[t]} — {lv}" for t in types for lv in LEVELS]
    rows, flat = [], []
    for planner in ordered_planners(list(data)):
        cells = []
        for t in types:
            for lv in LEVELS:
                cell = data[planner].get((t, lv))
                cells.append(Cell(None if cell is None else round(cell["mean"], 1)))
                if cell is not None:
                    flat.append(
                        {
                            "table": "types",
                            "planner": row_planner(planner),
                            "label": names.get(planner, planner),
                            "type": t,
                            "level": lv,
                            "metric": "behavior_match",
                            "value": round(cell["mean"], 1),
                            "min": round(cell["min"], 1),
                            "max": round(cell["max"], 1),
                        }
                    )
        rows.append((names.get(planner, planner), tuple(cells)))
    return Table(
        "Behavior match by problem type and level (all environments)",
        tuple(header),
        tuple(rows),
        "All values in %; at base the mean of the three phrasings.",
        tuple(flat),
    )


def ablation_table(
    runs: Sequence[tuple[str, Sequence[Record]]],
    planner: str = "cors",
    *,
    ci: bool = True,
    reps: int = 2000,
    seed: int = 0,
) -> Table | None:
    """Table II: behaviour match, pair agreement and over-conservatism of one planner per run."""
    rows, flat = [], []
    for label, records in runs:
        recs = [r for r in records if r.planner == planner]
        if not recs:
            continue
        s = scores(recs)
        cells = []
        for m in ("behavior_match", "pair_agreement", "over_conservatism"):
            interval = cluster_interval(recs, RATES[m][2], reps=reps, seed=seed) if ci else None
            cells.append(Cell(s[m], interval))
            flat.append(_flat(planner, "all", m, s[m], interval, len(recs), run=label))
        rows.append((label, tuple(cells)))
    if len(rows) < 2:
        return None
    header = ("Run", "Behavior match ↑", "Pair agreement ↑", "Over-conservatism ↓")
    return Table(
        f"Table II: ablation of {registry.labels().get(planner, planner)} over all environments",
        header,
        tuple(rows),
        "All values in %.",
        tuple(flat),
    )


def _flat(planner, env, metric, value, interval, n, run=None):
    row = {
        "table": "main" if run is None else "ablation",
        "planner": row_planner(planner),
        "env": env,
        "metric": metric,
        "value": value,
        "ci_low": None if interval is None else interval[0],
        "ci_high": None if interval is None else interval[1],
        "n": n,
        "ci_reps": getattr(interval, "reps", None),
        "ci_dropped": getattr(interval, "dropped", None),
    }
    if run is not None:
        row["run"] = run
    return row


def results_once(out: str | Path) -> list[Record]:
    """The result records of run directory ``out``, refusing a file that holds one twice.

    Two results for one planner and problem mean two runs wrote the file at once (before
    runs were locked); counting both would double ``n``. Error records (problems that
    failed and have no result) are left out; a later result supersedes them.
    """
    return _read_results(out)[0]


def _read_results(out: str | Path) -> tuple[list[Record], dict[str, list[str]]]:
    """:func:`results_once`'s records, and the ids of each planner's problems that failed
    and have no result (error records that no result superseded)."""
    first: dict[tuple[str, str], int] = {}
    kept = []
    errors: dict[tuple[str, str], None] = {}
    for line, r in enumerate(load_results(out, errors=True), 1):
        if r.is_error:
            errors[(r.planner, r.id)] = None
            continue
        key = (r.planner, r.id)
        if key in first:
            raise RunError(
                f"{Path(out) / RESULTS}: planner {key[0]!r} has two records for {key[1]!r} (records "
                f"{first[key]} and {line}); two runs wrote this file at once — keep one run's records "
                "or run again into a new --out"
            )
        first[key] = line
        kept.append(r)
    failed: dict[str, list[str]] = {}
    for planner, pid in errors:
        if (planner, pid) not in first:
            failed.setdefault(planner, []).append(pid)
    return kept, failed


def run_label(out: Path) -> str:
    """A run's label for Table II: its model, describer and thinking budget, from run.json."""
    try:
        settings = json.loads((out / RUN).read_text("utf-8")).get("settings", {})
    except (OSError, ValueError):
        settings = {}
    parts = [str(settings[k]) for k in ("model", "describer") if settings.get(k)]
    if settings.get("thinking"):
        parts.append(f"thinking {settings['thinking']}")
    return ", ".join(parts) or out.name


def render(tables: Sequence[Table], fmt: str = "md", ci: bool = True) -> str:
    """The tables in markdown, LaTeX (booktabs) or CSV (one long table of every cell)."""
    if fmt == "csv":
        buf = io.StringIO()
        flat = [row for t in tables for row in t.csv_rows]
        fields: list[str] = []
        for row in flat:
            fields += [k for k in row if k not in fields]
        writer = csv.DictWriter(buf, fieldnames=fields, lineterminator="\n")
        writer.writeheader()
        writer.writerows(flat)
        return buf.getvalue()
    out = []
    for t in tables:
        if fmt == "md":
            out.append(f"### {t.title}\n")
            out.append("| " + " | ".join(t.header) + " |")
            out.append("|" + "|".join(["---"] + [":-:"] * (len(t.header) - 1)) + "|")
            for label, cells in t.rows:
                out.append("| " + " | ".join([label] + [c.text(ci) for c in cells]) + " |")
            if t.note:
                out.append(f"\n{t.note}")
            if ci and dropped_note(t):
                out.append(f"\n{dropped_note(t)}")
            out.append("")
        elif fmt == "latex":
            esc = _latex
            out.append("\\begin{table}[t]\n\\centering\n\\caption{" + esc(t.title) + "}")
            out.append("\\begin{tabular}{l" + "c" * (len(t.header) - 1) + "}\n\\toprule")
            out += _latex_header(t.header)
            for label, cells in t.rows:
                out.append(" & ".join([esc(label)] + [esc(c.text(ci)) for c in cells]) + " \\\\")
            out.append("\\bottomrule\n\\end{tabular}")
            if t.note:
                out.append("\\\\[2pt]{\\footnotesize " + esc(t.note) + "}")
            if ci and dropped_note(t):
                out.append("\\\\[2pt]{\\footnotesize " + esc(dropped_note(t)) + "}")
            out.append("\\end{table}\n")
        else:
            raise ValueError(f"unknown format {fmt!r}; choose one of {', '.join(FORMATS)}")
    return "\n".join(out)


def dropped_note(table: Table) -> str:
    """The line under a table for its intervals (marked †) that dropped bootstrap resamples,
    each with how many of how many; ``""`` when none did."""
    parts = []
    for label, cells in table.rows:
        for column, cell in zip(table.header[1:], cells):
            if cell.dropped and cell.value is not None:
                parts.append(f"{label}, {column}: {cell.dropped} of {cell.interval.reps}")
    if not parts:
        return ""
    return (
        f"{DAGGER} Interval over fewer bootstrap resamples: resamples that drew no record the "
        f"rate applies to (an empty denominator) were dropped — {'; '.join(parts)}."
    )


def _latex_header(header: Sequence[str]) -> list[str]:
    """Header rows: columns named "Group — Column" get a grouped first row, as in the paper."""
    esc = _latex
    parts = [h.split(" — ", 1) if " — " in h else [h] for h in header]
    if not any(len(p) == 2 for p in parts[1:]):
        return [" & ".join(esc(h) for h in header) + " \\\\", "\\midrule"]
    groups: list[tuple[str, int, int]] = []  # (name, first column, width)
    for i, p in enumerate(parts[1:], 1):
        name = p[0] if len(p) == 2 else ""
        if groups and groups[-1][0] == name and name:
            groups[-1] = (name, groups[-1][1], groups[-1][2] + 1)
        else:
            groups.append((name, i, 1))
    top = [esc(parts[0][0]) if len(parts[0]) == 1 else ""]
    rules = []
    for name, first, width in groups:
        top.append(f"\\multicolumn{{{width}}}{{c}}{{{esc(name)}}}" if width > 1 else esc(name))
        if name:
            rules.append(f"\\cmidrule(lr){{{first + 1}-{first + width}}}")
    second = [""] + [esc(p[1] if len(p) == 2 else p[0]) for p in parts[1:]]
    return [" & ".join(top) + " \\\\", " ".join(rules), " & ".join(second) + " \\\\", "\\midrule"]


def _latex(text: str) -> str:
    text = text.replace("\\", "\\textbackslash{}")
    for a, b in (
        ("%", "\\%"),
        ("&", "\\&"),
        ("_", "\\_"),
        ("#", "\\#"),
        ("↑", "$\\uparrow$"),
        ("↓", "$\\downarrow$"),
        ("–", "--"),
        ("—", "--"),
        (DAGGER, "$^\\dagger$"),
    ):
        text = text.replace(a, b)
    return text


@dataclass(frozen=True)
class Run:
    """A run directory read for a report: its records and ``run.json``."""

    path: Path
    records: list[Record]
    info: dict[str, Any]
    failed: dict[str, list[str]] = field(default_factory=dict)
    """planner → ids of its problems that failed (error records no result superseded)."""

    @classmethod
    def read(cls, path: str | Path) -> Run:
        path = Path(path)
        records, failed = _read_results(path)
        try:
            info = json.loads((path / RUN).read_text("utf-8"))
        except (OSError, ValueError):
            info = {}
        return cls(path, records, info if isinstance(info, dict) else {}, failed)

    @property
    def partial(self) -> str:
        return partial_note(self.info)

    def labels(self) -> dict[str, str]:
        planners = self.info.get("planners", {}) or {}
        return {
            k: v.get("label")
            for k, v in planners.items()
            if v.get("label") and k not in registry.REGISTRY
        }


def row_label(
    planner: str, records: Sequence[Record], info: Mapping[str, Any], labels: Mapping[str, str]
) -> str:
    """A planner's row across runs: its name, and for a model planner the model, the
    describer (unless the source texts) and the thinking budget."""
    name = labels.get(planner, planner)
    first = records[0] if records else None
    if first is None or not first.model:
        return name
    settings = info.get("settings", {}) or {}
    parts = [str(first.model)]
    if first.describer and first.describer != SOURCE:
        parts.append(f"described by {first.describer}")
    if settings.get("thinking"):
        parts.append(f"thinking {settings['thinking']}")
    return f"{name} ({', '.join(parts)})"


CONFIG_SETTINGS = ("thinking", "temperature", "both_orders", "max_tokens", "seed")
"""The run settings that make a model planner's runs differ (with its model, prompt version
and describer, from its records)."""


def configuration(
    planner: str, records: Sequence[Record], info: Mapping[str, Any]
) -> tuple[Any, ...]:
    """What makes a planner's records of one run comparable with another run's: the planner
    and the benchmark, and for a model planner its model, prompt version, describer and the
    :data:`CONFIG_SETTINGS` of ``run.json``."""
    first = records[0]
    if not any(r.model for r in records):
        return (planner, first.benchmark)
    settings = info.get("settings", {}) or {}
    return (
        planner,
        first.benchmark,
        first.model,
        first.prompt_version,
        first.describer,
        *(settings.get(k) for k in CONFIG_SETTINGS),
    )


@dataclass
class Row:
    """One row of the merged tables: a planner's records of one or more runs of one
    configuration, over problems no two of those runs share."""

    key: str  # ``planner``, or ``planner#i`` (i the first run's index) beside another row
    planner: str
    config: tuple[Any, ...]
    label: str
    runs: list[Run] = field(default_factory=list)
    ids: set[str] = field(default_factory=set)


@dataclass(frozen=True)
class Merged:
    """Several runs as one set of records: each record's ``planner`` is its row's key."""

    records: list[Record]
    labels: dict[str, str]
    rows: tuple[Row, ...]
    failed: dict[str, list[str]]
    """row key → ids of its problems that failed (as :attr:`Run.failed`)."""

    runs: tuple[Run, ...] = ()

    @property
    def partial(self) -> str:
        """A run's "partial: n of N problems", or for several runs each partial one's, named
        (``""`` when none is partial)."""
        if len(self.runs) == 1:
            return self.runs[0].partial
        return "; ".join(f"{r.path}: {r.partial}" for r in self.runs if r.partial)


def read_runs(dirs: Sequence[str | Path]) -> Merged:
    """Run directories read for a figure or the viewer: one run as it is, several merged
    (:func:`merge`)."""
    runs = [Run.read(d) for d in dirs]
    if len(runs) == 1:
        return Merged(runs[0].records, runs[0].labels(), (), dict(runs[0].failed), (runs[0],))
    return merge(runs)


def merge(runs: Sequence[Run]) -> Merged:
    """Every planner of every run, a row per configuration (:func:`configuration`).

    Runs of one configuration over disjoint problems (one run per environment, say) are one
    row. A planner without a model that an earlier row already ran on the same problems
    adds nothing (the same numbers); any other overlap is a row of its own, labelled with
    its run. A model planner's label names its model and describer (:func:`row_label`).
    """
    rows: list[Row] = []
    merged: list[Record] = []
    failed: dict[str, list[str]] = {}
    for i, run in enumerate(runs):
        names = {**registry.labels(), **run.labels()}
        by_planner = _group(run.records, "planner")
        for planner in ordered_planners(list(by_planner)):
            recs = by_planner[planner]
            row = _row_for(rows, planner, recs, run, i, names)
            if row is None:
                continue
            row.runs.append(run)
            row.ids |= {r.id for r in recs}
            merged += [dataclasses.replace(r, planner=row.key) for r in recs]
        for planner, ids in run.failed.items():
            mine = (r.key for r in rows if r.planner == planner and any(x is run for x in r.runs))
            key = next(mine, planner)
            failed.setdefault(key, []).extend(ids)
    return Merged(merged, {r.key: r.label for r in rows}, tuple(rows), failed, tuple(runs))


def _row_for(
    rows: list[Row],
    planner: str,
    recs: Sequence[Record],
    run: Run,
    i: int,
    names: Mapping[str, str],
) -> Row | None:
    """The row ``recs`` join (a new one if none fits), or None when they add nothing."""
    config = configuration(planner, recs, run.info)
    ids = {r.id for r in recs}
    uses_model = any(r.model for r in recs)
    same = [r for r in rows if r.config == config]
    if not uses_model and any(r.ids == ids for r in same):
        return None  # the same planner on the same problems: the same numbers
    fits = next((r for r in same if r.ids.isdisjoint(ids)), None)
    if fits is not None:
        return fits
    taken = any(r.planner == planner for r in rows)
    key = planner if not uses_model and not taken else f"{planner}#{i}"
    label = row_label(planner, recs, run.info, names)
    if (not uses_model and taken) or label in {r.label for r in rows}:
        label += f" ({run.path.name})"
    row = Row(key, planner, config, label)
    rows.append(row)
    return row


def merge_runs(runs: Sequence[Run]) -> tuple[list[Record], dict[str, str]]:
    """:func:`merge`'s records and row labels."""
    merged = merge(runs)
    return merged.records, merged.labels


def report(
    dirs: Sequence[str | Path], fmt: str = "md", *, ci: bool = True, reps: int = 2000
) -> str:
    """Table I with every planner of every run, behaviour match by type and level, and model
    use; Table II across runs when there are several. Runs of one configuration over
    disjoint problems are one row (:func:`merge`). Partial runs say so, with n per cell."""
    runs = [Run.read(d) for d in dirs]
    merged = merge(runs) if len(runs) > 1 else None
    if merged:
        records, labels = merged.records, merged.labels
    else:
        records, labels = runs[0].records, runs[0].labels()
    named = len(runs) > 1
    note = " ".join(
        (f"{r.path}: " if named else "") + _sentence(r.partial) for r in runs if r.partial
    )
    if note:
        note += " Each cell shows its number of records n; intervals are wider than a full run's."
    main = table_one(
        records, labels, ci=ci, reps=reps, show_n=bool(note), partial=note, failed=failed_note(runs)
    )
    tables = [replace(main, csv_rows=main.csv_rows + tuple(failure_counts(runs)))]
    tables.append(type_table(records, labels))
    model = model_table(records, labels)
    if model:
        tables.append(model)
    ablation = ablation_table(ablation_rows(merged), ci=ci, reps=reps) if merged else None
    if ablation:
        tables.append(ablation)
    return render(tables, fmt, ci)


def _sentence(text: str) -> str:
    return text[0].upper() + text[1:] + "."


def ablation_rows(merged: Merged, planner: str = "cors") -> list[tuple[str, list[Record]]]:
    """Table II's rows: each row of ``planner`` in ``merged`` (runs of one configuration
    together) labelled as :func:`run_label` labels its first run, with the runs' names
    where two rows would read the same."""
    rows = [row for row in merged.rows if row.planner == planner]
    labels = [run_label(row.runs[0].path) for row in rows]
    out = []
    for row, label in zip(rows, labels, strict=True):
        if labels.count(label) > 1:
            label += " (" + ", ".join(run.path.name for run in row.runs) + ")"
        recs = [
            dataclasses.replace(r, planner=planner) for r in merged.records if r.planner == row.key
        ]
        out.append((label, recs))
    return out
