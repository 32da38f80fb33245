"""Hints for a failing ρ spread: what to change so that a group's pairs reach bands with room.

:func:`group_hints` computes, for a group of scenarios whose pair choice fell short
(:class:`~cors.benchmark.problems.PairChoice`), at most one :class:`Hint` per scenario from
the candidate pairs' own routes; :func:`next_step` is the most useful of them, which the plain
build's one-line failure ends with. ``cors bench build --explain`` (:mod:`cors.benchmark.explain`)
prints them beside each scenario's ρ histogram.

A hint names the band the pairs must reach and two ways to get there, with numbers from the
pairs that need the least change (docs/benchmark.md, "ρ bands and shares"):

* ρ too high (it must fall to the band's upper edge): the detour at most ρ_max × inside
  metres longer than the shortest route, or a region deeper along the shortest route, so
  that the route runs extra / ρ_max metres inside regions — as a rectangle, the region
  lengthened along the aisle its edges run on, half at each end;
* ρ too low: the reverse (a longer detour, or a shallower region);
* between two bands, or in a full band: the band with room that needs the least change.

The numbers are exact for the routes they name (the shortest route with least length inside
regions, the detour ρ compares with); the map's other routes may change with the region,
which is why a hint names the pairs it is computed from and the build is the judge. A pair
and its reverse count once, as pair choice takes only one of them.
"""

from __future__ import annotations

import math
from collections import Counter
from dataclasses import dataclass
from itertools import pairwise, product

from cors.benchmark.conditions import (
    RHO_MARGIN,
    RHO_MEDIAN,
    RHO_NEVER,
    RHO_PAYS,
    RHO_SETS,
    RhoParts,
    inside_range,
    rho_band,
    rho_parts,
    rho_set,
)
from cors.benchmark.scenarios import Scenario
from cors.benchmark.spec import DETOUR_MIN_METRES, DETOUR_MIN_RATIO
from cors.maps.topological import Place

BAND_NAMES = ("pays", "middle", "never")

MIDDLE: tuple[float, float] = (RHO_MEDIAN[0] + RHO_MARGIN, RHO_MEDIAN[1] - RHO_MARGIN)
"""The middle band's closed ends as pair choice applies them."""

LIMITS: dict[str, tuple[float | None, float | None]] = {
    "pays": (None, RHO_PAYS - RHO_MARGIN),
    "middle": MIDDLE,
    "never": (RHO_NEVER + RHO_MARGIN, None),
}
"""Each band's edges as pair choice applies them (:func:`~cors.benchmark.conditions.rho_band`:
pays ρ < 1.44, middle 1.51 ≤ ρ ≤ 3.99, never ρ > 5.01); ρ between them is refused."""

AIM = 0.005
"""A hint aims this far inside its band's edge, so that a rounded rectangle lands inside."""

GRID = 0.05
"""Metres: a hinted rectangle's edges are rounded to this grid (outwards when deepening)."""


@dataclass(frozen=True)
class Candidate:
    """A pair that meets every condition of its group, with one scenario's ρ."""

    pair: tuple[Place, Place]
    parts: RhoParts
    lo: float
    """ρ over the shortest route with most length inside regions."""
    hi: float
    """ρ over the shortest route with least length inside regions (what :func:`rho` gives)."""

    @property
    def band(self) -> str | None:
        return rho_band((self.lo, self.hi))


def candidates(scn: Scenario, pairs: list[tuple[Place, Place]]) -> list[Candidate]:
    """``scn``'s ρ of each pair (those with a ρ)."""
    out = []
    for s, g in pairs:
        parts = rho_parts(scn, s, g)
        if parts is None:
            continue
        least, most = inside_range(scn.map, s, g)
        out.append(Candidate((s, g), parts, parts.extra / most, parts.extra / least))
    return out


@dataclass(frozen=True)
class Hint:
    """What to change in a scenario so that enough of its group's pairs reach bands with room."""

    scenario: Scenario
    direction: str
    """``down`` (ρ too high), ``up`` (ρ too low) or ``""`` (the bands lack room)."""
    count: int
    """How many of the scenario's pairs must change band."""
    text: str
    region: str | None = None
    """The region whose new rectangle the hint gives, if it gives one."""
    rect: tuple[float, float, float, float] | None = None


def _scale(c: Candidate, band: str) -> tuple[float, str] | None:
    """By what factor ρ must change for the pair to enter ``band``, and which way."""
    if c.band == band:
        return 1.0, ""
    lo_edge, hi_edge = LIMITS[band]
    if hi_edge is not None and c.hi > hi_edge:
        return (hi_edge - AIM) / c.hi, "down"
    if lo_edge is not None and c.lo < lo_edge:
        return (lo_edge + AIM) / c.lo, "up"
    return None  # within the band's edges but refused (a span across its edge): no factor


def _factor(c: Candidate, band: str) -> float:
    """:func:`_scale`'s factor for a pair known to reach ``band`` (1 when it cannot)."""
    found = _scale(c, band)
    return 1.0 if found is None else found[0]


def _assign(scns, cands, pairs, room: Counter, need: int) -> dict[int, tuple]:
    """Bands for up to ``need`` pairs, the pairs needing the least change of ρ first: per pair
    index, one (band, factor, direction) per scenario of ``scns``, within ``room`` (per ρ set
    and band, shared by the group's scenarios of one set, as pair choice counts them)."""
    items = []
    for i, pair in enumerate(pairs):
        options = [
            [(band, *found) for band in BAND_NAMES if (found := _scale(cands[s.id][pair], band))]
            for s in scns
        ]
        for combo in product(*options):
            items.append((sum(abs(math.log(o[1])) for o in combo), i, combo))
    items.sort(key=lambda t: (t[0], t[1]))
    given: dict[int, tuple] = {}
    taken: set[frozenset] = set()  # a pair and its reverse are one pair to pair choice
    used: Counter = Counter()
    for _, i, combo in items:
        if i in given or frozenset(pairs[i]) in taken:
            continue
        use = Counter((rho_set(s), o[0]) for s, o in zip(scns, combo, strict=True))
        if any(used[k] + n > room[k] for k, n in use.items()):
            continue
        given[i] = combo
        taken.add(frozenset(pairs[i]))
        used.update(use)
        if len(given) == need:
            break
    return given


def _axis(scn: Scenario, rid: str) -> int:
    """0 when the region's edges run mostly along x, 1 along y: the aisle it lies on."""
    m, along = scn.map, [0.0, 0.0]
    for u, v in m.edges_in(rid):
        (x0, y0), (x1, y1) = m.position(u), m.position(v)
        along[0 if abs(x1 - x0) >= abs(y1 - y0) else 1] += m.e(rid, u, v)
    return 0 if along[0] >= along[1] else 1


def _resized(rect, axis: int, delta: float) -> tuple[float, float, float, float]:
    """``rect`` lengthened by ``delta`` metres along ``axis`` (negative: shortened), half at
    each end, its ends on a :data:`GRID` of metres (rounded away from its old ends)."""
    r = list(rect)
    lo, hi = (math.floor, math.ceil) if delta >= 0 else (math.ceil, math.floor)
    r[axis] = round(lo((r[axis] - delta / 2) / GRID - 1e-9) * GRID, 3)
    r[axis + 2] = round(hi((r[axis + 2] + delta / 2) / GRID + 1e-9) * GRID, 3)
    return (r[0], r[1], r[2], r[3])


def _fitting(scns, pairs, values, room: Counter, need: int) -> int:
    """How many pairs, taken in order, fit bands with room in every scenario (at most ``need``):
    a pair's bands from ``values[scenario id, pair]`` = (lo, hi). A pair and its reverse
    count once, as pair choice takes only one of them."""
    used: Counter = Counter()
    taken: set[frozenset] = set()
    n = 0
    for pair in pairs:
        if frozenset(pair) in taken:
            continue
        use: Counter = Counter()
        for s in scns:
            band = rho_band(values[s.id, pair])
            if band is None:
                break
            use[rho_set(s), band] += 1
        else:
            if all(used[k] + m <= room[k] for k, m in use.items()):
                used.update(use)
                taken.add(frozenset(pair))
                n += 1
                if n == need:
                    break
    return n


@dataclass(frozen=True)
class RegionChange:
    """A region's new rectangle and what it does to the pairs (on their present routes)."""

    region: str
    old: tuple[float, float, float, float]
    new: tuple[float, float, float, float]
    axis: int
    scenarios: tuple[Scenario, ...]
    fitting: int
    example: tuple[Candidate, float] | None
    """A pair the change moves into a band with room and its new length inside regions."""

    @property
    def grows(self) -> bool:
        return self.size(self.new) > self.size(self.old)

    def size(self, rect) -> float:
        return rect[self.axis + 2] - rect[self.axis]


def region_change(scns, cands, pairs, room: Counter, need: int) -> RegionChange | None:
    """The smallest change of one region's depth along its aisle (in :data:`GRID` steps, every
    scenario of the group holding the same rectangle changed alike) after which ``need`` of the
    pairs fit bands with room, ρ recomputed on each pair's present shortest route and detour;
    None when no change of up to :data:`MAX_CHANGE` metres does."""
    routes = {
        (s.id, p): _segments(s, cands[s.id][p].parts.shortest.places) for s in scns for p in pairs
    }
    base = {(s.id, p): (cands[s.id][p].lo, cands[s.id][p].hi) for s in scns for p in pairs}
    best: RegionChange | None = None
    seen = set()
    for scn in scns:
        for rid, reg in scn.regions.items():
            if (rid, reg.rect) in seen:
                continue
            seen.add((rid, reg.rect))
            holders = tuple(s for s in scns if rid in s.regions and s.regions[rid].rect == reg.rect)
            axis = _axis(scn, rid)
            reach = _resized(reg.rect, axis, 2 * MAX_CHANGE)
            # Per pair: its length inside the other regions (fixed) and the route's segments
            # that the region can reach when it grows (the only ones its change affects).
            fixed, near = {}, {}
            for s in holders:
                others = [r.rect for q, r in s.regions.items() if q != rid]
                for p in pairs:
                    segs = routes[s.id, p]
                    fixed[s.id, p] = sum(clip_length(g, r) for g in segs for r in others)
                    near[s.id, p] = [g for g in segs if clip_length(g, reach) > 0]
            length = reg.rect[axis + 2] - reg.rect[axis]
            for sign in (1, -1):
                top = MAX_CHANGE if sign > 0 else length - MIN_DEPTH
                for k in range(1, int(top / GRID + 1e-9) + 1):
                    delta = sign * k * GRID
                    if best is not None and k * GRID >= abs(
                        best.size(best.new) - best.size(best.old)
                    ):
                        break
                    new = _resized(reg.rect, axis, delta)
                    values = dict(base)
                    for s in holders:
                        for p in pairs:
                            inside = fixed[s.id, p] + sum(
                                clip_length(g, new) for g in near[s.id, p]
                            )
                            c = cands[s.id][p]
                            if inside <= 1e-6:
                                values[s.id, p] = NO_RHO  # it crosses no region: no band
                                continue
                            hi = c.parts.extra / inside
                            values[s.id, p] = (c.lo * hi / c.hi, hi)
                    n = _fitting(scns, pairs, values, room, need)
                    if n >= need:
                        best = RegionChange(
                            rid,
                            reg.rect,
                            new,
                            axis,
                            holders,
                            n,
                            _example(holders[0], pairs, cands, base, values, room),
                        )
                        break
    return best


Segment = tuple[float, float, float, float]


def _segments(scn: Scenario, places) -> list[Segment]:
    pos = [scn.map.position(p) for p in places]
    return [(*a, *b) for a, b in pairwise(pos)]


def clip_length(seg: Segment, rect) -> float:
    """The length of a straight segment inside an axis-aligned rectangle, boundary included
    (Liang–Barsky clipping: the hint tries hundreds of rectangles per pair)."""
    x0, y0, x1, y1 = seg
    dx, dy = x1 - x0, y1 - y0
    lo, hi = 0.0, 1.0
    for p, q in ((-dx, x0 - rect[0]), (dx, rect[2] - x0), (-dy, y0 - rect[1]), (dy, rect[3] - y0)):
        if p == 0:
            if q < 0:
                return 0.0
        elif p < 0:
            lo = max(lo, q / p)
        else:
            hi = min(hi, q / p)
    return (hi - lo) * math.hypot(dx, dy) if hi > lo else 0.0


NO_RHO = (0.0, math.inf)
"""The (lo, hi) of a pair a change leaves with no length inside regions: a range across
every band, so :func:`rho_band` gives it none (the pair would break condition (a); as
(inf, inf) it counted in 'never' and the example's length inside was 0)."""

MAX_CHANGE = 12.0
"""Metres: the most a hint lengthens a region by."""

MIN_DEPTH = 0.2
"""Metres: the least a hint leaves of a region's depth along its aisle."""


def _example(scn, pairs, cands, before, after, room) -> tuple[Candidate, float] | None:
    """A pair of ``scn`` the change moves from outside the bands with room into one of them."""
    which = rho_set(scn)
    for p in pairs:
        if not 0 < after[scn.id, p][1] < math.inf:
            continue  # no detour (ρ 0) or no length inside: no metres to quote
        old, new = rho_band(before[scn.id, p]), rho_band(after[scn.id, p])
        if new is not None and new != old and room[which, new] > 0:
            c = cands[scn.id][p]
            return c, c.parts.extra / after[scn.id, p][1]
    return None


def _name(pair) -> str:
    return " → ".join(str(p) for p in pair)


def _pairs(n: int) -> str:
    return f"{n} pair" if n == 1 else f"{n} pairs"


def _nth(n: int) -> str:
    return f"{n}{'th' if 10 <= n % 100 <= 20 else {1: 'st', 2: 'nd', 3: 'rd'}.get(n % 10, 'th')}"


def _region_text(change: RegionChange, scn: Scenario) -> str:
    also = [f"s{s.number}" for s in change.scenarios if s is not scn]
    shared = f" (and in {', '.join(also)}, which shares it)" if also else ""
    xy = "xy"[change.axis]
    text = (
        f"make region {change.region!r}{shared} {'deeper' if change.grows else 'shallower'} "
        f"along {xy} ({change.size(change.old):.2f} → {change.size(change.new):.2f} m): "
        f"rect [{', '.join(f'{v:g}' for v in change.new)}], after which {change.fitting} "
        "pairs fit the bands (counted on their present routes"
    )
    if change.example is not None:
        c, inside = change.example
        text += (
            f"; e.g. {_name(c.pair)} runs {inside:.2f} m inside regions, now "
            f"{c.parts.inside:.2f} m, with its detour {c.parts.extra:.2f} m longer: "
            f"ρ {c.hi:.2f} → {c.parts.extra / inside:.2f}"
        )
    return text + ")"


def _detour_text(scn: Scenario, worst: Candidate, band: str, direction: str, count: int) -> str:
    """The other way: change the detour's extra length, for the pair that needs most."""
    lo_edge, hi_edge = LIMITS[band]
    what = "the detour" if scn.detour_right else "the route around the regions"
    pair = f"the {_nth(count)}, {_name(worst.pair)}, is {worst.parts.extra:.2f} m longer now"
    if direction == "down":
        assert hi_edge is not None  # ρ falls only to a band's upper edge
        most = (hi_edge - AIM) * worst.parts.inside
        floor = max(DETOUR_MIN_METRES, DETOUR_MIN_RATIO * worst.parts.shortest.length)
        if scn.detour_right and most < floor:
            return (
                f"a cheaper detour cannot do it ({pair}: band {band!r} needs it at most "
                f"{most:.2f} m longer, condition b at least {floor:.2f} m)"
            )
        return (
            f"make {what} cheaper: at most {most:.2f} m longer than the shortest route for "
            f"{_pairs(count)} ({pair}, with {worst.parts.inside:.2f} m inside regions)"
        )
    assert lo_edge is not None  # ρ rises only to a band's lower edge
    least = (lo_edge + AIM) * worst.parts.extra / worst.lo
    return (
        f"make {what} dearer: at least {least:.2f} m longer than the shortest route for "
        f"{_pairs(count)} ({pair})"
    )


def group_hints(choice, caps) -> list[Hint]:
    """What to change so that enough of a failed group's pairs fall in bands with room: at
    most one hint per scenario.

    Two ways, each computed from the pairs that meet every condition: the smallest change of
    one region's depth after which enough pairs fit (:func:`region_change`), and, per
    scenario, how much cheaper or dearer the detour must be for the pairs that must change
    band when pairs get bands greedily, least change first (:func:`_assign`).
    """
    from cors.benchmark.problems import PAIRS_PER_SCENARIO as need

    scns = [s for s in choice.group if rho_set(s) is not None]
    if not scns:
        return []
    cands = {s.id: {c.pair: c for c in candidates(s, choice.passing)} for s in scns}
    pairs = [p for p in choice.passing if all(p in cands[s.id] for s in scns)]
    room: Counter = Counter(
        {(w, b): max(0, caps.get(w, 0) - choice.before[w, b]) for w in RHO_SETS for b in BAND_NAMES}
    )
    given = _assign(scns, cands, pairs, room, need)
    change = region_change(scns, cands, pairs, room, need)
    out = []
    for j, scn in enumerate(scns):
        mine = list(cands[scn.id].values())
        rooms = ", ".join(f"{b} {room[rho_set(scn), b]}" for b in BAND_NAMES)
        where = ", ".join(f"{k} {n}" for k, n in band_counts(mine).items() if n)
        head = (
            f"the environment's {rho_set(scn)} bands have room for {rooms} "
            f"more pairs, and its {len(mine)} candidate pairs are {where or 'none'}"
        )
        moves: dict[tuple[str, str], list] = {}
        for i, combo in given.items():
            band, factor, direction = combo[j]
            if factor != 1.0:
                moves.setdefault((band, direction), []).append(cands[scn.id][pairs[i]])
        steps, direction, count = [], "", 0
        if change is not None and change.scenarios[0] is scn:
            steps.append(_region_text(change, scn))
            direction = "down" if change.grows else "up"
        if moves:
            (band, way), moved = max(moves.items(), key=lambda kv: len(kv[1]))
            worst = max(moved, key=lambda c: abs(math.log(_factor(c, band))))
            steps.append(_detour_text(scn, worst, band, way, len(moved)))
            direction, count = direction or way, len(moved)
        if len(given) < need and not steps:
            steps.append(
                f"too few for {need} pairs of this group whatever their ρ: the groups before "
                "take the room, so give some of their pairs other bands"
            )
        if not steps:
            continue
        lead = {"down": "ρ too high: ", "up": "ρ too low: "}.get(direction, "")
        if direction == "down" and all(c.lo > MIDDLE[1] for c in mine):
            lead += f"every candidate pair has ρ ≥ {min(c.lo for c in mine):.2f}; "
        elif direction == "up" and all(c.hi < MIDDLE[0] for c in mine):
            lead += f"every candidate pair has ρ ≤ {max(c.hi for c in mine):.2f}; "
        text = f"s{scn.number}: {lead}{head}: " + "; or ".join(steps)
        region = change if change is not None and change.scenarios[0] is scn else None
        out.append(
            Hint(
                scn,
                direction,
                count,
                text,
                region.region if region else None,
                region.new if region else None,
            )
        )
    return out


def band_counts(cands: list[Candidate]) -> dict[str, int]:
    counts = Counter(c.band or "refused" for c in cands)
    return {k: counts[k] for k in (*BAND_NAMES, "refused")}


def _rho_refusals(choice) -> Counter:
    """Per scenario number, how often pair choice refused a pair for its ρ."""
    out: Counter = Counter()
    for why, n in choice.why.items():
        head, _, rest = why.partition(": ")
        if "ρ" in rest:
            out[int(head[1:])] += n
    return out


def next_step(choice, rules: str, caps, *, pointer: bool = True) -> str:
    """The best next step for a group whose pairs fell short (the plain build's message): the
    hint that changes a region if there is one, else the one for the most refused scenario;
    with ``pointer``, ending with where to see more (``--explain``)."""
    from cors.benchmark.problems import PAIRS_PER_SCENARIO

    more = "; run with --explain for the {}" if pointer else ""

    if len(choice.passing) < PAIRS_PER_SCENARIO or rules == "v1":
        top = choice.why.most_common(1)
        cause = f"'{top[0][0]}' ({top[0][1]}×)" if top else "none recorded"
        return (
            f"only {len(choice.passing)} pairs meet every condition; the most common failure, "
            f"{cause}, is the one to change (docs/benchmark.md, 'Endpoint pairs and the "
            f"conditions they meet')" + more.format("counts per condition")
        )
    hints = group_hints(choice, caps)
    if not hints:
        return "no one change found: see the ρ histogram" + more.format("ρ histogram")
    refusals = _rho_refusals(choice)
    best = max(hints, key=lambda h: (h.rect is not None, refusals[h.scenario.number]))
    return best.text + more.format("ρ histogram")
