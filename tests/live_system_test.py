#!/usr/bin/env python3
"""imp_live with real clients during a wall-clock run of imp_run (ctest label "system").

Starts imp_live (port chosen by the kernel), then imp_run --clock wall; meanwhile Foxglove's own
client (tests/live_interop/check_live.js: @foxglove/ws-protocol + @foxglove/omgidl-serialization)
subscribes to every channel and checks the decoded messages, and headless Chromium
(tests/live_interop/screenshots.js) loads imp_live's page and takes two screenshots at least
GAP seconds of the run apart, which must differ in the arm and in each curve canvas. Then
imp_run must succeed, imp_live must stop cleanly on SIGINT and log its totals.

  live_system_test.py --bin DIR --interop DIR --chromium PATH [--vendor fastdds|cyclone]
"""

import argparse
import json
import os
import signal
import subprocess
import sys
import tempfile
import time

import matplotlib.image


def fail(why, *logs):
    print(f"live_system_test: FAIL: {why}", file=sys.stderr)
    for path in logs:
        if os.path.exists(path):
            with open(path, errors="replace") as f:
                print(f"--- last lines of {path}:\n" + "".join(f.readlines()[-25:]), file=sys.stderr)
    sys.exit(1)


def wait_for_file(path, proc, log, timeout_s):
    """Waits for `path` to appear while `proc` runs (polled at 20 Hz); returns its text."""
    until = time.monotonic() + timeout_s
    while not os.path.exists(path):
        if proc.poll() is not None:
            fail(f"{proc.args[0]} exited with {proc.returncode} before creating {path}", log)
        if time.monotonic() > until:
            fail(f"no {path} after {timeout_s} s", log)
        time.sleep(0.05)
    with open(path) as f:
        return f.read().strip()


def changed_fraction(a, b, box, scale):
    """Fraction of pixels of `box` (page coordinates) that differ between screenshots a and b."""
    left, top, width, height = (int(round(v * scale)) for v in box)
    ra = a[top:top + height, left:left + width, :3]
    rb = b[top:top + height, left:left + width, :3]
    if ra.size == 0 or ra.shape != rb.shape:
        fail(f"region {box} outside the screenshots {a.shape}")
    return float((abs(ra - rb).max(axis=2) > 0.1).mean())


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--bin", required=True)
    p.add_argument("--interop", required=True)
    p.add_argument("--chromium", required=True)
    p.add_argument("--node", default="node")
    p.add_argument("--vendor", default="fastdds")
    p.add_argument("--domain", default="41")
    p.add_argument("--gap", default="1.5", help="run seconds between the two screenshots")
    a = p.parse_args()

    tmp = tempfile.mkdtemp(prefix="imp_live_test.")
    common = ["--clock", "wall", "--vendor", a.vendor, "--domain", a.domain]
    live_log, run_log = f"{tmp}/live.log", f"{tmp}/run.log"
    ready = f"{tmp}/live.ready"
    with open(live_log, "w") as out:
        live = subprocess.Popen([f"{a.bin}/imp_live", *common, "--port", "0", "--ready-file", ready],
                                stdout=out, stderr=subprocess.STDOUT)
    try:
        port = wait_for_file(ready, live, live_log, 30)
        # imp_live's participant exists once it listens: the system starts after it (two Fast DDS
        # participants created at the same instant can pick the same participant index).
        with open(run_log, "w") as out:
            run = subprocess.Popen([f"{a.bin}/imp_run", *common, "--law", "pd", "--logs",
                                    f"{tmp}/logs"], stdout=out, stderr=subprocess.STDOUT)
        node_log, shots_log = f"{tmp}/node.log", f"{tmp}/shots.log"
        with open(node_log, "w") as out:
            node = subprocess.Popen([a.node, "check_live.js", f"ws://127.0.0.1:{port}", "40"],
                                    cwd=a.interop, stdout=out, stderr=subprocess.STDOUT)
        with open(shots_log, "w") as out:
            shots = subprocess.Popen([a.node, "screenshots.js", a.chromium,
                                      f"http://127.0.0.1:{port}/", tmp, a.gap, "40"],
                                     cwd=a.interop, stdout=out, stderr=subprocess.STDOUT)
        if node.wait(timeout=60) != 0:
            fail("Foxglove client check failed", node_log, live_log, run_log)
        if shots.wait(timeout=60) != 0:
            fail("page screenshots failed", shots_log, live_log, run_log)
        if run.wait(timeout=120) != 0:
            fail(f"imp_run exited with {run.returncode}", run_log)
        live.send_signal(signal.SIGINT)
        if live.wait(timeout=30) != 0:
            fail(f"imp_live exited with {live.returncode} after SIGINT", live_log)
    finally:
        for proc in [live]:
            if proc.poll() is None:
                proc.kill()
    with open(node_log) as f:
        print("Foxglove client:", f.read().strip())
    with open(live_log) as f:
        totals = [line for line in f if "received" in line and "dropped" in line]
    if not totals:
        fail("imp_live logged no totals at exit", live_log)
    print("imp_live:", totals[-1].strip())

    with open(f"{tmp}/regions.json") as f:
        info = json.load(f)
    shot_a = matplotlib.image.imread(f"{tmp}/A.png")
    shot_b = matplotlib.image.imread(f"{tmp}/B.png")
    for name, box in info["regions"].items():
        changed = changed_fraction(shot_a, shot_b, box, info["scale"])
        print(f"page: {name} canvas {box}: {100 * changed:.2f} % of pixels changed between "
              f"t = {info['t'][0]:.2f} s and {info['t'][1]:.2f} s")
        if changed < 0.002:
            fail(f"the {name} canvas did not change between the screenshots ({tmp})")
    # The arm itself is drawn (its blue, #1f4e99), not only the wall.
    left, top, width, height = (int(v * info["scale"]) for v in info["regions"]["arm"])
    arm = shot_b[top:top + height, left:left + width, :3]
    blue = ((abs(arm[:, :, 0] - 0x1f / 255) < 0.05) & (abs(arm[:, :, 2] - 0x99 / 255) < 0.05)).mean()
    if blue < 0.002:
        fail(f"no arm drawn in the second screenshot ({tmp}/B.png)")
    print(f"live_system_test: OK ({tmp})")


if __name__ == "__main__":
    main()
