"""deploy/'s deployment model: each validation rule on a small bad file (the error names the file
and the key path: "FILE: key.path: reason"), the constants taken from idl/contract.yaml, the
immutable model and the QoS override merge."""

import copy
import dataclasses
import os
import sys
import tempfile
import unittest

import yaml

HERE = os.path.dirname(os.path.abspath(__file__))
SOURCE = os.path.dirname(os.path.dirname(HERE))
CONFIG = os.path.join(SOURCE, "deploy", "config", "paper_experiment.yaml")
sys.dont_write_bytecode = True
sys.path.insert(0, os.path.join(SOURCE, "deploy"))
import commands  # noqa: E402
import contract  # noqa: E402
import deployment  # noqa: E402
import schema  # noqa: E402

COMPONENTS = ["plant", "force_sensor", "joint_io", "trajectory_generator", "impedance_controller"]

# A valid two-host deployment; each case below breaks one rule of it.
BASE = {
    "name": "small",
    "config": CONFIG,
    "hosts": {"robot": {"reach": "netns robot", "address": "10.77.0.2"},
              "sensor": {"reach": "netns sensor", "address": "10.77.0.3"}},
    "components": {c: {"host": "sensor" if c == "force_sensor" else "robot"} for c in COMPONENTS},
}
ROUTED = {"robot": {"reach": "netns robot", "address": "10.77.1.2"},
          "sensor": {"reach": "netns sensor", "address": "10.77.2.2"}}
SSH = {"robot": {"reach": "local", "address": "192.168.1.10"},
       "sensor": {"reach": "ssh imp@box", "address": "192.168.1.11"}}
KEYS = "clock, components, config, description, discovery, discovery_server, domain, env, hosts, " \
       "keys, launcher, link, name, profile, qos, qos_override, security, vendor"


def edited(changes):
    """BASE with `changes` applied: {"a.b": value} sets, {"a.b": DELETE} removes."""
    doc = copy.deepcopy(BASE)
    for path, value in changes.items():
        *parents, last = path.split(".")
        node = doc
        for p in parents:
            node = node[p]
        if value is DELETE:
            del node[last]
        else:
            node[last] = value
    return doc


DELETE = object()

# (name, changes to BASE or a whole document, expected error after "FILE: ").
CASES = [
    # The schema (deploy/schema.py).
    ("not_a_mapping", [1, 2], "[1, 2]: expected a mapping"),
    ("unknown_key", {"nmae": "x"}, f"nmae: unknown key (expected one of {KEYS})"),
    ("missing_name", {"name": DELETE}, "name: missing key"),
    ("missing_config", {"config": DELETE}, "config: missing key"),
    ("missing_hosts", {"hosts": DELETE}, "hosts: missing key"),
    ("bad_name", {"name": "a b"}, "name: 'a b': expected letters, digits, '_' or '-'"),
    ("empty_name", {"name": ""}, "name: '': expected letters, digits, '_' or '-'"),
    ("domain_range", {"domain": 231}, "domain: 231: expected an integer in 0..230"),
    ("domain_type", {"domain": "1"}, "domain: '1': expected an integer in 0..230"),
    ("domain_bool", {"domain": True}, "domain: True: expected an integer in 0..230"),
    ("clock", {"clock": "fast"}, "clock: 'fast': expected lockstep or wall"),
    ("discovery", {"discovery": "gossip"},
     "discovery: 'gossip': expected unicast, multicast or server"),
    ("vendor", {"vendor": "rti"}, "vendor: 'rti': expected fastdds or cyclone"),
    ("host_vendor", {"hosts.sensor.vendor": "rti"},
     "hosts.sensor.vendor: 'rti': expected fastdds or cyclone"),
    ("component_vendor", {"components.plant.vendor": "rti"},
     "components.plant.vendor: 'rti': expected fastdds or cyclone"),
    ("config_type", {"config": 3}, "config: 3: expected a non-empty string"),
    ("profile_empty", {"profile": ""}, "profile: '': expected a non-empty string"),
    ("env_name", {"env": {"1A": "x"}}, "env.1A: '1A': expected an environment variable name"),
    ("env_value", {"env": {"A": [1]}}, "env.A: [1]: expected a scalar value"),
    ("env_type", {"env": ["A=1"]}, "env: ['A=1']: expected a mapping"),
    ("host_env_name", {"hosts.robot.env": {"A-B": 1}},
     "hosts.robot.env.A-B: 'A-B': expected an environment variable name"),
    ("no_host", {"hosts": {}}, "hosts: {}: expected at least 1 entry"),
    ("host_type", {"hosts.robot": "netns robot"}, "hosts.robot: 'netns robot': expected a mapping"),
    ("host_unknown_key", {"hosts.robot.adress": "10.77.0.2"},
     "hosts.robot.adress: unknown key (expected one of address, env, prefix, reach, ssh_config, "
     "vendor)"),
    ("host_missing_reach", {"hosts.robot.reach": DELETE}, "hosts.robot.reach: missing key"),
    ("unknown_component", {"components.trajectory_generatr": {"host": "robot"}},
     "components.trajectory_generatr: unknown key (expected one of force_sensor, "
     "impedance_controller, joint_io, plant, trajectory_generator)"),
    ("missing_component", {"components.plant": DELETE}, "components.plant: missing key"),
    ("component_missing_host", {"components.plant": {}}, "components.plant.host: missing key"),
    ("component_unknown_key", {"components.plant.hots": "robot"},
     "components.plant.hots: unknown key (expected one of config, device, domain, env, host, "
     "vendor)"),
    ("device_unknown", {"components.force_sensor.device": "ati"},
     "components.force_sensor.device: 'ati': expected sim, netft, plant or udp_image"),
    ("link_negative", {"hosts": ROUTED, "link": {"delay_ms": -1}},
     "link.delay_ms: -1: expected a number >= 0"),
    ("link_loss", {"hosts": ROUTED, "link": {"loss": 1.5}},
     "link.loss: 1.5: expected a number in 0..1"),
    ("link_unknown_key", {"hosts": ROUTED, "link": {"delay": 1}},
     "link.delay: unknown key (expected one of delay_ms, jitter_ms, loss)"),
    ("server_port", {"discovery": "server", "discovery_server": {"port": 80}},
     "discovery_server.port: 80: expected an integer in 1024..65535"),
    ("server_unknown_key", {"discovery": "server", "discovery_server": {"hots": "robot"}},
     "discovery_server.hots: unknown key (expected one of host, port)"),
    ("qos_unknown_clock", {"qos_override": {"walll": {}}},
     "qos_override.walll: unknown key (expected one of lockstep, wall)"),
    ("qos_unknown_stream", {"qos_override": {"wall": {"periodical": {}}}},
     "qos_override.wall.periodical: unknown key (expected one of command, diagnostics, "
     "periodic, state)"),
    ("qos_unknown_key", {"qos_override": {"wall": {"periodic": {"deadline_ms": 1}}}},
     "qos_override.wall.periodic.deadline_ms: unknown key (expected one of deadline_periods, "
     "deadline_s, history, lease_periods, lease_s, liveliness, reliable, transient_local)"),
    ("qos_bool", {"qos_override": {"wall": {"state": {"reliable": 1}}}},
     "qos_override.wall.state.reliable: 1: expected true or false"),
    ("qos_history", {"qos_override": {"wall": {"state": {"history": -1}}}},
     "qos_override.wall.state.history: -1: expected an integer >= 0"),
    ("qos_deadline", {"qos_override": {"wall": {"periodic": {"deadline_s": 0}}}},
     "qos_override.wall.periodic.deadline_s: 0: expected a number > 0"),
    ("qos_liveliness", {"qos_override": {"wall": {"periodic": {"liveliness": "manual"}}}},
     "qos_override.wall.periodic.liveliness: 'manual': expected automatic or manual_by_topic"),
    # Rules across keys and files (deploy/deployment.py).
    ("device_not_force_sensor", {"clock": "wall", "components.plant.device": "netft"},
     "components.plant.device: only force_sensor and joint_io have a device"),
    ("device_wrong_kind", {"clock": "wall", "components.joint_io.device": "netft"},
     "components.joint_io.device: expected one of plant, udp_image, got 'netft'"),
    ("device_udp_image_lockstep", {"components.joint_io.device": "udp_image"},
     "components.joint_io.device: udp_image streams in wall time: needs 'clock: wall'"),
    ("device_netft_lockstep", {"components.force_sensor.device": "netft"},
     "components.force_sensor.device: netft streams in wall time: needs 'clock: wall'"),
    ("config_file", {"config": "/nonexistent/c.yaml"},
     "config: file '/nonexistent/c.yaml' does not exist"),
    ("qos_file", {"qos": "/nonexistent/q.yaml"}, "qos: file '/nonexistent/q.yaml' does not exist"),
    ("component_config_file", {"components.plant.config": "/nonexistent/c.yaml"},
     "components.plant.config: file '/nonexistent/c.yaml' does not exist"),
    ("reach", {"hosts.robot.reach": "telnet robot"},
     "hosts.robot.reach: 'telnet robot': expected 'local', 'netns NAME' or 'ssh USER@HOST'"),
    ("netns_name", {"hosts.robot.reach": "netns 1robot"},
     "hosts.robot.reach: netns host name '1robot' must be [a-z][a-z0-9]{0,9}"),
    ("ssh_config_not_ssh", {"hosts.robot.ssh_config": CONFIG},
     "hosts.robot.ssh_config: only for 'reach: ssh' hosts"),
    ("ssh_config_file", {"hosts": dict(SSH, sensor=dict(SSH["sensor"], ssh_config="/no/f"))},
     "hosts.sensor.ssh_config: file '/no/f' does not exist"),
    ("prefix_relative", {"hosts.robot.prefix": "opt/imp"},
     "hosts.robot.prefix: 'opt/imp' is not an absolute path (the folder the project is installed "
     "under on that host, e.g. /usr or /opt/impedance_dds)"),
    ("address", {"hosts.robot.address": "10.77.0.256"},
     "hosts.robot.address: '10.77.0.256' is not an IPv4 address"),
    ("netns_without_address", {"hosts.robot.address": DELETE},
     "hosts.robot: a 'netns' host needs an 'address'"),
    ("netns_address_range", {"hosts.robot.address": "10.78.0.2"},
     "hosts.robot.address: 10.78.0.2 is neither 10.77.0.1..254 (bridged) nor 10.77.N.2 "
     "(routed) (emulated hosts, deploy/hosts.sh)"),
    ("shared_address", {"hosts.sensor.address": "10.77.0.2"}, "hosts: two hosts share an address"),
    ("local_without_address", {"hosts": {"a": {"reach": "local"}, "b": {"reach": "local"}}},
     "hosts: with more than one host every host needs an 'address'"),
    ("undefined_host", {"components.force_sensor.host": "sensr"},
     "components.force_sensor.host: host 'sensr' is used but not defined under 'hosts'"),
    ("component_domain", {"components.plant.domain": 3},
     "components.plant.domain: all components of one system share the deployment's domain"),
    ("undefined_launcher", {"launcher": "robut"},
     "launcher: host 'robut' is used but not defined under 'hosts'"),
    ("ssh_launcher", {"hosts": SSH, "launcher": "sensor"},
     "launcher: the launcher host must be local or netns (imp_run runs there)"),
    ("link_bridged_hosts", {"link": {"delay_ms": 1}},
     "hosts.robot: link conditions need routed emulated hosts (reach: netns NAME, address "
     "10.77.N.2)"),
    ("link_jitter", {"hosts": ROUTED, "link": {"delay_ms": 1, "jitter_ms": 2}},
     "link: need jitter_ms <= delay_ms"),
    ("server_without_server_mode", {"discovery_server": {"port": 11811}},
     "discovery_server: only with 'discovery: server'"),
    ("server_undefined_host", {"discovery": "server", "discovery_server": {"host": "robut"}},
     "discovery_server.host: host 'robut' is used but not defined under 'hosts'"),
    ("server_ssh_host", {"hosts": SSH, "discovery": "server",
                         "discovery_server": {"host": "sensor"}},
     "discovery_server.host: the discovery server runs on a local or netns host"),
    ("server_secure", {"discovery": "server", "security": True},
     "security: " + deployment.SECURE_SERVER_REFUSED),
    ("server_cyclone_launcher", {"discovery": "server", "vendor": "cyclone"},
     "vendor: 'cyclone' cannot be imp_run's vendor in 'discovery: server': the launcher joins "
     "as a discovery-server client, which only Fast DDS has (components may still be "
     "'cyclone': imp_bridge connects them)"),
]


class ValidationTest(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.TemporaryDirectory()

    def tearDown(self):
        self.dir.cleanup()

    def write(self, name, text):
        path = os.path.join(self.dir.name, name + ".yaml")
        with open(path, "w", encoding="utf-8") as f:
            f.write(text)
        return path

    def expect_error(self, path, message):
        with self.assertRaises(deployment.DeploymentError) as e:
            deployment.load(path)
        self.assertEqual(str(e.exception), f"{path}: {message}")

    def test_the_base_file_is_valid(self):
        d = deployment.load(self.write("base", yaml.safe_dump(BASE, sort_keys=False)))
        self.assertEqual(list(d.components), COMPONENTS)
        self.assertEqual((d.domain, d.clock, d.discovery, d.vendor), (0, "lockstep", "unicast",
                                                                     "fastdds"))

    def test_each_rule_on_a_small_bad_file(self):
        for name, changes, message in CASES:
            with self.subTest(name):
                doc = edited(changes) if isinstance(changes, dict) else changes
                self.expect_error(self.write(name, yaml.safe_dump(doc, sort_keys=False)), message)

    def test_unreadable_and_invalid_yaml(self):
        missing = os.path.join(self.dir.name, "missing.yaml")
        self.expect_error(missing, "cannot read: No such file or directory")
        path = self.write("invalid", "name: [unclosed\n")
        with self.assertRaises(deployment.DeploymentError) as e:
            deployment.load(path)
        self.assertTrue(str(e.exception).startswith(f"{path}: not valid YAML: "), e.exception)

    def test_hostile_files_are_refused_without_reading_them(self):
        self.expect_error("/dev/zero", "not a regular file")
        self.expect_error(self.dir.name, "not a regular file")
        fifo = os.path.join(self.dir.name, "fifo.yaml")
        os.mkfifo(fifo)
        self.expect_error(fifo, "not a regular file")
        huge = os.path.join(self.dir.name, "huge.yaml")
        with open(huge, "w", encoding="utf-8") as f:
            f.truncate(deployment.MAX_FILE_BYTES + 1)
        self.expect_error(huge,
                          f"{deployment.MAX_FILE_BYTES + 1} bytes, larger than the limit of 1 MiB")
        two = self.write("two_documents", yaml.safe_dump(BASE) + "---\nname: other\n")
        with self.assertRaises(deployment.DeploymentError) as e:
            deployment.load(two)
        self.assertIn("but found another document", str(e.exception))

    def test_relative_paths_are_resolved_beside_the_file(self):
        os.mkdir(os.path.join(self.dir.name, "config"))
        with open(os.path.join(self.dir.name, "config", "c.yaml"), "w", encoding="utf-8") as f:
            f.write("{}\n")
        self.expect_error(self.write("rel", yaml.safe_dump(edited({"config": "config/c.yaml"}))),
                          f"qos: file '{self.dir.name}/config/qos.yaml' does not exist")


class ContractTest(unittest.TestCase):
    def test_constants_come_from_the_contract(self):
        with open(os.path.join(SOURCE, "idl", "contract.yaml"), encoding="utf-8") as f:
            doc = yaml.safe_load(f)
        self.assertEqual(contract.COMPONENTS, tuple(doc["components"]))
        self.assertEqual(contract.VENDORS, tuple(doc["vendors"]))
        self.assertEqual(contract.QOS_KEYS, tuple(doc["qos_keys"]))
        # One stop order for imp_run (contract::kStopOrder) and the ssh wrappers' --stop-rank.
        self.assertEqual(contract.STOP_ORDER, tuple(doc["stop_order"]))
        self.assertIs(commands.STOP_ORDER, contract.STOP_ORDER)
        self.assertEqual(sorted(contract.STOP_ORDER),
                         sorted(contract.COMPONENTS + contract.DEVICE_BOXES))
        components = schema.DEPLOYMENT["properties"]["components"]
        self.assertEqual(components["required"], list(doc["components"]))
        self.assertEqual(schema.DEPLOYMENT["properties"]["vendor"]["enum"], doc["vendors"])
        self.assertEqual(set(schema.QOS_VALUE), set(doc["qos_keys"]))

    def test_the_shipped_qos_file_has_the_contracts_classes(self):
        with open(os.path.join(SOURCE, "deploy", "config", "qos.yaml"), encoding="utf-8") as f:
            qos = yaml.safe_load(f)
        # periodic_ahead (the setpoints) is periodic's unless a file gives it an entry of its own
        # (components/contract/src/qos_profile.cc), so that an override of periodic reaches it.
        for clock in schema.CLOCKS:
            self.assertEqual(sorted(qos[clock]),
                             sorted(set(contract.QOS_CLASSES) - {"periodic_ahead"}), clock)


class ModelTest(unittest.TestCase):
    def setUp(self):
        self.d = deployment.load(os.path.join(SOURCE, "deploy", "deployments",
                                              "two_hosts_delay.yaml"))

    def test_values_are_immutable(self):
        with self.assertRaises(dataclasses.FrozenInstanceError):
            self.d.domain = 3
        with self.assertRaises(dataclasses.FrozenInstanceError):
            self.d.hosts["robot"].address = "10.77.3.2"
        with self.assertRaises(TypeError):  # read-only mappings
            self.d.hosts["third"] = self.d.hosts["robot"]
        with self.assertRaises(TypeError):
            self.d.components["plant"].env["A"] = "1"

    def test_defaults_and_merged_environment(self):
        self.assertEqual(self.d.link, deployment.Link(delay_ms=1.0, jitter_ms=0.2, loss=0.0))
        self.assertEqual(self.d.netns_hosts(), {"robot": "10.77.1.2", "sensor": "10.77.2.2"})
        self.assertIsNone(self.d.discovery_server)
        doc = edited({"env": {"A": 1, "B": 1}, "hosts.sensor.env": {"B": 2, "C": 2},
                      "components.force_sensor.env": {"C": 3.5}})
        with tempfile.TemporaryDirectory() as tmp:
            path = os.path.join(tmp, "env.yaml")
            with open(path, "w", encoding="utf-8") as f:
                yaml.safe_dump(doc, f, sort_keys=False)
            d = deployment.load(path)
        self.assertEqual(d.components["force_sensor"].env, {"A": "1", "B": "2", "C": "3.5"})
        self.assertEqual(d.components["plant"].env, {"A": "1", "B": "1"})

    def test_qos_override_replaces_the_twin_key(self):
        override = deployment.QosOverride({"wall": {"periodic": {"deadline_s": 0.002},
                                                    "state": {"lease_periods": 4}}})
        qos = {"wall": {"periodic": {"deadline_periods": 2, "history": 1},
                        "state": {"lease_s": 1.0}}}
        self.assertEqual(override.merged_into(qos), {
            "wall": {"periodic": {"history": 1, "deadline_s": 0.002},
                     "state": {"lease_periods": 4}}})


if __name__ == "__main__":
    unittest.main()
