#!/usr/bin/python3
"""By hand (about 35 minutes on 2 cores: too long for the suite): the Hausner ratio of the deep cup
(Drivers/Calibration/hausner_cup.ini) near 1.0-1.1 at Bo 0 and higher with cohesion. ApparentDensity
runs Bo 0 and Bo 15 (seed 1, one thread each, both at once) into OUT_DIR/bo0 and OUT_DIR/bo15;
the ratio of each is that of the mean level over the last 5 taps (Drivers/Calibration/hausner_levels.py).
Checks: Bo 0 within 0.98-1.10; Bo 15 above Bo 0 by at least 0.05 and by more than 3 times the larger
tap-to-tap scatter; no powder lost from the cup. With --reuse, finished run folders are not run again.

usage: hausner_cohesion_check.py [--reuse] DRIVER CONFIG OUT_DIR"""
import argparse
import os
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "Drivers", "Calibration"))
import hausner_levels  # noqa: E402


def finished(folder):
    try:
        hausner_levels.load(folder)  # refuses a folder without a finished run
        return True
    except ValueError:
        return False


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--reuse", action="store_true", help="keep finished run folders")
    parser.add_argument("driver")
    parser.add_argument("config")
    parser.add_argument("out_dir")
    args = parser.parse_args()
    folders = {bo: os.path.join(args.out_dir, f"bo{bo}") for bo in (0, 15)}
    runs = []
    for bo, folder in folders.items():
        if args.reuse and finished(folder):
            continue
        runs.append(subprocess.Popen([args.driver, "--config", args.config, "--bond-number", str(bo), "--seed", "1",
                                      "--threads", "1", "--out", folder, "--overwrite", "--quiet"]))
    for r in runs:
        if r.wait() != 0:
            sys.exit(f"hausner_cohesion_check: {r.args[0]} exited with {r.returncode}")
    rows = {bo: hausner_levels.row(folder, 5) for bo, folder in folders.items()}
    for bo, r in rows.items():
        print(f"Bo {bo}: Hausner ratio {r['hausner_mean']:.3f} (mean level, last 5 taps; last tap {r['hausner']:.3f}), "
              f"scatter {r['scatter']:.3f}, apparent phi {r['apparent']:.3f}, tapped phi {r['tapped']:.3f}, "
              f"mass kept {r['kept']:.3f}")
    low, high = rows[0]["hausner_mean"], rows[15]["hausner_mean"]
    scatter = max(rows[0]["scatter"], rows[15]["scatter"])
    failures = []
    if not 0.98 <= low <= 1.10:
        failures.append(f"Bo 0 gives {low:.3f}, outside 0.98-1.10")
    if high - low < max(0.05, 3 * scatter):
        failures.append(f"Bo 15 exceeds Bo 0 by {high - low:.3f}, less than max(0.05, 3 x scatter {scatter:.3f})")
    for bo, r in rows.items():
        if r["kept"] < 0.999:
            failures.append(f"Bo {bo} lost {1 - r['kept']:.1%} of the struck mass")
    if failures:
        sys.exit("hausner_cohesion_check: FAILED: " + "; ".join(failures))
    print(f"hausner_cohesion_check: passed: Bo 0 {low:.3f}, Bo 15 {high:.3f} (+{high - low:.3f})")


if __name__ == "__main__":
    main()
