#!/usr/bin/env python3
"""Runs one component on a host reached over ssh, so that stopping it here stops it there cleanly.

  ssh_run.py [SSH_OPTIONS...] USER@HOST -- COMMAND [ARGS...]

imp_run stops a process with SIGTERM and judges it by its exit status. A plain `ssh` would die
of that signal (and the remote process of SIGHUP). This wrapper instead runs COMMAND on the
remote host under a small shell that sends it SIGTERM when this side closes ssh's standard
input; on SIGTERM, SIGINT or SIGHUP here it closes that input and waits for the remote command
to end. Its exit status is the remote command's (255: ssh itself failed, e.g. no key).
Standard output and error of the remote command arrive here unchanged.
"""

import shlex
import signal
import subprocess
import sys

# Remote side: COMMAND in the background, a watcher that turns EOF on stdin (fd 3) into SIGTERM,
# and the command's own exit status. Builtin `read`, so killing the watcher leaves nothing.
REMOTE = ('exec 3<&0 </dev/null; "$@" & pid=$!; '
          '( while read -r _ <&3; do :; done; kill -TERM "$pid" 2>/dev/null ) >/dev/null 2>&1 & '
          'watcher=$!; wait "$pid"; rc=$?; kill "$watcher" 2>/dev/null; exit "$rc"')


def main(argv):
    if "--" not in argv or argv.index("--") == 0 or argv.index("--") == len(argv) - 1:
        sys.exit("ssh_run: usage: ssh_run.py [SSH_OPTIONS...] USER@HOST -- COMMAND [ARGS...]")
    split = argv.index("--")
    ssh_args, command = argv[:split], argv[split + 1:]
    remote = " ".join(shlex.quote(w) for w in ["sh", "-c", REMOTE, "sh", *command])
    procs = []

    def stop(_signum, _frame):
        for proc in procs:
            if proc is not None and proc.stdin and not proc.stdin.closed:
                proc.stdin.close()  # the remote watcher sees EOF and sends SIGTERM
        procs.append(None)  # a stop before ssh started: start it with its input closed

    for s in (signal.SIGTERM, signal.SIGINT, signal.SIGHUP):
        signal.signal(s, stop)
    proc = subprocess.Popen(["ssh", "-T", "-o", "BatchMode=yes", *ssh_args, remote],
                            stdin=subprocess.PIPE)
    if procs:
        proc.stdin.close()
    procs.insert(0, proc)
    return proc.wait()


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
