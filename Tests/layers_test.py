#!/usr/bin/env python3
"""The include layers: the source tree passes scripts/check_layers.py, and the check does fail on
an upward include and on a sideways one (planted in a scratch copy of two folders)."""
import os
import subprocess
import sys
import tempfile

source, script = sys.argv[1], os.path.join(sys.argv[1], "scripts", "check_layers.py")


def check(tree):
    return subprocess.run([sys.executable, script, tree], capture_output=True, text=True)


def main():
    ok = check(source)
    if ok.returncode != 0:
        print(ok.stdout)
        return 1
    with tempfile.TemporaryDirectory() as tree:
        for folder, text in [("Base", '#include "Kernel/Simulation.h"\n'), ("Walls", '#include "Species/ContactLaw.h"\n'),
                             ("Kernel", '#include "Base/Vec3.h"\n#include "IO/Hdf5Writer.h"\n')]:
            os.makedirs(os.path.join(tree, folder))
            with open(os.path.join(tree, folder, "Planted.h"), "w") as f:
                f.write(text)
        bad = check(tree)
        lines = [l for l in bad.stdout.splitlines() if l.startswith(("Base/", "Walls/", "Kernel/"))]
        expected = ["Base/Planted.h:1: Base (layer 0) includes Kernel (layer 3)",
                    "Walls/Planted.h:1: Walls (layer 1) includes Species (layer 1)"]
        if bad.returncode != 1 or len(lines) != 2 or not all(l.startswith(e) for l, e in zip(sorted(lines), expected)):
            print("the check did not refuse the planted includes as expected:\n" + bad.stdout)
            return 1
    print("layers: source tree clean; planted upward and sideways includes refused")
    return 0


if __name__ == "__main__":
    sys.exit(main())
