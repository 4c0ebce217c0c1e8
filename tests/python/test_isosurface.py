"""`vislab isosurface` against independent references: scikit-image's marching_cubes (the same vertices, as sets,
within 1e-4 voxels) and VTK's readers of the four formats written (the same counts back)."""
import re

import numpy as np
import pytest

from conftest import ensure

vtk = ensure("vtk", "python3-vtk9")
ensure("skimage", "python3-skimage")
ensure("scipy", "python3-scipy")
from scipy.spatial import cKDTree  # noqa: E402
from skimage.measure import marching_cubes  # noqa: E402


def field():
    """A smooth field of three Gaussian blobs on 40 x 36 x 30 voxels, array [z, y, x] (x fastest, as .npy holds)."""
    z, y, x = np.mgrid[0:30, 0:36, 0:40].astype(np.float64)
    f = np.zeros_like(x)
    for cx, cy, cz, s in ((12, 14, 10, 6.0), (27, 20, 17, 7.5), (18, 25, 22, 4.0)):
        f += np.exp(-((x - cx) ** 2 + (y - cy) ** 2 + (z - cz) ** 2) / (2 * s * s))
    return f.astype(np.float32)


def extract(binary, tmp_path, out, *extra):
    np.save(tmp_path / "f.npy", field())
    r = binary("isosurface", tmp_path / "f.npy", "--value", "0.5", "--out", tmp_path / out, *extra)
    m = re.search(r"(\d+) triangles, (\d+) vertices", r.stdout)
    return int(m.group(1)), int(m.group(2)), r.stdout


def read_ply(path):
    r = vtk.vtkPLYReader()
    r.SetFileName(str(path))
    r.Update()
    return r.GetOutput()


def test_vertices_equal_scikit_image(binary, tmp_path):
    tris, verts, out = extract(binary, tmp_path, "m.ply")
    mesh = read_ply(tmp_path / "m.ply")
    ours = np.array([mesh.GetPoint(i) for i in range(mesh.GetNumberOfPoints())])
    sv, sf, _, _ = marching_cubes(field(), 0.5, method="lewiner")
    theirs = sv[:, ::-1]  # skimage's (z, y, x) as (x, y, z)
    assert len(ours) == verts == len(theirs)
    d1, _ = cKDTree(theirs).query(ours)
    d2, _ = cKDTree(ours).query(theirs)
    assert d1.max() < 1e-4 and d2.max() < 1e-4
    assert tris == len(sf)


@pytest.mark.parametrize("ext", ["ply", "stl", "obj", "vtp"])
def test_files_read_back_by_vtk(binary, tmp_path, ext):
    tris, verts, out = extract(binary, tmp_path, "m." + ext)
    assert ", closed, Euler characteristic 2" in out  # the three blobs merge into one closed surface at 0.5
    reader = {"ply": vtk.vtkPLYReader, "stl": vtk.vtkSTLReader, "obj": vtk.vtkOBJReader,
              "vtp": vtk.vtkXMLPolyDataReader}[ext]()
    reader.SetFileName(str(tmp_path / ("m." + ext)))
    reader.Update()
    mesh = reader.GetOutput()
    assert mesh.GetNumberOfPolys() == tris
    assert mesh.GetNumberOfPoints() == verts  # STL holds corners per triangle: VTK's reader merges them back
    if ext in ("ply", "vtp", "obj"):
        normals = mesh.GetPointData().GetNormals()
        assert normals is not None and normals.GetNumberOfTuples() == verts


def test_bad_arguments(binary, tmp_path):
    np.save(tmp_path / "f.npy", field())
    r = binary("isosurface", tmp_path / "f.npy", "--value", "0.5", "--out", tmp_path / "m.xyz", check=False)
    assert r.returncode != 0 and "error: --out" in r.stderr and ".ply" in r.stderr
    r = binary("isosurface", tmp_path / "f.npy", "--value", "7", "--out", tmp_path / "e.ply", check=False)
    assert r.returncode == 0 and "outside the volume's range" in r.stderr and "0 triangles" in r.stdout
    assert read_ply(tmp_path / "e.ply").GetNumberOfPolys() == 0


def test_python_equals_command_line(binary, tmp_path):
    import vislab
    tris, verts, _ = extract(binary, tmp_path, "m.ply")
    cli = read_ply(tmp_path / "m.ply")
    m = vislab.isosurface(vislab.read_volume(str(tmp_path / "f.npy")), 0.5)
    assert m["triangles"].shape == (tris, 3) and m["vertices"].shape == (verts, 3) == m["normals"].shape
    points = np.array([cli.GetPoint(i) for i in range(cli.GetNumberOfPoints())], dtype=np.float32)
    np.testing.assert_array_equal(m["vertices"], points)  # the same mesh, in the same order
    assert m["closed"] and m["euler"] == 2
    np.testing.assert_allclose(np.linalg.norm(m["normals"], axis=1), 1.0, atol=1e-5)
    both = vislab.isosurface(vislab.read_volume(str(tmp_path / "f.npy")), [0.5, 0.8])
    assert len(both["triangles"]) > tris and both["euler"] > 2  # a second, inner surface in the same mesh


def test_smooth_and_largest_component(binary, tmp_path):
    import vislab
    extract(binary, tmp_path, "s.ply", "--smooth", "5", "--largest-component")
    cli = read_ply(tmp_path / "s.ply")
    v = vislab.read_volume(str(tmp_path / "f.npy"))
    plain = vislab.isosurface(v, 0.5)
    m = vislab.isosurface(v, 0.5, smooth=5, largest_component=True)
    assert m["closed"] and m["euler"] == 2 and len(m["triangles"]) == cli.GetNumberOfPolys()
    assert abs(m["volume"] - plain["volume"]) < 0.01 * plain["volume"]  # Taubin's steps do not shrink it
    points = np.array([cli.GetPoint(i) for i in range(cli.GetNumberOfPoints())], dtype=np.float32)
    np.testing.assert_array_equal(m["vertices"], points)
    r = binary("isosurface", tmp_path / "f.npy", "--value", "0.5", "--smooth", "-1", "--out", tmp_path / "x.ply",
               check=False)
    assert r.returncode != 0 and "error: --smooth -1" in r.stderr


VTK_WRITERS = {  # file name: (writer, its settings) - every layout VTK's mesh writers produce
    "default.vtp": (vtk.vtkXMLPolyDataWriter, []),  # appended, base64, zlib
    "raw.vtp": (vtk.vtkXMLPolyDataWriter, ["SetDataModeToAppended", "EncodeAppendedDataOff"]),
    "binary.vtp": (vtk.vtkXMLPolyDataWriter, ["SetDataModeToBinary"]),
    "ascii.vtp": (vtk.vtkXMLPolyDataWriter, ["SetDataModeToAscii"]),
    "be64.vtp": (vtk.vtkXMLPolyDataWriter, ["SetCompressorTypeToNone", "SetHeaderTypeToUInt64",
                                             "SetByteOrderToBigEndian"]),
    "binary.ply": (vtk.vtkPLYWriter, []),
    "ascii.ply": (vtk.vtkPLYWriter, ["SetFileTypeToASCII"]),
    "be.ply": (vtk.vtkPLYWriter, ["SetDataByteOrderToBigEndian"]),
    "ascii.stl": (vtk.vtkSTLWriter, ["SetFileTypeToASCII"]),
    "binary.stl": (vtk.vtkSTLWriter, ["SetFileTypeToBinary"]),
    "vtk.obj": (vtk.vtkOBJWriter, []),
    "strips.vtp": (vtk.vtkXMLPolyDataWriter, []),  # triangle strips (vtkStripper)
}


@pytest.mark.parametrize("name", sorted(VTK_WRITERS))
def test_files_vtk_writes_are_read(binary, tmp_path, name):
    """`vislab info` of what VTK's writers write: VTK's own counts of points and triangles, its area
    (vtkMassProperties) and the closed surface with its normals where the format holds them."""
    import json
    extract(binary, tmp_path, "m.ply")
    mesh = read_ply(tmp_path / "m.ply")
    writer_class, settings = VTK_WRITERS[name]
    data = mesh
    if name == "strips.vtp":
        strip = vtk.vtkStripper()
        strip.SetInputData(mesh)
        strip.Update()
        data = strip.GetOutput()
        assert data.GetNumberOfStrips() > 0
    w = writer_class()
    for s in settings:
        getattr(w, s)()
    w.SetFileName(str(tmp_path / name))
    w.SetInputData(data)
    assert w.Write() == 1
    info = json.loads(binary("info", "--json", tmp_path / name).stdout)
    area = vtk.vtkMassProperties()
    area.SetInputData(mesh)
    area.Update()
    assert info["vertices"] == mesh.GetNumberOfPoints()
    assert info["triangles"] == mesh.GetNumberOfPolys()
    assert info["area"] == pytest.approx(area.GetSurfaceArea(), rel=1e-5)
    assert info["volume"] == pytest.approx(area.GetVolume(), rel=1e-4)
    assert info["closed"] and info["euler"] == 2
    # Normals where VTK's own reader finds them in the file (whether vtkPLYWriter writes them varies between builds).
    back = {"vtp": vtk.vtkXMLPolyDataReader, "ply": vtk.vtkPLYReader, "stl": vtk.vtkSTLReader,
            "obj": vtk.vtkOBJReader}[name.rsplit(".", 1)[1]]()
    back.SetFileName(str(tmp_path / name))
    back.Update()
    assert info["normals"] == (back.GetOutput().GetPointData().GetNormals() is not None)


def test_convert_between_mesh_formats(binary, tmp_path):
    """`vislab convert` of a mesh keeps it: PLY to OBJ to STL to VTP, the counts and area as VTK reads them."""
    extract(binary, tmp_path, "m.ply")
    prev = tmp_path / "m.ply"
    for ext in ("obj", "stl", "vtp"):
        binary("convert", prev, tmp_path / ("c." + ext))
        prev = tmp_path / ("c." + ext)
    r = vtk.vtkXMLPolyDataReader()
    r.SetFileName(str(prev))
    r.Update()
    src = read_ply(tmp_path / "m.ply")
    assert r.GetOutput().GetNumberOfPolys() == src.GetNumberOfPolys()
    assert r.GetOutput().GetNumberOfPoints() == src.GetNumberOfPoints()
    bad = binary("convert", tmp_path / "m.ply", tmp_path / "m.nrrd", check=False)
    assert bad.returncode != 0 and "error: convert" in bad.stderr and "a mesh converts to a mesh" in bad.stderr


def boxes():
    """Label 2 on x 1..3, y 1..4, z 1..5 and label 5 on x 6..7, y 6..7, z 6..7 (touching the last slice), as an int16
    array [z, y, x]."""
    s = np.zeros((8, 10, 10), np.int16)
    s[1:6, 1:5, 1:4] = 2
    s[6:8, 6:8, 6:8] = 5
    return s


def test_label_meshes(binary, tmp_path):
    """`isosurface --labels`: one closed mesh a label, named from a 3D Slicer colour table, each enclosing its box of
    voxels less marching cubes' chamfers (a b c - (a + b + c) / 2 + 2/3, by VTK's vtkMassProperties), in the world
    of the label volume's affine (a NIfTI written by nibabel: spacing 2, origin (10, 20, 30))."""
    nib = ensure("nibabel", "python3-nibabel")
    affine = np.diag([2.0, 2.0, 2.0, 1.0])
    affine[:3, 3] = (10, 20, 30)
    nib.save(nib.Nifti1Image(np.ascontiguousarray(boxes().transpose(2, 1, 0)), affine), tmp_path / "seg.nii.gz")
    (tmp_path / "t.ctbl").write_text("# Color table file\n0 Background 0 0 0 0\n2 kidney 1 2 3 255\n")
    r = binary("isosurface", "--labels", tmp_path / "seg.nii.gz", "--label-table", tmp_path / "t.ctbl", "--out",
               tmp_path / "meshes")
    assert "2 labels" in r.stdout
    for name, (a, b, c), lo in (("2_kidney.ply", (3, 4, 5), (1, 1, 1)), ("5.ply", (2, 2, 2), (6, 6, 6))):
        mesh = read_ply(tmp_path / "meshes" / name)
        mass = vtk.vtkMassProperties()
        mass.SetInputData(mesh)
        mass.Update()
        assert mass.GetVolume() == pytest.approx(8 * (a * b * c - (a + b + c) / 2 + 2 / 3), rel=1e-6)  # 2^3 a voxel
        bounds = mesh.GetBounds()
        for axis in range(3):  # half a voxel outside the first voxel, in world units
            assert bounds[2 * axis] == pytest.approx(affine[axis, 3] + 2 * (lo[axis] - 0.5))
    only = binary("isosurface", "--labels", tmp_path / "seg.nii.gz", "--label", "5,9", "--format", "stl", "--out",
                  tmp_path / "only")
    assert sorted(p.name for p in (tmp_path / "only").iterdir()) == ["5.stl"]
    assert "label 9 is not in" in only.stderr
    np.save(tmp_path / "f.npy", field())
    bad = binary("isosurface", "--labels", tmp_path / "f.npy", "--out", tmp_path / "x", check=False)
    assert bad.returncode != 0 and "not a whole number" in bad.stderr


def test_label_surfaces_in_the_render(binary, tmp_path):
    """render --labels: each label's surface in the view in its table's colour, lit head-on (k_a + k_d of the colour
    plus k_s of white), where its box of voxels is; --label picks; a label the table does not name takes the
    default palette's colour (5: the fifth), and a hidden one (ITK-SNAP's VIS 0) is left out."""
    seg = boxes()
    np.save(tmp_path / "seg.npy", seg)
    np.save(tmp_path / "vol.npy", np.zeros(seg.shape, np.float32))  # an empty scan: only the labels show
    (tmp_path / "t.txt").write_text('0 0 0 0 0 0 0 "bg"\n2 255 0 0 1 1 1 "red"\n5 0 0 255 1 0 1 "hidden"\n')
    out = tmp_path / "l.npy"
    base = ["render", tmp_path / "vol.npy", "--view", "+z", "--ortho", "--size", "10x10", "--out", out]
    binary(*base, "--labels", tmp_path / "seg.npy", "--label-table", tmp_path / "t.txt")
    img = np.load(out)
    np.testing.assert_allclose(img[2, 2, :3], [1.0, 0.2, 0.2], atol=1e-5)  # label 2 over x, y 1..3, 1..4: red, lit
    np.testing.assert_allclose(img[6, 6, :3], [0, 0, 0], atol=1e-6)  # label 5 hidden
    binary(*base, "--labels", tmp_path / "seg.npy", "--label", "5")
    img = np.load(out)
    np.testing.assert_allclose(img[2, 2, :3], [0, 0, 0], atol=1e-6)  # label 2 not asked for
    c = img[7, 7, :3]  # label 5 (its box two voxels wide: no normal faces the eye) in the default palette's colour
    assert c.max() > 0.3 and abs(c[2] - c[0]) > 0.1
    bad = binary(*base, "--labels", tmp_path / "seg.npy", "--label", "x", check=False)
    assert bad.returncode != 0 and "expected whole numbers" in bad.stderr


def test_decimate(binary, tmp_path):
    """--decimate 0.25 keeps a quarter of the triangles (VTK's reader counts them), the blobs' surface closed and its
    volume (vtkMassProperties) within 1% of the full mesh's; Python's decimate= gives the command line's mesh."""
    import vislab
    tris, _, _ = extract(binary, tmp_path, "full.ply")
    quarter, verts, out = extract(binary, tmp_path, "q.ply", "--decimate", "0.25")
    assert "decimated: %d of %d triangles" % (quarter, tris) in out
    assert 0.24 * tris <= quarter <= 0.25 * tris + 2
    assert ", closed, Euler characteristic 2" in out
    volumes = []
    for name in ("full.ply", "q.ply"):
        mass = vtk.vtkMassProperties()
        mass.SetInputData(read_ply(tmp_path / name))
        mass.Update()
        volumes.append(mass.GetVolume())
    assert volumes[1] == pytest.approx(volumes[0], rel=0.01)
    m = vislab.isosurface(vislab.read_volume(str(tmp_path / "f.npy")), 0.5, decimate=0.25)
    assert m["triangles"].shape == (quarter, 3) and m["vertices"].shape == (verts, 3)
    with pytest.raises(ValueError, match="decimate"):
        vislab.isosurface(vislab.read_volume(str(tmp_path / "f.npy")), 0.5, decimate=0)
    bad = binary("isosurface", tmp_path / "f.npy", "--value", "0.5", "--decimate", "1.5", "--out", tmp_path / "x.ply",
                 check=False)
    assert bad.returncode != 0 and "error: --decimate 1.5" in bad.stderr


def test_read_and_write_mesh(binary, tmp_path):
    """vislab.read_mesh gives VTK's points and triangles of a file VTK wrote (the default zlib .vtp), with the
    measures `vislab info` prints; write_mesh writes isosurface's dict back, and refuses a triangle past the vertices."""
    import vislab
    extract(binary, tmp_path, "m.ply")
    mesh = read_ply(tmp_path / "m.ply")
    w = vtk.vtkXMLPolyDataWriter()
    w.SetFileName(str(tmp_path / "m.vtp"))
    w.SetInputData(mesh)
    w.Write()
    m = vislab.read_mesh(str(tmp_path / "m.vtp"))
    points = np.array([mesh.GetPoint(i) for i in range(mesh.GetNumberOfPoints())], dtype=np.float32)
    np.testing.assert_array_equal(m["vertices"], points)
    from vtk.util.numpy_support import vtk_to_numpy
    cells = vtk_to_numpy(mesh.GetPolys().GetData()).reshape(-1, 4)[:, 1:]
    np.testing.assert_array_equal(m["triangles"], cells)
    assert m["closed"] and m["euler"] == 2 and m["normals"].shape == points.shape
    vislab.write_mesh(str(tmp_path / "back.obj"), m)
    back = vislab.read_mesh(str(tmp_path / "back.obj"))
    np.testing.assert_array_equal(back["triangles"], m["triangles"])
    np.testing.assert_allclose(back["vertices"], m["vertices"], rtol=1e-6)
    with pytest.raises(ValueError, match="names vertex 5 of 3"):
        vislab.write_mesh(str(tmp_path / "bad.ply"), {"vertices": np.zeros((3, 3)), "triangles": [[0, 1, 5]]})
    with pytest.raises(ValueError):
        vislab.read_mesh(str(tmp_path / "missing.ply"))


def test_meshes_in_the_render(binary, tmp_path):
    """A mesh in the volume view: the surface the render extracts draws as the same surface read from the file
    `vislab isosurface` wrote; a VTK plane in front of the box covers it, lit head-on: k_a + k_d of the mesh colour
    plus k_s of white (0.1 + 0.7, 0.2: the course's Phong terms)."""
    import vislab
    extract(binary, tmp_path, "m.ply", "--normals", "gradient")
    v = vislab.Volume.from_numpy(field())
    kw = dict(size=(64, 48), view="+z", ortho=True)
    inside = vislab.render(v, surface=True, surfaceValue=0.5, **kw)
    from_file = vislab.render(v, mesh=str(tmp_path / "m.ply"), **kw)
    bare = vislab.render(v, **kw)
    np.testing.assert_allclose(from_file, inside, atol=1e-6)
    assert np.abs(inside - bare).max() > 0.3  # the surface shows
    plane = vtk.vtkPlaneSource()
    plane.SetOrigin(-50, -50, -3)
    plane.SetPoint1(100, -50, -3)
    plane.SetPoint2(-50, 100, -3)
    tri = vtk.vtkTriangleFilter()
    tri.SetInputConnection(plane.GetOutputPort())
    w = vtk.vtkPLYWriter()
    w.SetFileName(str(tmp_path / "plane.ply"))
    w.SetInputConnection(tri.GetOutputPort())
    w.Write()
    covered = vislab.render(v, mesh=str(tmp_path / "plane.ply"), meshColor=(0.5, 0.25, 1.0), **kw)
    np.testing.assert_allclose(covered[..., :3], np.broadcast_to([0.6, 0.4, 1.0], covered[..., :3].shape), atol=1e-5)
    with pytest.raises(ValueError, match="missing.ply"):
        vislab.render(v, mesh=str(tmp_path / "missing.ply"), **kw)


def test_labels_over_the_slicer(binary, tmp_path):
    """render --mode slicer --labels: the slice of an empty scan (black) under label 2's voxels in its table's red,
    filled at --label-fill times its opacity and outlined at its opacity where the label's voxel has another beside
    it within the plane, --label-overlay picking; the label surfaces are left out while it shows (no lit shades)."""
    seg = boxes()
    np.save(tmp_path / "seg.npy", seg)
    np.save(tmp_path / "vol.npy", np.zeros(seg.shape, np.float32))
    (tmp_path / "t.txt").write_text('0 0 0 0 0 0 0 "bg"\n2 255 0 0 1 1 1 "red"\n')
    out = tmp_path / "s.npy"
    base = ["render", tmp_path / "vol.npy", "--mode", "slicer", "--view", "+z", "--ortho", "--size", "64x64",
            "--labels", tmp_path / "seg.npy", "--label-table", tmp_path / "t.txt", "--out", out]

    def reds(*args):
        binary(*base, *args)
        img = np.load(out)[..., :3]
        assert np.all(img[..., 1:] == 0)  # black, or red alone
        return {round(float(v), 4): int(n) for v, n in zip(*np.unique(img[..., 0], return_counts=True))}

    both = reds()  # the plane z = 3.5 (nearest voxels z = 4): label 2 on x 1..3, y 1..4, inside it x = 2, y = 2..3
    assert set(both) == {0.0, 0.4, 1.0}
    assert both[1.0] > 3 * both[0.4]  # 10 voxels of outline about 2 of fill
    assert set(reds("--label-overlay", "outline")) == {0.0, 1.0}
    fill = reds("--label-overlay", "fill", "--label-fill", "0.5")
    assert set(fill) == {0.0, 0.5} and fill[0.5] == both[1.0] + both[0.4]
    binary(*base, "--label-overlay", "none")  # no overlay: the label surfaces are back, lit (white highlights)
    assert np.load(out)[..., 1].max() > 0.05
