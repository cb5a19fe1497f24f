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
    setting DISPLAY. A server that does not answer, or whose display another server holds (two
    starting at the same moment can be given the same number: the display's lock file names
    the one that got it), is replaced, XVFB_ATTEMPTS times in all."""
    for _ in range(XVFB_ATTEMPTS):
        server = _launch(screen)
        deadline = time.time() + XVFB_READY_S
        while time.time() < deadline and server.poll() is None:
            if (_holds_display(server) and
                    subprocess.run(["xdotool", "getdisplaygeometry"], capture_output=True).returncode == 0):
                return server
            time.sleep(XVFB_POLL_S)
        server.terminate()
        server.wait()
    raise RuntimeError("Xvfb started but did not answer on DISPLAY=" + os.environ.get("DISPLAY", ""))


def _holds_display(server):
    """This server listens on DISPLAY's socket (its lock file is not to be trusted here: two
    servers have been seen on one display number)."""
    path = "/tmp/.X11-unix/X" + os.environ["DISPLAY"].lstrip(":")
    try:
        with open("/proc/net/unix", encoding="ascii") as f:
            # Num RefCount Protocol Flags Type St Inode Path; "@path" is the abstract twin
            inodes = {fields[6] for fields in (line.split() for line in f)
                      if len(fields) >= 8 and fields[7].lstrip("@") == path}
        ours = {os.readlink(f"/proc/{server.pid}/fd/{fd}") for fd in os.listdir(f"/proc/{server.pid}/fd")}
    except OSError:
        return False
    return any(f"socket:[{inode}]" in ours for inode in inodes)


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
