"""Route coordinates: distance along a vehicle's route [m], from the start of its first edge.

A vehicle's coordinate is its depart lane position plus SUMO's odometer (VAR_DISTANCE), which
counts the short internal junction lanes too; edge starts here include them the same way.
"""

from __future__ import annotations

import numpy as np


class RouteGeometry:
    """Edge start coordinates and trainStop positions along routes, cached per route."""

    def __init__(self, api):
        self.api = api
        self._cache: dict[tuple[str, ...], dict] = {}
        self._bidi_of: dict[str, str] = {}
        # Rail signals: (incoming lane, outgoing lane) -> (signal id, link index), and the
        # contested ones: links whose block another route may enter other than through them
        # (their outgoing lane is entered from more than one lane: a merge; their junction
        # lane crosses another train's: a diamond, a scissors; their outgoing track is used
        # both ways: a bidi pocket or platform). Behind its leader a follower passes those
        # only when no train outside its convoy wants or holds the block (docs/coupling.md).
        self.signal_of: dict[tuple[str, str], tuple[str, int]] = {}
        into: dict[str, set[str]] = {}
        via_of: dict[tuple[str, str], str] = {}
        for tls in api.trafficlight.getIDList():
            for index, links in enumerate(api.trafficlight.getControlledLinks(tls)):
                for link in links:
                    self.signal_of.setdefault((link[0], link[1]), (tls, index))
                    into.setdefault(link[1], set()).add(link[0])
                    via_of.setdefault((link[0], link[1]), link[2])
        self._came_from = self._junction_entries()
        self.contested_signals = {
            sig
            for (i, o), sig in self.signal_of.items()
            if len(into.get(o, ())) > 1
            or self._foes_from_elsewhere(via_of.get((i, o), ""))
            or api.lane.getBidiLane(o) != ""
        }
        self.conflict_vias = self._unsignalled_conflicts()
        # Stopping places by edge: (stop id, start pos, end pos) on its lane.
        self._stops_on: dict[str, list[tuple[str, float, float]]] = {}
        for sid in api.busstop.getIDList():
            edge = api.lane.getEdgeID(api.busstop.getLaneID(sid))
            self._stops_on.setdefault(edge, []).append(
                (sid, api.busstop.getStartPos(sid), api.busstop.getEndPos(sid))
            )

    def _unsignalled_conflicts(self) -> set[str]:
        """The junction lanes that no rail signal controls and that a train from another lane
        may occupy at the same time (a merge or a crossing at a ``priority`` node; not a
        split, whose branches SUMO lists as foes of each other from one lane)."""
        controlled = set(self.signal_of)
        candidates = [
            via for via, (lane, out) in self._came_from.items() if (lane, out) not in controlled
        ]
        # The junction lanes a foe occupies while it crosses (its rear included: occupancy).
        self.foe_lanes: dict[str, tuple[str, ...]] = {}
        for via in candidates:
            foes = self._foes_from_elsewhere(via)
            if foes:
                self.foe_lanes[via] = foes
        return set(self.foe_lanes)

    def _junction_entries(self) -> dict[str, tuple[str, str]]:
        """First junction lane of every link -> (its incoming lane, its outgoing lane)."""
        lanes = self.api.lane
        came_from = {}
        for lane in lanes.getIDList():
            if lane.startswith(":"):
                continue
            for link in lanes.getLinks(lane):
                if link[4].startswith(":"):
                    came_from[link[4]] = (lane, link[0])
        return came_from

    def _foes_from_elsewhere(self, via: str) -> tuple[str, ...]:
        """The junction lanes crossing ``via`` that trains from another incoming lane take
        (a split's branches, foes of each other from one lane, are none)."""
        if not via.startswith(":") or via not in self._came_from:
            return ()
        own = self._came_from[via][0]
        return tuple(
            foe
            for foe in self.api.lane.getInternalFoes(via)
            if self._came_from.get(foe, (own,))[0] != own
        )

    def _via_chain(self, lane: str, next_edge: str) -> list[str]:
        """The internal junction lanes from ``lane`` into ``next_edge``, in driving order."""
        lanes = self.api.lane
        for link in lanes.getLinks(lane):
            if lanes.getEdgeID(link[0]) != next_edge:
                continue
            out, current = [], link[4]
            for _ in range(16):  # internal lanes chain at most a few times
                if not current.startswith(":"):
                    break
                out.append(current)
                nxt = lanes.getLinks(current)
                current = nxt[0][0] if nxt else ""
            return out
        return []

    def _via_lanes(self, lane: str, next_edge: str) -> list[tuple[float, float]]:
        """(length [m], speed limit [m/s]) of the internal junction lanes from ``lane`` into
        ``next_edge``: a curve inside a junction may have a lower limit than both edges."""
        lanes = self.api.lane
        return [
            (lanes.getLength(via), lanes.getMaxSpeed(via))
            for via in self._via_chain(lane, next_edge)
        ]

    def coordinate(self, info: dict, index: int, lane: str, lane_pos_m: float) -> float:
        """Route coordinate [m] (in ``info``'s frame) of a vehicle at ``lane_pos_m`` on
        ``lane``, ``index`` being its route index (an internal lane: the junction after it)."""
        start = info["index_start"][index]
        if not lane.startswith(":"):
            return start + lane_pos_m
        edges = info["edges"]
        s = start + self.api.lane.getLength(f"{edges[index]}_0")
        if index + 1 < len(edges):
            for via in self._via_chain(f"{edges[index]}_0", edges[index + 1]):
                if via == lane:
                    break
                s += self.api.lane.getLength(via)
        return s + lane_pos_m

    def lane_at(self, info: dict, s_m: float) -> tuple[str, float] | None:
        """(lane, lane position [m]) of route coordinate ``s_m`` of ``info``; None off the
        route. A coordinate inside a junction gives its internal lane."""
        starts, edges = info["index_start"], info["edges"]
        i = int(np.searchsorted(starts, s_m, side="right")) - 1
        if i < 0:
            return None
        lane = f"{edges[i]}_0"
        rest = s_m - starts[i]
        length = self.api.lane.getLength(lane)
        if rest <= length or i + 1 >= len(edges):
            return (lane, rest) if rest <= length else None
        rest -= length
        for via in self._via_chain(lane, edges[i + 1]):
            via_length = self.api.lane.getLength(via)
            if rest <= via_length:
                return via, rest
            rest -= via_length
        return f"{edges[i + 1]}_0", max(rest, 0.0)

    def station_positions(self) -> dict[str, float]:
        """Station id -> platform end coordinate on the first route seen that serves it [m]."""
        positions: dict[str, float] = {}
        for info in self._cache.values():
            for sid, _, end in info["stations"]:
                positions.setdefault(sid, end)
        return positions

    def route(self, edges: tuple[str, ...]) -> dict:
        """{'index_start': [s of the i-th edge], 'end': s_end,
        'stations': [(id, s_start, s_end)],
        'limits': [(s, speed limit [m/s]) where the limit changes],
        'signals': [(stop line s, signal id, link index)],
        'junctions': [stop line s before an unsignalled conflict],
        'junction_vias': [the junction lane each of those leads into], 'edges': edges,
        'repeats': whether the route passes an edge twice (a loop: two trains on it may be
        laps apart in its coordinates while one is right behind the other on the track),
        'reversal_index': indices of the edges on which the route reverses (the next edge is
        their bidi twin: a pocket or a platform the train turns back in),
        'reversals': the start coordinate of each of those edges}.

        Along a route that reverses, coordinates run on through the reversal as SUMO's
        odometer does: the reverse edge starts where its twin ends, so the front of a train
        that reverses at lane position p on an edge of length L (its front and rear swap)
        moves at once from s + p to s + 2 L - p + its length (s: the twin's start)."""
        if edges in self._cache:
            return self._cache[edges]
        s = 0.0
        limits: list[tuple[float, float]] = []  # (start coordinate, speed limit) changes

        def limit_from(start: float, limit: float) -> None:
            if not limits or limits[-1][1] != limit:
                limits.append((start, limit))

        index_starts: list[float] = []  # start of the i-th edge of the route
        signals: list[tuple[float, str, int]] = []  # (stop line [m], signal id, link index)
        junctions: list[float] = []  # stop lines before unsignalled conflicts [m]
        junction_vias: list[str] = []  # ... and the junction lane each leads into
        reversal_index = [i for i in range(len(edges) - 1) if self.bidi(edges[i]) == edges[i + 1]]
        for i, edge in enumerate(edges):
            index_starts.append(s)
            lane = f"{edge}_0"
            limit_from(s, self.api.lane.getMaxSpeed(lane))
            s += self.api.lane.getLength(lane)
            if i + 1 < len(edges):
                sig = self.signal_of.get((lane, f"{edges[i + 1]}_0"))
                if sig is not None:
                    signals.append((s, *sig))
                elif self.conflict_vias:
                    via = next(iter(self._via_chain(lane, edges[i + 1])), "")
                    if via in self.conflict_vias:
                        junctions.append(s)
                        junction_vias.append(via)
                for length, limit in self._via_lanes(lane, edges[i + 1]):
                    limit_from(s, limit)
                    s += length
        # A station on an edge the route passes twice (a loop) is on the route twice.
        stations = sorted(
            (
                (sid, index_starts[i] + a, index_starts[i] + b)
                for i, edge in enumerate(edges)
                for sid, a, b in self._stops_on.get(edge, ())
            ),
            key=lambda x: x[2],
        )
        info = {
            "index_start": index_starts,
            "end": s,
            "stations": stations,
            "limits": limits,
            "signals": signals,
            "junctions": junctions,
            "junction_vias": junction_vias,
            "edges": edges,
            "repeats": len(set(edges)) < len(edges),
            "reversal_index": reversal_index,
            "reversals": [index_starts[i] for i in reversal_index],
        }
        self._cache[edges] = info
        return info

    def bidi(self, edge: str) -> str:
        """The edge's bidi twin (the same track the other way), or ""."""
        if edge not in self._bidi_of:
            self._bidi_of[edge] = self.api.edge.getBidiEdge(edge)
        return self._bidi_of[edge]


def shifted(info: dict, delta_m: float) -> dict:
    """A route's coordinates moved by ``delta_m`` [m]: a vehicle given a new route mid-run keeps
    its coordinate where it is, so its history, packets in flight and gaps stay continuous."""
    if delta_m == 0.0:
        return info
    return {
        "index_start": [x + delta_m for x in info["index_start"]],
        "end": info["end"] + delta_m,
        "stations": [(sid, a + delta_m, b + delta_m) for sid, a, b in info["stations"]],
        "limits": [(x + delta_m, v) for x, v in info["limits"]],
        "signals": [(x + delta_m, tls, k) for x, tls, k in info["signals"]],
        "junctions": [x + delta_m for x in info["junctions"]],
        "junction_vias": info["junction_vias"],
        "edges": info["edges"],
        "repeats": info["repeats"],
        "reversal_index": info["reversal_index"],
        "reversals": [x + delta_m for x in info["reversals"]],
    }


def padded(rows: list[list[tuple]], fills: tuple) -> tuple[np.ndarray, ...]:
    """Ragged per-vehicle lists of tuples as padded 2-D arrays, one per tuple field.

    ``fills`` gives each field's padding value (its dtype follows: a str fill makes an object
    array). At least one column, so empty lists still index.
    """
    width = max([len(r) for r in rows] + [1])
    out = [
        np.full((len(rows), width), fill, dtype=object if isinstance(fill, str) else float)
        for fill in fills
    ]
    for i, row in enumerate(rows):
        for k, values in enumerate(row):
            for a, v in zip(out, values, strict=True):
                a[i, k] = v
    return tuple(out)


def widen(rows: np.ndarray, width: int, fill=np.inf) -> np.ndarray:
    """A padded 2-D array (one row per vehicle) padded with ``fill`` to ``width`` columns."""
    if rows.shape[1] >= width:
        return rows
    extra = np.full((rows.shape[0], width - rows.shape[1]), fill, dtype=rows.dtype)
    return np.concatenate([rows, extra], axis=1)


def station_arrays(infos: list[dict]):
    """Per vehicle padded arrays of station ids, platform start and end coordinates."""
    return padded([i["stations"] for i in infos], ("", np.inf, np.inf))
