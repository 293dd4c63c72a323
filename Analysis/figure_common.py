#!/usr/bin/python3
"""What the figure scripts share: the paper's constants, the errors, reading numbers and
parameters, saving a figure."""

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


CV_UNIFORM, CV_MAX = 0.2, 0.9  # the paper's cv_u and cv_m
D1, P1 = 20.0, 0.5             # fixed master-curve parameters (MF in %)
MM, UM = 1e3, 1e6
DPI = 120


class BadInput(Exception):
    pass


class Skip(Exception):
    """A figure this run cannot have; the message says why."""


def number(x):
    """A number of summary.json as a float: JSON null (NaN, an empty layer's cv), and anything that is
    not a number (a corrupt summary), as nan."""
    if isinstance(x, bool):
        return float("nan")
    try:
        return float("nan") if x is None else float(x)
    except (TypeError, ValueError, OverflowError):
        return float("nan")



def plain(value):
    """An HDF5 attribute as a plain Python value."""
    if isinstance(value, bytes):
        value = value.decode()
    return value.item() if isinstance(value, np.generic) else value



def parameter(p, key):
    """An option as a float (older run.h5 files hold them as text), None if missing or not a number."""
    try:
        return float(p[key])
    except (KeyError, IndexError, TypeError, ValueError, OverflowError):
        return None



def save(fig, path):
    fig.savefig(path, dpi=DPI, bbox_inches="tight", pad_inches=0.06)
    plt.close(fig)
    print(f"wrote {path}")


# --- layout: axes of a given physical aspect ratio, the colour bar beside or below them -----------
