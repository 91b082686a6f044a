"""Example user claims as a Python file: ``certify verify proofs/examples/user_claims.py``.

A Python claims file defines ``CLAIMS``, a list of dicts with the fields of ``proofs/SCHEMA.md``.
Python makes it easy to generate families of claims; here, the bound (17) for the quartic at a few
fixed weights, a false variant of (13), and a point where (13) is attained.
"""

H3 = ("Eq(h3, (3*w1*d1*t*(1-t)**2 + 3*w2*d2*t**2*(1-t))"
      "/((1-t)**3 + 3*w1*t*(1-t)**2 + 3*w2*t**2*(1-t) + t**3))")
CUBIC = ["t >= 0", "t <= 1", "w1 > 0", "w2 > 0", "d1 >= 0", "d2 >= 0", "Eq(m, Min(w1, w2))", H3]

CLAIMS = [
    {
        "id": "user.eq13_scaled",
        "where": "user example",
        "statement": "(13) with the weaker constant 4/(1 + 3m) instead of 3/(1 + 3m)",
        "formula": "h3 <= 4/(1 + 3*m)*Max(w1*d1, w2*d2)",
        "domain": CUBIC,
        "expected": "proved",
    },
    {
        "id": "user.eq13_too_strong",
        "where": "user example",
        "statement": "(13) with the constant lowered by 1 %: 2.97/(1 + 3m) (false)",
        "formula": "h3 <= 297/100/(1 + 3*m)*Max(w1*d1, w2*d2)",
        "domain": CUBIC,
        "expected": "refuted",
    },
    {
        "id": "user.eq13_attained",
        "where": "user example",
        "kind": "exists",
        "statement": "(13) is attained for w1 = w2 = 1, d1 = d2 = 1 at t = 1/2",
        "formula": "Eq(h3, 3/(1 + 3*m)*Max(w1*d1, w2*d2))",
        "domain": CUBIC,
        "witness": {"t": "1/2", "w1": "1", "w2": "1", "d1": "1", "d2": "1"},
        "expected": "proved",
    },
] + [
    {
        "id": f"user.eq17_w{w.replace('/', '_')}",
        "where": "user example",
        "statement": f"(17) for the quartic with all weights w1 = w2 = w3 = {w}",
        "formula": f"h4 <= 7/(1 + 7*{w})*Max(d1, d2, d3)*{w}",
        "domain": ["t >= 0", "t <= 1", "d1 >= 0", "d2 >= 0", "d3 >= 0",
                   f"Eq(h4, {w}*(4*d1*(1-t)**3*t + 6*d2*(1-t)**2*t**2 + 4*d3*(1-t)*t**3)"
                   f"/((1-t)**4 + {w}*(4*(1-t)**3*t + 6*(1-t)**2*t**2 + 4*(1-t)*t**3) + t**4))"],
        "expected": "proved",
    }
    for w in ("1/2", "1", "3")
]
