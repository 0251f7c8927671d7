#!/usr/bin/env python3
"""Splits a build's system tests (every test not labelled unit) into the two lanes that
tools/run_tests.sh runs side by side: the timing lane (tests with RUN_SERIAL: they judge
wall-clock timing and run one at a time) and the other lane (lockstep runs, refusals, security
handshakes: three at a time, at nice 19). Writes each lane as a ctest -I file.

usage: system_test_lanes.py BUILD_DIR TIMING_FILE OTHER_FILE
"""
import json
import subprocess
import sys


def main() -> int:
    if len(sys.argv) != 4:
        print(__doc__.strip().splitlines()[-1], file=sys.stderr)
        return 2
    build, timing_file, other_file = sys.argv[1:]
    shown = subprocess.run(["ctest", "--test-dir", build, "--show-only=json-v1"],
                           capture_output=True, text=True, check=True).stdout
    timing, other = [], []
    for number, test in enumerate(json.loads(shown)["tests"], start=1):
        props = {p["name"]: p["value"] for p in test.get("properties", [])}
        if "unit" in props.get("LABELS", []):
            continue
        if props.get("RUN_SERIAL", False):
            timing.append(number)
        elif "FIXTURES_REQUIRED" in props or "FIXTURES_CLEANUP" in props:
            # Its fixture's set-up or clean-up would run in this lane, beside the timing lane's
            # users of the same fixture (deploy_cleanup removes every emulated host).
            print(f"system_test_lanes: {test['name']} uses a fixture but has no RUN_SERIAL: "
                  "give it RUN_SERIAL (tests/CMakeLists.txt)", file=sys.stderr)
            return 1
        else:
            other.append(number)
    for path, numbers in ((timing_file, timing), (other_file, other)):
        with open(path, "w", encoding="utf-8") as f:  # ctest -I: Start,End,Stride,test#,...
            if numbers:  # empty: no test in this lane (an empty -I would select them all)
                f.write("0,0,0," + ",".join(map(str, numbers)) + "\n")
    print(f"system_test_lanes: {len(timing)} timing tests, {len(other)} others")
    return 0


if __name__ == "__main__":
    sys.exit(main())
