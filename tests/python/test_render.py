"""vislab.render against its command-line twin `vislab render` (the same core: bit for bit), and every settings row
as a keyword with the row's range."""
import json
import os
import re
import signal
import threading
import time
import warnings

import numpy as np
import pytest

from conftest import MRI_HEAD

import vislab

TF = [[0, 0, 0, 0, 0], [120, 1, 0.6, 0.3, 0.05], [254, 1, 1, 1, 0.9]]


@pytest.fixture(scope="module")
def head():
    return vislab.read_volume(MRI_HEAD)


def cli_render(binary, tmp_path, *args):
    """`vislab render ARGS` as a loop of renders runs it (--repeat: stored gradients where they pay), which is how
    the module derives the scene it keeps for the next render."""
    out = tmp_path / "cli.npy"
    binary("render", *args, "--out", out, "--repeat", "1")
    return np.load(out)


@pytest.mark.parametrize("flags, kwargs", [
    (["--mode", "mip"], dict(mode="mip")),
    (["--mode", "composite", "--shading", "phong", "--step", "0.7", "--azimuth", "120"],
     dict(mode="composite", shading="phong", step=0.7, azimuth=120)),
    (["--mode", "iso", "--iso", "90", "--ambient", "0.3", "--ortho", "--elevation", "-30"],
     dict(mode="iso", isoValue=90, ambient=0.3, ortho=True, elevation=-30)),
    (["--mode", "average", "--no-skipping", "--background", "0.2,0.3,0.4"],
     dict(mode="average", emptySpaceSkipping=False, background=(0.2, 0.3, 0.4))),
])
def test_render_equals_command_line(binary, tmp_path, head, flags, kwargs):
    expected = cli_render(binary, tmp_path, MRI_HEAD, "--size", "96x64", *flags)
    img = vislab.render(head, size=(96, 64), **kwargs)
    assert img.shape == (64, 96, 4) and img.dtype == np.float32
    np.testing.assert_array_equal(img, expected)


def test_tf_and_camera_equal_command_line(binary, tmp_path, head):
    tf_file = tmp_path / "tf.json"
    tf_file.write_text(json.dumps({"points": TF}))
    cam = vislab.Camera(position=(300, -200, 150), focal_point=(0, -18, 18), view_up=(0, 0, 1), view_angle=25)
    expected = cli_render(binary, tmp_path, MRI_HEAD, "--size", "80x80", "--tf", tf_file, "--camera-position",
                          "300,-200,150", "--focal-point", "0,-18,18", "--view-angle", "25")
    np.testing.assert_array_equal(vislab.render(head, tf=TF, size=(80, 80), camera=cam), expected)
    np.testing.assert_array_equal(vislab.render(head, tf=str(tf_file), size=(80, 80), camera=cam), expected)


def test_render_session_equals_command_line(binary, tmp_path):
    session = {"view": "volume", "raycaster": {"volume": MRI_HEAD, "mode": "mip", "azimuth": 200, "zoom": 1.5}}
    path = tmp_path / "s.json"
    path.write_text(json.dumps(session))
    expected = cli_render(binary, tmp_path, "--session", path, "--size", "64x48")
    default = cli_render(binary, tmp_path, MRI_HEAD, "--mode", "mip", "--size", "64x48")
    assert not np.array_equal(default, expected)  # the session's camera counts
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # a session this test got wrong would warn
        np.testing.assert_array_equal(vislab.render_session(str(path), size=(64, 48)), expected)
        np.testing.assert_array_equal(vislab.render_session(session, size=(64, 48)), expected)
    over = cli_render(binary, tmp_path, "--session", path, "--size", "64x48", "--azimuth", "20")
    np.testing.assert_array_equal(vislab.render_session(session, size=(64, 48), azimuth=20), over)
    with pytest.warns(UserWarning, match="unknown session key 'colour'"):
        vislab.render_session({**session, "colour": 1}, size=(8, 8))


def test_from_numpy_renders_as_the_file(head):
    copy = vislab.Volume.from_numpy(head.voxels, spacing=head.spacing, origin=head.origin, direction=head.direction)
    np.testing.assert_array_equal(vislab.render(copy, size=(48, 48), mode="mip"),
                                  vislab.render(head, size=(48, 48), mode="mip"))


def test_image_shows_inline_as_the_command_line_png(binary, tmp_path, head):
    out = tmp_path / "cli.png"
    binary("render", MRI_HEAD, "--size", "40x30", "--out", out, "--repeat", "1")
    assert vislab.render(head, size=(40, 30))._repr_png_() == out.read_bytes()


def cli_flags(binary):
    """The flags `vislab render --help` lists: an independent list of what the command line takes."""
    return set(re.findall(r"(--[a-z][a-z0-9-]*)", binary("render", "--help").stdout))


def test_every_render_row_is_a_keyword_with_its_range(binary):
    tiny = vislab.Volume.from_numpy(np.arange(27, dtype=np.float32).reshape(3, 3, 3))
    rows = vislab.render_settings()
    flags = cli_flags(binary)
    # Every flag of a row is a keyword; the others are the command's own (read_volume's, size, tf, tf2d, view,
    # trace_ray's, the output): a new flag without a row fails here until Python has its counterpart.
    command_only = {"--annotations", "--array", "--backend", "--clip-range", "--frame", "--help", "--label",
                    "--label-table", "--labels", "--mesh", "--origin",
                    "--out", "--print-command", "--repeat", "--sample-distance", "--series", "--series-range",
                    "--session", "--size", "--spacing", "--tf", "--tf2d", "--time", "--trace-out", "--trace-pixel",
                    "--view", "--visibility-histogram"}  # (Python: vislab.visibility_histogram)
    assert flags - {r["cli"] for r in rows if r["cli"]} == command_only
    for row in rows:
        name, kind = row["name"], row["kind"]
        if kind == "enum":
            for choice in row["choices"]:
                if row["key"] != "backend" or choice == "cpu":
                    vislab.render(tiny, size=(4, 4), **{name: choice})
            with pytest.raises(ValueError, match=f"^{name}: 'nonsense' is not a choice: choose"):
                vislab.render(tiny, size=(4, 4), **{name: "nonsense"})
            continue
        if kind == "bool":
            for b in (False, True):
                vislab.render(tiny, size=(4, 4), **{name: b})
            with pytest.raises(ValueError, match="is not True or False"):
                vislab.render(tiny, size=(4, 4), **{name: 3})
            continue
        n = {"vec3": 3, "vec4": 4}.get(kind, 1)
        lo, hi = row["min"], row["max"]
        for x in (lo, hi):
            vislab.render(tiny, size=(4, 4), **{name: x if n == 1 else [x] * n})
        beyond = hi + max(1.0, abs(hi))
        with pytest.raises(ValueError, match=rf"^{name}: .* must be in "):
            vislab.render(tiny, size=(4, 4), **{name: beyond if n == 1 else [beyond] * n})


def test_array_keys_of_the_session_set_all_their_rows(head):
    by_rows = vislab.render(head, size=(32, 32), mode="composite", shading="phong", ambient=0.4, diffuse=0.5,
                            specular=0.1, specularPower=20)
    by_key = vislab.render(head, size=(32, 32), mode="composite", shading="phong", material=[0.4, 0.5, 0.1, 20])
    np.testing.assert_array_equal(by_rows, by_key)
    with pytest.raises(ValueError, match="material: .* is not a sequence of 4 values"):
        vislab.render(head, material=[1, 2])


def test_trace_ray_equals_command_line(binary, tmp_path, head):
    out = tmp_path / "ray.json"
    binary("render", MRI_HEAD, "--size", "64x64", "--mode", "composite", "--trace-pixel", "32,30", "--trace-out", out,
           "--repeat", "1")
    assert vislab.trace_ray(head, (32, 30), size=(64, 64), mode="composite") == json.loads(out.read_text())
    with pytest.raises(ValueError, match="outside"):
        vislab.trace_ray(head, (64, 0), size=(64, 64))


def test_ctrl_c_stops_a_render(head):
    """A render far longer than the signal's delay on any machine (4096^2 pixels at a 0.05 voxel step): SIGINT
    raises KeyboardInterrupt instead of waiting for the picture."""
    timer = threading.Timer(0.3, lambda: signal.raise_signal(signal.SIGINT))
    timer.start()
    with pytest.raises(KeyboardInterrupt):
        vislab.render(head, size=(4096, 4096), step=0.05, mode="composite", emptySpaceSkipping=False)
    timer.join()


def test_the_kept_scene_follows_the_settings_and_the_tf_file(binary, tmp_path, head):
    """A render keeps the scene it derived for the next one with the same TFs and render settings (a camera loop
    costs what `render --repeat` does); a different setting, or a TF file written since, derives it again."""
    tf_file = tmp_path / "tf.json"
    tf_file.write_text(json.dumps({"points": TF}))
    first = vislab.render(head, tf=str(tf_file), size=(48, 48))
    tf_file.write_text(json.dumps({"points": [[0, 0, 0, 0, 0], [254, 0.2, 0.9, 0.4, 0.8]]}))
    os.utime(tf_file, ns=(10**18, 10**18))  # a time unlike the first write's, however fast the machine
    expected = cli_render(binary, tmp_path, MRI_HEAD, "--size", "48x48", "--tf", tf_file)
    assert not np.array_equal(first, expected)
    np.testing.assert_array_equal(vislab.render(head, tf=str(tf_file), size=(48, 48)), expected)
    mip = cli_render(binary, tmp_path, MRI_HEAD, "--size", "48x48", "--mode", "mip")
    np.testing.assert_array_equal(vislab.render(head, size=(48, 48), mode="mip"), mip)
    head.release_scene()
    np.testing.assert_array_equal(vislab.render(head, size=(48, 48), mode="mip"), mip)


def test_threads_rendering_one_volume_get_their_own_pictures(head):
    settings = [dict(mode="mip"), dict(mode="composite", shading="phong"), dict(mode="iso", isoValue=80)] * 2
    alone = [vislab.render(head, size=(40, 40), **s) for s in settings]
    together = [None] * len(settings)

    def work(i):
        together[i] = vislab.render(head, size=(40, 40), **settings[i])
    threads = [threading.Thread(target=work, args=(i,)) for i in range(len(settings))]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for a, b in zip(alone, together):
        np.testing.assert_array_equal(a, b)


@pytest.mark.skipif(not os.environ.get("DISPLAY"), reason="the GPU back end needs a display (ctest gives one)")
def test_gpu_backend_equals_the_command_line_and_the_cpu(binary, tmp_path, head):
    expected = cli_render(binary, tmp_path, MRI_HEAD, "--size", "96x64", "--backend", "gpu", "--mode", "composite")
    gpu = vislab.render(head, size=(96, 64), backend="gpu", mode="composite")
    np.testing.assert_array_equal(gpu, expected)
    cpu = vislab.render(head, size=(96, 64), mode="composite")
    assert np.abs(gpu[..., :3] - cpu[..., :3]).max() < 4 / 255  # the two ray casters agree (alpha: the GPU's opaque)
    with pytest.raises(ValueError, match="trace_ray records the CPU's ray"):
        vislab.trace_ray(head, (1, 1), backend="gpu")


ORBIT = {"view": "volume",
         "raycaster": {"volume": MRI_HEAD, "mode": "mip", "azimuth": 0},
         "animation": {"duration": 2, "tracks": [
             {"key": "raycaster.azimuth", "keys": [{"t": 0, "value": 0}, {"t": 2, "value": 90}]}]}}


def test_animate_equals_the_command_line(binary, tmp_path):
    path = tmp_path / "orbit.json"
    path.write_text(json.dumps(ORBIT))
    binary("animate", "--session", path, "--fps", "2", "--size", "48x40", "--out", str(tmp_path / "cli") + "/")
    frames = vislab.animate(ORBIT, fps=2, size=(48, 40))
    assert frames.shape == (4, 40, 48, 4) and frames.dtype == np.float32
    assert vislab.animate(str(path), fps=2, size=(48, 40), out=str(tmp_path / "py") + "/") == 4
    for k in range(4):
        cli = (tmp_path / "cli" / f"frame_{k:04d}.png").read_bytes()
        assert (tmp_path / "py" / f"frame_{k:04d}.png").read_bytes() == cli
        assert vislab.png(frames[k]) == cli
    # frame k is the still of the session at t_k = k D / n: frame 1 at t = 0.5, the azimuth a quarter of the way
    still = vislab.render_session({**ORBIT, "raycaster": {**ORBIT["raycaster"], "azimuth": 22.5}}, size=(48, 40))
    assert vislab.png(still) == vislab.png(frames[1])
    with pytest.raises(ValueError, match="nothing moves: .* give duration=SECONDS"):
        vislab.animate({"view": "volume", "raycaster": {"volume": MRI_HEAD}}, size=(16, 16))


def test_a_forked_process_renders(head):
    """multiprocessing forks by default: a child of a process that has rendered renders too (the parent's worker
    thread is not in the child)."""
    vislab.render(head, size=(16, 16), mode="mip")
    pid = os.fork()
    if pid == 0:
        try:
            img = vislab.render(head, size=(16, 16), mode="mip")
            os._exit(0 if img.shape == (16, 16, 4) else 1)
        except BaseException:
            os._exit(2)
    for _ in range(600):  # up to a minute: a child stuck on the parent's worker would never end
        done, status = os.waitpid(pid, os.WNOHANG)
        if done:
            break
        time.sleep(0.1)
    else:
        os.kill(pid, signal.SIGKILL)
        os.waitpid(pid, 0)
        pytest.fail("the forked child hung")
    assert os.waitstatus_to_exitcode(status) == 0


def test_visibility_histogram_as_the_command_line_writes_it(binary, tmp_path):
    """vislab.visibility_histogram gives `render --visibility-histogram`'s bins for the same settings; its total is the
    accumulated opacity of render()'s picture summed over the pixels; MIP is refused."""
    head = vislab.read_volume(MRI_HEAD)
    out = tmp_path / "v.json"
    binary("render", MRI_HEAD, "--size", "40x30", "--visibility-histogram", out)
    cli = json.loads(out.read_text())
    vh = vislab.visibility_histogram(head, size=(40, 30))
    assert vh["pixels"] == cli["pixels"] == 1200
    np.testing.assert_allclose(vh["bins"], cli["bins"], rtol=1e-12, atol=0)
    rgba = np.asarray(vislab.render(head, size=(40, 30)))
    assert vh["total"] == pytest.approx(float(rgba[..., 3].astype(np.float64).sum()), rel=1e-4)
    with pytest.raises(ValueError, match="compositing"):
        vislab.visibility_histogram(head, size=(8, 8), mode="mip")
