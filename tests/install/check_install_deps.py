#!/usr/bin/python3
"""Proves scripts/install-deps on the distributions it knows, without changing this machine:
dpkg-query, apt-cache and apt-get are stand-ins (on PATH) that report a chosen state and record
what they were asked, and /etc/os-release is a file of each distribution's.

    check_install_deps.py --root ROOT

- Everything installed: silent, exit 0.
- A student without root, packages missing: names the distribution, prints the one
  'sudo apt-get install ...' line with exactly the missing packages, exit 1, installs nothing;
  only optional ones missing: the same line, exit 0 (the build leaves out what they give).
- Debian testing (no OSMesa in its Mesa): the package it lacks is named with what is lost, and
  is neither asked for nor installed; once the rest is there, it is not named again.
- Root: apt-get update, then apt-get install with exactly the missing packages.
- A distribution it does not know: says so, and tries Debian 12's names.
Exit 0 when every check passes.
"""
import argparse
import os
import shutil
import subprocess
import sys
import tempfile

OS_RELEASES = {
    "debian-12": 'PRETTY_NAME="Debian GNU/Linux 12 (bookworm)"\nID=debian\nVERSION_ID="12"\nVERSION_CODENAME=bookworm\n',
    "debian-13": 'PRETTY_NAME="Debian GNU/Linux 13 (trixie)"\nID=debian\nVERSION_ID="13"\nVERSION_CODENAME=trixie\n',
    "debian-testing": 'PRETTY_NAME="Debian GNU/Linux forky/sid"\nID=debian\nVERSION_CODENAME=forky\n',
    "ubuntu-24.04": 'PRETTY_NAME="Ubuntu 24.04.3 LTS"\nID=ubuntu\nVERSION_ID="24.04"\nVERSION_CODENAME=noble\n',
    "unknown": 'PRETTY_NAME="Arch Linux"\nID=arch\n',
}
# A student without root: an unnamed uid (when this test runs as root).
STUDENT_UID = 64124
# The stand-ins: $FAKE/installed lists the installed packages, $FAKE/absent those the
# distribution lacks; each call is appended to $FAKE/calls.
DPKG_QUERY = """#!/bin/sh
pkg="$3"
grep -qx "$pkg" "$FAKE/installed" && echo "install ok installed" && exit 0
exit 1
"""
APT_CACHE = """#!/bin/sh
echo "apt-cache $*" >>"$FAKE/calls"
grep -qx "$2" "$FAKE/absent" && { echo "$2:"; echo "  Candidate: (none)"; exit 0; }
echo "$2:"; echo "  Candidate: 1.0-1"
"""
APT_GET = """#!/bin/sh
echo "apt-get $*" >>"$FAKE/calls"
"""
failures = []


def fail(text):
    failures.append(text)
    print("FAIL " + text, flush=True)


def required_packages(root, mode=""):
    """What install-deps asks for, from its own --list on a machine with nothing installed."""
    fake = make_fake(tempfile.mkdtemp(prefix="install-deps-list-"), installed=[], absent=[])
    done = run(root, fake, "debian-12", [mode, "--list"] if mode else ["--list"])
    lines = dict(line.split(": ", 1) for line in done.stdout.splitlines() if ": " in line)
    return lines["required"].split(), lines["optional"].split()


def make_fake(folder, installed, absent):
    os.makedirs(folder, exist_ok=True)
    os.chmod(folder, 0o755)
    bin_dir = os.path.join(folder, "bin")
    os.makedirs(bin_dir, exist_ok=True)
    for name, text in (("dpkg-query", DPKG_QUERY), ("apt-cache", APT_CACHE), ("apt-get", APT_GET)):
        with open(os.path.join(bin_dir, name), "w") as f:
            f.write(text)
        os.chmod(os.path.join(bin_dir, name), 0o755)
    lists = os.path.join(folder, "lists")
    os.makedirs(lists, exist_ok=True)
    open(os.path.join(lists, "deb.example_dists_main_binary-amd64_Packages"), "w").close()
    for name, packages in (("installed", installed), ("absent", absent), ("calls", [])):
        with open(os.path.join(folder, name), "w") as f:
            f.write("".join(p + "\n" for p in packages))
        os.chmod(os.path.join(folder, name), 0o666)
    return folder


def run(root, fake, distro, args, as_root=False):
    release = os.path.join(fake, "os-release")
    with open(release, "w") as f:
        f.write(OS_RELEASES[distro])
    env = dict(os.environ, FAKE=fake, PATH=os.path.join(fake, "bin") + ":" + os.environ["PATH"],
               SANDBOX_OS_RELEASE=release, SANDBOX_APT_LISTS=os.path.join(fake, "lists"))
    prefix = []
    if os.geteuid() == 0 and not as_root:
        prefix = ["setpriv", f"--reuid={STUDENT_UID}", f"--regid={STUDENT_UID}", "--clear-groups"]
    # A copy of the script, where the student's uid can read it (the repository may be in a
    # folder of root's).
    script = os.path.join(fake, "install-deps")
    shutil.copy(os.path.join(root, "scripts", "install-deps"), script)
    command = [*prefix, "bash", script, *args]
    return subprocess.run(command, capture_output=True, text=True, timeout=60, env=env, check=False)


def calls(fake):
    with open(os.path.join(fake, "calls")) as f:
        return [line.split() for line in f.read().splitlines()]


def installs(fake):
    return [c for c in calls(fake) if c[:2] == ["apt-get", "install"]]


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--root", required=True)
    root = os.path.abspath(parser.parse_args().root)
    required, optional = required_packages(root)
    if not required or "cmake" not in required or "libosmesa6-dev" not in optional:
        fail(f"install-deps --list does not list the packages: {required} {optional}")
        return 1
    grader_required, _ = required_packages(root, "--grader")
    if not set(grader_required) < set(required) or "libimgui-dev" in grader_required:
        fail(f"install-deps --grader is not a smaller list without the window's panel: {grader_required}")
    everything = required + optional
    work = tempfile.mkdtemp(prefix="check-install-deps-")
    os.chmod(work, 0o755)

    def case(name, installed, absent=(), distro="debian-12", args=(), as_root=False):
        return make_fake(os.path.join(work, name), installed=list(installed), absent=list(absent)), distro, list(args), as_root

    # Everything there: nothing said, nothing done.
    fake, distro, args, as_root = case("all", everything)
    done = run(root, fake, distro, args)
    if done.returncode != 0 or done.stdout or done.stderr or installs(fake):
        fail(f"with everything installed: exit {done.returncode}, said {done.stdout + done.stderr!r}")

    # A student without root on Debian 13, two packages missing.
    missing = ["cmake", "libimgui-dev"]
    fake, distro, args, _ = case("student", [p for p in everything if p not in missing], distro="debian-13")
    done = run(root, fake, distro, args)
    sudo = [line for line in done.stderr.splitlines() if line.startswith("sudo apt-get install")]
    if done.returncode != 1:
        fail(f"a student without root, packages missing: exit {done.returncode}, not 1")
    if len(sudo) != 1 or sorted(sudo[0].split()[3:]) != sorted(missing):
        fail(f"a student without root is not told the one line to run for {missing}: {done.stderr!r}")
    if "Debian GNU/Linux 13 (trixie)" not in done.stderr:
        fail(f"install-deps does not name the distribution it found: {done.stderr!r}")
    if installs(fake):
        fail(f"install-deps without root ran apt-get: {calls(fake)}")

    # A student without root, only an optional package missing: told the line, not stopped.
    fake, distro, args, _ = case("student-optional", [p for p in everything if p != "libimgui-dev"], distro="debian-13")
    done = run(root, fake, distro, args)
    if done.returncode != 0 or "sudo apt-get install libimgui-dev" not in done.stderr.splitlines():
        fail(f"a student without root, only libimgui-dev missing: exit {done.returncode} (not 0), said {done.stderr!r}")

    # Debian testing: no OSMesa. Root installs the rest and names what is lost.
    missing = ["g++", "libosmesa6-dev", "bubblewrap"]
    fake, distro, args, _ = case("testing", [p for p in everything if p not in missing], absent=["libosmesa6-dev"],
                                 distro="debian-testing")
    done = run(root, fake, distro, args, as_root=True) if os.geteuid() == 0 else None
    if done is not None:
        asked = installs(fake)
        if done.returncode != 0 or len(asked) != 1 or sorted(asked[0][5:]) != ["bubblewrap", "g++"]:
            fail(f"root on Debian testing: exit {done.returncode}, installs {asked} (want g++ and bubblewrap)")
        order = [c[1] for c in calls(fake) if c[0] == "apt-get"]
        if order != ["update", "install"]:
            fail(f"root on Debian testing: no apt-get update before installing: {calls(fake)}")
        if "has no libosmesa6-dev" not in done.stderr or "osmesa headless back-end" not in done.stderr:
            fail(f"root on Debian testing does not name OSMesa as lacking and what is lost: {done.stderr!r}")
        # The rest is there now: OSMesa is not asked for, nor named, again.
        fake, distro, args, _ = case("testing-after", [p for p in everything if p != "libosmesa6-dev"],
                                     absent=["libosmesa6-dev"], distro="debian-testing")
        done = run(root, fake, distro, args, as_root=True)
        if done.returncode != 0 or done.stderr or installs(fake):
            fail(f"Debian testing with the rest installed: exit {done.returncode}, said {done.stderr!r}")
    # A student on Debian testing: OSMesa is named as lacking and not in the line to run.
    fake, distro, args, _ = case("testing-student", [p for p in everything if p not in missing],
                                 absent=["libosmesa6-dev"], distro="debian-testing")
    done = run(root, fake, distro, args)
    sudo = [line for line in done.stderr.splitlines() if line.startswith("sudo apt-get install")]
    if done.returncode != 1 or len(sudo) != 1 or sorted(sudo[0].split()[3:]) != ["bubblewrap", "g++"]:
        fail(f"a student on Debian testing: exit {done.returncode}, told {sudo} (want g++ and bubblewrap)")

    # Ubuntu 24.04 and an unknown distribution.
    fake, distro, args, _ = case("ubuntu", [p for p in everything if p != "xvfb"], distro="ubuntu-24.04")
    done = run(root, fake, distro, args)
    if done.returncode != 1 or "Ubuntu 24.04.3 LTS" not in done.stderr or "sudo apt-get install xvfb" not in done.stderr:
        fail(f"Ubuntu 24.04, xvfb missing: exit {done.returncode}, said {done.stderr!r}")
    fake, distro, args, _ = case("unknown", [p for p in everything if p != "xvfb"], distro="unknown")
    done = run(root, fake, distro, args)
    if done.returncode != 1 or "not one this project knows" not in done.stderr:
        fail(f"an unknown distribution is not named as such: {done.stderr!r}")

    # Bad arguments.
    fake, distro, args, _ = case("bad", everything, args=["--everything"])
    done = run(root, fake, distro, args)
    if done.returncode != 2 or "--everything" not in done.stderr:
        fail(f"install-deps --everything: exit {done.returncode}, said {done.stderr!r}")

    print(f"{len(failures)} failed" if failures else "install-deps checks passed")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
