#!/usr/bin/env python3
"""Checks that every reference in the user-facing text points at something in the repository.

Read: README.md, every file under docs/ and idl/ (text files). Refused, each named FILE:LINE:
  - a missing README.md, LICENSE or CITATION.cff at the root;
  - a Markdown link [text](target) whose relative target does not exist, or whose #anchor names
    no heading of the target page (GitHub's heading slugs);
  - a repository path written in the text (`docs/qos.md`, `tools/run/run_main.cc`, ...) that does
    not exist;
  - a relative mention (`../x`) that does not resolve, from the mentioning file, to something in
    the repository, and any absolute path of this machine: a reader of a clone has no such folder.
    Cite outside material by its reference instead. (In a fenced code block a `../` path is an
    example relative to another file and is left alone; topic names such as `sim/plant_joints`
    are not paths.)
Web links (http, https, mailto) are not fetched: the machines that run this have no network.

Usage: check_links.py [ROOT]   (exit 0: all resolve, 1: one does not)
       check_links.py --self-test
"""

import os
import re
import sys
import tempfile

TOP_FOLDERS = ("components", "deploy", "docs", "idl", "sim", "tests", "tools")
MD_LINK = re.compile(r"\[[^\]]*\]\(([^)\s]+)(?:\s+\"[^\"]*\")?\)")
REPO_PATH = re.compile(r"(?<![\w./-])((?:%s)/[\w.+-]+(?:/[\w.+-]+)*)" % "|".join(TOP_FOLDERS))
OUTSIDE = re.compile(r"(?<![\w./>}])(\.\./[\w./-]+|/work/[\w./-]+|/home/[\w./-]+)")
WEB = ("http://", "https://", "mailto:")


def heading_slugs(path):
    """GitHub's anchors of a Markdown page: lower case, punctuation dropped, spaces to '-'."""
    slugs = set()
    with open(path, encoding="utf-8") as page:
        in_code = False
        for line in page:
            if line.startswith("```"):
                in_code = not in_code
            if in_code or not line.startswith("#"):
                continue
            title = line.lstrip("#").strip().lower()
            slug = re.sub(r"[^\w\- ]", "", title).replace(" ", "-")
            base, n = slug, 1
            while slug in slugs:
                slug, n = "%s-%d" % (base, n), n + 1
            slugs.add(slug)
    return slugs


def inside(root, path):
    return os.path.realpath(path).startswith(os.path.realpath(root) + os.sep)


def check_markdown_link(root, source, target):
    if target.startswith(WEB):
        return None
    file_part, _, anchor = target.partition("#")
    resolved = os.path.normpath(os.path.join(os.path.dirname(source), file_part)) if file_part else source
    if not inside(root, resolved):
        return "link %s leaves the repository" % target
    if not os.path.exists(resolved):
        return "link %s: no such file %s" % (target, os.path.relpath(resolved, root))
    if anchor and resolved.endswith(".md") and anchor not in heading_slugs(resolved):
        return "link %s: %s has no heading with anchor #%s" % (target, os.path.relpath(resolved, root), anchor)
    return None


def check_repo_path(root, path):
    path = path.rstrip(".,:;")
    if "*" in path or "<" in path or path.endswith("/"):
        return None
    candidate = os.path.join(root, path)
    if os.path.exists(candidate):
        return None
    # A generated file is named by its place in the build tree; its generator must exist.
    if path.startswith("build/"):
        return None
    return "path %s does not exist in the repository" % path


def topic_names(root):
    """The DDS topic names of the contract (`sim/plant_joints`): they look like paths but are not."""
    path = os.path.join(root, "idl", "contract.yaml")
    if not os.path.exists(path):
        return set()
    with open(path, encoding="utf-8") as contract:
        return set(re.findall(r"name:\s*([\w/]+)", contract.read()))


def check_relative_mention(root, source, mention):
    resolved = os.path.normpath(os.path.join(os.path.dirname(source), mention.rstrip(".,:;")))
    if inside(root, resolved) and os.path.exists(resolved):
        return None
    return "%s points outside the repository or at nothing; cite it by its reference instead" % mention


def problems_in(root, source, topics):
    rel = os.path.relpath(source, root)
    try:
        with open(source, encoding="utf-8") as text:
            lines = text.readlines()
    except UnicodeDecodeError:
        return []
    found = []
    in_code = False
    for number, line in enumerate(lines, 1):
        if line.lstrip().startswith("```"):
            in_code = not in_code
        for target in MD_LINK.findall(line):
            message = check_markdown_link(root, source, target)
            if message:
                found.append("%s:%d: %s" % (rel, number, message))
        stripped = MD_LINK.sub("", line)
        for path in REPO_PATH.findall(stripped):
            message = None if path in topics else check_repo_path(root, path)
            if message:
                found.append("%s:%d: %s" % (rel, number, message))
        for mention in OUTSIDE.findall(stripped):
            # In a code block a relative path is an example relative to another file (a deployment).
            if in_code and mention.startswith(".."):
                continue
            message = check_relative_mention(root, source, mention)
            if message:
                found.append("%s:%d: %s" % (rel, number, message))
    return found


def sources(root):
    yield os.path.join(root, "README.md")
    for folder in ("docs", "idl"):
        for dirpath, dirnames, filenames in os.walk(os.path.join(root, folder)):
            dirnames[:] = sorted(d for d in dirnames if d != "__pycache__")
            for name in sorted(filenames):
                if name.endswith((".md", ".idl", ".yaml", ".txt")):
                    yield os.path.join(dirpath, name)


REQUIRED_AT_ROOT = ("README.md", "LICENSE", "CITATION.cff")


def check(root):
    found = ["%s: missing at the repository's root" % name for name in REQUIRED_AT_ROOT
             if not os.path.exists(os.path.join(root, name))]
    topics = topic_names(root)
    for source in sources(root):
        if os.path.exists(source):
            found.extend(problems_in(root, source, topics))
    return found


def self_test():
    """Builds small trees, each with one broken reference, and expects exactly that one reported."""
    cases = {
        "missing file": ("[q](docs/nothing.md)", "no such file docs/nothing.md"),
        "missing anchor": ("[q](docs/page.md#absent)", "has no heading with anchor #absent"),
        "outside link": ("[q](../shared/x.md)", "leaves the repository"),
        "outside mention": ("see ../shared/seed/ for it", "points outside the repository"),
        "machine path": ("in /work/main/docs", "points outside the repository"),
        "missing path": ("see `tools/gone/gone.cc`", "path tools/gone/gone.cc does not exist"),
    }
    failures = 0
    for name, (text, expected) in cases.items():
        with tempfile.TemporaryDirectory() as root:
            os.makedirs(os.path.join(root, "docs"))
            with open(os.path.join(root, "docs", "page.md"), "w") as page:
                page.write("# Page\n## A heading, with words\n")
            for name in REQUIRED_AT_ROOT[1:]:
                open(os.path.join(root, name), "w").close()
            with open(os.path.join(root, "README.md"), "w") as readme:
                readme.write("[ok](docs/page.md#a-heading-with-words) and `docs/page.md`\n" + text + "\n")
            found = check(root)
            if len(found) != 1 or expected not in found[0] or not found[0].startswith("README.md:2:"):
                print("self-test %s: expected one 'README.md:2: ...%s', got %s" % (name, expected, found))
                failures += 1
    with tempfile.TemporaryDirectory() as root:
        with open(os.path.join(root, "README.md"), "w") as readme:
            readme.write("[web](https://example.org/x) fine\n")
        open(os.path.join(root, "LICENSE"), "w").close()
        found = check(root)
        if found != ["CITATION.cff: missing at the repository's root"]:
            print("self-test: expected only the missing CITATION.cff, got %s" % found)
            failures += 1
    print("check_links self-test: %s" % ("passed" if failures == 0 else "%d failed" % failures))
    return 1 if failures else 0


def main(argv):
    if argv[1:] == ["--self-test"]:
        return self_test()
    root = argv[1] if len(argv) > 1 else os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    found = check(root)
    for line in found:
        print(line)
    print("check_links: %s" % ("every reference resolves" if not found else "%d broken" % len(found)))
    return 1 if found else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
