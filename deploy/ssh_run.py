#!/usr/bin/env python3
"""Runs one component on a host reached over ssh, so that stopping it here stops it there cleanly,
and a silently dead link stops it there too.

  ssh_run.py [SSH_OPTIONS...] USER@HOST -- COMMAND [ARGS...]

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
"""

import shlex
import signal
import subprocess
import sys
import threading

HEARTBEAT_S = 0.5  # a line through the ssh channel this often
SILENCE_S = 3      # the remote side stops the command after this long without one

# Remote side: COMMAND in the background; a watcher reading the heartbeat lines from stdin (fd 3)
# that (re)starts a timer at each line — the timer sends SIGTERM to the command after SILENCE_S
# — and sends SIGTERM at EOF; the command's own exit status. A timer ended early ends its sleep;
# at the command's end the watcher (SIGKILL: dash defers a trapped signal during `read`) and
# its current timer (its pid in a temporary file) are ended: nothing is left. POSIX sh (dash
# has no `read -t`).
REMOTE = (r'exec 3<&0 </dev/null; "$@" & pid=$!; f=$(mktemp); '
          r'( t=; arm() { [ -n "$t" ] && kill "$t" 2>/dev/null; '
          r'( s=; trap '"'"'kill "$s" 2>/dev/null; exit 0'"'"' TERM; sleep ' + str(SILENCE_S) +
          r' & s=$!; wait "$s" && kill -TERM "$pid" ) & t=$!; echo "$t" >"$f"; }; '
          r'arm; while read -r _ <&3; do arm; done; kill -TERM "$pid" ) >/dev/null 2>&1 & '
          r'watcher=$!; wait "$pid"; rc=$?; kill -KILL "$watcher" 2>/dev/null; '
          r'kill $(cat "$f") 2>/dev/null; rm -f "$f"; exit "$rc"')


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
    remote = " ".join(shlex.quote(w) for w in ["sh", "-c", REMOTE, "sh", *command])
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
