#!/usr/bin/env python3
"""Runs idl/generate.py on the bad inputs of this folder and checks its errors.

Each bad file names the error it must give on its first line: "// expect: LINE: TEXT" (IDL) or
"# expect: LINE: TEXT" (contract YAML, checked against the real IDL). generate.py must exit with
2 and print "FILE:LINE: error: ...TEXT...". The real IDL and contract must generate cleanly.
Usage: check_generator.py GENERATE_PY IDL CONTRACT
"""

import os
import re
import subprocess
import sys
import tempfile


def run(generator, *args):
    return subprocess.run([sys.executable, generator, *args], capture_output=True, text=True)


def main(generator, idl, contract):
    here = os.path.dirname(os.path.abspath(__file__))
    failures = []
    cases = sorted(f for f in os.listdir(here) if f.endswith((".idl", ".yaml")))
    for name in cases:
        path = os.path.join(here, name)
        with open(path, encoding="utf-8") as f:
            m = re.match(r"(?://|#) expect: (\d+): (.+)", f.readline())
        if not m:
            failures.append(f"{name}: first line is not '// expect: LINE: TEXT'")
            continue
        line, text = m.group(1), m.group(2).strip()
        args = ["--idl", path] if name.endswith(".idl") else ["--idl", idl, "--contract", path]
        result = run(generator, *args)
        wanted = f"{path}:{line}: error: "
        if result.returncode != 2 or wanted not in result.stderr or text not in result.stderr:
            failures.append(f"{name}: expected exit 2 and '{wanted}...{text}...', got exit "
                            f"{result.returncode}: {result.stderr.strip()}")
        else:
            print(f"ok  {name}: {result.stderr.strip()}")
    with tempfile.TemporaryDirectory() as out:
        result = run(generator, "--idl", idl, "--contract", contract, "--out", out)
        if result.returncode != 0:
            failures.append(f"the real IDL and contract fail: {result.stderr.strip()}")
        elif not os.path.exists(os.path.join(out, "include/imp/contract/messages.h")):
            failures.append("the real IDL generated no messages.h")
        else:
            print("ok  impedance.idl + contract.yaml generate")
    for f in failures:
        print(f"FAIL {f}", file=sys.stderr)
    return 1 if failures else 0


if __name__ == "__main__":
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    sys.exit(main(*sys.argv[1:]))
