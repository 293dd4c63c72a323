#!/usr/bin/env python3
"""Checks that no #include runs from a lower layer of the project to a higher one.

Usage: check_layers.py [SOURCE_DIR]   exit 0 when clean, 1 with one line per offending include.

A folder may include itself and the folders of lower layers, never a folder of its own layer or
above (so there is no circle). The table is the one in docs/architecture.md.
"""
import os
import re
import sys

LAYERS = [
    ["Base"],                      # vector type, constants, particle store
    ["Species", "Walls", "IO"],    # contact laws; wall geometry; files
    ["Boundaries"],                # periodic box, deletion, insertion, size distribution
    ["Kernel"],                    # time loop, neighbour list, force loop, options
    ["Analysis"],                  # coarse graining; Analysis/Spreading: the layer's metrics
    ["Drivers", "Study"],          # experiments and tools
    ["Tests"],
]
LEVEL = {folder: level for level, folders in enumerate(LAYERS) for folder in folders}
INCLUDE = re.compile(r'^\s*#\s*include\s+"([A-Za-z]+)/[^"]+"')


def violations(source_dir):
    found = []
    for folder in LEVEL:
        for root, _, files in os.walk(os.path.join(source_dir, folder)):
            for name in sorted(files):
                if not name.endswith((".h", ".hpp", ".cpp", ".cc")):
                    continue
                path = os.path.join(root, name)
                with open(path, encoding="utf-8", errors="replace") as f:
                    for number, line in enumerate(f, 1):
                        m = INCLUDE.match(line)
                        if not m or m.group(1) not in LEVEL or m.group(1) == folder:
                            continue
                        if LEVEL[m.group(1)] >= LEVEL[folder]:
                            rel = os.path.relpath(path, source_dir)
                            found.append(f"{rel}:{number}: {folder} (layer {LEVEL[folder]}) includes "
                                         f"{m.group(1)} (layer {LEVEL[m.group(1)]}): {line.strip()}")
    return found


def main():
    source_dir = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "..")
    found = violations(source_dir)
    for line in found:
        print(line)
    if found:
        print(f"{len(found)} include(s) against the layers (docs/architecture.md)")
        return 1
    print("layers: no include runs upward or sideways")
    return 0


if __name__ == "__main__":
    sys.exit(main())
