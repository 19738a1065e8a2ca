"""RiverCover: coverage planning of river reaches for an autonomous surface vehicle."""

__version__ = "0.2.0"

from .errors import RiverCoverError  # noqa: F401
