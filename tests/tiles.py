"""Large sparse GeoTIFF tiles holding a small river, as a global water product's tile would
(the JRC Global Surface Water tiles are 40,000 x 40,000 pixels): for the windowed-read tests and
bench/bench_tiles.py. Only the blocks that hold water are written, so a 60,000 x 60,000 tile
takes a few hundred kilobytes of disk."""
from __future__ import annotations

import numpy as np
import rasterio
from rasterio.transform import Affine
from rasterio.windows import Window

BLOCK = 512


def tile_profile(size: int, transform, crs, dtype="uint8") -> dict:
    return {"driver": "GTiff", "width": size, "height": size, "count": 1, "dtype": dtype, "crs": crs,
            "transform": transform, "tiled": True, "blockxsize": BLOCK, "blockysize": BLOCK,
            "compress": "deflate", "sparse_ok": True, "BIGTIFF": "IF_SAFER"}


def embed_mask(mask_path: str, out_path: str, size: int, at=(0.37, 0.61)) -> tuple[int, int]:
    """The mask written into a size x size tile of land (0) with the mask's own pixel grid, its top-left
    pixel at the fractions `at` of the tile; returns that pixel's (col, row)."""
    with rasterio.open(mask_path) as src:
        data = src.read(1)
        t, crs = src.transform, src.crs
    if src.nodata is not None:
        data = np.where(data == src.nodata, 0, data).astype(data.dtype)
    col, row = int(at[0] * (size - data.shape[1])), int(at[1] * (size - data.shape[0]))
    origin = t * (-col, -row)
    tile_t = Affine(t.a, 0.0, origin[0], 0.0, t.e, origin[1])
    with rasterio.open(out_path, "w", **tile_profile(size, tile_t, crs, data.dtype)) as dst:
        dst.write(data, 1, window=Window(col, row, data.shape[1], data.shape[0]))
    return col, row


def rasterize_into_tile(water_lonlat, out_path: str, size: int, pixel_deg: float, at=(0.3, 0.3), rows_per_step=2048):
    """A WGS84 water polygon burnt (1 = water) into a size x size tile of `pixel_deg` pixels, in strips,
    so memory stays at one strip; the polygon's top-left corner at the fractions `at` of the tile."""
    import shapely
    from rasterio.features import rasterize

    x0, y0, x1, y1 = water_lonlat.bounds
    cols, rows = int(np.ceil((x1 - x0) / pixel_deg)), int(np.ceil((y1 - y0) / pixel_deg))
    col, row = int(at[0] * (size - cols)), int(at[1] * (size - rows))
    transform = Affine(pixel_deg, 0.0, x0 - col * pixel_deg, 0.0, -pixel_deg, y1 + row * pixel_deg)
    with rasterio.open(out_path, "w", **tile_profile(size, transform, "EPSG:4326")) as dst:
        for r in range(row, row + rows, rows_per_step):
            n = min(rows_per_step, row + rows - r)
            win = Window(col, r, cols, n)
            wt = dst.window_transform(win)
            box = shapely.box(*rasterio.windows.bounds(win, dst.transform))
            part = shapely.intersection(water_lonlat, box)
            if part.is_empty:
                continue
            strip = rasterize([part], out_shape=(n, cols), transform=wt, fill=0, default_value=1, dtype="uint8")
            dst.write(strip, 1, window=win)
    return transform
