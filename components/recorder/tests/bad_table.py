#!/usr/bin/python3
"""A recording.h5 whose one table is not what dock-recorder writes, for the tests that every reader
(dock-console, dock-replay, a resuming dock-recorder) refuses it with one line before reading it.

Usage: bad_table.py FILE TABLE KIND
  KIND rank2: TABLE is a 3 x 4 dataset (rank 2) of rows with the columns src_ns and step; on the
              code before the type map's check its extent (two numbers) was read into one integer
              and 12 rows into a buffer of 3.
  KIND float_src_ns: TABLE has rank 1 but its src_ns column is a float (the map says int64).
"""
import sys

import h5py  # Debian's python3-h5py, in /usr/bin/python3 (scripts/packages/recording.txt)
import numpy as np

path, table, kind = sys.argv[1:4]
src = "<f8" if kind == "float_src_ns" else "<i8"
row = np.dtype([("src_ns", src), ("step", "<i8")])
shape = (3, 4) if kind == "rank2" else (3,)
if kind not in ("rank2", "float_src_ns"):
    sys.exit("bad_table.py: KIND is rank2 or float_src_ns, not " + kind)
with h5py.File(path, "w") as f:
    f.create_dataset(table, data=np.zeros(shape, dtype=row), maxshape=tuple(None for _ in shape), chunks=True)
