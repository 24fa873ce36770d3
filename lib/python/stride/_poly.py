"""Evaluating a PiecewisePolynomial payload field (formats/README.md, PolynomialSegment):
value_d(t) = sum_j coefficients[d * (degree + 1) + j] * (t - start)^(degree - j), Eq. 4.3."""
import numpy as np


def evaluate(trajectory, t):
    """The trajectory's value (one entry per dimension) at simulation time t, from the segment
    that covers t (the first or last segment outside them all); None without segments."""
    segments = trajectory["segments"]
    if not segments:
        return None
    degree, dims = trajectory["degree"], trajectory["dimensions"]
    segment = segments[-1]
    for s in segments:
        if t < s["start"] + s["duration"]:
            segment = s
            break
    local = min(max(t - segment["start"], 0.0), segment["duration"])
    powers = local ** np.arange(degree, -1, -1, dtype=np.float64)
    coefficients = np.asarray(segment["coefficients"], np.float64).reshape(dims, degree + 1)
    return coefficients @ powers
