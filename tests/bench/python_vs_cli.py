#!/usr/bin/python3
"""The Python module's costs beside the command line, in one run (README: Python; issue: call overhead, copies, the
GIL): tests/bench/python_vs_cli.py [build/bin/vislab]

1. vislab.render of the MRI head at 512 x 512 against `vislab render --repeat 7`, per mode, in alternating rounds.
2. 1000 vislab.filters.gaussian calls on a 64 x 64 field against `vislab filter --op gaussian --repeat 1000`'s median
   (the C++ call alone): the call overhead and the copies in and out.
3. Two Python threads running single-threaded work (the Gaussian of a 2048^2 field, ten times each) at once
   against one after the other: the GIL released while the core works.
4. Peak resident memory of Volume.from_numpy of a 512^3 int16 array and a MIP of it, against the array's bytes,
   and how soon Ctrl+C (SIGINT one second into a 2048^2 composite render of it) raises KeyboardInterrupt.
Medians and ratios only: the machine is shared."""
import os
import re
import resource
import statistics
import subprocess
import sys
import threading
import time

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
BIN = os.path.abspath(sys.argv[1] if len(sys.argv) > 1 else "build/bin/vislab")
sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(BIN)), "python"))
import vislab  # noqa: E402

HEAD = "/usr/share/mricron/templates/ch2.nii.gz"


def cli_median(args):
    out = subprocess.run([BIN, *args], check=True, capture_output=True, text=True).stdout
    return float(re.search(r"median ([0-9.]+) ms", out).group(1)) / 1e3


def median_time(f, n):
    times = []
    for _ in range(n):
        t0 = time.perf_counter()
        f()
        times.append(time.perf_counter() - t0)
    return statistics.median(times)


def render_overhead():
    """Rounds of (the command line's median of 7, Python's median of 7) in turn, so that load drifting over the run
    falls on both; the ratio is the median of the rounds'."""
    head = vislab.read_volume(HEAD)
    for mode, extra in (("mip", {}), ("composite", {}), ("composite", {"shading": "phong"})):
        flags = ["--mode", mode] + sum((["--" + k, v] for k, v in extra.items()), [])
        rounds = []
        for _ in range(5):
            cli = cli_median(["render", HEAD, "--size", "512x512", "--out", "/tmp/vislab_bench.npy", "--repeat", "7",
                              *flags])
            py = median_time(lambda: vislab.render(head, mode=mode, size=(512, 512), **extra), 7)
            rounds.append((py / cli, py, cli))
        ratio, py, cli = sorted(rounds)[len(rounds) // 2]
        name = mode + ("+" + extra["shading"] if extra else "")
        print(f"render {name:16s} python {py * 1e3:7.2f} ms  command line {cli * 1e3:7.2f} ms  ratio {ratio:.3f} "
              f"(median of {len(rounds)} rounds)")


def call_overhead():
    field = np.random.default_rng(0).random((64, 64)).astype(np.float32)
    np.save("/tmp/vislab_bench_field.npy", field)
    cli = cli_median(["filter", "/tmp/vislab_bench_field.npy", "--op", "gaussian", "--out", "/tmp/vislab_bench_o.npy",
                      "--repeat", "1000"])
    loops = [median_time(lambda: [vislab.filters.gaussian(field) for _ in range(1000)], 1) / 1000 for _ in range(5)]
    py = statistics.median(loops)
    print(f"gaussian 64x64     python {py * 1e6:7.2f} us  C++ alone    {cli * 1e6:7.2f} us  ratio {py / cli:.3f}")


def threads_overlap():
    y, x = np.mgrid[0:2048, 0:2048]
    field = (np.sin(x / 40.0) * np.cos(y / 53.0)).astype(np.float32)

    def work():
        for _ in range(10):
            vislab.filters.gaussian(field)
    serial = median_time(lambda: (work(), work()), 5)

    def both():
        ts = [threading.Thread(target=work) for _ in range(2)]
        for t in ts:
            t.start()
        for t in ts:
            t.join()
    parallel = median_time(both, 5)
    print(f"two threads        together {parallel:.3f} s  one after the other {serial:.3f} s  ratio "
          f"{parallel / serial:.3f} ({os.cpu_count()} cores)")


def zero_copy():
    script = ("import resource, sys, numpy as np; sys.path.insert(0, %r); import vislab\n"
              "a = np.full((512, 512, 512), 5, np.int16); a[100:400, 100:400, 100:400] = 1000\n"
              "base = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss\n"
              "v = vislab.Volume.from_numpy(a)\n"
              "img = vislab.render(v, mode='mip', size=(256, 256))\n"
              "peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss\n"
              "import signal, threading, time\n"
              "threading.Timer(1.0, lambda: signal.raise_signal(signal.SIGINT)).start()\n"
              "t0 = time.perf_counter()\n"
              "try:\n"
              "    vislab.render(v, mode='composite', size=(2048, 2048), step=0.1, emptySpaceSkipping=False)\n"
              "    late = -1.0\n"
              "except KeyboardInterrupt:\n"
              "    late = time.perf_counter() - t0 - 1.0\n"
              "print(base, peak, a.nbytes // 1024, late)") % os.path.join(os.path.dirname(os.path.dirname(BIN)),
                                                                       "python")
    base, peak, array, late = subprocess.run([sys.executable, "-c", script], check=True, capture_output=True,
                                             text=True).stdout.split()
    base, peak, array, late = int(base), int(peak), int(array), float(late)
    print(f"from_numpy 512^3 int16 + MIP: {(peak - base) / 1024:.0f} MiB above the array's own "
          f"{array / 1024:.0f} MiB (peak {peak / 1024:.0f} MiB, {peak / array:.2f}x the array)")
    print(f"Ctrl+C one second into a 2048^2 render of it: KeyboardInterrupt {late * 1e3:.0f} ms later" if late >= 0
          else "Ctrl+C: the render ended before the signal")


if __name__ == "__main__":
    render_overhead()
    call_overhead()
    threads_overlap()
    zero_copy()
