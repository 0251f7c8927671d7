#!/usr/bin/env python3
"""imp_live with real clients during a wall-clock run of imp_run (ctest label "system").

Starts imp_run --clock wall --live (imp_live on a free port); meanwhile Foxglove's own
client (tests/live_interop/check_live.js: @foxglove/ws-protocol + @foxglove/omgidl-serialization)
subscribes to every channel and checks the decoded messages, and headless Chromium
(tests/live_interop/screenshots.js) loads imp_live's page and takes two screenshots at least
GAP seconds of the run apart, which must differ in the arm and in each curve canvas. Then
imp_run must succeed without reporting a failure of imp_live, which logs its totals at exit.

  live_system_test.py --bin DIR --interop DIR --chromium PATH [--vendor fastdds|cyclone]
                      [--live-vendor fastdds|cyclone] [--domain N]

--live-vendor runs imp_live on another vendor than the system (imp_run --vendors live=...): the
ctest variant live_system_cyclone has it join a Fast DDS system through Cyclone DDS.
"""

import argparse
import json
import os
import shutil
import socket
import subprocess
import sys
import tempfile
import time
import struct
import zlib


def fail(why, *logs):
    print(f"live_system_test: FAIL: {why}", file=sys.stderr)
    for path in logs:
        if os.path.exists(path):
            with open(path, errors="replace") as f:
                print(f"--- last lines of {path}:\n" + "".join(f.readlines()[-25:]), file=sys.stderr)
    sys.exit(1)


def read_png(path):
    """(width, height, rows of RGB(A) bytes) of an 8-bit, non-interlaced RGB or RGBA PNG (what
    Chromium writes), decoded here: the test needs no imaging package."""
    with open(path, "rb") as f:
        data = f.read()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        fail(f"{path}: not a PNG")
    at, idat = 8, b""
    while at < len(data):
        length, kind = struct.unpack(">I4s", data[at:at + 8])
        body = data[at + 8:at + 8 + length]
        if kind == b"IHDR":
            width, height, depth, color, _, _, interlace = struct.unpack(">IIBBBBB", body)
            if depth != 8 or color not in (2, 6) or interlace:
                fail(f"{path}: PNG layout {depth}/{color}/{interlace} not read here")
            bpp = 3 if color == 2 else 4
        elif kind == b"IDAT":
            idat += body
        at += 12 + length
    raw = zlib.decompress(idat)
    stride = width * bpp
    rows, prev = [], bytearray(stride)
    for y in range(height):
        kind, line = raw[y * (stride + 1)], bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):  # the five filters of the PNG spec, §9.2
            a = line[i - bpp] if i >= bpp else 0
            b, c = prev[i], prev[i - bpp] if i >= bpp else 0
            if kind == 1:
                line[i] = (line[i] + a) & 255
            elif kind == 2:
                line[i] = (line[i] + b) & 255
            elif kind == 3:
                line[i] = (line[i] + (a + b) // 2) & 255
            elif kind == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append(bytes(line))
        prev = line
    return width, height, bpp, rows


def pixels(png, box, scale):
    """The RGB triples of `box` (page coordinates) of a decoded PNG, row by row."""
    width, height, bpp, rows = png
    left, top, w, h = (int(round(v * scale)) for v in box)
    if left < 0 or top < 0 or left + w > width or top + h > height or w <= 0 or h <= 0:
        fail(f"region {box} outside the screenshot ({width}x{height})")
    return [rows[y][x * bpp:x * bpp + 3] for y in range(top, top + h) for x in range(left, left + w)]


def changed_fraction(a, b, box, scale):
    """Fraction of pixels of `box` that differ (by more than 25 of 255) between screenshots."""
    pa, pb = pixels(a, box, scale), pixels(b, box, scale)
    changed = sum(1 for x, y in zip(pa, pb) if max(abs(u - v) for u, v in zip(x, y)) > 25)
    return changed / len(pa)


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--bin", required=True)
    p.add_argument("--interop", required=True)
    p.add_argument("--chromium", required=True)
    p.add_argument("--node", default="node")
    p.add_argument("--vendor", default="fastdds")
    p.add_argument("--live-vendor", default="", help="imp_live's vendor (default: --vendor)")
    p.add_argument("--domain", default="41")
    p.add_argument("--gap", default="1.5", help="run seconds between the two screenshots")
    p.add_argument("--duration", default="20.0", help="run seconds (timing.duration_s)")
    a = p.parse_args()

    tmp = tempfile.mkdtemp(prefix="imp_live_test.")
    os.mkdir(f"{tmp}/logs")
    run_log, live_log = f"{tmp}/run.log", f"{tmp}/logs/pd_live.log"
    node_log, shots_log = f"{tmp}/node.log", f"{tmp}/shots.log"
    # A free port for imp_live; the clients start with imp_run and retry until imp_live, which
    # imp_run starts once every process is ready, listens.
    with socket.socket() as probe:
        probe.bind(("127.0.0.1", 0))
        port = str(probe.getsockname()[1])
    # The paper's experiment, slowed down: the run lasts --duration s, its trajectory twice as
    # long, so that the arm moves all along (on a loaded machine a browser takes seconds to start,
    # load the page and connect).
    config_dir = os.path.join(a.bin, "..", "share", "impedance_dds", "deploy", "config")
    with open(os.path.join(config_dir, "paper_experiment.yaml")) as f:
        config = f.read()
    for text, value in (("  duration_s: 10.0", a.duration), ("tf_s: 10.0", 2 * float(a.duration))):
        if text not in config:
            fail(f"paper_experiment.yaml has no '{text}' to lengthen")
        config = config.replace(text, text.replace("10.0", str(value)))
    with open(f"{tmp}/config.yaml", "w") as f:
        f.write(config)
    clients, run = [], None
    try:
        # Chromium first: on a loaded machine it takes seconds to start.
        with open(shots_log, "w") as out:
            clients.append(subprocess.Popen(
                [a.node, "screenshots.js", a.chromium, f"http://127.0.0.1:{port}/", tmp, a.gap,
                 "90"], cwd=a.interop, stdout=out, stderr=subprocess.STDOUT))
        until = time.monotonic() + 60
        while True:
            with open(shots_log) as f:
                if "chromium listens" in f.read():
                    break
            if clients[0].poll() is not None or time.monotonic() > until:
                fail("headless Chromium did not start", shots_log)
            time.sleep(0.05)  # re-read its log at 20 Hz
        with open(run_log, "w") as out:
            run = subprocess.Popen([f"{a.bin}/imp_run", "--config", f"{tmp}/config.yaml", "--qos",
                                    os.path.join(config_dir, "qos.yaml"), "--clock", "wall",
                                    "--vendor", a.vendor,
                                    *(["--vendors", f"live={a.live_vendor}"] if a.live_vendor
                                      else []),
                                    "--domain", a.domain, "--law", "pd", "--logs",
                                    f"{tmp}/logs", "--live", "--live-port", port],
                                   stdout=out, stderr=subprocess.STDOUT)
        with open(node_log, "w") as out:
            clients.insert(0, subprocess.Popen(
                [a.node, "check_live.js", f"ws://127.0.0.1:{port}", "60"], cwd=a.interop,
                stdout=out, stderr=subprocess.STDOUT))
        if clients[0].wait(timeout=90) != 0:
            fail("Foxglove client check failed", node_log, live_log, run_log)
        if clients[1].wait(timeout=90) != 0:
            fail("page screenshots failed", shots_log, live_log, run_log)
        if run.wait(timeout=120) != 0:
            fail(f"imp_run exited with {run.returncode}", run_log)
    finally:
        for proc in [run, *clients]:
            if proc is not None and proc.poll() is None:
                proc.kill()
    with open(run_log) as f:
        if "without the live view" in f.read():
            fail("imp_run reports a failure of imp_live", run_log, live_log)
    with open(node_log) as f:
        print("Foxglove client:", f.read().strip())
    with open(live_log) as f:
        totals = [line for line in f if "received" in line and "dropped" in line]
    if not totals:
        fail("imp_live logged no totals at exit", live_log)
    print("imp_live:", totals[-1].strip())

    with open(f"{tmp}/regions.json") as f:
        info = json.load(f)
    shot_a = read_png(f"{tmp}/A.png")
    shot_b = read_png(f"{tmp}/B.png")
    for name, box in info["regions"].items():
        changed = changed_fraction(shot_a, shot_b, box, info["scale"])
        print(f"page: {name} canvas {box}: {100 * changed:.2f} % of pixels changed between "
              f"t = {info['t'][0]:.2f} s and {info['t'][1]:.2f} s")
        if changed < 0.002:
            fail(f"the {name} canvas did not change between the screenshots ({tmp})")
    # The arm itself is drawn (its blue, #1f4e99), not only the wall.
    arm = pixels(shot_b, info["regions"]["arm"], info["scale"])
    blue = sum(1 for r, g, b in arm if abs(r - 0x1f) < 12 and abs(b - 0x99) < 12) / len(arm)
    if blue < 0.002:
        fail(f"no arm drawn in the second screenshot ({tmp}/B.png)")
    shutil.rmtree(tmp, ignore_errors=True)
    print("live_system_test: OK")


if __name__ == "__main__":
    main()
