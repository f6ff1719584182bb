"""Oracle for ringtire-sim's timeseries.mat: scipy.io.loadmat must read it, and every
channel column must equal the corresponding timeseries.csv column (to CSV round-trip
precision, exact for f64). Usage: mat_check.py timeseries.mat timeseries.csv"""
import sys

import numpy as np
import scipy.io

mat_path, csv_path = sys.argv[1], sys.argv[2]
mat = scipy.io.loadmat(mat_path)
with open(csv_path) as f:
    header = f.readline().strip().split(",")
data = np.loadtxt(csv_path, delimiter=",", skiprows=1, ndmin=2)

names = [str(n[0]) for n in mat["names"].ravel()]
units = [str(u[0]) for u in mat["units"].ravel()]
expected = [h[: h.index("[")] for h in header[1:]]
assert names == expected, (names, expected)
assert [h[h.index("[") + 1 : -1] for h in header[1:]] == units, units
assert mat["time"].shape == (data.shape[0], 1), mat["time"].shape
assert np.array_equal(mat["time"][:, 0], data[:, 0])
for j, name in enumerate(names):
    var = "".join(c if c.isalnum() else "_" for c in name)
    if not var[0].isalpha():
        var = "x" + var
    assert np.array_equal(mat[var][:, 0], data[:, j + 1]), name
print(f"ok {len(names)} columns {data.shape[0]} rows")
