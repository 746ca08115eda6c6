"""Verification of a pole plan against Satz 1 and Satz 2 (seed 002)."""
from __future__ import annotations

import itertools
import math
from dataclasses import dataclass

from .geometry import Line, is_finite_point
from .plan import PolePlan

__all__ = ["PlanCheck", "check_plan"]

# ---------------------------------------------------------------------------
@dataclass
class PlanCheck:
    """Result of :func:`check_plan`: the largest violation and every item.

    Violations are distances divided by the plan's ``scale`` (the diameter of
    its relative poles), or dimensionless residuals; ``details`` maps a short
    description to its violation; ``skipped`` lists items not checkable (special
    points).
    """
    max_violation: float
    worst: str
    details: dict
    skipped: list

    def ok(self, tol=1e-9):
        """``max_violation <= tol``.

        >>> PlanCheck(1e-12, "x", {"x": 1e-12}, []).ok()
        True
        """
        return self.max_violation <= tol

    def __str__(self):
        return (f"pole plan check: max violation {self.max_violation:.3g} at {self.worst} "
                f"({len(self.details)} items, {len(self.skipped)} skipped)")


def _on(curve, z, L):
    return curve.distance(z) / L


def check_plan(plan):
    """Verify Satz 1 and Satz 2 on a :class:`PolePlan`; returns a :class:`PlanCheck`.

    Satz 1 (per triple): Q passes through its three relative poles; (4.7)
    vanishes there (residual relative to the size of its terms); A and C are
    imaginary; the target point lies on Q and (3.7) gives the same point for
    all three observers.  Satz 2 (per quadruple): the four-pole lies on its
    four three-pole circles (5.4 with every observer agrees), and the four
    target points and the four-pole lie on the target line.

    >>> plan = PolePlan.from_states([1j, 1, 2j, 1 + 1j], [1j, 0, 1, -1])
    >>> report = check_plan(plan)
    >>> report.ok(1e-9), len(report.details) > 0
    (True, True)
    """
    if not isinstance(plan, PolePlan):
        raise ValueError(f"check_plan: expected a PolePlan, got {plan!r}")
    L = plan.scale
    det, skipped = {}, []

    def put(name, value):
        det[name] = float(value)

    for key, Q in plan.three_pole_circles.items():
        i, j, k = key
        A, B, C = plan.circle_coefficients(*key)
        for pair in ((i, j), (i, k), (j, k)):
            z = plan.relative_pole(*pair)
            put(f"Q{key} through p{pair}", _on(Q, z, L))
            terms = abs(A) * abs(z) ** 2 + 2 * abs(B) * abs(z) + abs(C)
            res = A * z * z.conjugate() + B.conjugate() * z - B * z.conjugate() + C
            put(f"(4.7) of Q{key} at p{pair}", abs(res) / terms if terms else 0.0)
        cs = [plan.spiral_constants[x] for x in key]
        ws = [plan._w[x] for x in key]
        nA = max(abs(x - y) for x, y in itertools.combinations(cs, 2)) ** 2
        nC = max(abs(x - y) for x, y in itertools.combinations(ws, 2)) ** 2
        put(f"A of Q{key} imaginary", abs(A.real) / nA if nA else 0.0)
        put(f"C of Q{key} imaginary", abs(C.real) / nC if nC else 0.0)
        s = plan.target_points[key]
        if is_finite_point(s):
            put(f"s{key} on Q{key}", _on(Q, s, L))
            for o in key:
                others = [x for x in key if x != o]
                try:
                    s2 = plan.target_point_from(o, *others)
                except ValueError:
                    skipped.append(f"s{key} from observer {o}: not finite")
                    continue
                put(f"s{key} same from observer {o}", abs(s2 - s) / max(L, abs(s)))
        else:
            skipped.append(f"s{key}: {s.kind} ({s.reason})")
    for key, v in plan.four_poles.items():
        line = plan.target_lines[key]
        if is_finite_point(v):
            for tr in itertools.combinations(key, 3):
                put(f"v{key} on Q{tr}", _on(plan.three_pole_circles[tr], v, max(L, abs(v))))
            put(f"v{key} on its target line", _on(line, v, max(L, abs(v))))
        else:
            all_lines = all(isinstance(plan.three_pole_circles[tr], Line)
                            for tr in itertools.combinations(key, 3))
            if v.kind == "infinite":
                put(f"v{key} at infinity: all four circles are lines", 0.0 if all_lines else math.inf)
            else:
                skipped.append(f"v{key}: {v.kind} ({v.reason})")
        for tr, s in line.target_points.items():
            if line.at_infinity:
                put(f"s{tr} on target line {key} (at infinity)",
                    0.0 if not is_finite_point(s) else math.inf)
            elif is_finite_point(s):
                put(f"s{tr} on target line {key}", _on(line, s, max(L, abs(s))))
            elif s.kind == "infinite" and s.direction is not None:
                put(f"s{tr} (at infinity) parallel to target line {key}",
                    abs((s.direction * line.direction.conjugate()).imag))
            elif s.kind == "undetermined" and s.direction is not None:
                # any point of the line Q is a target point: Q must be the target line
                put(f"s{tr} (undetermined on Q{tr}) Q{tr} parallel to target line {key}",
                    abs((s.direction * line.direction.conjugate()).imag))
            else:
                skipped.append(f"s{tr} on target line {key}: {s.kind}")
    if det:
        worst = max(det, key=det.get)
        mv = det[worst]
    else:
        worst, mv = "nothing to check", 0.0
    return PlanCheck(mv, worst, det, skipped)

