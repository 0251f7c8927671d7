#!/usr/bin/env python3
"""imp_report on a short wall-clock recording (ctest label "system", about 30 s).

Records a 2 s wall-clock run of the PD law (imp_run --record, the plant on Cyclone DDS, the rest
on Fast DDS), checks the recording with @mcap/core and Foxglove's omgidl decoder
(tests/mcap_interop/check_recording.js: schema version 3, enums, log time = stamp, publish time on every
message), renders the report and checks that it stands alone:
  - every figure summary.json lists exists, is a PNG and is not blank (pixels read back with
    the PNG decoder of live_system_test.py), including the latency CDF and the deadline-miss
    timeline of a wall run;
  - report.md and report.html name every figure and its caption;
  - the provenance is the run's: commit (imp_record --version), date, clock, vendor per process,
    profile, configuration path and SHA-256, h, and the recorded JointState rate near 1/h.

  report_system_test.py --bin DIR --interop DIR [--node node] [--domain 92]
"""

import argparse
import datetime
import hashlib
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from live_system_test import read_png  # noqa: E402  (PNG decoding without an imaging package)


def fail(why):
    print(f"report_system_test: FAIL: {why}", file=sys.stderr)
    sys.exit(1)


def run(argv, what):
    r = subprocess.run(argv, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                       timeout=240)
    if r.returncode != 0:
        fail(f"{what} exited with {r.returncode}:\n{r.stdout[-4000:]}")
    return r.stdout


def not_blank(path):
    """The fraction of pixels that differ from the image's most common colour (its background),
    and the number of colours, every other pixel of every other row."""
    width, _, bpp, rows = read_png(path)
    pixels = [row[x * bpp:x * bpp + 3] for row in rows[::2] for x in range(0, width, 2)]
    counts = {}
    for p in pixels:
        counts[p] = counts.get(p, 0) + 1
    return 1 - max(counts.values()) / len(pixels), len(counts)


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--bin", required=True)
    p.add_argument("--interop", required=True, help="tests/mcap_interop")
    p.add_argument("--node", default="node")
    p.add_argument("--domain", default="92")
    a = p.parse_args()
    tmp = tempfile.mkdtemp(prefix="imp_report_test.")
    config_dir = os.path.join(a.bin, "..", "share", "impedance_dds", "deploy", "config")
    with open(os.path.join(config_dir, "paper_experiment.yaml")) as f:
        config = f.read()
    if "  duration_s: 10.0" not in config:
        fail("paper_experiment.yaml has no '  duration_s: 10.0' to shorten")
    config_path = f"{tmp}/config.yaml"
    with open(config_path, "w") as f:
        f.write(config.replace("  duration_s: 10.0", "  duration_s: 2.0"))
    with open(config_path, "rb") as f:
        config_sha = hashlib.sha256(f.read()).hexdigest()
    os.makedirs(f"{tmp}/rec")
    os.makedirs(f"{tmp}/logs")
    day_before = datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d")
    run([f"{a.bin}/imp_run", "--config", config_path, "--qos",
         os.path.join(config_dir, "qos.yaml"), "--clock", "wall", "--law", "pd",
         "--vendors", "plant=cyclone", "--domain", a.domain, "--logs", f"{tmp}/logs",
         "--record", f"{tmp}/rec/wall.mcap"], "imp_run")
    day_after = datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d")
    checked = json.loads(run([a.node, os.path.join(a.interop, "check_recording.js"), f"{tmp}/rec/wall.mcap",
                              "--min-messages", "100"], "check_recording.js (@mcap/core)")
                         .strip().splitlines()[-1])
    if checked["schema_version"] != 3:
        fail(f"recording has schema version {checked['schema_version']}")
    if checked["enum_values_checked"] < 100:
        fail(f"only {checked['enum_values_checked']} enum values were checked")
    print("@mcap/core:", json.dumps({k: checked[k] for k in ("messages", "schema_version",
                                                            "enum_values_checked")}))
    out = f"{tmp}/report"
    print(run([f"{a.bin}/imp_report", "--config", config_path, "--out", out, f"{tmp}/rec"],
              "imp_report").strip())

    with open(f"{out}/summary.json") as f:
        summary = json.load(f)
    with open(f"{out}/report.md") as f:
        markdown = f.read()
    with open(f"{out}/report.html") as f:
        html = f.read()
    files = [fig["file"] for fig in summary["figures"]]
    for wanted in ("fig2_xy.png", "fig2_contact_zoom.png", "fig_per_law.png", "fig_lyapunov.png",
                   "fig_joints.png", "fig_latency_cdf.png", "fig_deadline_misses.png"):
        if wanted not in files:
            fail(f"summary.json lists no {wanted}: {files}")
    for fig in summary["figures"]:
        path = f"{out}/{fig['file']}"
        with open(path, "rb") as f:
            if f.read(8) != b"\x89PNG\r\n\x1a\n":
                fail(f"{path}: not a PNG")
        drawn, colours = not_blank(path)
        print(f"{fig['file']}: {100 * drawn:.1f} % of pixels drawn, {colours} colours")
        if drawn < 0.01 or colours < 4:
            fail(f"{path} looks blank ({100 * drawn:.2f} % drawn, {colours} colours)")
        if f"]({fig['file']})" not in markdown or fig["caption"] not in markdown:
            fail(f"report.md does not show {fig['file']} with its caption")
        if f'src="{fig["file"]}"' not in html:
            fail(f"report.html does not show {fig['file']}")

    version = run([f"{a.bin}/imp_record", "--version"], "imp_record --version")
    commit = re.search(r"\(git ([^)]+)\)", version).group(1)
    prov = summary["runs"][0]["provenance"]
    expected = {"commit": commit, "clock": "wall", "profile": "rig", "config": config_path,
                "config_sha256": config_sha, "h_s": "0.0025", "law": "pd", "vendor": "fastdds",
                "schema_version": "3",
                "vendors": "plant=cyclone,force_sensor=fastdds,joint_io=fastdds,"
                           "trajectory_generator=fastdds,impedance_controller=fastdds"}
    for key, value in expected.items():
        if prov.get(key) != value:
            fail(f"provenance {key} = {prov.get(key)!r}, the run's is {value!r}")
        if value not in markdown:
            fail(f"report.md does not show {key} = {value}")
    if prov.get("date_utc", "")[:10] not in (day_before, day_after):
        fail(f"provenance date_utc {prov.get('date_utc')} is not the run's day")
    rate = summary["runs"][0]["rates_hz"].get("imp/joint_state", 0)
    if not 300 < rate < 500:
        fail(f"recorded JointState rate {rate:.1f} Hz, the run's is 400 Hz")
    for text in ("ours / paper", "Profile rig"):
        if text not in markdown:
            fail(f"report.md has no '{text}'")
    shutil.rmtree(tmp, ignore_errors=True)
    print(f"report_system_test: OK (JointState {rate:.1f} Hz recorded)")


if __name__ == "__main__":
    main()
