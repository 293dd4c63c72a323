"""Finds the driver process that writes into a case folder (for tests that kill one mid-run)."""
import os
import time


def command_lines():
    """(pid, argv as bytes) of every process that can still be read."""
    for pid in filter(str.isdigit, os.listdir("/proc")):
        try:
            with open(f"/proc/{pid}/cmdline", "rb") as f:
                yield pid, f.read().split(b"\0")
        except OSError:
            continue


def find_driver(folder, timeout):
    """The pid of the process whose command line names `folder` (not a Study worker), or None
    when none appears within `timeout` seconds."""
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        for pid, argv in command_lines():
            if b"--run-case" not in argv and folder.encode() in argv:
                return int(pid)
        time.sleep(0.05)
    return None
