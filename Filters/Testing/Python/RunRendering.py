# SPDX-License-Identifier: GPL-3.0-or-later
"""Runs a rendering command (pvpython or paraview under the suite's Xvfb) and
retries it when it died before rendering because it could not open the display.

usage: python3 RunRendering.py [--attempts N] -- COMMAND ARGUMENTS...

ParaView 5.11 on Debian has no offscreen or EGL rendering: every render window
is an X window. On a loaded machine about one start in ten aborts at once with
"vtkXOpenGLRenderWindow: bad X server connection" although the X server is up
(the next start works). That is not what the tests test, so such a run is
repeated (up to N times, default 5), after a pause that grows by a second
per attempt: the failures come in bursts (a clean clone's CI on 2026-12-22
saw three starts in 0.15 s fail, which the three immediate attempts of
before could not outlast). Any other failure is reported as it is. The
command's output is passed through.
"""
import subprocess
import sys
import time

MARKER = "bad X server connection"


def main():
    arguments = sys.argv[1:]
    attempts = 5
    if arguments[:1] == ["--attempts"]:
        attempts = int(arguments[1])
        arguments = arguments[2:]
    if arguments[:1] == ["--"]:
        arguments = arguments[1:]
    if not arguments:
        sys.exit(__doc__)
    for attempt in range(1, attempts + 1):
        run = subprocess.run(arguments, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                             text=True, errors="replace")
        sys.stdout.write(run.stdout)
        sys.stdout.flush()
        if run.returncode == 0 or MARKER not in run.stdout or attempt == attempts:
            return run.returncode
        print(f"RunRendering: the X display could not be opened (attempt {attempt} of "
              f"{attempts}); running again in {attempt} s", flush=True)
        time.sleep(attempt)
    return 1


if __name__ == "__main__":
    sys.exit(main())
