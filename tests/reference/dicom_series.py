#!/usr/bin/python3
"""Writes the DICOM series of tests/core/test_dicom.cpp with pydicom (python3-pydicom) into a folder:

  oblique/   series A: 5 slices of 4 x 3 int16 pixels, Image Orientation turned 30 degrees about the patient's
             z axis, 0.8 x 0.6 mm pixels, 2.5 mm between slices, Rescale Slope 2 / Intercept -1024, file names
             in an order unrelated to the positions; stored value = 100 k + 10 row + column for slice k (k counted
             along the slice normal); series B: 2 slices of 2 x 2 (a smaller second series in the same folder)
  gap/       4 slices at 0, 1, 2 and 4 mm (one missing)
  mixed/     2 slices of different sizes
  temporal/  a series in time: 3 temporal positions of 4 slices of 3 x 2 pixels, 1.5 mm apart, every file at
             its Temporal Position Identifier (1, 2, 3) and a Trigger Time (5 + 40 t + slice ms: 5.0 .. 86.5 within
             a position), file names in no order; stored value = 1000 t + 100 k + 10 row + column
  trigger/   2 frames of 3 slices told apart by the Trigger Time alone (0 and 500 ms); value = 10 t + k
  twins/     2 slices at one position and nothing to tell them apart

  tests/reference/dicom_series.py tests/core/data/dicom
"""
import math
import os
import subprocess
import sys

try:
    import numpy as np
    import pydicom
except ImportError:
    subprocess.run(["apt-get", "install", "-y", "-qq", "python3-pydicom"], check=True)
    import numpy as np
    import pydicom
from pydicom.dataset import FileDataset, FileMetaDataset
from pydicom.uid import ExplicitVRLittleEndian, generate_uid

out = sys.argv[1] if len(sys.argv) > 1 else "tests/core/data/dicom"


def write(path, series_uid, position, orientation, spacing, pixels, slope=1.0, intercept=0.0, **tags):
    meta = FileMetaDataset()
    meta.MediaStorageSOPClassUID = "1.2.840.10008.5.1.4.1.1.2"  # CT Image Storage
    meta.MediaStorageSOPInstanceUID = generate_uid(entropy_srcs=[path])
    meta.TransferSyntaxUID = ExplicitVRLittleEndian
    ds = FileDataset(path, {}, file_meta=meta, preamble=b"\0" * 128)
    ds.SOPClassUID = meta.MediaStorageSOPClassUID
    ds.SOPInstanceUID = meta.MediaStorageSOPInstanceUID
    ds.Modality = "CT"
    ds.StudyInstanceUID = "1.2.826.0.1.3680043.8.498.1"
    ds.SeriesInstanceUID = series_uid
    ds.ImagePositionPatient = [f"{x:.6f}" for x in position]
    ds.ImageOrientationPatient = [f"{x:.6f}" for x in orientation]
    ds.PixelSpacing = [f"{spacing[0]}", f"{spacing[1]}"]  # row spacing (between rows), column spacing
    ds.Rows, ds.Columns = pixels.shape
    ds.SamplesPerPixel = 1
    ds.PhotometricInterpretation = "MONOCHROME2"
    ds.BitsAllocated, ds.BitsStored, ds.HighBit, ds.PixelRepresentation = 16, 16, 15, 1
    ds.RescaleSlope, ds.RescaleIntercept = f"{slope}", f"{intercept}"
    ds.PixelData = pixels.astype("<i2").tobytes()
    for name, value in tags.items():
        setattr(ds, name, value)
    ds.is_little_endian, ds.is_implicit_VR = True, False
    ds.save_as(path, write_like_original=False)


for d in ("oblique", "gap", "mixed", "temporal", "trigger", "twins"):
    os.makedirs(os.path.join(out, d), exist_ok=True)
a = math.radians(30)
row = [math.cos(a), math.sin(a), 0.0]   # direction of a row (increasing column index), LPS
col = [-math.sin(a), math.cos(a), 0.0]  # direction of a column (increasing row index)
normal = np.cross(row, col)
origin = np.array([10.0, -20.0, 30.0])
names = ["img_c", "img_a", "img_e", "img_b", "img_d"]  # k = 0..4 written under these names
for k in range(5):
    px = np.array([[100 * k + 10 * r + c for c in range(4)] for r in range(3)], dtype=np.int16)
    write(os.path.join(out, "oblique", names[k]), "1.2.3.4.100", origin + 2.5 * k * normal, row + col, (0.6, 0.8),
          px, 2.0, -1024.0)
for k in range(2):
    write(os.path.join(out, "oblique", f"small_{k}"), "1.2.3.4.200", [0, 0, k], [1, 0, 0, 0, 1, 0], (1, 1),
          np.full((2, 2), k, dtype=np.int16))
for i, z in enumerate([0.0, 1.0, 2.0, 4.0]):
    write(os.path.join(out, "gap", f"s{i}"), "1.2.3.4.300", [0, 0, z], [1, 0, 0, 0, 1, 0], (1, 1),
          np.full((2, 2), i, dtype=np.int16))
for i, shape in enumerate([(2, 2), (3, 2)]):
    write(os.path.join(out, "mixed", f"m{i}"), "1.2.3.4.400", [0, 0, i], [1, 0, 0, 0, 1, 0], (1, 1),
          np.zeros(shape, dtype=np.int16))
for t in range(3):
    for k in range(4):
        px = np.array([[1000 * t + 100 * k + 10 * r + c for c in range(3)] for r in range(2)], dtype=np.int16)
        write(os.path.join(out, "temporal", f"im{(7 * (4 * t + k)) % 12:02d}"), "1.2.3.4.500", [0, 0, 1.5 * k],
              [1, 0, 0, 0, 1, 0], (1, 1), px, TemporalPositionIdentifier=t + 1, NumberOfTemporalPositions=3,
              TriggerTime=f"{5 + 40 * t + 0.5 * k}")
for t in range(2):
    for k in range(3):
        write(os.path.join(out, "trigger", f"t{t}_{k}"), "1.2.3.4.600", [0, 0, k], [1, 0, 0, 0, 1, 0], (1, 1),
              np.full((2, 2), 10 * t + k, dtype=np.int16), TriggerTime=f"{500 * t}")
for i in range(2):
    write(os.path.join(out, "twins", f"w{i}"), "1.2.3.4.700", [0, 0, 0], [1, 0, 0, 0, 1, 0], (1, 1),
          np.full((2, 2), i, dtype=np.int16))
print("written to", out)
