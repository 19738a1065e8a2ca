"""Optimal, stage 1: the pieces of the reach.

Takes the channel, its width clusters and meander segments and the request's options (piece_length, cuts,
passes); gives the chain of `Piece`s, each with its pass-count options and the line fractions (lanes and
slack lines) its states may drive. The constants every later stage shares (NOT_LANE, WIDE_LANES, SAFE_BLOCK)
are declared here.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ...passes import strip_fraction
from ....model.segments import (ISLAND_MARGIN_WIDTHS, island_spans, meander_segments, lanes_needed, off_islands,
                                width_clusters)
from ..mcover import even


PIECE_WIDTHS = 1.5  # default piece length, in median widths
PIECE_TURN_RADII = 8.0  # and at least this many turn radii: a piece boundary where lanes change costs turning
# at both ends of its joins, which on a narrow river (25 m at 8 m spacing, 37 m pieces) outweighed all the
# pieces saved (18 h 46 m against L-cover's 16 h 25 m)
ZONE_WIDTHS = 0.25  # end-zone length, in median widths (M-cover's crossing half-length)
ZONE_SHARE = 0.3  # and at most this share of its piece's length
# per piece, the lane subsets above MAX_STATES are narrowed (reported in the plan); the search passes on
# BEAM states a piece (the cheapest so far, joins below bounded); on wide water a pass-through moves at
# most MAX_JUMP_SPACINGS across (None: any). Declared with the plan options (options.py).
WIDE_LANES = 8  # pieces with more lanes than this are wide water
SLACK_SHARE = 0.5  # a slack line lies this share of the outermost lane's offset from its bank
SLACK_CLEARANCES = 1.5  # and at least this many clearances off it (the survey lanes keep one)
NOT_LANE = -1
SAFE_BLOCK = 32  # pieces whose survey water is clipped from one block's


@dataclass(frozen=True)
class Piece:
    index: int
    s0: float
    s1: float
    h: float  # end-zone length at each end
    cluster: int
    ks: tuple[int, ...]  # pass-count options
    lines: tuple[float, ...]  # lane fractions from the right bank over all options (and slack lines), ascending
    side: int  # inner bank of its bend (segments.LEFT_INNER / RIGHT_INNER / STRAIGHT), for labels
    slack: tuple[int, ...] = ()  # line indices of the slack-water lines near each bank (upstream deadheads)

    def lanes(self, k: int) -> list[int]:
        """Line indices of the k lanes, from the right bank."""
        return [self.lines.index(strip_fraction(j, k)) for j in range(k)]


def piece_cuts(channel, clusters, bends, options: dict, min_step: float = 0.0) -> np.ndarray:
    """Chainages cutting the reach into pieces: the cluster and bend ends, then every piece_length
    (default the longer of PIECE_WIDTHS median widths and `min_step`) between them (or the `cuts`
    option's chainages)."""
    if options.get("cuts") is not None:
        cuts = np.unique(np.r_[0.0, np.asarray(options["cuts"], float), channel.length])
        return cuts[(cuts >= 0) & (cuts <= channel.length)]
    keys = np.unique(np.r_[[c.s0 for c in clusters], [b.s0 for b in bends], channel.length])
    width_step = PIECE_WIDTHS * channel.median_width
    margin = ISLAND_MARGIN_WIDTHS * channel.median_width
    islands = island_spans(channel, margin)
    cuts = [keys[0]]
    for a, b in zip(keys[:-1], keys[1:]):
        # the turn radii make a piece no longer than half its stretch: a short bend of a small river laid
        # as one piece lost coverage (a 10 m river at 1.9 m spacing: 95.9% against 96.2% in two pieces)
        step = float(options.get("piece_length") or max(width_step, min(min_step, 0.5 * (b - a))))
        n = max(1, int(np.ceil((b - a) / step - 1e-9)))
        between = off_islands(a + (b - a) * np.arange(1, n) / n, islands, a + margin, b - margin)
        cuts.extend([*between, b])
    cuts = np.asarray(cuts)
    cuts[-1] = channel.length
    return cuts[np.r_[True, np.diff(cuts) > 1e-6]]


def pass_counts(channel, spacing: float, cluster, bend, forced=None, widths=None) -> tuple[int, ...]:
    """A piece's pass-count options: its cluster's (L-cover), that rounded up to even (LM-cover) and its bend's
    even count (M-cover) where that is no fewer than its cluster's; or the `passes` option's. Each holds the
    spacing at every station of the piece: the cluster's count holds it over the whole cluster (segments.
    width_clusters), and the bend's, over the bend (lanes_needed). On wide water (more than WIDE_LANES) the
    cluster's count only: one lane more changes little there, and every option's lanes are laid, clipped and
    routed round islands (a piece's own count above its cluster's, wide_pass_count, is no longer needed: the
    cluster's holds the spacing over the piece). `widths`: what the counts read (default the water's; a depth
    layout's lane widths)."""
    if forced:
        return tuple(sorted({int(k) for k in np.atleast_1d(forced)}))
    widths = channel.width if widths is None else widths
    if spacing >= float(widths.max()):
        return (1,)
    if cluster.k > WIDE_LANES:
        return (cluster.k,)
    sel = (channel.s >= bend.s0) & (channel.s <= bend.s1)
    k_bend = even(lanes_needed(widths[sel], spacing)) if sel.any() else even(cluster.k)
    return tuple(sorted(k for k in {cluster.k, even(cluster.k), k_bend} if k >= cluster.k))


def slack_fractions(channel, s0: float, s1: float, k: int, clearance: float) -> tuple[float, ...]:
    """The lines an upstream deadhead of a k-lane option drives near each bank, out of the current: halfway
    from the outermost lane to the bank, at least SLACK_CLEARANCES clearances off it (the bank's own water is
    the slowest: u ~ h^(2/3)); none where that is not nearer the bank than the lane by a fifth of its offset."""
    sel = (channel.s >= s0) & (channel.s <= s1)
    width = float(np.median(channel.width[sel])) if sel.any() else float(channel.at(0.5 * (s0 + s1), "width"))
    outer = 0.5 / k
    f = max(SLACK_SHARE * outer, SLACK_CLEARANCES * clearance / max(width, 1e-9))
    return () if f > 0.8 * outer else (f, 1.0 - f)


def make_pieces(channel, spacing: float, options: dict, widths=None, turn_radius: float = 0.0,
                clearance: float | None = None) -> list[Piece]:
    clusters = width_clusters(channel, spacing, min_length=options.get("min_cluster_length"), widths=widths)
    bends = meander_segments(channel, min_length=options.get("min_segment_length"))
    cuts = piece_cuts(channel, clusters, bends, options, PIECE_TURN_RADII * turn_radius)
    zone = ZONE_WIDTHS * channel.median_width
    pieces = []
    for i, (a, b) in enumerate(zip(cuts[:-1], cuts[1:])):
        mid = 0.5 * (a + b)
        cluster = next((c for c in clusters if c.s0 <= mid <= c.s1), clusters[-1])
        bend = next((c for c in bends if c.s0 <= mid <= c.s1), bends[-1])
        ks = pass_counts(channel, spacing, cluster, bend, options.get("passes"), widths)
        # only odd pass counts have a deadhead; on wide water pass-throughs move at most max_jump across, which
        # would tie a deadhead on the bank to the lanes beside it (the wide analogue: 14 min slower)
        odd = [k for k in ks if k % 2] if max(ks) <= WIDE_LANES else []
        slack = (slack_fractions(channel, float(a), float(b), max(odd), clearance)
                 if clearance is not None and odd else ())
        lines = tuple(sorted({strip_fraction(j, k) for k in ks for j in range(k)} | set(slack)))
        pieces.append(Piece(index=i, s0=float(a), s1=float(b), h=float(min(zone, ZONE_SHARE * (b - a))),
                            cluster=cluster.index, ks=ks, lines=lines, side=bend.side,
                            slack=tuple(lines.index(f) for f in slack)))
    return pieces
