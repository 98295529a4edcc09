"""Atomic file writes: a temporary file beside the target, then ``os.replace``.

Readers never see a half-written file, and a crash leaves at most a stray ``.*.tmp``.
"""

from __future__ import annotations

import json
import os
import tempfile
from pathlib import Path
from typing import Any

import pyarrow as pa
import pyarrow.parquet as pq


def write_atomic(target: Path, write) -> None:
    """``write(fh)`` into a temporary file beside ``target``, then replace ``target`` with it."""
    target.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{target.name}.", suffix=".tmp", dir=target.parent)
    try:
        with os.fdopen(fd, "wb") as fh:
            write(fh)
            fh.flush()
            os.fsync(fh.fileno())
        os.replace(tmp, target)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


def write_text_atomic(path: str | Path, text: str) -> None:
    write_atomic(Path(path), lambda fh: fh.write(text.encode("utf-8")))


def write_json_atomic(path: str | Path, data: Any) -> None:
    write_text_atomic(path, json.dumps(data, indent=2, sort_keys=True, allow_nan=False) + "\n")


def write_parquet_atomic(path: str | Path, table: pa.Table) -> None:
    write_atomic(Path(path), lambda fh: pq.write_table(table, fh))
