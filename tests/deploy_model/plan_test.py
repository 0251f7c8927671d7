"""The resolved plans of the shipped deployments (deploy/deployments/) and of the variants here
equal plans/NAME.txt, captured from main's deploy/ before the typed model replaced its dict:
`imp_deploy check`, the merged QoS file, resolved.yaml, launch.tsv, the discovery server's
profile and command line and the link relay's, for one run folder and one set of imp_run
options. Paths of this machine are written as @SOURCE@, @PYTHON@, @IP@ and @FASTDDS@."""

import os
import shutil
import subprocess
import sys
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
SOURCE = os.path.dirname(os.path.dirname(HERE))
DEPLOY = os.path.join(SOURCE, "deploy")
os.environ.update(IMP_RUN="/BIN/imp_run", IMP_NETNS_PREFIX="imp-")
sys.dont_write_bytecode = True
sys.path.insert(0, DEPLOY)
import commands  # noqa: E402
import deployment  # noqa: E402

RUN = "/RUN"
EXTRA = ["--law", "pd", "--domain", "7", "--clock", "wall"]


def normalised(text):
    for path, name in ((SOURCE, "@SOURCE@"), (sys.executable, "@PYTHON@"),
                       (shutil.which("ip") or "/usr/sbin/ip", "@IP@"),
                       (shutil.which("fastdds") or "/usr/bin/fastdds", "@FASTDDS@")):
        text = text.replace(path, name)
    return text


def plan_text(path):
    check = subprocess.run([sys.executable, os.path.join(DEPLOY, "imp_deploy"), "check", path],
                           capture_output=True, text=True, check=True).stdout
    out = ["# imp_deploy check\n", check]
    d = deployment.load(path)
    plan = commands.run_plan(d, deployment.resolved_qos(d) if d.qos_override else None,
                             os.environ["IMP_RUN"], RUN, EXTRA)
    if plan.qos is not None:
        out += ["# qos.yaml\n", deployment.yaml.safe_dump(plan.qos, sort_keys=False)]
    out += ["# resolved.yaml\n", deployment.yaml.safe_dump(plan.resolved(), sort_keys=False)]
    out += ["# launch.tsv\n", plan.launch]
    if d.discovery_server:
        out += ["# discovery_server.xml\n", commands.server_xml(d), "# discovery server\n",
                "\t".join(commands.server_argv(d, RUN + "/discovery_server.xml")) + "\n"]
    relay = commands.relay_argv(d, "/SCRIPT/link_relay.py")
    if relay:
        out += ["# link relay\n", "\t".join(relay) + "\n"]
    return normalised("".join(out))


class PlanTest(unittest.TestCase):
    def test_every_plan_is_unchanged(self):
        names = sorted(f[:-4] for f in os.listdir(os.path.join(HERE, "plans")))
        shipped = sorted(f[:-5] for f in os.listdir(os.path.join(DEPLOY, "deployments")))
        self.assertTrue(set(shipped) <= set(names), "a shipped deployment has no plan")
        for name in names:
            with self.subTest(name):
                path = os.path.join(DEPLOY, "deployments", name + ".yaml")
                if not os.path.exists(path):
                    path = os.path.join(HERE, "variants", name + ".yaml")
                with open(os.path.join(HERE, "plans", name + ".txt"), encoding="utf-8") as f:
                    expected = f.read()
                self.maxDiff = None
                self.assertEqual(plan_text(path), expected)


if __name__ == "__main__":
    unittest.main()
