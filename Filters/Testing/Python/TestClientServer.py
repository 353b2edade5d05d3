# SPDX-License-Identifier: GPL-3.0-or-later
"""The OMTParam filters through pvserver: start a server on a free localhost
port, run ClientServerScript.py in pvpython against it, always stop the server.

usage: python3 TestClientServer.py PVSERVER PVPYTHON PLUGIN.so MESH.vtp [--mpiexec MPIEXEC]

With --mpiexec the server is `MPIEXEC -n 2 PVSERVER`: the reader hands rank 0 the
whole mesh and rank 1 nothing, and the filters solve through their gather.

Exit code: the client's (0 when every check passed); 1 when the server could
not be started or the client did not finish in time. The server never outlives
the test: it runs in its own process group, which is ended on every way out of
this script (including SIGTERM from ctest), and it runs under `timeout`, so
even a SIGKILLed driver leaves no server behind for more than SERVER_SECONDS.
"""
import os
import shutil
import signal
import socket
import subprocess
import sys
import threading
import time

SERVER_START_SECONDS = 30
CLIENT_SECONDS = 120
SERVER_SECONDS = SERVER_START_SECONDS + CLIENT_SECONDS + 20


def free_port():
    """A localhost TCP port nobody listens on right now."""
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as probe:
        probe.bind(("localhost", 0))
        return probe.getsockname()[1]


def stop(process):
    """Ends the process group of `process`: SIGTERM, then SIGKILL."""
    if process.poll() is not None:
        return
    for sig, grace in ((signal.SIGTERM, 5), (signal.SIGKILL, 5)):
        try:
            os.killpg(process.pid, sig)
        except ProcessLookupError:
            return
        try:
            process.wait(timeout=grace)
            return
        except subprocess.TimeoutExpired:
            continue


def start_server(pvserver, port, mpiexec=None):
    """pvserver on `port`, or None when it did not say it accepts connections."""
    command = [pvserver, "--force-offscreen-rendering", f"--server-port={port}"]
    if mpiexec:
        command = [mpiexec, "--allow-run-as-root", "--oversubscribe", "-n", "2"] + command
    limit = shutil.which("timeout")
    if limit:
        command = [limit, "--kill-after=5", str(SERVER_SECONDS)] + command
    server = subprocess.Popen(
        command,
        stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, start_new_session=True)
    ready = threading.Event()
    lines = []

    def read():
        for line in server.stdout:
            lines.append(line)
            if "Accepting connection" in line:
                ready.set()
        ready.set()  # the server exited

    threading.Thread(target=read, daemon=True).start()
    ready.wait(SERVER_START_SECONDS)
    if server.poll() is not None or not any("Accepting connection" in l for l in lines):
        print("pvserver did not start:", "".join(lines), flush=True)
        stop(server)
        return None, lines
    return server, lines


def main():
    pvserver, pvpython, plugin, mesh = sys.argv[1:5]
    mpiexec = sys.argv[sys.argv.index("--mpiexec") + 1] if "--mpiexec" in sys.argv else None
    # ctest ends a test that runs too long with SIGTERM: stop the server then too.
    signal.signal(signal.SIGTERM, lambda *_: sys.exit("FAIL: terminated"))
    script = os.path.join(os.path.dirname(os.path.abspath(__file__)), "ClientServerScript.py")
    server = None
    try:
        for _ in range(3):  # another process may take the port between probe and bind
            port = free_port()
            server, server_lines = start_server(pvserver, port, mpiexec)
            if server:
                break
        if not server:
            return 1
        print(f"pvserver listening on localhost:{port}", flush=True)
        try:
            client = subprocess.run(
                [pvpython, "--force-offscreen-rendering", script, str(port), plugin, mesh,
                 "2" if mpiexec else "1"],
                timeout=CLIENT_SECONDS, start_new_session=True)
        except subprocess.TimeoutExpired:
            print(f"FAIL: the client did not finish in {CLIENT_SECONDS} s", flush=True)
            return 1
        # The server ends by itself when its only client disconnects.
        deadline = time.time() + 10
        while server.poll() is None and time.time() < deadline:
            time.sleep(0.2)
        print("server output:\n" + "".join(server_lines), flush=True)
        if client.returncode == 0 and server.poll() is None:
            print("FAIL: pvserver still runs after the client disconnected", flush=True)
            return 1
        return client.returncode
    finally:
        if server:
            stop(server)


if __name__ == "__main__":
    sys.exit(main())
