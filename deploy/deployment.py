"""Deployment files: loading, validation and resolution into imp_run's launch plan.

A deployment names hosts (how each is reached, its address) and places the five components on
them; see docs/deploy.md. Every check runs before anything is started; errors name the file and
the key path.
"""

import ipaddress
import os
import shutil
import sys

import yaml

COMPONENTS = ("plant", "force_sensor", "joint_io", "trajectory_generator", "impedance_controller")
VENDORS = ("fastdds", "cyclone")
TOP_KEYS = {"name", "description", "domain", "clock", "discovery", "discovery_server", "config",
            "qos", "qos_override", "vendor", "profile", "launcher", "env", "hosts", "components",
            "link"}
HOST_KEYS = {"reach", "address", "env", "vendor", "ssh_config"}
DISCOVERY = ("unicast", "multicast", "server")
SERVER_PORT = 11811  # `fastdds discovery`'s default UDP port
QOS_KEYS = {"reliable", "history", "transient_local", "deadline_periods", "deadline_s",
            "lease_periods", "lease_s", "liveliness"}  # one stream class (runtime/qos_profile.cc)
COMPONENT_KEYS = {"host", "vendor", "config", "env", "domain"}
NETNS_NET = ipaddress.ip_network("10.77.0.0/16")  # deploy/hosts.sh's range
NETNS_PREFIX = os.environ.get("IMP_NETNS_PREFIX", "imp-")  # as deploy/hosts.sh


class DeploymentError(Exception):
    """A deployment file that cannot be honoured; the message names file and key."""


class _Checker:
    def __init__(self, path):
        self.path = path

    def fail(self, key, reason):
        raise DeploymentError(f"{self.path}: {key}: {reason}")

    def mapping(self, value, key, allowed):
        if not isinstance(value, dict):
            self.fail(key, "expected a mapping")
        for k in value:
            if k not in allowed:
                self.fail(f"{key}.{k}" if key else k,
                          f"unknown key (expected one of {', '.join(sorted(allowed))})")
        return value

    def string(self, value, key):
        if not isinstance(value, str) or not value:
            self.fail(key, "expected a non-empty string")
        return value

    def env(self, value, key):
        if value is None:
            return {}
        self.mapping(value, key, set(value) if isinstance(value, dict) else set())
        for k, v in value.items():
            if not isinstance(k, str) or not k.replace("_", "a").isalnum() or k[0].isdigit():
                self.fail(f"{key}.{k}", "not a valid environment variable name")
            if not isinstance(v, (str, int, float)):
                self.fail(f"{key}.{k}", "expected a scalar value")
        return {k: str(v) for k, v in value.items()}

    def file(self, value, key, base):
        name = self.string(value, key)
        full = os.path.normpath(os.path.join(base, name))
        if not os.path.isfile(full):
            self.fail(key, f"file '{full}' does not exist")
        return full


def _emulated_address(address):
    """deploy/hosts.sh's addresses: 10.77.0.X bridged, 10.77.N.2 routed (N >= 1)."""
    a = ipaddress.IPv4Address(address)
    if a not in NETNS_NET:
        return False
    third, fourth = a.packed[2], a.packed[3]
    return (third == 0 and 1 <= fourth <= 254) or (1 <= third <= 254 and fourth == 2)


def _parse_reach(c, value, key):
    words = c.string(value, key).split()
    if words == ["local"]:
        return {"kind": "local"}
    if len(words) == 2 and words[0] == "netns":
        if not words[1].isalnum() or not words[1][0].isalpha() or len(words[1]) > 10:
            c.fail(key, f"netns host name '{words[1]}' must be [a-z][a-z0-9]{{0,9}}")
        return {"kind": "netns", "netns": words[1]}
    if len(words) == 2 and words[0] == "ssh":
        return {"kind": "ssh", "target": words[1]}
    c.fail(key, f"'{value}': expected 'local', 'netns NAME' or 'ssh USER@HOST'")
    return None


def _host(c, name, spec, base):
    key = f"hosts.{name}"
    c.mapping(spec, key, HOST_KEYS)
    if "reach" not in spec:
        c.fail(key, "missing key 'reach'")
    host = {"name": name, "reach": _parse_reach(c, spec["reach"], key + ".reach"),
            "env": c.env(spec.get("env"), key + ".env"), "address": None,
            "vendor": spec.get("vendor"), "ssh_config": None}
    if "ssh_config" in spec:
        if host["reach"]["kind"] != "ssh":
            c.fail(key + ".ssh_config", "only for 'reach: ssh' hosts")
        host["ssh_config"] = c.file(spec["ssh_config"], key + ".ssh_config", base)
    if "address" in spec:
        try:
            address = ipaddress.IPv4Address(c.string(spec["address"], key + ".address"))
        except ipaddress.AddressValueError:
            c.fail(key + ".address", f"'{spec['address']}' is not an IPv4 address")
        host["address"] = str(address)
    kind = host["reach"]["kind"]
    if kind != "local" and host["address"] is None:
        c.fail(key, f"a '{kind}' host needs an 'address'")
    if kind == "netns" and not _emulated_address(host["address"]):
        c.fail(key + ".address", f"{host['address']} is neither 10.77.0.1..254 (bridged) nor "
               "10.77.N.2 (routed) (emulated hosts, deploy/hosts.sh)")
    return host


def load(path):
    """Loads and checks a deployment; returns the resolved deployment (a dict)."""
    c = _Checker(path)
    try:
        with open(path, encoding="utf-8") as f:
            doc = yaml.safe_load(f)
    except OSError as e:
        raise DeploymentError(f"{path}: cannot read: {e.strerror}") from e
    except yaml.YAMLError as e:
        raise DeploymentError(f"{path}: not valid YAML: {e}") from e
    base = os.path.dirname(os.path.abspath(path))
    c.mapping(doc, "", TOP_KEYS)
    for key in ("name", "hosts", "components", "config"):
        if key not in doc:
            c.fail(key, "missing key")
    name = c.string(doc["name"], "name")
    if not name.replace("_", "a").replace("-", "a").isalnum():
        c.fail("name", f"'{name}' must be letters, digits, '_' or '-'")
    domain = doc.get("domain", 0)
    if not isinstance(domain, int) or not 0 <= domain <= 230:
        c.fail("domain", f"expected an integer in 0..230, got {domain!r}")
    clock = doc.get("clock", "lockstep")
    if clock not in ("lockstep", "wall"):
        c.fail("clock", f"'{clock}': expected lockstep or wall")
    discovery = doc.get("discovery", "unicast")
    if discovery not in DISCOVERY:
        c.fail("discovery", f"'{discovery}': expected unicast, multicast or server")
    vendor = doc.get("vendor", "fastdds")
    if vendor not in VENDORS:
        c.fail("vendor", f"'{vendor}': expected fastdds or cyclone")
    config = c.file(doc["config"], "config", base)
    qos = c.file(doc["qos"], "qos", base) if "qos" in doc else os.path.join(
        os.path.dirname(config), "qos.yaml")
    if not os.path.isfile(qos):
        c.fail("qos", f"file '{qos}' does not exist")
    env = c.env(doc.get("env"), "env")

    c.mapping(doc["hosts"], "hosts", set(doc["hosts"]) if isinstance(doc["hosts"], dict) else set())
    if not doc["hosts"]:
        c.fail("hosts", "no host defined")
    hosts = {h: _host(c, h, spec, base) for h, spec in doc["hosts"].items()}
    addresses = [h["address"] for h in hosts.values() if h["address"]]
    if len(addresses) != len(set(addresses)):
        c.fail("hosts", "two hosts share an address")
    if any(h["address"] is None for h in hosts.values()) and len(hosts) > 1:
        c.fail("hosts", "with more than one host every host needs an 'address'")

    c.mapping(doc["components"], "components", set(COMPONENTS))
    components = {}
    for comp, spec in doc["components"].items():
        key = f"components.{comp}"
        c.mapping(spec, key, COMPONENT_KEYS)
        if "host" not in spec:
            c.fail(key, "missing key 'host'")
        host = spec["host"]
        if host not in hosts:
            c.fail(key + ".host", f"host '{host}' is used but not defined under 'hosts'")
        v = spec.get("vendor", hosts[host]["vendor"] or vendor)
        if v not in VENDORS:
            c.fail(key + ".vendor", f"'{v}': expected fastdds or cyclone")
        if spec.get("domain", domain) != domain:
            c.fail(key + ".domain", "all components of one system share the deployment's domain")
        comp_config = c.file(spec["config"], key + ".config", base) if "config" in spec else config
        comp_env = dict(env)
        comp_env.update(hosts[host]["env"])
        comp_env.update(c.env(spec.get("env"), key + ".env"))
        components[comp] = {"host": host, "vendor": v, "config": comp_config, "env": comp_env}
    missing = [comp for comp in COMPONENTS if comp not in components]
    if missing:
        c.fail("components", f"missing {', '.join(missing)} (the system needs all five)")
    launcher = doc.get("launcher", components["plant"]["host"])
    if launcher not in hosts:
        c.fail("launcher", f"host '{launcher}' is used but not defined under 'hosts'")
    if hosts[launcher]["reach"]["kind"] == "ssh":
        c.fail("launcher", "the launcher host must be local or netns (imp_run runs there)")
    link = _link(c, doc.get("link"), hosts)
    server = _discovery_server(c, doc, discovery, hosts, components, vendor, launcher)
    qos_override = _qos_override(c, doc.get("qos_override"), qos)
    return {"file": os.path.abspath(path), "name": name, "link": link, "domain": domain, "clock": clock,
            "discovery": discovery, "discovery_server": server, "vendor": vendor,
            "config": config, "qos": qos, "qos_override": qos_override,
            "profile": doc.get("profile"), "launcher": launcher, "hosts": hosts,
            "components": components}


def _discovery_server(c, doc, discovery, hosts, components, vendor, launcher):
    """discovery_server: {host, port} (discovery: server): where `fastdds discovery` runs.

    Only Fast DDS participants can be its clients, and the server itself drops every
    participant announcement from another vendor or from simple-discovery participants (Fast DDS
    2.9 PDPServerListener). Cyclone components therefore discover by unicast peers and reach the
    clients through imp_bridge, which runs beside the server (`bridge_sources`: their names)."""
    spec = doc.get("discovery_server")
    if discovery != "server":
        if spec is not None:
            c.fail("discovery_server", "only with 'discovery: server'")
        return None
    spec = c.mapping(spec if spec is not None else {}, "discovery_server", {"host", "port"})
    host = spec.get("host", launcher)
    if host not in hosts:
        c.fail("discovery_server.host", f"host '{host}' is used but not defined under 'hosts'")
    if hosts[host]["reach"]["kind"] == "ssh":
        c.fail("discovery_server.host", "the discovery server runs on a local or netns host")
    port = spec.get("port", SERVER_PORT)
    if not isinstance(port, int) or not 1024 <= port <= 65535:
        c.fail("discovery_server.port", f"expected an integer in 1024..65535, got {port!r}")
    if vendor != "fastdds":
        c.fail("vendor", f"'{vendor}' cannot be imp_run's vendor in 'discovery: server': the "
               "launcher joins as a discovery-server client, which only Fast DDS has (components "
               "may still be 'cyclone': imp_bridge connects them)")
    bridged = sorted(n for n, s in components.items() if s["vendor"] != "fastdds")
    return {"host": host, "address": hosts[host]["address"] or "127.0.0.1", "port": port,
            "bridge_sources": bridged}


def _qos_override(c, spec, qos_path):
    """qos_override: {wall|lockstep: {STREAM: {KEY: VALUE}}} merged over the QoS file."""
    if spec is None:
        return None
    with open(qos_path, encoding="utf-8") as f:
        base = yaml.safe_load(f) or {}
    c.mapping(spec, "qos_override", set(base))
    for clock, streams in spec.items():
        c.mapping(streams, f"qos_override.{clock}", set(base[clock]))
        for stream, values in streams.items():
            key = f"qos_override.{clock}.{stream}"
            c.mapping(values, key, QOS_KEYS)
            for k, v in values.items():
                if k in ("reliable", "transient_local"):
                    ok, want = isinstance(v, bool), "true or false"
                elif k == "history":
                    ok, want = isinstance(v, int) and not isinstance(v, bool) and v >= 0, "an integer >= 0"
                else:
                    ok, want = isinstance(v, (int, float)) and not isinstance(v, bool) and v > 0, \
                        "a number > 0"
                if not ok:
                    c.fail(f"{key}.{k}", f"{v!r}: expected {want}")
    return spec


def resolved_qos(d):
    """The QoS file's contents with the deployment's qos_override merged in (a dict)."""
    with open(d["qos"], encoding="utf-8") as f:
        qos = yaml.safe_load(f)
    for clock, streams in (d["qos_override"] or {}).items():
        for stream, values in streams.items():
            target = qos[clock][stream]
            for k, v in values.items():
                for twin in ({"deadline_periods", "deadline_s"}, {"lease_periods", "lease_s"}):
                    if k in twin:  # periods and seconds exclude each other
                        for other in twin - {k}:
                            target.pop(other, None)
                target[k] = v
    return qos


SERVER_XML = """<?xml version="1.0" encoding="UTF-8"?>
<!-- Discovery server of deployment {name} (written by imp_deploy). Every socket on {address}
     only: a server without an interface allow-list rewrites same-host locators to 127.0.0.1,
     where interface-bound clients do not listen. -->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>imp_bound_udp</transport_id>
        <type>UDPv4</type>
        <interfaceWhiteList><address>{address}</address></interfaceWhiteList>
      </transport_descriptor>
    </transport_descriptors>
    <participant profile_name="imp_discovery_server" is_default_profile="true">
      <rtps>
        <name>imp_discovery_server</name>
        <prefix>44.53.00.5f.45.50.52.4f.53.49.4d.41</prefix>
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports><transport_id>imp_bound_udp</transport_id></userTransports>
        <builtin>
          <discovery_config><discoveryProtocol>SERVER</discoveryProtocol></discovery_config>
          <metatrafficUnicastLocatorList>
            <locator><udpv4><address>{address}</address><port>{port}</port></udpv4></locator>
          </metatrafficUnicastLocatorList>
        </builtin>
      </rtps>
    </participant>
  </profiles>
</dds>
"""


def server_xml(d):
    """Fast DDS profile of the discovery server: server id 0 (the prefix clients expect for
    the first server), listening on ADDRESS:PORT, every socket bound to ADDRESS."""
    s = d["discovery_server"]
    return SERVER_XML.format(name=d["name"], address=s["address"], port=s["port"])


def server_argv(d, xml_path):
    """Command line of the discovery server on its host (profile in xml_path), or None."""
    s = d["discovery_server"]
    if s is None:
        return None
    return wrapper(d["hosts"][s["host"]]) + [
        shutil.which("fastdds") or "/usr/bin/fastdds", "discovery", "-x", xml_path]


def _link(c, spec, hosts):
    """link: {delay_ms, jitter_ms, loss}: deploy/link_relay.py between routed emulated hosts."""
    if spec is None:
        return None
    c.mapping(spec, "link", {"delay_ms", "jitter_ms", "loss"})
    link = {"delay_ms": 0.0, "jitter_ms": 0.0, "loss": 0.0}
    for k, v in spec.items():
        if not isinstance(v, (int, float)) or v < 0:
            c.fail(f"link.{k}", f"expected a number >= 0, got {v!r}")
        link[k] = float(v)
    if link["jitter_ms"] > link["delay_ms"] or link["loss"] > 1:
        c.fail("link", "need jitter_ms <= delay_ms and loss <= 1")
    for h in hosts.values():
        if h["reach"]["kind"] != "netns" or h["address"].split(".")[2] == "0":
            c.fail(f"hosts.{h['name']}", "link conditions need routed emulated hosts "
                   "(reach: netns NAME, address 10.77.N.2)")
    return link


def relay_argv(d, script):
    """Command line of the link relay in the router namespace, or None."""
    link = d["link"]
    if link is None:
        return None
    return [shutil.which("ip") or "/usr/sbin/ip", "netns", "exec", NETNS_PREFIX + "sw",
            sys.executable, script, "--delay-ms", str(link["delay_ms"]), "--jitter-ms",
            str(link["jitter_ms"]), "--loss", str(link["loss"])]


def _peer_options(d, host, flag="--peer"):
    """FLAG ADDRESS for every other host of the deployment."""
    me = d["hosts"][host]["address"]
    opts = []
    for other in d["hosts"].values():
        if other["address"] and other["address"] != me:
            opts += [flag, other["address"]]
    return opts


def _dds_options(d, host, vendor="fastdds"):
    """--interface/--peer/--multicast/--discovery-server of a `vendor` participant on `host`
    (none on a lone local host). With the discovery server, Fast DDS participants are its
    clients and others use unicast peers (they meet the clients through imp_bridge)."""
    me = d["hosts"][host]
    server = d["discovery_server"]
    opts = ["--interface", me["address"]] if me["address"] else []
    if server is not None and vendor == "fastdds":
        return opts + ["--discovery-server", f"{server['address']}:{server['port']}"]
    if me["address"] is None:
        return []
    opts += _peer_options(d, host)
    if d["discovery"] == "multicast":
        opts.append("--multicast")
    return opts


def with_run_options(d, imp_run_args):
    """`d` with the --domain, --clock, --config and --qos that extra imp_run options override
    (they come after the deployment's on imp_run's command line, so they win there too)."""
    keys = {"--domain": "domain", "--clock": "clock", "--config": "config", "--qos": "qos"}
    out = dict(d)
    for flag, value in zip(imp_run_args, imp_run_args[1:]):
        if flag in keys:
            out[keys[flag]] = value
    return out


def bridge_argv(d, bridge):
    """Command line of imp_bridge beside the discovery server (`bridge`: its binary), or None
    when every component is a Fast DDS client. Side A: a client like the others; side B:
    Cyclone, unicast to every host, forwarding what the Cyclone components publish."""
    server = d["discovery_server"]
    if server is None or not server["bridge_sources"]:
        return None
    host = server["host"]
    return wrapper(d["hosts"][host]) + [
        bridge, "--config", d["config"], "--qos", d["qos"], "--clock", d["clock"],
        "--domain", str(d["domain"]), "--vendor", "fastdds", "--b-vendor", "cyclone",
        "--b-sources", ",".join(server["bridge_sources"])] + _dds_options(
        d, host) + _peer_options(d, host, "--b-peer")


def wrapper(host):
    """Command tokens that run a program on `host` (empty for local)."""
    reach = host["reach"]
    if reach["kind"] == "netns":
        return [shutil.which("ip") or "/usr/sbin/ip", "netns", "exec",
                NETNS_PREFIX + reach["netns"]]
    if reach["kind"] == "ssh":  # ssh_run.py: a stop becomes SIGTERM on the remote side
        ssh = [sys.executable, os.path.join(os.path.dirname(os.path.abspath(__file__)),
                                            "ssh_run.py")]
        if host["ssh_config"]:
            ssh += ["-F", host["ssh_config"]]
        return ssh + [reach["target"], "--"]
    return []


def launch_plan(d):
    """imp_run --launch lines: NAME, wrapper, env, {} and the per-host DDS options."""
    lines = []
    for comp, spec in d["components"].items():
        host = d["hosts"][spec["host"]]
        env = [f"{k}={v}" for k, v in sorted(spec["env"].items())]
        tokens = wrapper(host) + ((["/usr/bin/env"] + env) if env else []) + ["{}"]
        tokens += _dds_options(d, spec["host"], spec["vendor"])
        if spec["config"] != d["config"]:
            tokens += ["--config", spec["config"]]
        lines.append("\t".join([comp] + tokens))
    return "\n".join(lines) + "\n"


def imp_run_argv(d, imp_run, run_dir, extra):
    """Command line of imp_run on the launcher host."""
    vendors = ",".join(f"{c}={s['vendor']}" for c, s in d["components"].items())
    argv = wrapper(d["hosts"][d["launcher"]]) + [
        imp_run, "--config", d["config"], "--qos", d["qos"], "--clock", d["clock"],
        "--domain", str(d["domain"]), "--vendor", d["vendor"], "--vendors", vendors,
        "--logs", run_dir, "--launch", os.path.join(run_dir, "launch.tsv"),
        "--status-file", os.path.join(run_dir, "status.json"), "--json"]
    if d["profile"]:
        argv += ["--profile", d["profile"]]
    return argv + _dds_options(d, d["launcher"]) + list(extra)
