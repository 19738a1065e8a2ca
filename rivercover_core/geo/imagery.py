"""Water from a satellite scene: a normalised-difference water index, thresholded and cleaned.

McFeeters' NDWI = (GREEN - NIR) / (GREEN + NIR) and Xu's MNDWI = (GREEN - SWIR) / (GREEN + SWIR)
are positive over open water and negative over vegetation and soil. The threshold is Otsu's
(OpenCV, on the index scaled to 8 bits over -1..1) unless a value is given. Nodata pixels (clouds,
shadows, the scene's edge) are never water by themselves; a patch of nodata whose rim is mostly
water (a cloud over the river) is filled as water, others stay land. Specks and holes smaller
than the minimum area go, as for any mask.
"""
from __future__ import annotations

from dataclasses import dataclass

import cv2
import numpy as np

from ..errors import RiverCoverError
from ..options import DEFAULT_THRESHOLD, WATER_INDEXES as INDEXES

NODATA_FILL_SHARE = 0.5  # a nodata patch is water when at least this share of its rim is water


@dataclass(frozen=True)
class ImageWater:
    """The water of a scene: the cleaned mask, the pixels that had data, and how it was decided."""

    water: np.ndarray  # bool
    valid: np.ndarray  # bool, both bands had data
    index: str
    threshold: float
    threshold_method: str  # "otsu" or "value"
    filled_nodata_px: int  # nodata pixels taken as water (clouds over the river)

    def summary(self) -> dict:
        valid = int(self.valid.sum())
        return {"index": self.index, "threshold": round(self.threshold, 4), "threshold_method": self.threshold_method,
                "water_pixels": int(self.water.sum()), "pixels_with_data": valid,
                "nodata_pixels": int(self.valid.size - valid), "nodata_taken_as_water": self.filled_nodata_px}


def parse_threshold(text) -> tuple[float | None, str]:
    """(value, 'value') or (None, 'otsu') from the --threshold text."""
    if text is None or str(text).strip().lower() == DEFAULT_THRESHOLD:
        return None, "otsu"
    try:
        value = float(text)
    except ValueError:
        raise RiverCoverError(f"--threshold {text!r} is neither 'otsu' nor a number; give e.g. 0 or otsu") from None
    if not -1.0 <= value <= 1.0:
        raise RiverCoverError(f"--threshold {value:g} is outside the index's range -1..1; give e.g. 0 or otsu")
    return value, "value"


def water_index(first: np.ma.MaskedArray, second: np.ma.MaskedArray) -> np.ndarray:
    """(first - second) / (first + second) as float32, NaN where either band is nodata or the sum is 0."""
    a = np.ma.getdata(first).astype(np.float32)
    b = np.ma.getdata(second).astype(np.float32)
    total = a + b
    bad = np.ma.getmaskarray(first) | np.ma.getmaskarray(second) | ~np.isfinite(total) | (total == 0)
    with np.errstate(divide="ignore", invalid="ignore"):
        index = (a - b) / total
    index[bad] = np.nan
    return np.clip(index, -1.0, 1.0)


def otsu_threshold(values: np.ndarray) -> float:
    """Otsu's threshold of index values in -1..1 (OpenCV on 8 bits; water is above it)."""
    if values.size < 2 or float(values.max() - values.min()) < 1e-6:
        raise RiverCoverError("the water index is the same everywhere in the scene, so Otsu's method finds no "
                              "threshold; check the bands (--bands) or give --threshold")
    scaled = np.round((values + 1.0) * 127.5).astype(np.uint8).reshape(1, -1)
    level, _ = cv2.threshold(scaled, 0, 255, cv2.THRESH_BINARY + cv2.THRESH_OTSU)
    return float((level + 0.5) / 127.5 - 1.0)  # between level and level + 1 on the 8-bit scale


def half_mix_threshold(first, second, values: np.ndarray, valid: np.ndarray, split: float) -> float:
    """The index of a pixel half water, half land: the classes either side of `split` (Otsu's) give the
    bands' water and land reflectances (medians), and their even mix is the threshold. The index is a
    ratio, so the plain Otsu split would take a bank pixel as water only when far more than half of it
    is water (85% for clear water against vegetation)."""
    a, b = np.ma.getdata(first).astype(float), np.ma.getdata(second).astype(float)
    wet, dry = valid & (values > split), valid & (values <= split)
    if not wet.any() or not dry.any():
        return split
    a_mix = (np.median(a[wet]) + np.median(a[dry])) / 2.0
    b_mix = (np.median(b[wet]) + np.median(b[dry])) / 2.0
    return float((a_mix - b_mix) / (a_mix + b_mix)) if a_mix + b_mix > 0 else split


def fill_covered_water(water: np.ndarray, valid: np.ndarray, share: float = NODATA_FILL_SHARE) -> np.ndarray:
    """Nodata patches whose rim is mostly water, as water (the rest stays land)."""
    nodata = (~valid).astype(np.uint8)
    n, labels = cv2.connectedComponents(nodata, connectivity=8)
    if n <= 1:
        return np.zeros_like(water)
    grown = cv2.dilate(labels.astype(np.float32), np.ones((3, 3), np.uint8))  # rim pixels take a patch's label
    rim = valid & (grown > 0)
    ids = grown[rim].astype(np.int64)
    wet = np.bincount(ids, weights=water[rim].astype(float), minlength=n)
    total = np.bincount(ids, minlength=n)
    fill = (total > 0) & (wet >= share * np.maximum(total, 1))
    fill[0] = False
    return fill[labels]


def image_water(first: np.ma.MaskedArray, second: np.ma.MaskedArray, index: str, threshold=None,
                min_pixels: int = 9) -> ImageWater:
    """The water of two bands (GREEN and NIR for NDWI, GREEN and SWIR for MNDWI), cleaned."""
    from .river import clean_mask

    values = water_index(first, second)
    valid = np.isfinite(values)
    if not valid.any():
        raise RiverCoverError("the scene has no pixel with data in both bands; check --bands and the nodata value")
    level, method = parse_threshold(threshold)
    if level is None:
        level = half_mix_threshold(first, second, values, valid, otsu_threshold(values[valid]))
    water = np.zeros(values.shape, bool)
    water[valid] = values[valid] > level
    filled = fill_covered_water(water, valid)
    water |= filled
    water = clean_mask(water, min_pixels).astype(bool)
    if not water.any():
        raise RiverCoverError(f"no water in the scene above the {index.upper()} threshold {level:.3f}; check the "
                              f"bands (--bands {INDEXES[index]}) or lower --threshold")
    return ImageWater(water=water, valid=valid, index=index, threshold=level, threshold_method=method,
                      filled_nodata_px=int((filled & water).sum()))


def parse_bands(text: str, index: str, count: int) -> tuple[int, int]:
    """The two band numbers of --bands (1-based), checked against the scene's band count."""
    names = INDEXES[index]
    try:
        bands = tuple(int(b) for b in str(text).replace(" ", "").split(","))
    except ValueError:
        bands = ()
    if len(bands) != 2:
        raise RiverCoverError(f"--bands {text!r}: give two band numbers {names} for {index.upper()}, e.g. 3,8")
    for b in bands:
        if not 1 <= b <= count:
            raise RiverCoverError(f"--bands {text!r}: band {b} does not exist; the scene has bands 1..{count}")
    return bands


def read_scene(path: str, index: str, bands_text: str, threshold=None, min_area_m2: float | None = None):
    """The water of a multispectral GeoTIFF: (ImageWater, affine transform, pyproj CRS)."""
    import os

    from pyproj import CRS

    from .river import min_pixels, open_raster
    from .window import check_whole_size

    if not os.path.exists(path):
        raise RiverCoverError(f"image not found: {path!r}; give the path of a multispectral GeoTIFF")
    if index not in INDEXES:
        raise RiverCoverError(f"--index {index!r}: use one of {', '.join(INDEXES)}")
    with open_raster(path, "image") as ds:
        check_whole_size(repr(path), ds.width, ds.height, fix="")
        first, second = parse_bands(bands_text, index, ds.count)
        crs, transform = CRS.from_user_input(ds.crs.to_wkt()), ds.transform
        a, b = ds.read(first, masked=True), ds.read(second, masked=True)
    return image_water(a, b, index, threshold, min_pixels(transform, crs, a.shape, min_area_m2)), transform, crs


def river_of_scene(found: ImageWater, transform, crs, source: str, name: str):
    """The scene's water as a River in its UTM zone (the bodies were already filtered by size)."""
    from .river import WaterRule, project_to_utm, water_polygons

    geom = water_polygons(found.water, transform, crs, WaterRule(), min_area_m2=0, name=name)
    return project_to_utm(geom, crs, source=source)


def write_water_mask(path: str, found: ImageWater, transform, crs) -> None:
    """A uint8 GeoTIFF: 1 water, 0 land, 255 nodata (pixels without data that were not taken as water)."""
    import rasterio

    from ..fileio import atomic_path

    out = np.where(found.water, 1, np.where(found.valid, 0, 255)).astype(np.uint8)
    with atomic_path(path) as tmp:
        with rasterio.open(tmp, "w", driver="GTiff", width=out.shape[1], height=out.shape[0], count=1,
                           dtype="uint8", crs=crs.to_wkt(), transform=transform, nodata=255,
                           compress="deflate") as dst:
            dst.write(out, 1)
