"""What `imp_deploy up` creates, one function per resource: the state record, the emulated hosts,
the link relay, the discovery server, imp_bridge and imp_run. Each registers its own cleanup on
the caller's contextlib.ExitStack as soon as it exists, so that leaving the stack — the run's
end, a failure at any step, an interrupt — undoes exactly what was made, in reverse order.

IMP_DEPLOY_FAIL_AFTER=STEP (hosts, relay, server, bridge, imp_run; ready: once every process
is ready) makes `up` fail right after that step; the deploy tests use it to check that a
failure anywhere leaves nothing behind.
"""

import ctypes
import json
import os
import select
import signal
import subprocess
import sys
import time

import commands

HERE = os.path.dirname(os.path.abspath(__file__))
HOSTS_SH = os.path.join(HERE, "hosts.sh")
STEPS = ("hosts", "relay", "server", "bridge", "imp_run", "ready")


class StartError(Exception):
    """A deployment that failed while coming up or running (not a bad file): exit status 1."""


def failing_after(step):
    """True if IMP_DEPLOY_FAIL_AFTER names `step` (one of STEPS)."""
    return os.environ.get("IMP_DEPLOY_FAIL_AFTER") == step


def fail_point(step):
    """Raises StartError if IMP_DEPLOY_FAIL_AFTER names `step`."""
    if failing_after(step):
        raise StartError(f"failure injected after step '{step}' (IMP_DEPLOY_FAIL_AFTER)")


def read_json(path):
    try:
        with open(path, encoding="utf-8") as f:
            return json.load(f)
    except (OSError, ValueError):
        return None


def alive(pid):
    try:
        with open(f"/proc/{pid}/stat", encoding="ascii") as f:
            return f.read().split(") ")[-1][0] != "Z"
    except (OSError, IndexError):
        return False


def die_with_supervisor():
    """A Popen preexec_fn: the child gets SIGTERM when the supervisor dies, even by SIGKILL
    (PR_SET_PDEATHSIG), and stops as on the stop sequence's SIGTERM; imp_run then stops its own
    children in order. A supervisor already gone before this ran: the child ends at once."""
    supervisor = os.getppid()
    ctypes.CDLL(None, use_errno=True).prctl(1, signal.SIGTERM)  # 1: PR_SET_PDEATHSIG
    if os.getppid() != supervisor:
        os._exit(1)


def hosts_sh(*args):
    return subprocess.run([HOSTS_SH, *args], check=False).returncode


def stop_group(proc):
    """SIGTERM to a process group started here (the server runs under a Python wrapper)."""
    if proc.poll() is None:
        os.killpg(proc.pid, signal.SIGTERM)
        try:
            proc.wait(10)
        except subprocess.TimeoutExpired:
            os.killpg(proc.pid, signal.SIGKILL)
            proc.wait()


class State:
    """The record of a running deployment ($IMP_DEPLOY_STATE/NAME.json) that `status` and `down`
    read: supervisor pid, run folder, emulated hosts and the server's and bridge's groups."""

    def __init__(self, path, values):
        self.path = path
        self.values = dict(values)

    def update(self, **values):
        self.values.update(values)
        with open(self.path, "w", encoding="utf-8") as f:
            json.dump(self.values, f)


def record_state(stack, path, values):
    """Writes the state record; removed when the stack unwinds."""
    os.makedirs(os.path.dirname(path), exist_ok=True)
    state = State(path, values)
    state.update()
    stack.callback(os.unlink, path)
    return state


def create_hosts(stack, d):
    """Creates the deployment's emulated hosts (none: nothing). Their removal is registered
    first, as `hosts.sh create` may fail half-way (`destroy` is idempotent)."""
    hosts = d.netns_hosts()
    if hosts:
        stack.callback(hosts_sh, "destroy", *sorted(hosts))
        if hosts_sh("create", *[f"{n}={a}" for n, a in hosts.items()]) != 0:
            raise StartError("cannot create the emulated hosts")
        print("imp_deploy: emulated hosts " + ", ".join(f"{n} ({a})" for n, a in hosts.items()),
              file=sys.stderr)
    fail_point("hosts")


def _log(stack, run_dir, name):
    return stack.enter_context(open(os.path.join(run_dir, name), "w", encoding="utf-8"))


def start_relay(stack, d, run_dir):
    """Starts the link relay (link:); returns once it says "ready". Every packet between the
    hosts crosses it. Stopping it copies its final line (packets, delays) to stderr."""
    argv = commands.relay_argv(d, os.path.join(HERE, "link_relay.py"))
    if argv is not None:
        log = _log(stack, run_dir, "link_relay.log")
        relay = subprocess.Popen(argv, stdout=subprocess.PIPE, stderr=log,
                                 preexec_fn=die_with_supervisor)

        def stop():
            relay.terminate()
            relay.wait()
            relay.stdout.close()
            with open(log.name, encoding="utf-8") as f:
                sys.stderr.write(f.read())
        stack.callback(stop)
        if relay.stdout.readline().strip() != b"ready":
            raise StartError(f"the link relay did not start; see {log.name}")
    fail_point("relay")


def start_server(stack, d, run_dir, state):
    """Starts the discovery server (discovery: server); returns once its UDP port is bound."""
    s = d.discovery_server
    if s is not None:
        xml = os.path.join(run_dir, "discovery_server.xml")
        with open(xml, "w", encoding="utf-8") as f:
            f.write(commands.server_xml(d))
        log = _log(stack, run_dir, "discovery_server.log")
        server = subprocess.Popen(commands.server_argv(d, xml), stdout=log,
                                  stderr=subprocess.STDOUT, start_new_session=True,
                                  preexec_fn=die_with_supervisor)
        stack.callback(stop_group, server)
        state.update(server_pgid=server.pid)  # `down` stops it too if this supervisor was killed
        if not _wait_bound(commands.server_probe(d), server):
            raise StartError(f"the discovery server did not start; see {log.name}")
        print(f"imp_deploy: discovery server on {s.address}:{s.port} (host {s.host})",
              file=sys.stderr)
    fail_point("server")


def _wait_bound(probe, server):
    deadline = time.monotonic() + 20
    while time.monotonic() < deadline and server.poll() is None:
        if subprocess.run(probe, capture_output=True, text=True, check=False).stdout.strip():
            return True
        time.sleep(0.05)  # polls the condition "the server's UDP port is bound"
    return False


def start_bridge(stack, d, argv, run_dir, state):
    """Starts imp_bridge (argv: commands.bridge_argv, None: nothing) for Cyclone components
    with the discovery server; returns it once its writers and readers exist on both sides (it
    prints "ready"), or None."""
    bridge = None
    if argv is not None:
        log = _log(stack, run_dir, "imp_bridge.log")
        bridge = subprocess.Popen(argv, stdout=subprocess.PIPE, stderr=log,
                                  start_new_session=True, preexec_fn=die_with_supervisor)
        stack.callback(bridge.stdout.close)
        stack.callback(stop_group, bridge)
        state.update(bridge_pgid=bridge.pid)
        ready, _, _ = select.select([bridge.stdout], [], [], 30)
        if not (ready and bridge.stdout.readline().strip() == b"ready"):
            ended = bridge.poll()
            with open(log.name, encoding="utf-8") as f:
                tail = f.read()[-2000:]
            raise StartError("imp_bridge did not start (" + (
                f"exit {ended}" if ended is not None else "no 'ready' within 30 s") +
                f"); {log.name}:\n{tail}")
        sources = ", ".join(d.discovery_server.bridge_sources)
        print(f"imp_deploy: imp_bridge up for {sources} (Cyclone, unicast) on host "
              f"{d.discovery_server.host}", file=sys.stderr)
    fail_point("bridge")
    return bridge


def stop_run(proc, run_dir, signum=signal.SIGTERM):
    """Stops a run: SIGTERM to every component imp_run reports alive (each exits 0 on it), then
    `signum` to imp_run, which stops what it started."""
    s = read_json(os.path.join(run_dir, "status.json")) or {"processes": {}}
    for p in s["processes"].values():
        if p.get("alive") and alive(p["pid"]):
            os.kill(p["pid"], signal.SIGTERM)
    if proc.poll() is None:
        proc.send_signal(signum)


def _end_imp_run(proc, run_dir):
    """Cleanup of imp_run: if it still runs, stop it in order (its remaining output goes to
    stdout), SIGKILL after 60 s."""
    if proc.poll() is None:
        stop_run(proc, run_dir)
        try:
            out, _ = proc.communicate(timeout=60)
            sys.stdout.write(out.decode(errors="replace"))
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.communicate()
    proc.stdout.close()


def wait_ready(run_dir, proc, timeout):
    """Waits until imp_run's status file shows a phase past "starting" (every process ready);
    False if `proc` ended first or `timeout` [s] passed."""
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        s = read_json(os.path.join(run_dir, "status.json"))
        if s and s["phase"] != "starting":
            return True
        if proc.poll() is not None:
            return False
        time.sleep(0.05)  # status.json is rewritten twice a second; poll it
    return False


def start_imp_run(stack, argv, run_dir):
    """Starts imp_run (its output piped to the caller); stopped in order when the stack unwinds
    while it still runs."""
    proc = subprocess.Popen(argv, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                            preexec_fn=die_with_supervisor)
    stack.callback(_end_imp_run, proc, run_dir)
    fail_point("imp_run")
    if failing_after("ready"):
        wait_ready(run_dir, proc, 90)
        fail_point("ready")
    return proc
