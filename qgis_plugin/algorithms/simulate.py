"""rivercover:simulate: the time to drive a saved plan, leg by leg, under the core's current model."""
from __future__ import annotations

import numpy as np
from qgis.core import QgsProcessing, QgsProcessingOutputBoolean, QgsWkbTypes

from ..parameters import values_of
from ..qgis_io import BOOL, DOUBLE, INT, STRING, feature, fields, polyline, utm_crs
from .base import RiverCoverAlgorithm


class SimulateAlgorithm(RiverCoverAlgorithm):
    NAME = "simulate"
    DISPLAY = "Simulate a saved plan"
    OPTIONS = "SIMULATE"
    GROUP_ID = "planning"
    INTRO = (
        "<p>Drives a saved plan, or the mission file that flew (.waypoints, .plan, with its line <b>SPACING</b>), "
        "in simulation, as <code>rivercover simulate</code>: the vehicle holds its track at "
        "<b>VEHICLE_SPEED</b> through the water and crabs into the cross-current of the current model (by "
        "default the geometric bend-flow model of the reach; or CURRENT_RASTER, CURRENT_POINTS); heading "
        "changes at the waypoints cost time at <b>TURN_RATE</b>. Where the current beats the vehicle a leg is "
        "infeasible. <b>LEGS</b>: each leg with its length, travel and turn time and whether it can be driven. "
        "Results: TIME_S (total), TRAVEL_S, TURN_S, FEASIBLE, COVERAGE, ON_LAND_M.</p>"
    )

    def define(self):
        self.add_layer_output("LEGS", "Simulated legs", QgsProcessing.TypeVectorLine)
        self.add_number_outputs(("TIME_S", "Total time (s)"), ("TRAVEL_S", "Travel time (s)"), ("TURN_S", "Turn time (s)"),
                                ("COVERAGE", "Coverage of the reach"), ("ON_LAND_M", "Metres on land"),
                                ("LENGTH_M", "Path length (m)"))
        self.addOutput(QgsProcessingOutputBoolean("FEASIBLE", "Every leg can be driven"))

    def check(self, parameters, context):
        return self.check_ends(parameters, context)

    def perform(self, parameters, context, feedback):
        from rivercover_core import pipeline
        from rivercover_core.mission.flown_plan import load_plan
        from rivercover_core.objectives.summary import summary

        values = values_of(self, self.help_options(), parameters, context)
        plan = load_plan(values.plan, values.spacing)
        progress = self.progress(feedback)
        with self.cancellable(feedback):
            river = self.river(parameters, context, feedback, progress.part(0.0, 0.2), epsg=plan.epsg)
            channel = pipeline.reach_channel(river, values, progress=progress.part(0.2, 0.6))
            progress(0.6, "simulating")
            sim = summary(plan, channel, pipeline.current_of(channel, values), pipeline.vehicle_of(values),
                          legs=True, step=values.step)
        for note in sim.get("warnings", []):
            self.warn(feedback, note)
        spec = fields(("seq", INT), ("kind", STRING), ("pass_id", INT), ("direction", STRING), ("length_m", DOUBLE),
                      ("time_s", DOUBLE), ("turn_s", DOUBLE), ("current_along_m_s", DOUBLE), ("feasible", BOOL))
        sink, legs_id = self.sink(parameters, "LEGS", context, spec, QgsWkbTypes.LineString, utm_crs(plan.epsg),
                                  "passes", "Simulated legs")
        self.add_features(sink, [
            feature(spec, polyline(plan.legs[r["seq"]].coords),
                    [r["seq"], r["kind"], r["pass_id"], r["direction"], r["length_m"], r["time_s"], r["turn_s"],
                     r["along_current_m_s"], bool(r["feasible"])])
            for r in sim["legs"] if len(plan.legs[r["seq"]].coords) >= 2])
        feedback.pushInfo(f"{plan.method}: {sim['time']} for {sim['length_m']:,.0f} m "
                          f"({'feasible' if sim['feasible'] else 'NOT feasible'}), coverage "
                          f"{'not measured' if sim['coverage'] is None else format(sim['coverage'], '.1%')}"
                          + (f"; start {sim['start_time']}, end {sim['end_time']}" if sim.get("start_time") else ""))
        feedback.setProgress(100)
        total = sim.get("time_s")
        return {"LEGS": legs_id, "TIME_S": total, "TRAVEL_S": sim.get("travel_s"), "TURN_S": sim.get("turn_s"),
                "COVERAGE": sim.get("coverage"), "ON_LAND_M": sim.get("on_land_m"), "LENGTH_M": sim.get("length_m"),
                "FEASIBLE": bool(sim.get("feasible")) and total is not None and bool(np.isfinite(total))}
