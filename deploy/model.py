"""The resolved deployment as typed, immutable values (built and validated by deployment.load).

Every path is absolute, every default filled in, every environment merged (deployment, then
host, then component). The values are frozen, their mappings read-only (`frozen()`). `plan()`
gives each value as plain data, the form `imp_deploy check` prints and `resolved.yaml` keeps.
"""

import dataclasses
from dataclasses import dataclass
from types import MappingProxyType
from typing import Dict, Mapping, Optional, Tuple


def frozen(mapping):
    """A read-only view of a copy of `mapping`."""
    return MappingProxyType(dict(mapping))


@dataclass(frozen=True)
class Reach:
    """How a host is reached: kind 'local', 'netns' (emulated host `netns`, deploy/hosts.sh) or
    'ssh' (`target` USER@HOST, through deploy/ssh_run.py)."""
    kind: str
    netns: Optional[str] = None
    target: Optional[str] = None

    def plan(self):
        out = {"kind": self.kind}
        if self.netns is not None:
            out["netns"] = self.netns
        if self.target is not None:
            out["target"] = self.target
        return out


@dataclass(frozen=True)
class Host:
    """One machine: how it is reached, the IPv4 address its DDS sockets bind to (None: a lone
    loopback-only host), its environment, its components' default vendor, its ssh_config and
    the prefix the project is installed under there (None: the launcher's own binaries)."""
    name: str
    reach: Reach
    env: Mapping[str, str]
    address: Optional[str]
    vendor: Optional[str]
    ssh_config: Optional[str]
    prefix: Optional[str] = None

    def plan(self):
        plan = {"name": self.name, "reach": self.reach.plan(), "env": dict(self.env),
                "address": self.address, "vendor": self.vendor, "ssh_config": self.ssh_config}
        if self.prefix:
            plan["prefix"] = self.prefix
        return plan


@dataclass(frozen=True)
class Component:
    """Where and how one process runs: its host's name, vendor, configuration file and the
    merged environment; force_sensor's or joint_io's device if the deployment names one (None:
    the configuration's; "netft": the Net F/T driver with imp_netft_emulator on the same host;
    "udp_image": joint_io's UDP process image plug-in with imp_udp_image_emulator there)."""
    host: str
    vendor: str
    config: str
    env: Mapping[str, str]
    device: Optional[str] = None

    def plan(self):
        plan = {"host": self.host, "vendor": self.vendor, "config": self.config,
                "env": dict(self.env)}
        if self.device is not None:
            plan["device"] = self.device
        return plan


@dataclass(frozen=True)
class Link:
    """Conditions deploy/link_relay.py puts on every packet between routed emulated hosts:
    delay and jitter [ms] (uniform, delay ± jitter), loss probability [0, 1]."""
    delay_ms: float
    jitter_ms: float
    loss: float

    def plan(self):
        return dataclasses.asdict(self)


@dataclass(frozen=True)
class DiscoveryServer:
    """The Fast DDS discovery server (discovery: server): its host, the address:port it listens
    on, and the Cyclone components imp_bridge forwards for (`bridge_sources`, sorted)."""
    host: str
    address: str
    port: int
    bridge_sources: Tuple[str, ...]

    def plan(self):
        return {"host": self.host, "address": self.address, "port": self.port,
                "bridge_sources": list(self.bridge_sources)}


@dataclass(frozen=True)
class QosOverride:
    """Values merged over the QoS file: {clock: {stream class: {key: value}}}."""
    values: Dict[str, Dict[str, Dict[str, object]]]

    def merged_into(self, qos):
        """`qos` (the QoS file's contents, changed in place) with these values; a `*_periods`
        value replaces a `*_s` one and vice versa, as they exclude each other."""
        for clock, streams in self.values.items():
            for stream, values in streams.items():
                target = qos[clock][stream]
                for k, v in values.items():
                    for twin in ({"deadline_periods", "deadline_s"}, {"lease_periods", "lease_s"}):
                        if k in twin:
                            for other in twin - {k}:
                                target.pop(other, None)
                    target[k] = v
        return qos

    def plan(self):
        return self.values


@dataclass(frozen=True)
class Deployment:
    """A whole system: its hosts, where each of the five components runs, the DDS domain, clock,
    discovery mode and default vendor, the configuration and QoS files, the link conditions and
    the host where imp_run joins (`launcher`). Hosts and components keep the file's order."""
    file: str
    name: str
    link: Optional[Link]
    domain: int
    clock: str
    discovery: str
    discovery_server: Optional[DiscoveryServer]
    vendor: str
    config: str
    qos: str
    qos_override: Optional[QosOverride]
    profile: Optional[str]
    launcher: str
    hosts: Mapping[str, Host]
    components: Mapping[str, Component]
    security: bool = False      # DDS Security on every participant of the run
    keys: Optional[str] = None  # imp_deploy keys' folder; None: fresh keys in the run folder

    def plan(self):
        """The deployment as plain data (mappings, lists, scalars), in the order printed."""
        def opt(v):
            return None if v is None else v.plan()
        return {"file": self.file, "name": self.name, "link": opt(self.link),
                "domain": self.domain, "clock": self.clock, "discovery": self.discovery,
                "discovery_server": opt(self.discovery_server), "vendor": self.vendor,
                "config": self.config, "qos": self.qos, "qos_override": opt(self.qos_override),
                "profile": self.profile, "launcher": self.launcher,
                "security": self.security, "keys": self.keys,
                "hosts": {n: h.plan() for n, h in self.hosts.items()},
                "components": {n: c.plan() for n, c in self.components.items()}}

    def netns_hosts(self):
        """{emulated host name: address} of the 'netns' hosts."""
        return {h.reach.netns: h.address for h in self.hosts.values() if h.reach.kind == "netns"}
