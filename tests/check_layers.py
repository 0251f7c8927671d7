#!/usr/bin/env python3
"""Checks that the folders of components/, sim/ and tools/ depend one way (docs/architecture.md).

Reads every `#include "..."` of their C++ files, resolves it to the folder that holds the header
and fails, naming the file and the include, when a folder includes a folder of a layer above
its own, a folder of its own layer where that layer forbids it (the processes talk only through
the contract), or when folders include each other in a cycle. A folder with no layer fails too:
a new folder gets its place in LAYERS (and in docs/architecture.md).

  check_layers.py [ROOT]     check the tree at ROOT (default: the repository)
  check_layers.py --self-test
"""

import os
import sys
import tempfile

# Layer of each folder, lowest first; "tools/*" is every folder under tools/. PEERS_MAY_INCLUDE:
# the layers whose folders may include each other (without a cycle).
LAYERS = {
    "components/core": 0,  # math, signal types, strict YAML
    "components/cli": 0,  # the command line of every binary (CLI11)
    "components/json": 0,  # JSON text of every binary (nlohmann-json)
    "components/contract": 1,  # generated messages, topics, QoS classes, modes
    "components/transport": 2,  # vendor-neutral DDS over the contract
    "components/wire": 3,  # contract messages <-> core signal types, inbound checks
    "components/runtime": 4,  # process shell, QoS file, logs, clocks
    "components/force_sensor": 5,
    "components/joint_io": 5,
    "components/impedance_controller": 5,
    "components/trajectory_generator": 5,
    "sim": 6,  # the plant and the whole system's composition
    "tools/netft_emulator": 6,  # the emulated Net F/T box (uses force_sensor's RDT codec)
    "tools/design": 6,  # imp_design: the design tool (check), over sim
    "tools/live": 6,  # imp_live: Foxglove WebSocket server and page (uses the recorder's QoS)
    "tools/*": 6,
}
LAYER_NAMES = {0: "core", 1: "contract", 2: "transport", 3: "wire", 4: "runtime",
               5: "components", 6: "sim / tools"}
PEERS_MAY_INCLUDE = {6}
CHECKED_TOPS = ("components", "sim", "tools")
SOURCE_SUFFIXES = (".h", ".hpp", ".cc", ".cpp", ".h.in", ".cc.in")


def folder_of(rel):
    """The folder (unit of layering) a repository-relative path belongs to, or None."""
    parts = rel.split("/")
    if parts[0] == "sim":
        return "sim"
    if parts[0] in ("components", "tools") and len(parts) > 2:
        return parts[0] + "/" + parts[1]
    return None


def layer_of(folder):
    if folder in LAYERS:
        return LAYERS[folder]
    if folder.startswith("tools/"):
        return LAYERS["tools/*"]
    return None


def source_files(root):
    for top in CHECKED_TOPS:
        for directory, _, names in os.walk(os.path.join(root, top)):
            for name in sorted(names):
                if name.endswith(SOURCE_SUFFIXES):
                    yield os.path.relpath(os.path.join(directory, name), root)


def includes_of(root, rel):
    """(line number, included text) of every #include "..." of a file."""
    with open(os.path.join(root, rel), encoding="utf-8", errors="replace") as f:
        for number, line in enumerate(f, 1):
            text = line.strip()
            if text.startswith("#") and text[1:].lstrip().startswith("include"):
                quoted = text.split('"')
                if len(quoted) >= 3:
                    yield number, quoted[1]


def resolve(files, rel, included):
    """The file an include names: beside the includer, else the one file whose path ends with
    it (an include root: components/, components/X/include/, sim/, tools/...), preferring the
    includer's own folder. None for a header generated into the build tree."""
    beside = os.path.normpath(os.path.join(os.path.dirname(rel), included))
    if beside in files:
        return beside
    candidates = [f for f in files if f.endswith("/" + included)]
    own = [f for f in candidates if folder_of(f) == folder_of(rel)]
    if len(own) == 1:
        return own[0]
    return candidates[0] if len(candidates) == 1 else None


def find_cycle(edges):
    """A list of folders forming a cycle in {folder: {folder: (file, line, include)}}, or None."""
    state = {}

    def visit(node, path):
        state[node] = "open"
        for nxt in sorted(edges.get(node, {})):
            if state.get(nxt) == "open":
                return path[path.index(nxt):] + [nxt] if nxt in path else [node, nxt]
            if nxt not in state:
                found = visit(nxt, path + [nxt])
                if found:
                    return found
        state[node] = "done"
        return None

    for start in sorted(edges):
        if start not in state:
            found = visit(start, [start])
            if found:
                return found
    return None


def check(root):
    """The violations of the tree at `root`, one message each."""
    files = set(source_files(root))
    problems = []
    edges = {}  # folder -> {included folder: first (file, line, include)}
    for rel in sorted(files):
        folder = folder_of(rel)
        if folder is None:
            continue
        layer = layer_of(folder)
        if layer is None:
            problems.append(f"{rel}: folder {folder} has no layer (add it to LAYERS in "
                            "tests/check_layers.py and to docs/architecture.md)")
            continue
        for line, included in includes_of(root, rel):
            target = resolve(files, rel, included)
            if target is None:
                continue  # generated into the build tree
            other = folder_of(target)
            if other is None or other == folder:
                continue
            other_layer = layer_of(other)
            where = f'{rel}:{line}: #include "{included}"'
            if other_layer is None:
                continue  # reported for the folder itself
            if other_layer > layer:
                problems.append(f"{where}: {folder} ({LAYER_NAMES[layer]}) includes {other}, "
                                f"a layer above it ({LAYER_NAMES[other_layer]})")
            elif other_layer == layer and layer not in PEERS_MAY_INCLUDE:
                problems.append(f"{where}: {folder} includes {other} of its own layer "
                                f"({LAYER_NAMES[layer]}): share through a lower layer instead")
            edges.setdefault(folder, {}).setdefault(other, (rel, line, included))
    cycle = find_cycle(edges)
    if cycle:
        steps = []
        for a, b in zip(cycle, cycle[1:]):
            rel, line, included = edges[a][b]
            steps.append(f'{a} -> {b} ({rel}:{line}: #include "{included}")')
        problems.append("include cycle between folders: " + "; ".join(steps))
    return problems


def write(root, rel, text):
    path = os.path.join(root, rel)
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w", encoding="utf-8") as f:
        f.write(text)


def self_test():
    """The checker finds a deliberately wrong include and a cycle, and passes a clean tree."""
    failures = []
    with tempfile.TemporaryDirectory() as root:
        write(root, "components/core/include/imp/types.h", "#pragma once\n")
        write(root, "components/runtime/process.h", '#include "imp/types.h"\n')
        write(root, "components/joint_io/joint_io.h", '#include "runtime/process.h"\n')
        write(root, "tools/record/recorder.h", '#include "joint_io/joint_io.h"\n')
        if check(root):
            failures.append(f"clean tree reported: {check(root)}")
        # Upward: core includes the runtime.
        write(root, "components/core/src/types.cc",
              '#include "imp/types.h"\n#include "runtime/process.h"\n')
        found = check(root)
        if not any('components/core/src/types.cc:2: #include "runtime/process.h"' in p
                   and "a layer above" in p for p in found):
            failures.append(f"upward include not named: {found}")
        os.remove(os.path.join(root, "components/core/src/types.cc"))
        # Sideways between processes.
        write(root, "components/impedance_controller/controller.h",
              '#include "joint_io/joint_io.h"\n')
        found = check(root)
        if not any("components/impedance_controller/controller.h:1" in p and "own layer" in p
                   for p in found):
            failures.append(f"include between processes not named: {found}")
        os.remove(os.path.join(root, "components/impedance_controller/controller.h"))
        # A cycle between two tools.
        write(root, "tools/replay/replayer.h", '#include "record/recorder.h"\n')
        write(root, "tools/record/topics.h", '#include "replay/replayer.h"\n')
        found = check(root)
        if not any("include cycle" in p and 'tools/record/topics.h:1: #include "replay/replayer.h"'
                   in p for p in found):
            failures.append(f"cycle not named: {found}")
        # A folder without a layer.
        write(root, "components/gadget/gadget.h", "#pragma once\n")
        if not any("components/gadget has no layer" in p for p in check(root)):
            failures.append("folder without a layer not reported")
    for f in failures:
        print("self-test FAILED:", f)
    if not failures:
        print("self-test passed: upward include, include between processes, cycle and a folder "
              "without a layer are reported; a clean tree passes")
    return 1 if failures else 0


def main(argv):
    if argv[1:] == ["--self-test"]:
        return self_test()
    root = argv[1] if len(argv) > 1 else os.path.join(os.path.dirname(__file__), "..")
    problems = check(os.path.abspath(root))
    for p in problems:
        print(p)
    if problems:
        print(f"{len(problems)} layering problem(s); the layers are in docs/architecture.md")
        return 1
    print("layers: every include goes down (or sideways in sim / tools), no cycles")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
