"""Command lines and files that run a model.Deployment: imp_run's launch plan and command line,
the discovery server's profile and command, imp_bridge's, the link relay's, and the wrapper that
runs a program on a host. Pure functions of the deployment (no process is started here)."""

import dataclasses
import os
import shutil
import sys
from typing import List, Optional

from contract import STOP_ORDER  # imp_run's: an ssh host's wrappers stop in it (--stop-rank)
from model import Deployment

NETNS_PREFIX = os.environ.get("IMP_NETNS_PREFIX", "imp-")  # as deploy/hosts.sh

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


def _ip():
    return shutil.which("ip") or "/usr/sbin/ip"


def wrapper(host, stop=None):
    """Command tokens that run a program on `host` (a model.Host; empty for local). `stop`:
    (deployment name, process name) of a process of the stop order, whose ssh wrapper then
    waits for the earlier ones of the host when it stops it on a dead link."""
    if host.reach.kind == "netns":
        return [_ip(), "netns", "exec", NETNS_PREFIX + host.reach.netns]
    if host.reach.kind == "ssh":  # ssh_run.py: a stop becomes SIGTERM on the remote side
        ssh = [sys.executable, os.path.join(os.path.dirname(os.path.abspath(__file__)),
                                            "ssh_run.py")]
        if stop is not None:
            ssh += ["--stop-rank", str(STOP_ORDER.index(stop[1])), "--stop-group", stop[0]]
        if host.ssh_config:
            ssh += ["-F", host.ssh_config]
        return ssh + [host.reach.target, "--"]
    return []


def server_xml(d):
    """Fast DDS profile of the discovery server: server id 0 (the prefix clients expect for
    the first server), listening on ADDRESS:PORT, every socket bound to ADDRESS."""
    s = d.discovery_server
    return SERVER_XML.format(name=d.name, address=s.address, port=s.port)


def server_argv(d, xml_path):
    """Command line of the discovery server on its host (profile in xml_path), or None."""
    s = d.discovery_server
    if s is None:
        return None
    return wrapper(d.hosts[s.host]) + [
        shutil.which("fastdds") or "/usr/bin/fastdds", "discovery", "-x", xml_path]


def server_probe(d):
    """Command that prints a line once the discovery server's UDP port is bound on its host."""
    s = d.discovery_server
    return wrapper(d.hosts[s.host]) + ["ss", "-Hlun", f"sport = {s.port}"]


def relay_argv(d, script):
    """Command line of the link relay in the router namespace, or None."""
    link = d.link
    if link is None:
        return None
    return [_ip(), "netns", "exec", NETNS_PREFIX + "sw", sys.executable, script,
            "--delay-ms", str(link.delay_ms), "--jitter-ms", str(link.jitter_ms),
            "--loss", str(link.loss)]


def _peer_options(d, host, flag="--peer"):
    """FLAG ADDRESS for every other host of the deployment."""
    me = d.hosts[host].address
    opts = []
    for other in d.hosts.values():
        if other.address and other.address != me:
            opts += [flag, other.address]
    return opts


def _dds_options(d, host, vendor="fastdds"):
    """--interface/--peer/--multicast/--discovery-server of a `vendor` participant on `host`
    (none on a lone local host). With the discovery server, Fast DDS participants are its
    clients and others use unicast peers (they meet the clients through imp_bridge)."""
    me = d.hosts[host]
    server = d.discovery_server
    opts = ["--interface", me.address] if me.address else []
    if server is not None and vendor == "fastdds":
        return opts + ["--discovery-server", f"{server.address}:{server.port}"]
    if me.address is None:
        return []
    opts += _peer_options(d, host)
    if d.discovery == "multicast":
        opts.append("--multicast")
    return opts


def _run_options(d, imp_run_args):
    """--config, --qos, --clock and --domain as imp_run uses them: the deployment's, unless the
    extra imp_run options give them (they come after the deployment's on imp_run's command
    line, so they win there too; imp_run checks their values)."""
    opts = {"--config": d.config, "--qos": d.qos, "--clock": d.clock, "--domain": str(d.domain)}
    for flag, value in zip(imp_run_args, imp_run_args[1:]):
        if flag in opts:
            opts[flag] = value
    return opts


def bridge_argv(d, bridge, imp_run_args=()):
    """Command line of imp_bridge beside the discovery server (`bridge`: its binary; the run's
    own --config, --qos, --clock and --domain from `imp_run_args`), or None when every component
    is a Fast DDS client. Side A: a client like the others; side B: Cyclone, unicast to every
    host, forwarding what the Cyclone components publish."""
    server = d.discovery_server
    if server is None or not server.bridge_sources:
        return None
    host = server.host
    run = [t for flag, value in _run_options(d, imp_run_args).items() for t in (flag, value)]
    return wrapper(d.hosts[host]) + [bridge] + run + [
        "--vendor", "fastdds", "--b-vendor", "cyclone",
        "--b-sources", ",".join(server.bridge_sources)] + _dds_options(
        d, host) + _peer_options(d, host, "--b-peer")


# The folder this module's data lies in: the source tree, or PREFIX/share/impedance_dds.
DATA_ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def on_host(host, path):
    """`path` (a launcher-side file) as the processes on `host` read it: a file of the launcher's
    data folder is the same file of the host's installed prefix; any other path is unchanged
    (it must then exist at that path over there)."""
    if not host.prefix:
        return path
    relative = os.path.relpath(os.path.realpath(path), os.path.realpath(DATA_ROOT))
    if relative.startswith(".."):
        return path
    return os.path.join(host.prefix, "share", "impedance_dds", relative)


def launch_plan(d):
    """imp_run --launch lines: NAME, wrapper, env, {} and the per-host DDS options. On a host
    with a prefix, {prefix=P} runs P/bin/<program> with the files mapped by on_host."""
    lines = []
    for name, comp in d.components.items():
        host = d.hosts[comp.host]
        env = [f"{k}={v}" for k, v in sorted(comp.env.items())]
        hole = f"{{prefix={host.prefix}}}" if host.prefix else "{}"
        program = ((["/usr/bin/env"] + env) if env else []) + [hole]
        program += _dds_options(d, comp.host, comp.vendor)
        if host.prefix:
            program += ["--config", on_host(host, comp.config), "--qos", on_host(host, d.qos)]
        elif comp.config != d.config:
            program += ["--config", comp.config]
        boxes = {"netft": "netft_emulator", "udp_image": "udp_image_emulator"}
        # the device's box, if any: on its host, with the same options
        for process in [name] + ([boxes[comp.device]] if comp.device in boxes else []):
            lines.append("\t".join([process] + wrapper(host, (d.name, process)) + program))
    return "\n".join(lines) + "\n"


def security_keys(d, run_dir):
    """The identities' folder of a secure run: the deployment's `keys:`, else run_dir/keys."""
    return d.keys or os.path.join(run_dir, "keys")


def imp_run_argv(d, imp_run, run_dir, extra):
    """Command line of imp_run on the launcher host."""
    vendors = ",".join(f"{n}={c.vendor}" for n, c in d.components.items())
    argv = wrapper(d.hosts[d.launcher]) + [
        imp_run, "--config", d.config, "--qos", d.qos, "--clock", d.clock,
        "--domain", str(d.domain), "--vendor", d.vendor, "--vendors", vendors,
        "--logs", run_dir, "--launch", os.path.join(run_dir, "launch.tsv"),
        "--status-file", os.path.join(run_dir, "status.json"), "--json"]
    if d.profile:
        argv += ["--profile", d.profile]
    device = d.components["force_sensor"].device
    if device is not None:
        argv += ["--device", device]
    joint_device = d.components["joint_io"].device
    if joint_device is not None:
        argv += ["--joint-device", joint_device]
    if d.security:
        argv += ["--security", security_keys(d, run_dir)]
    return argv + _dds_options(d, d.launcher) + list(extra)


@dataclasses.dataclass(frozen=True)
class RunPlan:
    """What `imp_deploy up` runs for a deployment in a run folder: the deployment as run (its
    `qos` the run folder's merged file when it has a qos_override), that file's contents (None
    without override), imp_run's and imp_bridge's command lines and the launch plan."""
    deployment: Deployment
    qos: Optional[dict]
    imp_run: List[str]
    imp_bridge: Optional[List[str]]
    launch: str

    def resolved(self):
        """resolved.yaml: the deployment with every default filled in and both command lines."""
        return dict(self.deployment.plan(), imp_run=self.imp_run, imp_bridge=self.imp_bridge)


def run_plan(d, qos, imp_run, run_dir, extra):
    """The RunPlan of `d` in `run_dir` (`qos`: the merged QoS contents or None; `imp_run`: its
    binary, imp_bridge beside it; `extra`: further imp_run options)."""
    if qos is not None:
        d = dataclasses.replace(d, qos=os.path.join(run_dir, "qos.yaml"))
    bridge = os.path.join(os.path.dirname(imp_run), "imp_bridge")
    return RunPlan(deployment=d, qos=qos, imp_run=imp_run_argv(d, imp_run, run_dir, extra),
                   imp_bridge=bridge_argv(d, bridge, extra), launch=launch_plan(d))
