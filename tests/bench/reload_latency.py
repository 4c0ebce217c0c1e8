#!/usr/bin/python3
"""Hot reload latency: a ShaderToy shader saved as an editor saves it, until the first frame drawn with it is on screen.

tests/bench/reload_latency.py build/bin/vislab [SAVES]
The lab runs interactively (real time, the watcher polling every 0.1 s) under xvfb-run with VISLAB_RELOAD_TRACE=1,
which prints the wall-clock moment each frame drawn with a rebuilt program was handed to the display. The script
saves a new version of the shader (write to a temporary file, rename over: what editors do) at random moments,
reads when it was on screen and reports the median and the largest of SAVES (default 20) saves, against the
300 ms goal (poll plus compile plus one frame)."""
import os, random, signal, subprocess, sys, tempfile, threading, time

GOAL_MS = 300.0


def shader(k):
    return ("void mainImage(out vec4 c, in vec2 p) {\n"
            f"  vec2 uv = p / iResolution.xy; float k = {k}.0;\n"
            "  c = vec4(0.5 + 0.5 * cos(k + iTime + uv.xyx * 6.0 + vec3(0, 2, 4)), 1.0);\n}\n")


def save(path, text):
    tmp = path + ".swp"
    with open(tmp, "w") as f:
        f.write(text)
    os.replace(tmp, path)


def main():
    vislab = os.path.abspath(sys.argv[1] if len(sys.argv) > 1 else "build/bin/vislab")
    saves = int(sys.argv[2]) if len(sys.argv) > 2 else 20
    work = tempfile.mkdtemp(prefix="vislab_reload_")
    path = os.path.join(work, "live.glsl")
    save(path, shader(0))
    env = dict(os.environ, VISLAB_RELOAD_TRACE="1", VISLAB_NO_AUTOSAVE="1")
    cmd = [vislab, "--shadertoy", path, "--view", "shadertoy", "--size", "1280x720"]
    if not os.environ.get("DISPLAY"):
        cmd = ["xvfb-run", "-a", "-s", "-screen 0 1280x720x24"] + cmd
    # A session of its own: the lab, and xvfb-run's server, are stopped together at the end.
    lab = subprocess.Popen(cmd, stderr=subprocess.PIPE, stdout=subprocess.DEVNULL, text=True, env=env,
                           start_new_session=True)
    shown, lock = [], threading.Condition()

    def read():
        for line in lab.stderr:
            if line.startswith("reload: on screen at "):
                with lock:
                    shown.append(float(line.split()[-1]))
                    lock.notify_all()

    threading.Thread(target=read, daemon=True).start()
    time.sleep(4.0)  # the window, the first frames
    latencies = []
    try:
        for k in range(1, saves + 1):
            time.sleep(random.uniform(0.2, 0.5))  # at any phase of the watcher's poll
            with lock:
                seen = len(shown)
            t0 = time.time()
            save(path, shader(k))
            with lock:
                if not lock.wait_for(lambda: len(shown) > seen, timeout=5.0):
                    sys.exit(f"FAILED: save {k} was not on screen within 5 s")
                latencies.append(1000.0 * (shown[seen] - t0))
    finally:
        os.killpg(lab.pid, signal.SIGTERM)
        lab.wait(timeout=10)
    latencies.sort()
    median, worst = latencies[len(latencies) // 2], latencies[-1]
    print(f"hot reload, save to screen ({saves} saves): median {median:.0f} ms, largest {worst:.0f} ms "
          f"(goal {GOAL_MS:.0f} ms: {'met' if worst <= GOAL_MS else 'NOT met'})")


if __name__ == "__main__":
    main()
