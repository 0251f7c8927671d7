"""Deployment files: loading and validation into a model.Deployment.

A deployment names hosts (how each is reached, its address) and places the five components on
them; see docs/deploy.md. The file is checked against schema.DEPLOYMENT first, then by the rules
that span keys or files below; every check runs before anything is started and each error names
the file and the key path ("FILE: key.path: reason").
"""

import ipaddress
import os
import stat

import yaml

import schema
from contract import VENDORS
from model import Component, Deployment, DiscoveryServer, Host, Link, QosOverride, Reach, frozen

NETNS_NET = ipaddress.ip_network("10.77.0.0/16")  # deploy/hosts.sh's range


class DeploymentError(Exception):
    """A deployment file that cannot be honoured; the message names file and key."""


class _Checker:
    """Failures and file lookups of one deployment file."""

    def __init__(self, path):
        self.path = path
        self.base = os.path.dirname(os.path.abspath(path))

    def fail(self, key, reason):
        raise DeploymentError(f"{self.path}: {key}: {reason}" if key else f"{self.path}: {reason}")

    def file(self, name, key):
        full = os.path.normpath(os.path.join(self.base, name))
        if not os.path.isfile(full):
            self.fail(key, f"file '{full}' does not exist")
        return full

    def host(self, name, hosts, key):
        if name not in hosts:
            self.fail(key, f"host '{name}' is used but not defined under 'hosts'")
        return name


MAX_FILE_BYTES = 1 << 20  # a deployment file is a few kB, as the C++ loaders' limit


def _read(path):
    try:
        # Opened without blocking (a FIFO) and read only if regular and small (not /dev/zero).
        fd = os.open(path, os.O_RDONLY | os.O_NONBLOCK)
        st = os.fstat(fd)
        if not stat.S_ISREG(st.st_mode) or st.st_size > MAX_FILE_BYTES:
            os.close(fd)
            if not stat.S_ISREG(st.st_mode):
                raise DeploymentError(f"{path}: not a regular file")
            raise DeploymentError(f"{path}: {st.st_size} bytes, larger than the limit of 1 MiB")
        with os.fdopen(fd, encoding="utf-8") as f:
            return yaml.safe_load(f)
    except OSError as e:
        raise DeploymentError(f"{path}: cannot read: {e.strerror}") from e
    except yaml.YAMLError as e:
        raise DeploymentError(f"{path}: not valid YAML: {e}") from e


def _env(value):
    return {k: str(v) for k, v in (value or {}).items()}


def _emulated_address(address):
    """deploy/hosts.sh's addresses: 10.77.0.X bridged, 10.77.N.2 routed (N >= 1)."""
    a = ipaddress.IPv4Address(address)
    if a not in NETNS_NET:
        return False
    third, fourth = a.packed[2], a.packed[3]
    return (third == 0 and 1 <= fourth <= 254) or (1 <= third <= 254 and fourth == 2)


def _reach(c, value, key):
    words = value.split()
    if words == ["local"]:
        return Reach("local")
    if len(words) == 2 and words[0] == "netns":
        if not words[1].isalnum() or not words[1][0].isalpha() or len(words[1]) > 10:
            c.fail(key, f"netns host name '{words[1]}' must be [a-z][a-z0-9]{{0,9}}")
        return Reach("netns", netns=words[1])
    if len(words) == 2 and words[0] == "ssh":
        return Reach("ssh", target=words[1])
    c.fail(key, f"'{value}': expected 'local', 'netns NAME' or 'ssh USER@HOST'")
    return None


def _host(c, name, spec):
    key = f"hosts.{name}"
    reach = _reach(c, spec["reach"], key + ".reach")
    ssh_config = None
    if "ssh_config" in spec:
        if reach.kind != "ssh":
            c.fail(key + ".ssh_config", "only for 'reach: ssh' hosts")
        ssh_config = c.file(spec["ssh_config"], key + ".ssh_config")
    address = None
    if "address" in spec:
        try:
            address = str(ipaddress.IPv4Address(spec["address"]))
        except ipaddress.AddressValueError:
            c.fail(key + ".address", f"'{spec['address']}' is not an IPv4 address")
    if reach.kind != "local" and address is None:
        c.fail(key, f"a '{reach.kind}' host needs an 'address'")
    if reach.kind == "netns" and not _emulated_address(address):
        c.fail(key + ".address", f"{address} is neither 10.77.0.1..254 (bridged) nor "
               "10.77.N.2 (routed) (emulated hosts, deploy/hosts.sh)")
    prefix = spec.get("prefix")
    if prefix is not None and not os.path.isabs(prefix):
        c.fail(key + ".prefix", f"'{prefix}' is not an absolute path (the folder the project is "
               "installed under on that host, e.g. /usr or /opt/impedance_dds)")
    return Host(name=name, reach=reach, env=frozen(_env(spec.get("env"))), address=address,
                vendor=spec.get("vendor"), ssh_config=ssh_config,
                prefix=os.path.normpath(prefix) if prefix else None)


def _hosts(c, specs):
    hosts = {name: _host(c, name, spec) for name, spec in specs.items()}
    addresses = [h.address for h in hosts.values() if h.address]
    if len(addresses) != len(set(addresses)):
        c.fail("hosts", "two hosts share an address")
    if any(h.address is None for h in hosts.values()) and len(hosts) > 1:
        c.fail("hosts", "with more than one host every host needs an 'address'")
    return hosts


def _components(c, doc, hosts, config):
    components = {}
    for name, spec in doc["components"].items():
        key = f"components.{name}"
        host = c.host(spec["host"], hosts, key + ".host")
        if spec.get("domain", doc["domain"]) != doc["domain"]:
            c.fail(key + ".domain", "all components of one system share the deployment's domain")
        env = _env(doc["env"])
        env.update(hosts[host].env)
        env.update(_env(spec["env"]))
        device = spec.get("device")
        allowed = {"force_sensor": schema.FT_DEVICES, "joint_io": schema.JOINT_DEVICES}.get(name)
        if device is not None and allowed is None:
            c.fail(key + ".device", "only force_sensor and joint_io have a device")
        if device is not None and device not in allowed:
            c.fail(key + ".device", f"expected one of {', '.join(allowed)}, got '{device}'")
        if device in ("netft", "udp_image") and doc["clock"] != "wall":
            c.fail(key + ".device", f"{device} streams in wall time: needs 'clock: wall'")
        components[name] = Component(
            host=host, vendor=spec.get("vendor", hosts[host].vendor or doc["vendor"]),
            config=c.file(spec["config"], key + ".config") if "config" in spec else config,
            env=frozen(env), device=device)
    return components


def load(path):
    """Loads and checks a deployment file; returns the model.Deployment."""
    c = _Checker(path)
    try:
        doc = schema.validate(_read(path), schema.DEPLOYMENT)
    except schema.SchemaError as e:
        c.fail(e.key, e.reason)
    config = c.file(doc["config"], "config")
    qos = c.file(doc["qos"], "qos") if "qos" in doc else os.path.join(
        os.path.dirname(config), "qos.yaml")
    if not os.path.isfile(qos):
        c.fail("qos", f"file '{qos}' does not exist")
    hosts = _hosts(c, doc["hosts"])
    components = _components(c, doc, hosts, config)
    launcher = c.host(doc.get("launcher", components["plant"].host), hosts, "launcher")
    if hosts[launcher].reach.kind == "ssh":
        c.fail("launcher", "the launcher host must be local or netns (imp_run runs there)")
    return Deployment(
        file=os.path.abspath(path), name=doc["name"], link=_link(c, doc["link"], hosts),
        domain=doc["domain"], clock=doc["clock"], discovery=doc["discovery"],
        discovery_server=_discovery_server(c, doc, hosts, components, launcher),
        vendor=doc["vendor"], config=config, qos=qos,
        qos_override=_qos_override(c, doc["qos_override"], qos), profile=doc["profile"],
        launcher=launcher, hosts=frozen(hosts), components=frozen(components),
        security=_security(c, doc, hosts, components), keys=_keys(c, doc))


def _security(c, doc, hosts, components):
    """security: on by default for more than one host (but not with the discovery server, whose
    protocol has no DDS Security in Fast DDS 2.9, SECURE_SERVER_REFUSED). What the secure run
    cannot honour is refused here, before anything starts (docs/security.md, "Discovery server",
    "Mixed vendors")."""
    default = len(hosts) > 1 and doc["discovery"] != "server"
    on = default if doc["security"] is None else doc["security"]
    if not on:
        return False
    if doc["discovery"] == "server":
        c.fail("security", SECURE_SERVER_REFUSED)
    for reason in security_refusals({n: comp.vendor for n, comp in components.items()},
                                    doc["vendor"]):
        c.fail("security", reason)
    return True


# Why a secure deployment cannot use the discovery server (measured and read in Fast DDS 2.9.1:
# docs/security.md, "Discovery server"; SecureDiscoveryServer.FastDdsClientsNeverAuthenticate).
SECURE_SERVER_REFUSED = (
    "a secure run cannot use 'discovery: server': Fast DDS 2.9's discovery-server clients and "
    "server never run the DDS Security handshake, so no participant would authenticate or match "
    "(secure discovery servers came with Fast DDS 2.10); use 'discovery: unicast' or "
    "'security: off'")

# Vendor pairs whose secure handshake fails with this machine's packages: {(a, b): why}
# (measured; docs/security.md, "Mixed vendors").
SECURE_PAIRS_REFUSED = {
    ("fastdds", "cyclone"):
        "Fast DDS 2.9 and Cyclone DDS 0.10 cannot complete the secure handshake: Fast DDS "
        "begins it with DH+MODP-2048-256 and sends its public key as raw bytes, which Cyclone "
        "cannot read as the ASN.1 integer it expects ('Failed to convert octet sequence to "
        "ASN1 integer'); use one vendor for every component, or 'security: off'",
}


def security_refusals(vendors, launcher_vendor):
    """Why a secure run of these vendors ({component: vendor}, imp_run's own) cannot work."""
    used = set(vendors.values()) | {launcher_vendor}
    return [f"{why} ({a} and {b} both used)" for (a, b), why in SECURE_PAIRS_REFUSED.items()
            if a in used and b in used]


def _keys(c, doc):
    if doc["keys"] is None:
        return None
    full = os.path.normpath(os.path.join(c.base, doc["keys"]))
    if not os.path.isdir(full):
        c.fail("keys", f"folder '{full}' does not exist (make it with imp_deploy keys)")
    return full


def _discovery_server(c, doc, hosts, components, launcher):
    """discovery_server: {host, port} (discovery: server): where `fastdds discovery` runs.

    Only Fast DDS participants can be its clients, and the server itself drops every
    participant announcement from another vendor or from simple-discovery participants (Fast DDS
    2.9 PDPServerListener). Cyclone components therefore discover by unicast peers and reach the
    clients through imp_bridge, which runs beside the server (`bridge_sources`: their names)."""
    spec = doc["discovery_server"]
    if doc["discovery"] != "server":
        if spec is not None:
            c.fail("discovery_server", "only with 'discovery: server'")
        return None
    spec = schema.validate({} if spec is None else spec,
                           schema.DEPLOYMENT["properties"]["discovery_server"], "discovery_server")
    host = c.host(spec.get("host", launcher), hosts, "discovery_server.host")
    if hosts[host].reach.kind == "ssh":
        c.fail("discovery_server.host", "the discovery server runs on a local or netns host")
    if doc["vendor"] != VENDORS[0]:
        c.fail("vendor", f"'{doc['vendor']}' cannot be imp_run's vendor in 'discovery: server': "
               "the launcher joins as a discovery-server client, which only Fast DDS has "
               "(components may still be 'cyclone': imp_bridge connects them)")
    bridged = sorted(n for n, s in components.items() if s.vendor != "fastdds")
    return DiscoveryServer(host=host, address=hosts[host].address or "127.0.0.1",
                           port=spec["port"], bridge_sources=tuple(bridged))


def _qos_override(c, spec, qos_path):
    """qos_override: {wall|lockstep: {STREAM: {KEY: VALUE}}} merged over the QoS file."""
    if spec is None:
        return None
    base = _read(qos_path)
    try:
        return QosOverride(schema.validate(spec, schema.qos_override(
            base if isinstance(base, dict) else {}), "qos_override"))
    except schema.SchemaError as e:
        c.fail(e.key, e.reason)
    return None


def _link(c, spec, hosts):
    """link: {delay_ms, jitter_ms, loss}: deploy/link_relay.py between routed emulated hosts."""
    if spec is None:
        return None
    link = Link(**{k: float(v) for k, v in spec.items()})
    if link.jitter_ms > link.delay_ms:
        c.fail("link", "need jitter_ms <= delay_ms")
    for h in hosts.values():
        if h.reach.kind != "netns" or h.address.split(".")[2] == "0":
            c.fail(f"hosts.{h.name}", "link conditions need routed emulated hosts "
                   "(reach: netns NAME, address 10.77.N.2)")
    return link


def resolved_qos(d):
    """The QoS file's contents with the deployment's qos_override merged in (a dict)."""
    qos = _read(d.qos)
    return d.qos_override.merged_into(qos) if d.qos_override else qos
