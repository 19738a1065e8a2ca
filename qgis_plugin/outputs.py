"""Nothing written on failure or cancel, at any stage: what an algorithm writes lands only when it succeeds.

The core writes a mission and its files (parts, .fence, .rally, the plan beside it, the shallow water)
all-or-none, but a cancel that comes while they are written, while the output layers are written or
after, used to leave them behind (QGIS then reports "Execution failed" without a word of the cancel).
So the files go to a hidden staging folder beside their destination first (`stage`), and `commit` moves
them into place only once everything else is done and the run was not cancelled; `discard` removes
the staging folder and any output layer file QGIS created for this run. Files that already existed
under the same names are left as they were until the commit replaces them.
"""
from __future__ import annotations

import contextlib
import os
import shutil
import tempfile

STAGING_PREFIX = ".rivercover-staging-"


class Outputs:
    def __init__(self):
        self._staging: dict[str, str] = {}  # destination folder -> its staging folder
        self._layer_files: list[tuple[str, str, set]] = []  # (folder, stem, names before) of output layers
        self.committed: list[str] = []

    # ------------------------------------------------------------ before writing

    def stage(self, path: str) -> str:
        """Where to write `path` (and the files named after it) until the commit: in a staging folder
        beside it, on the same file system, so that the commit is a rename."""
        folder = os.path.dirname(os.path.abspath(path))
        if folder not in self._staging:
            os.makedirs(folder, exist_ok=True)
            self._staging[folder] = tempfile.mkdtemp(prefix=STAGING_PREFIX, dir=folder)
        return os.path.join(self._staging[folder], os.path.basename(path))

    def final(self, path: str) -> str:
        """The destination of a staged path (a path not staged is its own)."""
        for folder, staging in self._staging.items():
            if os.path.dirname(os.path.abspath(path)) == staging:
                return os.path.join(folder, os.path.basename(path))
        return path

    def finals(self, text: str) -> str:
        """`text` (a JSON summary, a log line) with every staging folder replaced by its destination."""
        for folder, staging in self._staging.items():
            text = text.replace(staging, folder)
        return text

    def layer_file(self, path: str) -> None:
        """An output layer QGIS is about to create at `path` (a file, not a memory layer): the files it
        makes there (a GeoPackage and its -wal, a shapefile's .dbf, .shx, ...) go again on a discard."""
        folder = os.path.dirname(os.path.abspath(path))
        names = set(os.listdir(folder)) if os.path.isdir(folder) else set()
        self._layer_files.append((folder, os.path.splitext(os.path.basename(path))[0], names))

    # ------------------------------------------------------------ the end

    def commit(self) -> list[str]:
        """Move every staged file into place; the destinations, in the order they were staged."""
        moved = []
        for folder, staging in self._staging.items():
            for name in sorted(os.listdir(staging)):
                target = os.path.join(folder, name)
                os.replace(os.path.join(staging, name), target)
                moved.append(target)
            os.rmdir(staging)
        self._staging.clear()
        self.committed = moved
        return moved

    def discard(self) -> None:
        """Remove the staging folders and the output layer files this run created."""
        for staging in self._staging.values():
            shutil.rmtree(staging, ignore_errors=True)
        self._staging.clear()
        for folder, stem, before in self._layer_files:
            for name in set(os.listdir(folder) if os.path.isdir(folder) else ()) - before:
                if name == stem or name.startswith(stem + "."):
                    with contextlib.suppress(FileNotFoundError, IsADirectoryError):
                        os.unlink(os.path.join(folder, name))
        self._layer_files.clear()
