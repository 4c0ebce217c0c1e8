#!/usr/bin/python3
"""Writes the NIfTI files of tests/core/test_geometry.cpp with nibabel and prints nibabel's affine and
orientation code for each: the numbers that test holds the reader to.

  tests/reference/nifti_geometry.py tests/core/data
"""
import os
import subprocess
import sys

try:
    import nibabel as nib
    import numpy as np
except ImportError:
    subprocess.run(["apt-get", "install", "-y", "-qq", "python3-nibabel"], check=True)
    import nibabel as nib
    import numpy as np

out = sys.argv[1] if len(sys.argv) > 1 else "tests/core/data"
data = np.arange(4 * 5 * 6, dtype=np.int16).reshape((4, 5, 6), order="F")  # x fastest in the file

# An oblique, anisotropic affine: 2 x 2 x 2.2 mm voxels turned 20 degrees about x, then 10 about z.
a, b = np.radians(20), np.radians(10)
rx = np.array([[1, 0, 0], [0, np.cos(a), -np.sin(a)], [0, np.sin(a), np.cos(a)]])
rz = np.array([[np.cos(b), -np.sin(b), 0], [np.sin(b), np.cos(b), 0], [0, 0, 1]])
oblique = np.eye(4)
oblique[:3, :3] = rz @ rx @ np.diag([-2.0, 2.0, 2.2])  # x flipped: a LAS-like scan
oblique[:3, 3] = [117.8, -35.7, -7.2]

cases = {}
# sform only (sform_code 2, qform_code 0)
img = nib.Nifti1Image(data, oblique)
img.header.set_qform(None, code=0)
img.header.set_sform(oblique, code=2)
cases["geometry_sform.nii"] = img
# qform only: the quaternion with qfac -1 (the determinant is negative)
img = nib.Nifti1Image(data, None)
img.header.set_qform(oblique, code=1)
img.header.set_sform(None, code=0)
cases["geometry_qform.nii"] = img
# neither: nibabel's base affine from pixdim
img = nib.Nifti1Image(data, None)
img.header.set_zooms((0.7, 0.8, 1.25))
img.header.set_qform(None, code=0)
img.header.set_sform(None, code=0)
cases["geometry_pixdim.nii"] = img

np.set_printoptions(precision=6, suppress=True)
for name, img in cases.items():
    path = os.path.join(out, name)
    nib.save(img, path)
    back = nib.load(path)
    print(name, "".join(nib.aff2axcodes(back.affine)))
    print(back.affine)
