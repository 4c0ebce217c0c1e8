"""pvbatch pvd_info.py FILE.pvd: what ParaView's own PVD reader makes of a collection, as JSON on stdout.

For each of the reader's time steps: the extent, the bounds and the range of the "values" point array at that time.
"""
import json
import sys

from paraview.simple import PVDReader

reader = PVDReader(FileName=sys.argv[1])
out = {"times": list(reader.TimestepValues), "frames": []}
for t in reader.TimestepValues:
    reader.UpdatePipeline(t)
    info = reader.GetDataInformation()
    values = info.GetPointDataInformation().GetArrayInformation("values")
    out["frames"].append({"extent": list(info.GetExtent()), "bounds": list(info.GetBounds()),
                          "range": list(values.GetComponentRange(0)) if values else None})
print("PVD-INFO " + json.dumps(out))
