"""A virtual X server of one's own for window tests and the window benchmark: Xvfb picks a
free display itself (-displayfd), so that nothing races another test for a display number.
-noreset: a server resets when its last client leaves, and a window opened then fails."""
import os
import subprocess
import time

XVFB_ATTEMPTS = 3
XVFB_READY_S = 10
XVFB_POLL_S = 0.2


def start_xvfb(screen="1024x768x24"):
    """Starts Xvfb on a free display and waits until it answers; returns the process after
    setting DISPLAY. A server that does not answer (it lost its display number to another
    starting at the same moment) is replaced, XVFB_ATTEMPTS times in all."""
    for _ in range(XVFB_ATTEMPTS):
        server = _launch(screen)
        deadline = time.time() + XVFB_READY_S
        while time.time() < deadline and server.poll() is None:
            if subprocess.run(["xdotool", "getdisplaygeometry"], capture_output=True).returncode == 0:
                return server
            time.sleep(XVFB_POLL_S)
        server.terminate()
        server.wait()
    raise RuntimeError("Xvfb started but did not answer on DISPLAY=" + os.environ.get("DISPLAY", ""))


def stop_xvfb(server):
    server.terminate()
    server.wait()


def _launch(screen):
    read, write = os.pipe()
    server = subprocess.Popen(["Xvfb", "-displayfd", str(write), "-screen", "0", screen, "-nolisten", "tcp",
                               "-noreset"],
                              pass_fds=[write], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    os.close(write)
    with os.fdopen(read) as f:
        number = f.readline().strip()
    if not number:
        raise RuntimeError("Xvfb did not start")
    os.environ["DISPLAY"] = ":" + number
    return server
