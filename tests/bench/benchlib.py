"""Shared helpers of the side-by-side benchmark scripts."""
import subprocess


def ensure(module, package):
    """Imports module, installing the Debian package that ships it when it is missing."""
    try:
        __import__(module)
    except ImportError:
        subprocess.run(["apt-get", "install", "-y", "-qq", package], check=True)


def vtk_volume_property(vtk, mode, hi, hmin):
    """The VTK side's vtkVolumeProperty of the side-by-side ray casting scripts: trilinear, vislab's course TF over
    [0, hi] ((0, black, 0), (0.7 hi, grey 0.7, 0.03), (hi, white, 1); MIP: black to white), opacity per smallest
    spacing hmin, and for mode "phong" the course's material (k_a 0.1, k_d 0.7, k_s 0.2, power 100)."""
    prop = vtk.vtkVolumeProperty()
    prop.SetInterpolationTypeToLinear()
    color, opacity = vtk.vtkColorTransferFunction(), vtk.vtkPiecewiseFunction()
    if mode == "mip":
        color.AddRGBPoint(0, 0, 0, 0); color.AddRGBPoint(hi, 1, 1, 1)
        opacity.AddPoint(0, 0); opacity.AddPoint(hi, 1)
    else:
        color.AddRGBPoint(0, 0, 0, 0); color.AddRGBPoint(0.7 * hi, 0.7, 0.7, 0.7); color.AddRGBPoint(hi, 1, 1, 1)
        opacity.AddPoint(0, 0); opacity.AddPoint(0.7 * hi, 0.03); opacity.AddPoint(hi, 1)
    prop.SetColor(color); prop.SetScalarOpacity(opacity)
    prop.SetScalarOpacityUnitDistance(hmin)  # vislab's opacity reference: one smallest spacing
    if mode == "phong":
        prop.ShadeOn(); prop.SetAmbient(0.1); prop.SetDiffuse(0.7); prop.SetSpecular(0.2); prop.SetSpecularPower(100)
    return prop


def write_nrrd_slabs(path, n, nrrd_type, dtype, spacing, slab):
    """Writes an n^3 raw NRRD one z slab at a time (so a large one needs little memory): slab(zz, xx, yy, rng) gives
    the float values of the slab at zz, with xx, yy, zz in [-1, 1]; clipped to the range of dtype (a numpy type
    string such as "<i2"). Written to path + ".part" and renamed; an existing file is kept."""
    import os
    import numpy as np
    if os.path.exists(path):
        return path
    rng = np.random.default_rng(1)
    yy, xx = np.mgrid[0:n, 0:n].astype(np.float32) / (n - 1) * 2 - 1
    info = np.iinfo(dtype)
    with open(path + ".part", "wb") as f:
        f.write(f"NRRD0004\ntype: {nrrd_type}\ndimension: 3\nsizes: {n} {n} {n}\nspacings: {spacing}\n"
                f"encoding: raw\nendian: little\n\n".encode())
        for z in range(n):
            f.write(np.clip(slab(z / (n - 1) * 2 - 1, xx, yy, rng), info.min, info.max).astype(dtype).tobytes())
    os.replace(path + ".part", path)
    return path


def ct_slab(zz, xx, yy, rng):
    """A CT-like slab of write_nrrd_slabs: air -1000, a body ellipsoid of soft tissue near 40, a bone shell near 1200,
    a contrast-filled vessel, noise."""
    import numpy as np
    r = np.sqrt((xx / 0.8) ** 2 + (yy / 0.7) ** 2 + (zz / 0.9) ** 2)
    s = np.full(xx.shape, -1000.0, np.float32)
    s[r < 1.0] = 40.0
    s[(r > 0.86) & (r < 0.93)] = 1200.0
    s[np.hypot(xx - 0.2, yy + 0.1) + abs(zz) * 0.1 < 0.08] = 300.0
    return s + rng.normal(0, 20, xx.shape).astype(np.float32)


def vtk_ct_reader(vtk, path, n, header):
    """VTK's reader of the generated n^3 int16 raw NRRD (VTK 9.1's vtkNrrdReader does not take it): its payload after
    `header` bytes, 0.5 x 0.5 x 1.25 spacing."""
    reader = vtk.vtkImageReader2()
    reader.SetHeaderSize(header)
    reader.SetDataScalarTypeToShort()
    reader.SetDataByteOrderToLittleEndian()
    reader.SetFileDimensionality(3)
    reader.SetDataExtent(0, n - 1, 0, n - 1, 0, n - 1)
    reader.SetDataSpacing(0.5, 0.5, 1.25)
    reader.SetFileName(path)
    return reader
