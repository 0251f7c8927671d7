#!/usr/bin/env python3
"""Link conditions between emulated hosts: delay, jitter and loss, at the one point every packet
between two hosts crosses (this kernel has no netem).

Runs inside the router namespace of routed emulated hosts (deploy/hosts.sh, addresses 10.77.N.2):
opens a TUN device, sends everything that arrives from a host's link (`iif r-NAME`) into it
(policy routing table 77), and writes each packet back after `delay ± jitter` (uniform), or
drops it with probability `loss`. Packets written back enter with `iif imp0` and are routed by
the main table to the destination host. Prints "ready" once the routes are in place; stops on
SIGTERM/SIGINT (the device and its routes disappear with the process). Counts go to stderr.

  link_relay.py [--delay-ms D] [--jitter-ms J] [--loss P] [--seed S]
"""

import argparse
import fcntl
import heapq
import os
import random
import select
import signal
import struct
import subprocess
import sys
import time

TUNSETIFF = 0x400454CA
IFF_TUN, IFF_NO_PI = 0x0001, 0x1000
DEVICE, TABLE = "imp0", "77"


def ip(*args):
    subprocess.run(["ip", *args], check=True)


def open_tun():
    fd = os.open("/dev/net/tun", os.O_RDWR | os.O_NONBLOCK)
    fcntl.ioctl(fd, TUNSETIFF, struct.pack("16sH", DEVICE.encode(), IFF_TUN | IFF_NO_PI))
    ip("link", "set", DEVICE, "up")
    ip("route", "replace", "default", "dev", DEVICE, "table", TABLE)
    links = subprocess.run(["ip", "-o", "link", "show"], check=True, capture_output=True,
                           text=True).stdout
    for line in links.splitlines():
        name = line.split(": ")[1].split("@")[0]
        if name.startswith("r-"):
            subprocess.run(["ip", "rule", "del", "iif", name, "lookup", TABLE],
                           check=False, stderr=subprocess.DEVNULL)
            ip("rule", "add", "iif", name, "lookup", TABLE)
    for conf in ("all", "default", DEVICE):  # packets from tun carry the hosts' own sources
        with open(f"/proc/sys/net/ipv4/conf/{conf}/rp_filter", "w", encoding="ascii") as f:
            f.write("0")
    return fd


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--delay-ms", type=float, default=0.0)
    parser.add_argument("--jitter-ms", type=float, default=0.0)
    parser.add_argument("--loss", type=float, default=0.0)
    parser.add_argument("--seed", type=int, default=1)
    a = parser.parse_args()
    if a.delay_ms < 0 or a.jitter_ms < 0 or a.jitter_ms > a.delay_ms or not 0 <= a.loss <= 1:
        sys.exit("link_relay: need 0 <= jitter <= delay and 0 <= loss <= 1")
    rng = random.Random(a.seed)
    try:  # above the components' SCHED_FIFO 50 in wall mode, or they starve the link
        os.sched_setscheduler(0, os.SCHED_FIFO, os.sched_param(60))
    except PermissionError:
        print("link_relay: no SCHED_FIFO (not root?): delays may stretch", file=sys.stderr)
    fd = open_tun()
    stop = []
    for s in (signal.SIGTERM, signal.SIGINT):
        signal.signal(s, lambda *_: stop.append(1))
    print("ready", flush=True)
    queue, seq = [], 0  # (due time, sequence, arrival time, packet)
    passed = dropped = 0
    held = held_max = 0.0  # measured time from read to write-back [s]
    while not stop:
        timeout = max(0.0, queue[0][0] - time.monotonic()) if queue else 0.5
        try:
            readable, _, _ = select.select([fd], [], [], timeout)
        except InterruptedError:
            continue
        now = time.monotonic()
        if readable:
            for _ in range(64):  # bounded, so due packets go out under a steady stream
                try:
                    packet = os.read(fd, 65536)
                except BlockingIOError:
                    break
                if rng.random() < a.loss:
                    dropped += 1
                    continue
                delay = a.delay_ms + rng.uniform(-a.jitter_ms, a.jitter_ms)
                heapq.heappush(queue, (now + delay / 1e3, seq, now, packet))
                seq += 1
        while queue and queue[0][0] <= time.monotonic():
            _, _, arrived, packet = heapq.heappop(queue)
            os.write(fd, packet)
            hold = time.monotonic() - arrived
            held, held_max, passed = held + hold, max(held_max, hold), passed + 1
    mean = 1e3 * held / passed if passed else 0.0
    print(f"link_relay: {passed} packets passed, {dropped} dropped, delay mean {mean:.3f} ms "
          f"max {1e3 * held_max:.3f} ms", file=sys.stderr)


if __name__ == "__main__":
    main()
