#!/usr/bin/python3
"""A full disk: a blade run into a small tmpfs (several sizes, so that the disk fills during a
snapshot, an XDMF rewrite, a checkpoint copy or the restart file) must exit 1 with a message
naming the cause (never a crash), and the last checkpoint's run.h5, where there is one, must open.
Needs root to mount the tmpfs; exits 77 (skipped) where it cannot mount.

usage: disk_full_test.py BLADE_DRIVER SCRATCH_DIR"""
import os
import shutil
import subprocess
import sys

import h5py

driver, scratch = sys.argv[1:3]
TINY = ["--width", "0.2e-3", "--length", "1.6e-3", "--powder-volume", "0.016e-9", "--heap-x-min", "0.2e-3",
        "--heap-x-max", "0.6e-3", "--layer-x-min", "0.6e-3", "--layer-x-max", "1.5e-3", "--tool-speed", "0.1",
        "--snapshot-interval", "0.0005", "--restart-interval", "0.01", "--time-max", "0.03"]
disk = os.path.join(scratch, "disk")
shutil.rmtree(scratch, ignore_errors=True)
os.makedirs(disk)
if os.geteuid() != 0 or subprocess.run(["mount", "-t", "tmpfs", "-o", "size=64k", "tmpfs", disk],
                                       capture_output=True).returncode != 0:
    print("skipped: cannot mount a tmpfs here (needs root)")
    sys.exit(77)
subprocess.run(["umount", disk], check=True)
failures = []
try:
    for size in ("300k", "700k", "900k", "1500k", "2500k", "4m"):
        subprocess.run(["mount", "-t", "tmpfs", "-o", f"size={size}", "tmpfs", disk], check=True)
        try:
            out = os.path.join(disk, "run")
            proc = subprocess.run([driver, "--quiet", "--out", out] + TINY, capture_output=True, text=True)
            message = proc.stderr.strip()
            if proc.returncode != 1 or "run failed" not in message:
                failures.append(f"{size}: exit {proc.returncode}, expected 1 with a message: {message[-300:]}")
            checkpoint = os.path.join(out, "run.h5")
            if os.path.exists(checkpoint):
                with h5py.File(checkpoint, "r") as f:
                    snapshots = len(f["snapshots"])
            else:
                snapshots = 0
            print(f"{size}: exit {proc.returncode}, checkpoint with {snapshots} snapshots; {message[-120:]}")
        finally:
            subprocess.run(["umount", disk], check=True)
finally:
    subprocess.run(["umount", disk], capture_output=True)
for f in failures:
    print("FAILED", f)
sys.exit(1 if failures else 0)
