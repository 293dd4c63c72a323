"""A bracketing root finder for a noisy function: f(x) = (seed mean of a result at x) - target.

It keeps an interval [a, b] whose ends give f of opposite signs and only ever shrinks it, so a
noisy evaluation can misplace the next point but never lose the root the two ends enclose (a secant
or Newton step can jump out of the range on one noisy slope). Next point: Illinois (regula falsi,
halving the weight of an end kept twice in a row, so one end cannot stay put for ever) or the
midpoint (bisection). The function is not called here: `evaluate` takes a list of x (both ends at
once first, so they can run in parallel) and returns a Point for each.
"""
import math

CONVERGED = "converged"          # |f| <= tolerance at a point
RESOLUTION = "resolution"        # the bracket is narrower than the resolution
UNREACHABLE = "unreachable"      # f has the same sign at both ends of the range
MAX_ITERATIONS = "max-iterations"
SIGNIFICANT = 3.0  # standard errors: a difference of means larger than this is not noise


class Point:
    """One evaluated x: f = mean - target and the standard error of the mean (0 without noise)."""

    def __init__(self, x, f, stderr, data=None):
        self.x, self.f, self.stderr, self.data = x, f, stderr, data


class Outcome:
    """status (one of the four above), best (the point to report), lower and upper (the final
    bracket's ends; when unreachable the range's ends), points (every point, in order) and
    brackets (the (lower, upper) ends after each point, nested: each holds the next)."""

    def __init__(self, status, best, points, brackets):
        self.status, self.best, self.points, self.brackets = status, best, points, brackets
        self.lower, self.upper = brackets[-1]

    def slope_bracket(self):
        """The bracket the slope is taken over: the narrowest whose ends differ by more than three
        standard errors of their difference (without noise: the final bracket), so that noise in a
        narrow bracket does not make the slope; else the range."""
        for lower, upper in reversed(self.brackets):
            if upper.x > lower.x and abs(upper.f - lower.f) > SIGNIFICANT * math.hypot(lower.stderr, upper.stderr):
                return lower, upper
        return self.brackets[0]

    def slope(self):
        """df/dx: the secant over slope_bracket(); None when it is 0."""
        lower, upper = self.slope_bracket()
        return (upper.f - lower.f) / (upper.x - lower.x) if upper.f != lower.f else None

    def uncertainty(self, tolerance):
        """(total, from the seeds, from the stopping rule) of best.x, None where the slope is unknown.
        Seeds: the mean's standard error over |slope|. Stopping rule: how far from the root the
        accepted point may be: within tolerance/|slope| (and the bracket) when converged, anywhere
        in the bracket otherwise. Combined in quadrature."""
        slope = self.slope()
        width = self.upper.x - self.lower.x
        if slope is None:
            return None, None, width if self.status == RESOLUTION else None
        seeds = self.best.stderr / abs(slope)
        stop = min(tolerance / abs(slope), width) if self.status == CONVERGED else width
        return math.hypot(seeds, stop), seeds, stop


def next_point(a, b, weight_a, weight_b, method):
    if method == "bisection" or weight_a == weight_b:
        return 0.5 * (a.x + b.x)
    return a.x - weight_a * (b.x - a.x) / (weight_b - weight_a)


def search(lo, hi, evaluate, tolerance, resolution, max_iterations, method="illinois", snap=float,
           on_point=None):
    """Finds x in [lo, hi] with |f(x)| <= tolerance. snap(x) rounds a new point to the value that
    is really run (its text form); on_point(point, lower, upper) is called after each evaluation
    with the bracket it leaves (before the bracket exists: both range ends)."""
    a, b = evaluate([lo, hi])
    points, brackets = [a, b], [(a, b), (a, b)]
    for p in points:
        if on_point:
            on_point(p, a, b)
    within = [p for p in points if abs(p.f) <= tolerance]
    if within:
        return Outcome(CONVERGED, min(within, key=lambda p: abs(p.f)), points, brackets)
    if (a.f > 0) == (b.f > 0):
        return Outcome(UNREACHABLE, min(points, key=lambda p: abs(p.f)), points, brackets)
    weight_a, weight_b, kept = a.f, b.f, None
    for _ in range(max_iterations):
        if b.x - a.x <= resolution:
            break
        x = snap(next_point(a, b, weight_a, weight_b, method))
        if not a.x < x < b.x:  # Illinois at an end, or rounding: the midpoint
            x = snap(0.5 * (a.x + b.x))
            if not a.x < x < b.x:
                break  # the value's precision cannot split the bracket further
        p = evaluate([x])[0]
        points.append(p)
        if (p.f > 0) == (a.f > 0) and p.f != 0:  # replaces a: b is kept
            a, weight_a = p, p.f
            weight_b = weight_b / 2 if kept == "b" else weight_b
            kept = "b"
        else:
            b, weight_b = p, p.f
            weight_a = weight_a / 2 if kept == "a" else weight_a
            kept = "a"
        brackets.append((a, b))
        if on_point:
            on_point(p, a, b)
        if abs(p.f) <= tolerance:
            return Outcome(CONVERGED, p, points, brackets)
    best = min((a, b), key=lambda p: abs(p.f))
    status = RESOLUTION if b.x - a.x <= resolution or len(points) - 2 < max_iterations else MAX_ITERATIONS
    return Outcome(status, best, points, brackets)
