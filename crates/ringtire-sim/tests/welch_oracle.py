"""Oracle for ringtire-sim's Welch PSD and peak picking: scipy.signal.welch and
scipy.signal.find_peaks on the same inputs.

Reads JSON from stdin: {"cases": [{"x": [...], "fs": float, "nperseg": int,
"noverlap": int, "window": "hann"|"boxcar", "detrend": "constant"|"linear"|"none",
"prominence_db": float}]}. Writes JSON: [{"f": [...], "p": [...], "peaks": [...],
"prominences": [...]}], the peaks found by find_peaks on 10*log10(p) (floored 300 dB
below its maximum, as the Rust code) with the given minimum prominence."""
import json
import sys

import numpy as np
import scipy.signal

cases = json.load(sys.stdin)["cases"]
results = []
for c in cases:
    detrend = False if c["detrend"] == "none" else c["detrend"]
    f, p = scipy.signal.welch(
        np.asarray(c["x"], dtype=float),
        fs=c["fs"],
        window=c["window"],
        nperseg=c["nperseg"],
        noverlap=c["noverlap"],
        detrend=detrend,
        scaling="density",
        return_onesided=True,
        average="mean",
    )
    level = 10.0 * np.log10(np.maximum(p, p.max() * 1e-30))
    peaks, props = scipy.signal.find_peaks(level, prominence=c["prominence_db"])
    results.append(
        {
            "f": f.tolist(),
            "p": p.tolist(),
            "peaks": peaks.tolist(),
            "prominences": props["prominences"].tolist(),
        }
    )
json.dump(results, sys.stdout)
