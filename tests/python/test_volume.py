"""vislab.read_volume and vislab.Volume against nibabel (an independent reader) and hand-made arrays."""
import gc
import os
import warnings

import numpy as np
import pytest

from conftest import MRI_HEAD, NIBABEL_DATA, ensure

import vislab

nib = ensure("nibabel", "python3-nibabel")


@pytest.mark.parametrize("path", [MRI_HEAD] + [os.path.join(NIBABEL_DATA, f) for f in (
    "anatomical.nii", "functional.nii", "example_nifti2.nii.gz", "reoriented_anat_moved.nii", "standard.nii.gz")])
def test_nifti_equals_nibabel(path):
    if not os.path.exists(path):
        pytest.skip(f"{path}: not installed")
    img = nib.load(path)
    v = vislab.read_volume(path, frame=0)
    data = np.asanyarray(img.dataobj)
    if data.ndim == 4:
        data = data[..., 0]
    slope = img.dataobj.slope if hasattr(img.dataobj, "slope") else 1.0
    expected = img.get_fdata()[..., 0] if data.ndim == 3 and img.ndim == 4 else img.get_fdata()
    assert v.dims == data.shape[:3]
    # voxels[k, j, i]: transposed, nibabel's [i, j, k]
    np.testing.assert_allclose(v.voxels.T, expected, rtol=1e-6, atol=1e-6 * max(1.0, abs(slope)))
    np.testing.assert_allclose(v.affine, img.affine, atol=5e-4)
    assert v.orientation == "".join(nib.aff2axcodes(img.affine))
    np.testing.assert_allclose(v.spacing, np.linalg.norm(img.affine[:3, :3], axis=0), rtol=1e-5)
    assert v.range == pytest.approx((float(expected.min()), float(expected.max())), rel=1e-6)


def test_voxels_are_a_view_of_the_file_type():
    v = vislab.read_volume(MRI_HEAD)
    a, b = v.voxels, v.voxels
    assert a.dtype == np.uint8 and v.type == "uint8"  # the file's type, not float32
    assert np.shares_memory(a, b)  # the same storage both times: a view, no copy
    assert not a.flags.writeable
    del v
    gc.collect()
    assert int(a[90, 108, 90]) == int(b[90, 108, 90])  # the array keeps the volume alive


def test_from_numpy_keeps_type_and_geometry():
    z, y, x = np.mgrid[0:4, 0:5, 0:6]
    a = (100 * z + 10 * y + x - 200).astype(np.int16)
    direction = np.array([[0, -1, 0], [1, 0, 0], [0, 0, 1]], float)  # i runs along +y, j along -x
    v = vislab.Volume.from_numpy(a, spacing=(0.5, 2, 3), origin=(10, 20, 30), direction=direction)
    assert v.type == "int16" and v.dims == (6, 5, 4) and v.range == (-200, 145)
    np.testing.assert_array_equal(v.voxels, a)
    # affine by hand: the columns are direction * spacing, the last column the origin
    np.testing.assert_allclose(v.affine, [[0, -2, 0, 10], [0.5, 0, 0, 20], [0, 0, 3, 30], [0, 0, 0, 1]])
    xyz = vislab.Volume.from_numpy(a.T, order="xyz")  # nibabel's order
    np.testing.assert_array_equal(xyz.voxels, a)


def test_from_numpy_converts_other_types():
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        v = vislab.Volume.from_numpy(np.arange(8, dtype=np.int64).reshape(2, 2, 2))  # exact: no warning
    assert v.type == "float32" and v.range == (0, 7)
    with pytest.warns(UserWarning, match="not all exact"):
        vislab.Volume.from_numpy(np.full((2, 2, 2), 0.1, dtype=np.float64))
    big = vislab.Volume.from_numpy(np.arange(8, dtype=">u2").reshape(2, 2, 2))  # big-endian: swapped to native
    assert big.type == "uint16" and big.range == (0, 7)
    with pytest.raises(ValueError, match="3D array"):
        vislab.Volume.from_numpy(np.zeros((3, 3)))


def test_write_and_read_back(tmp_path):
    a = np.arange(60, dtype=np.uint8).reshape(3, 4, 5)
    v = vislab.Volume.from_numpy(a, spacing=(1, 2, 3), origin=(4, 5, 6))
    path = tmp_path / "v.nii.gz"
    v.write(str(path))
    img = nib.load(str(path))
    np.testing.assert_array_equal(img.get_fdata().T, a)
    np.testing.assert_allclose(img.affine, v.affine)


def test_bad_files_raise_value_error(tmp_path):
    with pytest.raises(ValueError, match="no such file"):
        vislab.read_volume(tmp_path / "missing.nii")
    junk = tmp_path / "junk.nrrd"
    junk.write_bytes(b"NRRD0004\nsizes: 99999 99999 99999\ntype: float\n\n")
    with pytest.raises(ValueError, match="junk.nrrd"):
        vislab.read_volume(junk)


def test_a_4d_nifti_series_equals_nibabel():
    path = os.path.join(NIBABEL_DATA, "example4d.nii.gz")
    if not os.path.exists(path):
        pytest.skip(f"{path}: not installed")
    img = nib.load(path)
    data = img.get_fdata()
    s = vislab.read_series(path)
    assert len(s) == data.shape[3]
    step, offset = float(img.header.get_zooms()[3]), float(img.header["toffset"])
    assert s.times == pytest.approx([offset + k * step for k in range(len(s))])
    for k in (0, len(s) - 1, -1):
        np.testing.assert_allclose(s[k].voxels.T, data[..., k], rtol=1e-6)
    assert s.value_range() == pytest.approx((data.min(), data.max()), rel=1e-6)
    # The histogram over the series against numpy's over the 4D array: the same voxels, each within one fine bin.
    counts, lo, hi = s.histogram(64)
    ref, _ = np.histogram(data, bins=64, range=(data.min(), data.max()))
    assert (lo, hi) == pytest.approx((data.min(), data.max()), rel=1e-6)
    assert counts.sum() == data.size
    assert np.abs(counts - ref).sum() <= 0.01 * data.size
    with pytest.raises(IndexError):
        s[len(s)]


def test_a_numbered_series_by_hand(tmp_path):
    for k in range(3):
        vislab.Volume.from_numpy(np.full((2, 3, 4), 10 * k, np.uint8)).write(str(tmp_path / f"v_{k:04d}.nii"))
    s = vislab.read_series(str(tmp_path / "v_%04d.nii"))
    assert len(s) == 3 and s.times == [0, 1, 2] and s.frame_at(1.5) == 1
    assert s[2].range == (20, 20) and s.value_range() == (0, 20)
    counts, lo, hi = s.histogram()  # 24 voxels each at 0, 10 and 20: bins 0, 128 and 255 over [0, 20]
    assert (lo, hi) == (0, 20) and counts[0] == counts[128] == counts[255] == 24 and counts.sum() == 72


def test_vtk_files_equal_vtk_readers(tmp_path):
    """VTK's own writers and readers (python3-vtk9) against vislab's: a volume VTK writes reads to its values and
    geometry, and one vislab writes reads back in VTK the same."""
    vtk = ensure("vtk", "python3-vtk9")
    from vtk.util import numpy_support
    src = vtk.vtkRTAnalyticSource()  # VTK's wavelet, 21 x 17 x 11 voxels
    src.SetWholeExtent(0, 20, 0, 16, 0, 10)
    src.Update()
    image = src.GetOutput()
    image.SetSpacing(0.5, 1.5, 2.0)
    image.SetOrigin(-3, 4, 7)
    expected = numpy_support.vtk_to_numpy(image.GetPointData().GetScalars()).reshape(11, 17, 21)
    for writer, ext in ((vtk.vtkXMLImageDataWriter(), ".vti"), (vtk.vtkStructuredPointsWriter(), ".vtk")):
        path = str(tmp_path / ("wavelet" + ext))
        writer.SetFileName(path)
        writer.SetInputData(image)
        if ext == ".vtk":
            writer.SetFileTypeToBinary()
        writer.Write()
        v = vislab.read_volume(path)
        np.testing.assert_array_equal(v.voxels, expected)
        assert v.spacing == (0.5, 1.5, 2.0) and v.origin == (-3, 4, 7)
    # every layout vtkXMLImageDataWriter writes: appended base64 (its default) or raw, inline binary, zlib or none,
    # 32- or 64-bit headers, several blocks (a block size below the array's bytes)
    variants = {"appended raw": lambda w: w.EncodeAppendedDataOff(), "inline binary": lambda w: w.SetDataModeToBinary(),
                "uncompressed": lambda w: w.SetCompressorTypeToNone(), "UInt64": lambda w: w.SetHeaderTypeToUInt64(),
                "blocks": lambda w: w.SetBlockSize(1000),
                "raw blocks": lambda w: (w.EncodeAppendedDataOff(), w.SetBlockSize(999))}
    for label, setup in variants.items():
        writer = vtk.vtkXMLImageDataWriter()
        path = str(tmp_path / "variant.vti")
        writer.SetFileName(path)
        writer.SetInputData(image)
        setup(writer)
        writer.Write()
        np.testing.assert_array_equal(vislab.read_volume(path).voxels, expected, err_msg=label)
    writer = vtk.vtkXMLImageDataWriter()
    writer.SetFileName(str(tmp_path / "lz4.vti"))
    writer.SetInputData(image)
    writer.SetCompressorTypeToLZ4()
    writer.Write()
    with pytest.raises(ValueError, match="compressor vtkLZ4DataCompressor is not supported"):
        vislab.read_volume(tmp_path / "lz4.vti")
    ours = vislab.Volume.from_numpy(expected, spacing=(0.5, 1.5, 2.0), origin=(-3, 4, 7))
    ours.write(str(tmp_path / "ours.vti"))
    reader = vtk.vtkXMLImageDataReader()
    reader.SetFileName(str(tmp_path / "ours.vti"))
    reader.Update()
    back = reader.GetOutput()
    assert back.GetDimensions() == (21, 17, 11)
    assert back.GetSpacing() == (0.5, 1.5, 2.0) and back.GetOrigin() == (-3, 4, 7)
    np.testing.assert_array_equal(numpy_support.vtk_to_numpy(back.GetPointData().GetScalars()).reshape(11, 17, 21),
                                  expected)
