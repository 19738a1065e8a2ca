"""Synthetic multispectral scenes made from a water mask, for the water-from-imagery tests.

Four bands (blue, green, red, near infrared) of surface reflectance: open water and vegetated land
with Gaussian noise; the banks' pixels are mixed (the mask blurred by a Gaussian of 0.7 pixels is
each pixel's share of water, whose half level is the mask's edge); clouds and their shadows are
nodata discs."""
from __future__ import annotations

import cv2
import numpy as np
import rasterio

WATER = np.array([0.08, 0.06, 0.04, 0.02])  # blue, green, red, NIR reflectance of clear water
LAND = np.array([0.04, 0.08, 0.05, 0.30])  # of vegetation
NODATA = -1.0


def water_share(mask: np.ndarray, sigma_px: float = 0.7) -> np.ndarray:
    return cv2.GaussianBlur(mask.astype(np.float32), (0, 0), sigma_px)


def scene_from_mask(mask: np.ndarray, seed: int = 0, noise: float = 0.01, clouds=()) -> np.ndarray:
    """(4, rows, cols) float32 reflectances; `clouds` are (row, col, radius) nodata discs."""
    rng = np.random.default_rng(seed)
    share = water_share(mask)[None]
    bands = share * WATER[:, None, None] + (1 - share) * LAND[:, None, None]
    bands = bands + rng.normal(0.0, noise, bands.shape)
    rows, cols = np.mgrid[: mask.shape[0], : mask.shape[1]]
    for r, c, radius in clouds:
        bands[:, (rows - r) ** 2 + (cols - c) ** 2 <= radius**2] = NODATA
    return bands.astype(np.float32)


def write_scene(path: str, bands: np.ndarray, transform, crs) -> str:
    with rasterio.open(path, "w", driver="GTiff", width=bands.shape[2], height=bands.shape[1], count=bands.shape[0],
                       dtype="float32", crs=crs, transform=transform, nodata=NODATA) as dst:
        dst.write(bands)
    return path
