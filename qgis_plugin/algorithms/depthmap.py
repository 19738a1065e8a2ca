"""rivercover:depthmap: a depth map (mean and standard deviation) of the soundings over the water."""
from __future__ import annotations

import os

from ..parameters import values_of
from .base import RiverCoverAlgorithm
from .logoptions import log_options


class DepthMapAlgorithm(RiverCoverAlgorithm):
    NAME = "depthmap"
    DISPLAY = "Depth map from soundings"
    GROUP_ID = "survey"
    OPTIONS = "DEPTH"
    HELP = (
        "<p>Gaussian-process regression of the soundings of a survey log (or a sounding CSV: lon, lat, depth"
        "[, time]) over the river's water: band 1 the mean depth (m, positive down), band 2 its standard "
        "deviation, float32, nodata outside the water.</p>"
        "<p>The kernel is aligned with the channel when <b>UPSTREAM</b> and <b>DOWNSTREAM</b> are given (along "
        "and across the centreline), else with the soundings' principal axis. A share <b>HOLDOUT</b> of the "
        "soundings is held out to measure the error (HOLDOUT_RMSE_M). <b>RESOLUTION</b>: grid cell size (m).</p>"
    )

    def define(self):
        self.add_number_outputs(("HOLDOUT_RMSE_M", "Hold-out RMSE (m)"), ("SOUNDINGS_USED", "Soundings used"),
                                ("DEPTH_MIN_M", "Shallowest (m)"), ("DEPTH_MAX_M", "Deepest (m)"),
                                ("WATER_CELLS", "Cells in the water"))

    def check(self, parameters, context):
        given = [parameters.get(k) not in (None, "") for k in ("UPSTREAM", "DOWNSTREAM")]
        if any(given) and not all(given):
            return f"give both {self.term('UPSTREAM')} and {self.term('DOWNSTREAM')} (the channel's ends), or neither"
        out = self.parameterAsOutputLayer(parameters, "OUTPUT", context)
        if out and os.path.splitext(out)[1].lower() not in (".tif", ".tiff"):
            return f"{self.term('OUTPUT')} {out!r}: the depth map is written as GeoTIFF; give a .tif file"
        return self.check_ends(parameters, context, names=("UPSTREAM", "DOWNSTREAM"))

    def perform(self, parameters, context, feedback):
        from rivercover_core.survey.bathymetry import depth_map_from_soundings, write_depth_geotiff
        from rivercover_core.options import DEPTH
        from rivercover_core.survey.logs import read_soundings

        values = values_of(self, DEPTH, parameters, context)
        out = values.output
        progress = self.progress(feedback)
        with self.cancellable(feedback):
            progress(0.0, "reading the soundings")
            soundings, notes = read_soundings(values.log, csv_epsg=values.csv_epsg,
                                              **log_options(self, parameters, context))
            river = self.river(parameters, context, feedback, progress.part(0.05, 0.1))
            to_sn = None
            if parameters.get("UPSTREAM") not in (None, ""):
                to_sn = self.channel(parameters, context, feedback, river, progress.part(0.1, 0.2)).to_sn
            dmap = depth_map_from_soundings(
                soundings, river, to_sn=to_sn, resolution=values.resolution, holdout=values.holdout, seed=values.seed,
                n_fit=values.fit_soundings, progress=progress.part(0.2, 0.95))
        for note in notes:
            feedback.pushInfo(note)
        write_depth_geotiff(dmap, self.outputs.stage(out))  # lands only when the run succeeds
        s = dmap.summary()
        feedback.pushInfo(f"{s['rows']} x {s['cols']} cells of {s['resolution_m']:g} m, {s['soundings_used']} "
                          f"soundings, hold-out RMSE {s['holdout_rmse_m']} m ({s['frame']} frame)")
        feedback.setProgress(100)
        return {"OUTPUT": out, "HOLDOUT_RMSE_M": s["holdout_rmse_m"], "SOUNDINGS_USED": s["soundings_used"],
                "DEPTH_MIN_M": s["depth_min_m"], "DEPTH_MAX_M": s["depth_max_m"], "WATER_CELLS": s["water_cells"]}
