"""Optimal: the L-/M-cover passes, ordered for the least survey time under a current model.

The search space (a family of tours that holds the structure of L-cover, M-cover and LM-cover):

* Pieces. The reach is cut at the width-cluster ends (L-cover), at the meander-segment ends (M-cover)
  and every `piece_length` (default 1.5 median widths, at least 8 turn radii) between them. A piece takes k lanes at the
  centres of k equal strips, with k from its width cluster (as L-cover), that k rounded up to even
  (as LM-cover) or its bend's even count (as M-cover); so the passes and coverage are theirs, and each count
  keeps the lanes at most a spacing apart at every station of the piece (the spacing is a maximum).
* Traversals. A closed tour drives every piece as often up as down, so a piece with k lanes is driven
  2R times, R = ceil(k / 2): R times up and R times down, in slots r = 0..R-1. With k odd one slot-0
  traversal is a deadhead, as L-cover's return along the centre: downstream on one of the lane lines,
  upstream on a slack line near either bank where the current is weakest (halfway from the outermost
  lane to the bank, at least 1.5 clearances off it; lane lines where there is no room or on wide water).
  A piece's state says which lanes go up and which down, in which slots (each side in lateral order,
  from the left or from the right bank) and, for odd k, which line and direction the deadhead takes.
* Rounds. Round r is a loop: up through a run of pieces on their up-slot r lanes, back down on their
  down-slot r lanes; round r + 1 loops are nested in round r ones and entered where the round-r
  sweep reaches their downstream end (M-cover's nesting). At the boundary between two pieces the
  first p rounds pass through and the others turn (1 <= p <= min(R_above, R_below)): p = 1
  everywhere is L-cover's cluster-by-cluster order, p as large as it can be is M-cover's.
* Joins. Every lane runs between end zones of length h (a quarter width) at both ends of its piece;
  the zones belong to the joins: a pass-through is a line from one lane to the next across the
  boundary (straight on when they are the same line, a diagonal crossing when not), a turn runs the
  zones to the boundary and crosses the section there.

Where segments begin and end and where the boat crosses are therefore the boundaries at which the
up/down assignment changes, chosen by the optimiser at the resolution of a piece.

The time of a tour is a sum of parts each of which depends on one piece's state (its lanes' middles)
or on the states of two neighbouring pieces and the p between them (the joins, with the turning at
their ends): each part is timed once by the simulator on its exact geometry, and a dynamic program over
the chain of pieces (Viterbi, states x states per boundary, minimised over p) finds the least total.
The plan is then built from the same geometry, so its simulated time is the optimum found. The whole
search is exact over this family (tests enumerate every assignment of small instances); the planner
narrows it in three places and says so (plan.details.search): a beam (each piece passes on its BEAM
states of least time so far plus a bound of their joins below; the same optimum as the whole search on
the real reaches), the lane splits of wide pieces (more than MAX_STATES states: blocks, bank blocks,
alternations; pass-throughs there move at most MAX_JUMP_SPACINGS across, so the zones stay surveyed),
and joins that would cross land (left out unless a line would have no join at all). The plan's search also
rules out pass-throughs that cross at a boundary (they leave water unswept; not on wide water) and joins
that leave two neighbouring survey lines more than a spacing apart there (spread_apart: the spacing is a
maximum; worked out once for every pair of states of two kinds of piece), and is never slower than the
family's best L-cover-like tour (lcover_solution) where one keeps to those rules. lower_bound()
is a time no tour of the family beats (a relaxation: each piece's best lanes and its own turns, the
joins between pieces at their cheapest lines), so bound_gap says how far the plan can be from the best.

A lane that the current makes impossible one way (V^2 < (c x t)^2 or ground speed <= 0) has an
infinite time that way: the optimum runs it the other way where it can, and the request gets a
warning naming the pass. A reach no tour can cover raises RiverCoverError.

Options (request.options): current (a currents model) or current_speed, depth, friction, gamma,
current_raster, current_points (default: the geometric model, Congaree defaults); vehicle (a
vehicle.Vehicle) or vehicle_speed, turn_rate; piece_length (m), cuts (explicit piece ends, m),
passes (force the pass counts), lane_deadheads (upstream deadheads on lane lines, not the slack lines),
max_states (per piece, default 3000), step (integration, m), beam
(default 64), max_jump (spacings a pass-through may move across on wide water, default 1; None: any).

The package holds these stages in this order, each module importing only the ones before it:
pieces -> states -> polylines, geometry -> timing, joins -> rules, tables -> search -> bound -> build.
"""
from .pieces import (NOT_LANE, PIECE_TURN_RADII, SLACK_CLEARANCES, ZONE_WIDTHS, Piece, make_pieces,
                     slack_fractions)
from .states import piece_states
from .polylines import RAMP_SLOPE, TO_ZONE, ramped
from .geometry import Geometry
from .timing import Timer, joined
from .joins import ISLANDS_ONLY, TURNS, join_blocks
from .rules import crossed, spread_apart
from .tables import build_tables, middle_tables, turn_floors
from .search import Solution, lcover_solution, solve
from .bound import joins_below, lower_bound
from .build import Problem, TourParts, joins_of, joins_routed, line_of, plan, prepare
from ....model.plan import TRANSIT
from ....options import OPTIMAL_BEAM as BEAM, OPTIMAL_MAX_JUMP as MAX_JUMP_SPACINGS, OPTIMAL_MAX_STATES as MAX_STATES

# plan is what planners.make_plan calls; the other names are the ones tests/ and bench/ reach through the
# package (test_optimal, test_threads, test_spacing_max, bench_colville_gaps)
