"""Reference heights from the official OpenCRG C library (PyPI pycrg 2.2.0), default options.

usage: pycrg_oracle.py FILE.crg POINTS.csv OUT.csv [FILE.crg POINTS.csv OUT.csv ...]

POINTS.csv has columns kind,a,b: kind "xy" (a = x, b = y, world) or "uv" (a = u, b = v).
OUT.csv gets, per row: for "xy" rows u,v,z from a fresh contact point (no history) and
u_seq,v_seq,z_seq from one contact point used for all xy rows in order; for "uv" rows
z = uv_to_z(u, v) and x,y = uv_to_xy(u, v). The road is opened as
pycrg.RoadSurface.open(path): the file's modifiers, or OpenCRG's default modifiers when it
has no $ROAD_CRG_MODS section. When OpenCRG refuses the file (loading, or its modifiers'
check), OUT.csv is the line "refused" and pycrg's message.
"""
import csv
import math
import sys

try:
    import pycrg
except ImportError:
    sys.stderr.write("pycrg is not installed: pip install pycrg==2.2.0\n")
    sys.exit(3)


def main():
    args = sys.argv[1:]
    if not args or len(args) % 3:
        sys.exit("usage: pycrg_oracle.py FILE.crg POINTS.csv OUT.csv [...]")
    pycrg.set_message_level(pycrg.MSG_LEVEL_NONE)
    for i in range(0, len(args), 3):
        evaluate(*args[i:i + 3])


def evaluate(crg, points, out):
    try:
        road = pycrg.RoadSurface.open(crg)
    except pycrg.OpenCRGError as e:
        with open(out, "w") as f:
            f.write("refused\n" + str(e).splitlines()[0] + "\n")
        return
    ds = road.dataset
    seq = road.contact_point
    rows = list(csv.DictReader(open(points)))
    with open(out, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["kind", "c1", "c2", "c3", "c4", "c5", "c6"])
        for r in rows:
            a, b = float(r["a"]), float(r["b"])
            if r["kind"] == "xy":
                fresh = ds.create_contact_point()
                u, v = fresh.xy_to_uv(a, b)
                try:
                    z = fresh.uv_to_z(u, v)
                except pycrg.OpenCRGError:
                    z = math.nan
                fresh.close()
                us, vs = seq.xy_to_uv(a, b)
                try:
                    zs = seq.uv_to_z(us, vs)
                except pycrg.OpenCRGError:
                    zs = math.nan
                w.writerow(["xy", repr(u), repr(v), repr(z), repr(us), repr(vs), repr(zs)])
            else:
                cp = ds.create_contact_point()
                try:
                    z = cp.uv_to_z(a, b)
                except pycrg.OpenCRGError:
                    z = math.nan
                x, y = cp.uv_to_xy(a, b)
                cp.close()
                w.writerow(["uv", repr(z), repr(x), repr(y), "nan", "nan", "nan"])
    road.close()


if __name__ == "__main__":
    main()
