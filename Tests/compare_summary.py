#!/usr/bin/python3
"""Compares a run's summary.json with a stored reference: every number in the reference within
|out - ref| <= atol + rtol |ref|, every string, boolean and null equal. Run-dependent keys
(timings, output folder, thread count) are skipped."""
import argparse
import json
import math
import sys

SKIPPED = {"wall_seconds", "particle_steps_per_second", "threads", "parameters.out", "parameters.threads",
           "parameters.quiet", "parameters.restart"}


def flatten(value, prefix=""):
    if isinstance(value, dict):
        out = {}
        for key, item in value.items():
            out.update(flatten(item, f"{prefix}.{key}" if prefix else key))
        return out
    return {prefix: value}


def is_number(x):
    return isinstance(x, (int, float)) and not isinstance(x, bool)


def close(got, expected, rtol, atol):
    """Numbers within tolerance, lists element by element, anything else equal."""
    if is_number(got) and is_number(expected):
        return math.isclose(got, expected, rel_tol=rtol, abs_tol=atol)
    if isinstance(got, list) and isinstance(expected, list):
        return len(got) == len(expected) and all(close(g, e, rtol, atol) for g, e in zip(got, expected))
    return got == expected


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("reference")
    parser.add_argument("output")
    parser.add_argument("--rtol", type=float, default=1e-3)
    parser.add_argument("--atol", type=float, default=1e-15)
    args = parser.parse_args()
    with open(args.reference) as f:
        ref = flatten(json.load(f))
    with open(args.output) as f:
        out = flatten(json.load(f))
    failures = []
    for key, expected in ref.items():
        if key in SKIPPED:
            continue
        if key not in out:
            failures.append(f"{key}: missing (reference {expected})")
            continue
        got = out[key]
        if not close(got, expected, args.rtol, args.atol):
            failures.append(f"{key}: {got!r} differs from reference {expected!r} "
                            f"(rtol {args.rtol}, atol {args.atol})")
    for line in failures:
        print("MISMATCH", line)
    print(f"compared {len(ref)} values: {len(failures)} mismatches")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
