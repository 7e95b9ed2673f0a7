"""Blender NURBS splines as exact cubic Bezier chains (no bpy needed).

A non-rational B-spline of degree p <= 3 is a polynomial of degree <= 3 on every knot span,
so each span is exactly one cubic Bezier segment. We evaluate the span's polynomial with
de Boor's algorithm at four parameters and solve for the Bezier control points (the Bernstein
matrix at u = 0, 1/3, 2/3, 1 is invertible). Rational curves (weights != 1) and degrees above
3 are not cubics and raise ValueError rather than being approximated silently.

Knot vectors follow Blender's ``calcknots`` (source/blender/blenkernel/intern/curve.cc): unit
steps, with ``use_endpoint_u`` repeating the end knots ``order`` times, ``use_bezier_u``
repeating inner knots ``order - 1`` times, and cyclic curves wrapping ``order - 1`` points.
"""

import numpy as np

# Weights farther than this from 1 make the curve rational (not a polynomial).
RATIONAL_WEIGHT_TOLERANCE = 1e-9

_SAMPLE_U = np.array([0.0, 1.0 / 3.0, 2.0 / 3.0, 1.0])
# Rows: Bernstein basis of degree 3 at the sample parameters; its inverse maps samples to controls.
_BERNSTEIN = np.stack(
    [(1 - _SAMPLE_U) ** 3, 3 * _SAMPLE_U * (1 - _SAMPLE_U) ** 2, 3 * _SAMPLE_U**2 * (1 - _SAMPLE_U), _SAMPLE_U**3],
    axis=1,
)
_SAMPLES_TO_CONTROLS = np.linalg.inv(_BERNSTEIN)


def blender_knots(point_count, order, *, endpoint=False, bezier=False, cyclic=False):
    """The knot vector Blender builds for a NURBS spline (length point_count + order, plus
    order - 1 when cyclic)."""
    repeat_inner = order - 1 if bezier else 1
    head = (order - (1 if cyclic else 0)) if endpoint else (min(2, repeat_inner) if bezier else 1)
    tail = 2 * order - 1 if cyclic else (order if endpoint else 0)
    count = point_count + order + (order - 1 if cyclic else 0)
    knots = np.zeros(count)
    remaining, current = head, 0.0
    offset = 1 if (endpoint and cyclic) else 0
    if offset:
        knots[0] = current
        current += 1.0
    for i in range(offset, count - tail):
        knots[i] = current
        remaining -= 1
        if remaining == 0:
            current += 1.0
            remaining = repeat_inner
    for i in range(tail):
        knots[count - tail + i] = current + (knots[i] - knots[0])
    return knots


def validate(point_count, order, *, endpoint=False, bezier=False, cyclic=False):
    """Blender's own validity rule for a NURBS spline (BKE_nurb_valid_message): a spline Blender
    refuses to evaluate is refused here too, with Blender's reason."""
    if point_count <= 1:
        raise ValueError(f"a NURBS spline needs at least two points, got {point_count}")
    if point_count < order:
        raise ValueError(f"a NURBS spline of order {order} needs at least {order} points, got {point_count}")
    if bezier:
        needed = 0
        if cyclic:
            remainder = point_count % (order - 1)
            needed = order - 1 - remainder if remainder else 0
        elif not endpoint and point_count <= order:
            needed = order + 1 - point_count
        if needed:
            raise ValueError(
                f"this NURBS spline (order {order}, Bezier knots, {point_count} points) needs {needed} "
                f"more point(s); Blender does not draw it either"
            )


def _de_boor(knots, controls, degree, span, u):
    """Points of the B-spline at parameters u (all in knot span ``span``), shape (len(u), D)."""
    d = np.repeat(controls[span - degree : span + 1][None, :, :], len(u), axis=0)
    for r in range(1, degree + 1):
        for j in range(degree, r - 1, -1):
            i = span - degree + j
            denominator = knots[i + degree - r + 1] - knots[i]
            alpha = ((u - knots[i]) / denominator)[:, None]
            d[:, j] = (1 - alpha) * d[:, j - 1] + alpha * d[:, j]
    return d[:, degree]


def bezier_chain(points, weights, order, *, endpoint=False, bezier=False, cyclic=False):
    """Exact Bezier control points (S, 4, D) and span knots (S + 1,) of a Blender NURBS spline.

    ``points``: (N, D) control points, ``weights``: (N,). Raises ValueError for rational
    weights, order outside 2..4, or too few points for the order.
    """
    points = np.asarray(points, dtype=np.float64)
    weights = np.asarray(weights, dtype=np.float64)
    n = len(points)
    validate(n, order, endpoint=endpoint, bezier=bezier, cyclic=cyclic)
    if not 2 <= order <= 4:
        raise ValueError(f"NURBS order {order} is not a cubic (orders 2 to 4 are exact); lower the spline's order")
    if np.any(np.abs(weights - 1.0) > RATIONAL_WEIGHT_TOLERANCE):
        bad = int(np.argmax(np.abs(weights - 1.0) > RATIONAL_WEIGHT_TOLERANCE))
        raise ValueError(
            f"rational NURBS are not supported: point {bad} has weight {weights[bad]:g} (weights must be 1)"
        )
    degree = order - 1
    controls = np.vstack([points, points[:degree]]) if cyclic else points
    knots = blender_knots(n, order, endpoint=endpoint, bezier=bezier, cyclic=cyclic)
    first, last = degree, len(controls)  # the curve lives on [knots[p], knots[n_controls]]
    spans = [i for i in range(first, last) if knots[i + 1] > knots[i]]
    if not spans:  # validate() rules this out; kept as an invariant, not a user-facing check
        raise ValueError(f"NURBS spline with {n} points of order {order} has no knot span to evaluate")
    segments = []
    for span in spans:
        a, b = knots[span], knots[span + 1]
        samples = _de_boor(knots, controls, degree, span, a + (b - a) * _SAMPLE_U)
        segments.append(_SAMPLES_TO_CONTROLS @ samples)
    boundaries = np.array([knots[s] for s in spans] + [knots[spans[-1] + 1]])
    return np.array(segments), boundaries
