#!/usr/bin/env python3
"""Runs one component on a host reached over ssh, so that stopping it here stops it there cleanly,
and a silently dead link stops it there too.

  ssh_run.py [--stop-rank N --stop-group NAME] [SSH_OPTIONS...] USER@HOST -- COMMAND [ARGS...]

imp_run stops a process with SIGTERM and judges it by its exit status. A plain `ssh` would die
of that signal (and the remote process of SIGHUP). This wrapper instead runs COMMAND on the
remote host under a small shell that sends it SIGTERM when this side closes ssh's standard
input; on SIGTERM, SIGINT or SIGHUP here it closes that input and waits for the remote command
to end. Its exit status is the remote command's (255: ssh itself failed, e.g. no key, or the link
died). Standard output and error of the remote command arrive here unchanged.

A link that dies without a FIN (packets dropped, a cable pulled) shows no EOF on either side.
Heartbeat: this side writes a line into ssh's standard input every HEARTBEAT_S; the remote shell
sends the command SIGTERM when none has arrived for SILENCE_S, and every process it started is
gone once the command has stopped. This side's ssh gives up after ServerAliveInterval 1 s x
ServerAliveCountMax 3 without an answer from the server (exit 255: imp_run then fails the run
and stops its own processes in the stop order).

Stop order across a dead link: several components on one remote host each have a wrapper, and
each misses the heartbeat at about the same time. With --stop-rank N (the component's place in
imp_run's stop order) and --stop-group NAME (the deployment), the remote shell registers its
command as RANK.PID in a folder of the group on that host while it runs; when the heartbeat is
missed it first waits until no command of a lower rank of the group is alive there (at most
ORDER_WAIT_S), then sends SIGTERM: the remote side stops in the stop order, within
SILENCE_S + ORDER_WAIT_S + the last one's own stop. The group is NAME-PPID (this wrapper's parent:
the imp_run of every component of the run). It says when it sent SIGTERM on a missed heartbeat
and when its command ended (wall-clock seconds) on stderr and, as that cannot cross a dead link,
in $TMPDIR/imp_ssh_run.GROUP.log on the remote host (left there; written only after a missed
heartbeat). A stop from this side (EOF) is not delayed: imp_run orders those itself.
"""

import os
import shlex
import signal
import subprocess
import sys
import threading

HEARTBEAT_S = 0.5  # a line through the ssh channel this often
SILENCE_S = 3      # the remote side stops the command after this long without one
ORDER_WAIT_S = 5   # then waits at most this long for the earlier ranks of its group to end

# Remote side (POSIX sh; dash has no `read -t`), positional: GROUP RANK COMMAND [ARGS...].
# COMMAND in the background; with a GROUP its marker RANK.PID in $TMPDIR/imp_ssh_run.GROUP. A
# watcher reads the heartbeat lines from stdin (fd 3) and (re)starts a timer at each line; the
# timer, after SILENCE_S, waits while a marker of a lower rank names a live process (polled at
# 10 Hz, at most ORDER_WAIT_S), says so (`say`: stderr, fd 4, and with a GROUP the host's
# $TMPDIR/imp_ssh_run.GROUP.log, since stderr cannot cross a dead link) and sends SIGTERM to the
# command. At EOF the watcher sends SIGTERM at once. A timer ended early ends its sleep; at the
# command's end (said in that log if it exists: only after a missed heartbeat; said before the
# marker goes, so that the end stamped is never after a later rank's SIGTERM) the watcher
# (SIGKILL: dash defers a trapped signal during `read`), its current timer (its pid in a
# temporary file) and the marker are removed: no process is left. Exit: the command's status.
REMOTE = (r'exec 3<&0 4>&2 </dev/null; g=$1; k=$2; shift 2; "$@" 4>&- & pid=$!; f=$(mktemp); '
          r'm=; d=; if [ -n "$g" ]; then d=${TMPDIR:-/tmp}/imp_ssh_run.$g; mkdir -p "$d"; '
          r'm=$d/$k.$pid; : >"$m"; fi; '
          r'say() { l="ssh_run: $* at $(date +%s.%N) (stop rank $k, pid $pid)"; echo "$l" >&4; '
          r'if [ -n "$m" ]; then case $1 in no*) : >>"$d.log" ;; esac; '
          r'[ -e "$d.log" ] && echo "$l" >>"$d.log"; fi; }; '
          r'earlier() { [ -n "$m" ] || return 1; for x in "$d"/*.*; do b=${x##*/}; '
          r'[ -e "$x" ] && [ "${b%%.*}" -lt "$k" ] && kill -0 "${b#*.}" 2>/dev/null && return 0; '
          r'done; return 1; }; '
          r'( t=; arm() { [ -n "$t" ] && kill "$t" 2>/dev/null; '
          r'( s=; trap '"'"'kill "$s" 2>/dev/null; exit 0'"'"' TERM; sleep ' + str(SILENCE_S) +
          r' & s=$!; wait "$s" || exit 0; n=0; '
          r'while earlier && [ "$n" -lt ' + str(ORDER_WAIT_S * 10) + r' ]; do sleep 0.1; '
          r'n=$((n+1)); done; say "no heartbeat for ' + str(SILENCE_S) +
          r' s: SIGTERM"; kill -TERM "$pid" ) & t=$!; echo "$t" >"$f"; }; '
          r'arm; while read -r _ <&3; do arm; done; kill -TERM "$pid" ) >/dev/null 2>&1 & '
          r'watcher=$!; wait "$pid"; rc=$?; say "the command ended (status $rc)"; '
          r'[ -n "$m" ] && rm -f "$m"; '
          r'kill -KILL "$watcher" 2>/dev/null; kill $(cat "$f") 2>/dev/null; rm -f "$f"; '
          r'[ -n "$m" ] && rmdir "$d" 2>/dev/null; exit "$rc"')


def heartbeat(proc, lock, stopped):
    """Writes a line into ssh's standard input every HEARTBEAT_S until it is closed."""
    while not stopped.wait(HEARTBEAT_S):
        with lock:
            if proc.stdin.closed:
                return
            try:
                proc.stdin.write(b"\n")
                proc.stdin.flush()
            except (BrokenPipeError, OSError):  # ssh has ended
                return


def main(argv):
    if "--" not in argv or argv.index("--") == 0 or argv.index("--") == len(argv) - 1:
        sys.exit("ssh_run: usage: ssh_run.py [SSH_OPTIONS...] USER@HOST -- COMMAND [ARGS...]")
    split = argv.index("--")
    ssh_args, command = argv[:split], argv[split + 1:]
    rank, group = "0", ""
    while ssh_args[:1] in (["--stop-rank"], ["--stop-group"]) and len(ssh_args) > 2:
        if ssh_args[0] == "--stop-rank":
            rank = ssh_args[1]
        else:
            group = ssh_args[1]
        ssh_args = ssh_args[2:]
    if not rank.isdigit() or not all(c.isalnum() or c in "_-" for c in group):
        sys.exit(f"ssh_run: --stop-rank {rank!r} --stop-group {group!r}: expected a number and "
                 "letters, digits, _ or -")
    if group:  # one group per imp_run (the parent of every component's ssh_run.py)
        group += f"-{os.getppid()}"
    remote = " ".join(shlex.quote(w) for w in ["sh", "-c", REMOTE, "sh", group, rank, *command])
    procs = []
    lock = threading.RLock()  # the signal handler may interrupt this thread holding it
    stopped = threading.Event()

    def close(proc):
        with lock:
            if not proc.stdin.closed:
                try:
                    proc.stdin.close()  # the remote watcher sees EOF and sends SIGTERM
                except (BrokenPipeError, OSError):
                    pass

    def stop(_signum, _frame):
        stopped.set()
        for proc in procs:
            if proc is not None:
                close(proc)
        procs.append(None)  # a stop before ssh started: start it with its input closed

    for s in (signal.SIGTERM, signal.SIGINT, signal.SIGHUP):
        signal.signal(s, stop)
    proc = subprocess.Popen(["ssh", "-T", "-o", "BatchMode=yes", "-o", "ServerAliveInterval=1",
                             "-o", "ServerAliveCountMax=3", *ssh_args, remote],
                            stdin=subprocess.PIPE)
    if procs:
        close(proc)
    procs.insert(0, proc)
    beat = threading.Thread(target=heartbeat, args=(proc, lock, stopped), daemon=True)
    beat.start()
    rc = proc.wait()
    stopped.set()
    return rc


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
