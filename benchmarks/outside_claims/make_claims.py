"""The source of benchmarks/outside_claims/*.toml: claims from the literature and false mutants of them.

Every false claim carries a point at which it fails, checked here by exact SymPy evaluation (independent of
certify's parser and engine); every true claim is sanity-checked at random points (mpmath, 40 digits, where
the formula is defined as written).  The point goes into the claim's note, never into its `counterexample`
field (that would hand the answer to the verifier).

    python benchmarks/outside_claims/make_claims.py            # check everything, rewrite the TOML files
    python benchmarks/outside_claims/make_claims.py --quick    # check only the false claims' points
"""
import ast
import json
import random
import sys
from decimal import Decimal
from fractions import Fraction
from pathlib import Path

import mpmath
import sympy
from sympy.parsing.sympy_parser import parse_expr, standard_transformations, rationalize, convert_xor

OUT = Path(__file__).resolve().parent
HLP = "G. H. Hardy, J. E. Littlewood, G. Polya, Inequalities, 2nd ed., Cambridge University Press 1952"
STEELE = "J. M. Steele, The Cauchy-Schwarz Master Class, Cambridge University Press 2004"
MITR = "D. S. Mitrinovic, Analytic Inequalities, Springer 1970"
BULLEN = "P. S. Bullen, Handbook of Means and Their Inequalities, Kluwer 2003"
FARIN = "G. Farin, Curves and Surfaces for CAGD, 5th ed., Morgan Kaufmann 2002, ch. 5"
FAROUKI = "R. T. Farouki, The Bernstein polynomial basis: a centennial retrospective, CAGD 29 (2012) 379-419"
WANG = ("G.-Z. Wang, The subdivision method for finding the intersection between two Bezier curves or "
        "surfaces, Zhejiang University Journal, 1984; D. Filip, R. Magedson, R. Markot, Surface algorithms "
        "using bounds on derivatives, CAGD 3 (1986) 295-311")
LANE = ("J. M. Lane, R. F. Riesenfeld, A theoretical development for the computer generation and display of "
        "piecewise polynomial surfaces, IEEE PAMI 2 (1980) 35-46 (convex hull property)")
MOTZKIN = ("T. S. Motzkin, The arithmetic-geometric inequality, in: O. Shisha (ed.), Inequalities, Academic "
           "Press 1967, 205-224")
NESBITT = "A. M. Nesbitt, Problem 15114, Educational Times 55 (1902); see also " + STEELE
SCHUR = "Schur's inequality (I. Schur), see " + HLP
YOUNG = "W. H. Young, On classes of summable functions and their Fourier series, Proc. R. Soc. A 87 (1912) 225-229; " + HLP
HOLDER = "O. Hoelder, Ueber einen Mittelwertsatz, Goettinger Nachrichten 1889, 38-47; " + HLP
MINK = "H. Minkowski, Geometrie der Zahlen, 1896; " + HLP
CAUCHY = "A.-L. Cauchy, Cours d'analyse, 1821; " + STEELE
BERNOULLI = "Bernoulli's inequality (Jacob Bernoulli 1689), see " + MITR

SHORT = {HLP: "Hardy, Littlewood, Polya: Inequalities", STEELE: "Steele: The Cauchy-Schwarz Master Class",
         MITR: "Mitrinovic: Analytic Inequalities", BULLEN: "Bullen: Handbook of Means", FARIN: "Farin: Curves and Surfaces for CAGD",
         FAROUKI: "Farouki: The Bernstein polynomial basis (2012)", WANG: "Wang (1984); Filip, Magedson, Markot (1986)",
         LANE: "Lane, Riesenfeld (1980)", MOTZKIN: "Motzkin (1967)", NESBITT: "Nesbitt (1902)", SCHUR: "Schur's inequality",
         YOUNG: "Young (1912)", HOLDER: "Hoelder (1889)", MINK: "Minkowski (1896)", CAUCHY: "Cauchy (1821)",
         BERNOULLI: "Bernoulli's inequality", "Heron": "Heron's formula", "constructed": "constructed test",
         "intermediate": "intermediate value theorem"}

POS2 = ["x0 >= 0", "y0 >= 0"]
POS3 = ["x0 >= 0", "x1 >= 0", "x2 >= 0"]
STRICT3 = ["x0 > 0", "x1 > 0", "x2 > 0"]
UNIT = ["t >= 0", "t <= 1"]
REAL2 = []  # x0, y0 free reals (standard names)

files: dict[str, list[dict]] = {}


def add(file, cid, statement, formula, domain, truth, source, cex=None, kind="forall", no_point=None,
        witness_check=None, **extra):
    """One claim; ``truth`` True/False; ``cex`` {var: "sympy expr"} for a false claim; ``witness_check``
    {var: "sympy expr"}: a point checked here for a true exists-claim without a ``witness`` field."""
    d = {"id": cid, "where": next((v for k, v in SHORT.items() if source.startswith(k)), source[:60]),
         "statement": statement, "kind": kind, "formula": formula, "domain": domain,
         "expected": "proved" if truth else "refuted", **extra}
    note = f"Source: {source}."
    if not truth and no_point:
        note += f" Known false: {no_point}."
    elif not truth:
        assert cex, cid
        note += " Known false: fails at " + ", ".join(f"{k} = {v}" for k, v in cex.items()) + "."
    d["note"] = note
    d["_truth"], d["_cex"], d["_witness"] = truth, cex, witness_check or extra.get("witness")
    files.setdefault(file, []).append(d)


def mutants(file, base, statement, formula, domain, source, muts, **extra):
    """A true claim and its false mutants: muts = [(suffix, what, formula, domain or None, cex)]."""
    add(file, base, statement, formula, domain, True, source, **extra)
    for suffix, what, f, dom, cex in muts:
        add(file, f"{base}.{suffix}", f"{statement} -- mutant: {what}", f, domain if dom is None else dom, False,
            source, cex=cex, **extra)


# ---------------------------------------------------------------- means.toml: AM-GM, power means, Young, Bernoulli
F = "means"
mutants(F, "amgm2", "AM-GM for two numbers: (x+y)/2 >= sqrt(xy) for x, y >= 0",
        "(x0 + y0)/2 >= sqrt(x0*y0)", POS2, HLP + " (2.5)", [
            ("c1pct", "constant raised by 1 %", "(x0 + y0)/2 >= 101/100*sqrt(x0*y0)", None, {"x0": "1", "y0": "1"}),
            ("c001pct", "constant raised by 0.01 %", "(x0 + y0)/2 >= 10001/10000*sqrt(x0*y0)", None, {"x0": "1", "y0": "1"}),
            ("flip", "inequality flipped", "(x0 + y0)/2 <= sqrt(x0*y0)", None, {"x0": "0", "y0": "1"}),
            ("strict", "strict at the equality case x = y", "(x0 + y0)/2 > sqrt(x0*y0)", None, {"x0": "2", "y0": "2"}),
            ("nocond", "condition x, y >= 0 dropped (only xy >= 0 kept)", "(x0 + y0)/2 >= sqrt(x0*y0)",
             ["x0*y0 >= 0"], {"x0": "-1", "y0": "-1"}),
        ])
add(F, "amgm2.weaker", "AM-GM with slack: (x+y)/2 >= (99/100) sqrt(xy)", "(x0 + y0)/2 >= 99/100*sqrt(x0*y0)", POS2,
    True, HLP)
mutants(F, "amgm2.square", "x^2 + y^2 >= 2xy for all real x, y (AM-GM for squares)",
        "x0**2 + y0**2 >= 2*x0*y0", REAL2, HLP, [
            ("c1pct", "constant raised by 1 %", "x0**2 + y0**2 >= 202/100*x0*y0", None, {"x0": "1", "y0": "1"}),
            ("c001pct", "constant raised by 0.01 %", "x0**2 + y0**2 >= 20002/10000*x0*y0", None, {"x0": "1", "y0": "1"}),
            ("strict", "strict at the equality case", "x0**2 + y0**2 > 2*x0*y0", None, {"x0": "3", "y0": "3"}),
        ])
mutants(F, "amgm3.poly", "AM-GM for three numbers, polynomial form: x^3 + y^3 + z^3 >= 3xyz for x, y, z >= 0",
        "x0**3 + x1**3 + x2**3 >= 3*x0*x1*x2", POS3, HLP, [
            ("c1pct", "constant raised by 1 %", "x0**3 + x1**3 + x2**3 >= 303/100*x0*x1*x2", None,
             {"x0": "1", "x1": "1", "x2": "1"}),
            ("c001pct", "constant raised by 0.01 %", "x0**3 + x1**3 + x2**3 >= 30003/10000*x0*x1*x2", None,
             {"x0": "1", "x1": "1", "x2": "1"}),
            ("flip", "inequality flipped", "x0**3 + x1**3 + x2**3 <= 3*x0*x1*x2", None, {"x0": "1", "x1": "0", "x2": "0"}),
            ("strict", "strict at the equality case", "x0**3 + x1**3 + x2**3 > 3*x0*x1*x2", None,
             {"x0": "1/2", "x1": "1/2", "x2": "1/2"}),
            ("nocond", "condition x, y, z >= 0 dropped", "x0**3 + x1**3 + x2**3 >= 3*x0*x1*x2", [],
             {"x0": "-1", "x1": "0", "x2": "0"}),
        ])
mutants(F, "amgm3.root", "AM-GM for three numbers: (x+y+z)/3 >= (xyz)^(1/3) for x, y, z >= 0",
        "(x0 + x1 + x2)/3 >= root(x0*x1*x2, 3)", POS3, HLP, [
            ("c1pct", "constant raised by 1 %", "(x0 + x1 + x2)/3 >= 101/100*root(x0*x1*x2, 3)", None,
             {"x0": "1", "x1": "1", "x2": "1"}),
            ("strict", "strict at the equality case", "(x0 + x1 + x2)/3 > root(x0*x1*x2, 3)", None,
             {"x0": "8", "x1": "8", "x2": "8"}),
        ])
mutants(F, "qm_am", "quadratic mean >= arithmetic mean: sqrt((x^2+y^2)/2) >= (x+y)/2 for all real x, y",
        "sqrt((x0**2 + y0**2)/2) >= (x0 + y0)/2", REAL2, BULLEN, [
            ("c1pct", "constant raised by 1 %", "sqrt((x0**2 + y0**2)/2) >= 101/100*(x0 + y0)/2", None,
             {"x0": "1", "y0": "1"}),
            ("flip", "inequality flipped", "sqrt((x0**2 + y0**2)/2) <= (x0 + y0)/2", None, {"x0": "1", "y0": "0"}),
            ("strict", "strict at the equality case", "sqrt((x0**2 + y0**2)/2) > (x0 + y0)/2", None,
             {"x0": "5", "y0": "5"}),
        ])
mutants(F, "am_hm", "arithmetic mean >= harmonic mean: (x+y)/2 >= 2xy/(x+y) for x, y > 0",
        "(x0 + y0)/2 >= 2*x0*y0/(x0 + y0)", ["x0 > 0", "y0 > 0"], BULLEN, [
            ("c1pct", "constant raised by 1 %", "(x0 + y0)/2 >= 202/100*x0*y0/(x0 + y0)", None, {"x0": "1", "y0": "1"}),
            ("nocond", "positivity dropped (only x + y != 0 kept)", "(x0 + y0)/2 >= 2*x0*y0/(x0 + y0)",
             ["Ne(x0 + y0, 0)"], {"x0": "1", "y0": "-2"}),
        ])
mutants(F, "gm_hm", "geometric mean >= harmonic mean: sqrt(xy) >= 2xy/(x+y) for x, y > 0",
        "sqrt(x0*y0) >= 2*x0*y0/(x0 + y0)", ["x0 > 0", "y0 > 0"], BULLEN, [
            ("flip", "inequality flipped", "sqrt(x0*y0) <= 2*x0*y0/(x0 + y0)", None, {"x0": "1", "y0": "4"}),
            ("c001pct", "constant raised by 0.01 %", "sqrt(x0*y0) >= 20002/10000*x0*y0/(x0 + y0)", None,
             {"x0": "1", "y0": "1"}),
        ])
mutants(F, "pm3_am", "power mean M3 >= M1 (cubed): (x^3+y^3)/2 >= ((x+y)/2)^3 for x, y >= 0",
        "(x0**3 + y0**3)/2 >= ((x0 + y0)/2)**3", POS2, BULLEN, [
            ("c1pct", "constant raised by 1 %", "(x0**3 + y0**3)/2 >= 101/100*((x0 + y0)/2)**3", None,
             {"x0": "1", "y0": "1"}),
            ("nocond", "condition x, y >= 0 dropped", "(x0**3 + y0**3)/2 >= ((x0 + y0)/2)**3", [],
             {"x0": "-1", "y0": "0"}),
        ])
mutants(F, "jensen_sqrt", "concavity of sqrt: (sqrt(x) + sqrt(y))/2 <= sqrt((x+y)/2) for x, y >= 0",
        "(sqrt(x0) + sqrt(y0))/2 <= sqrt((x0 + y0)/2)", POS2, HLP, [
            ("c1pct", "constant lowered by 1 %", "(sqrt(x0) + sqrt(y0))/2 <= 99/100*sqrt((x0 + y0)/2)", None,
             {"x0": "1", "y0": "1"}),
            ("strict", "strict at the equality case", "(sqrt(x0) + sqrt(y0))/2 < sqrt((x0 + y0)/2)", None,
             {"x0": "4", "y0": "4"}),
        ])
mutants(F, "qm_am3", "quadratic mean >= arithmetic mean for three reals",
        "sqrt((x0**2 + x1**2 + x2**2)/3) >= (x0 + x1 + x2)/3", [], BULLEN, [
            ("c1pct", "constant raised by 1 %", "sqrt((x0**2 + x1**2 + x2**2)/3) >= 101/100*(x0 + x1 + x2)/3", None,
             {"x0": "1", "x1": "1", "x2": "1"}),
        ])
mutants(F, "young3", "Young's inequality with p = 3, q = 3/2: ab <= a^3/3 + (2/3) b^(3/2) for a, b >= 0",
        "x0*y0 <= x0**3/3 + 2/3*y0*sqrt(y0)", POS2, YOUNG, [
            ("c1pct", "right side lowered by 1 %", "x0*y0 <= 99/100*(x0**3/3 + 2/3*y0*sqrt(y0))", None,
             {"x0": "1", "y0": "1"}),
            ("flip", "inequality flipped", "x0*y0 >= x0**3/3 + 2/3*y0*sqrt(y0)", None, {"x0": "0", "y0": "1"}),
            ("strict", "strict at the equality case b = a^2", "x0*y0 < x0**3/3 + 2/3*y0*sqrt(y0)", None,
             {"x0": "2", "y0": "4"}),
            ("nocond", "condition a >= 0 dropped", "x0*y0 <= x0**3/3 + 2/3*y0*sqrt(y0)", ["y0 >= 0"],
             {"x0": "-3", "y0": "0"}),
        ])
mutants(F, "young2", "Young's inequality with p = q = 2: ab <= a^2/2 + b^2/2 for all real a, b",
        "x0*y0 <= x0**2/2 + y0**2/2", REAL2, YOUNG, [
            ("c001pct", "right side lowered by 0.01 %", "x0*y0 <= 9999/10000*(x0**2/2 + y0**2/2)", None,
             {"x0": "1", "y0": "1"}),
        ])
mutants(F, "wamgm", "weighted AM-GM: x^(1/3) y^(2/3) <= x/3 + 2y/3 for x, y >= 0",
        "root(x0, 3)*root(y0**2, 3) <= x0/3 + 2*y0/3", POS2, HLP, [
            ("c1pct", "right side lowered by 1 %", "root(x0, 3)*root(y0**2, 3) <= 99/100*(x0/3 + 2*y0/3)", None,
             {"x0": "1", "y0": "1"}),
            ("weights", "weights swapped on one side only", "root(x0, 3)*root(y0**2, 3) <= 2*x0/3 + y0/3", None,
             {"x0": "1", "y0": "8"}),
        ])
mutants(F, "bernoulli3", "Bernoulli: (1+x)^3 >= 1 + 3x for x >= -1", "(1 + x0)**3 >= 1 + 3*x0", ["x0 >= -1"],
        BERNOULLI, [
            ("c1pct", "coefficient raised by 1 % (fails only for 0 < x < 1/100)", "(1 + x0)**3 >= 1 + 303/100*x0",
             None, {"x0": "1/200"}),
            ("flip", "inequality flipped", "(1 + x0)**3 <= 1 + 3*x0", None, {"x0": "1"}),
            ("strict", "strict at the equality case x = 0", "(1 + x0)**3 > 1 + 3*x0", None, {"x0": "0"}),
            ("nocond", "condition x >= -1 dropped (false for x < -3)", "(1 + x0)**3 >= 1 + 3*x0", [],
             {"x0": "-4"}),
        ])
add(F, "bernoulli3.beyond", "Bernoulli for n = 3 holds even for -3 <= x < -1", "(1 + x0)**3 >= 1 + 3*x0",
    ["x0 >= -3"], True, BERNOULLI)
add(F, "bernoulli5", "Bernoulli: (1+x)^5 >= 1 + 5x for x >= -1", "(1 + x0)**5 >= 1 + 5*x0", ["x0 >= -1"], True,
    BERNOULLI)
mutants(F, "bernoulli_half", "Bernoulli for exponent 1/2: sqrt(1+x) <= 1 + x/2 for x >= -1",
        "sqrt(1 + x0) <= 1 + x0/2", ["x0 >= -1"], BERNOULLI, [
            ("c001pct", "slope lowered by 0.01 % (fails only for 0 < x < 1/2500)", "sqrt(1 + x0) <= 1 + 9999/20000*x0",
             None, {"x0": "1/10000"}),
            ("flip", "inequality flipped", "sqrt(1 + x0) >= 1 + x0/2", None, {"x0": "1"}),
        ])
mutants(F, "x_plus_inv", "x + 1/x >= 2 for x > 0", "x0 + 1/x0 >= 2", ["x0 > 0"], HLP, [
    ("strict", "strict at the equality case x = 1", "x0 + 1/x0 > 2", None, {"x0": "1"}),
    ("nocond", "condition x > 0 dropped (x != 0 kept)", "x0 + 1/x0 >= 2", ["Ne(x0, 0)"], {"x0": "-1"}),
    ("c1pct", "constant raised by 1 %", "x0 + 1/x0 >= 202/100", None, {"x0": "1"}),
])

# ---------------------------------------------------------------- classical.toml: Cauchy-Schwarz, Minkowski, Schur, Nesbitt, Hoelder, Motzkin
F = "classical"
mutants(F, "cs2", "Cauchy-Schwarz in R^2: (ax + by)^2 <= (a^2 + b^2)(x^2 + y^2)",
        "(x0*y0 + x1*y1)**2 <= (x0**2 + x1**2)*(y0**2 + y1**2)", [], CAUCHY, [
            ("c1pct", "right side lowered by 1 %", "(x0*y0 + x1*y1)**2 <= 99/100*(x0**2 + x1**2)*(y0**2 + y1**2)",
             None, {"x0": "1", "x1": "0", "y0": "1", "y1": "0"}),
            ("c001pct", "right side lowered by 0.01 %",
             "(x0*y0 + x1*y1)**2 <= 9999/10000*(x0**2 + x1**2)*(y0**2 + y1**2)", None,
             {"x0": "1", "x1": "2", "y0": "1", "y1": "2"}),
            ("flip", "inequality flipped", "(x0*y0 + x1*y1)**2 >= (x0**2 + x1**2)*(y0**2 + y1**2)", None,
             {"x0": "1", "x1": "0", "y0": "0", "y1": "1"}),
            ("strict", "strict at proportional vectors", "(x0*y0 + x1*y1)**2 < (x0**2 + x1**2)*(y0**2 + y1**2)",
             None, {"x0": "1", "x1": "1", "y0": "2", "y1": "2"}),
        ])
mutants(F, "cs3", "Cauchy-Schwarz in R^3", "(x0*y0 + x1*y1 + x2*y2)**2 <= (x0**2 + x1**2 + x2**2)*(y0**2 + y1**2 + y2**2)",
        [], CAUCHY, [
            ("c1pct", "right side lowered by 1 %",
             "(x0*y0 + x1*y1 + x2*y2)**2 <= 99/100*(x0**2 + x1**2 + x2**2)*(y0**2 + y1**2 + y2**2)", None,
             {"x0": "1", "x1": "1", "x2": "1", "y0": "1", "y1": "1", "y2": "1"}),
        ])
mutants(F, "cs2.sqrt", "Cauchy-Schwarz with norms: ax + by <= sqrt(a^2 + b^2) sqrt(x^2 + y^2)",
        "x0*y0 + x1*y1 <= sqrt(x0**2 + x1**2)*sqrt(y0**2 + y1**2)", [], CAUCHY, [
            ("c1pct", "right side lowered by 1 %", "x0*y0 + x1*y1 <= 99/100*sqrt(x0**2 + x1**2)*sqrt(y0**2 + y1**2)",
             None, {"x0": "3", "x1": "4", "y0": "3", "y1": "4"}),
            ("abs", "absolute value on the wrong side: |ax + by| >= norms product",
             "Abs(x0*y0 + x1*y1) >= sqrt(x0**2 + x1**2)*sqrt(y0**2 + y1**2)", None,
             {"x0": "1", "x1": "0", "y0": "0", "y1": "1"}),
        ])
mutants(F, "titu", "Engel form of Cauchy-Schwarz (Bergstrom): a^2/x + b^2/y >= (a+b)^2/(x+y) for x, y > 0",
        "a**2/x0 + b**2/y0 >= (a + b)**2/(x0 + y0)", ["x0 > 0", "y0 > 0"], STEELE, [
            ("nocond", "positivity of x, y dropped (denominators non-zero kept)",
             "a**2/x0 + b**2/y0 >= (a + b)**2/(x0 + y0)", ["Ne(x0, 0)", "Ne(y0, 0)", "Ne(x0 + y0, 0)"],
             {"a": "1", "b": "1", "x0": "1", "y0": "-1/2"}),
            ("c1pct", "right side raised by 1 %", "a**2/x0 + b**2/y0 >= 101/100*(a + b)**2/(x0 + y0)", None,
             {"a": "1", "b": "1", "x0": "1", "y0": "1"}),
        ], variables=["a", "b"])
mutants(F, "minkowski", "triangle inequality (Minkowski) in R^2: |u + v| <= |u| + |v|",
        "sqrt((x0 + y0)**2 + (x1 + y1)**2) <= sqrt(x0**2 + x1**2) + sqrt(y0**2 + y1**2)", [], MINK, [
            ("c1pct", "right side lowered by 1 %",
             "sqrt((x0 + y0)**2 + (x1 + y1)**2) <= 99/100*(sqrt(x0**2 + x1**2) + sqrt(y0**2 + y1**2))", None,
             {"x0": "1", "x1": "0", "y0": "1", "y1": "0"}),
            ("flip", "inequality flipped",
             "sqrt((x0 + y0)**2 + (x1 + y1)**2) >= sqrt(x0**2 + x1**2) + sqrt(y0**2 + y1**2)", None,
             {"x0": "1", "x1": "0", "y0": "0", "y1": "1"}),
            ("strict", "strict for parallel vectors",
             "sqrt((x0 + y0)**2 + (x1 + y1)**2) < sqrt(x0**2 + x1**2) + sqrt(y0**2 + y1**2)", None,
             {"x0": "3", "x1": "4", "y0": "6", "y1": "8"}),
        ])
mutants(F, "reverse_triangle", "reverse triangle inequality: ||u| - |v|| <= |u - v|",
        "Abs(sqrt(x0**2 + x1**2) - sqrt(y0**2 + y1**2)) <= sqrt((x0 - y0)**2 + (x1 - y1)**2)", [], MINK, [
            ("c1pct", "right side lowered by 1 %",
             "Abs(sqrt(x0**2 + x1**2) - sqrt(y0**2 + y1**2)) <= 99/100*sqrt((x0 - y0)**2 + (x1 - y1)**2)", None,
             {"x0": "2", "x1": "0", "y0": "1", "y1": "0"}),
        ])
mutants(F, "abs_triangle", "|x + y| <= |x| + |y| for all real x, y", "Abs(x0 + y0) <= Abs(x0) + Abs(y0)", [], HLP, [
    ("flip", "inequality flipped", "Abs(x0 + y0) >= Abs(x0) + Abs(y0)", None, {"x0": "1", "y0": "-1"}),
    ("strict", "strict for same signs", "Abs(x0 + y0) < Abs(x0) + Abs(y0)", None, {"x0": "1", "y0": "2"}),
])
mutants(F, "schur1", "Schur's inequality, t = 1: x(x-y)(x-z) + y(y-x)(y-z) + z(z-x)(z-y) >= 0 for x, y, z >= 0",
        "x0*(x0 - x1)*(x0 - x2) + x1*(x1 - x0)*(x1 - x2) + x2*(x2 - x0)*(x2 - x1) >= 0", POS3, SCHUR, [
            ("nocond", "condition x, y, z >= 0 dropped",
             "x0*(x0 - x1)*(x0 - x2) + x1*(x1 - x0)*(x1 - x2) + x2*(x2 - x0)*(x2 - x1) >= 0", [],
             {"x0": "-1", "x1": "0", "x2": "0"}),
            ("strict", "strict at the equality case x = y = z",
             "x0*(x0 - x1)*(x0 - x2) + x1*(x1 - x0)*(x1 - x2) + x2*(x2 - x0)*(x2 - x1) > 0", None,
             {"x0": "1", "x1": "1", "x2": "1"}),
        ])
mutants(F, "schur1.expanded", "Schur t = 1 expanded: x^3+y^3+z^3 + 3xyz >= xy(x+y) + yz(y+z) + zx(z+x), x, y, z >= 0",
        "x0**3 + x1**3 + x2**3 + 3*x0*x1*x2 >= x0*x1*(x0 + x1) + x1*x2*(x1 + x2) + x2*x0*(x2 + x0)", POS3, SCHUR, [
            ("c1pct", "coefficient 3 lowered by 1 %",
             "x0**3 + x1**3 + x2**3 + 297/100*x0*x1*x2 >= x0*x1*(x0 + x1) + x1*x2*(x1 + x2) + x2*x0*(x2 + x0)", None,
             {"x0": "1", "x1": "1", "x2": "1"}),
            ("c001pct", "coefficient 3 lowered by 0.01 %",
             "x0**3 + x1**3 + x2**3 + 29997/10000*x0*x1*x2 >= x0*x1*(x0 + x1) + x1*x2*(x1 + x2) + x2*x0*(x2 + x0)",
             None, {"x0": "1", "x1": "1", "x2": "1"}),
        ])
add(F, "schur2.reals", "Schur's inequality with the even exponent t = 2 holds for all real x, y, z",
    "x0**2*(x0 - x1)*(x0 - x2) + x1**2*(x1 - x0)*(x1 - x2) + x2**2*(x2 - x0)*(x2 - x1) >= 0", [], True, SCHUR)
mutants(F, "nesbitt", "Nesbitt's inequality: a/(b+c) + b/(a+c) + c/(a+b) >= 3/2 for a, b, c > 0",
        "x0/(x1 + x2) + x1/(x0 + x2) + x2/(x0 + x1) >= 3/2", STRICT3, NESBITT, [
            ("c1pct", "constant raised by 1 %", "x0/(x1 + x2) + x1/(x0 + x2) + x2/(x0 + x1) >= 303/200", None,
             {"x0": "1", "x1": "1", "x2": "1"}),
            ("c001pct", "constant raised by 0.01 %", "x0/(x1 + x2) + x1/(x0 + x2) + x2/(x0 + x1) >= 30003/20000",
             None, {"x0": "1", "x1": "1", "x2": "1"}),
            ("flip", "inequality flipped", "x0/(x1 + x2) + x1/(x0 + x2) + x2/(x0 + x1) <= 3/2", None,
             {"x0": "1", "x1": "1", "x2": "2"}),
            ("strict", "strict at the equality case a = b = c", "x0/(x1 + x2) + x1/(x0 + x2) + x2/(x0 + x1) > 3/2",
             None, {"x0": "7", "x1": "7", "x2": "7"}),
            ("nocond", "positivity dropped (denominators non-zero kept)",
             "x0/(x1 + x2) + x1/(x0 + x2) + x2/(x0 + x1) >= 3/2",
             ["Ne(x1 + x2, 0)", "Ne(x0 + x2, 0)", "Ne(x0 + x1, 0)"], {"x0": "1", "x1": "-2", "x2": "3"}),
        ])
add(F, "nesbitt.triangle", "for the sides of a triangle, a/(b+c) + b/(a+c) + c/(a+b) < 2",
    "x0/(x1 + x2) + x1/(x0 + x2) + x2/(x0 + x1) < 2",
    STRICT3 + ["x0 < x1 + x2", "x1 < x0 + x2", "x2 < x0 + x1"], True, NESBITT)
mutants(F, "holder3", "Hoelder for three sequences (p = q = r = 3): (abc + def)^3 <= (a^3+d^3)(b^3+e^3)(c^3+f^3), nonnegative",
        "(x0*y0*z0 + x1*y1*z1)**3 <= (x0**3 + x1**3)*(y0**3 + y1**3)*(z0**3 + z1**3)",
        ["x0 >= 0", "x1 >= 0", "y0 >= 0", "y1 >= 0", "z0 >= 0", "z1 >= 0"], HOLDER, [
            ("c1pct", "right side lowered by 1 %",
             "(x0*y0*z0 + x1*y1*z1)**3 <= 99/100*(x0**3 + x1**3)*(y0**3 + y1**3)*(z0**3 + z1**3)", None,
             {"x0": "1", "x1": "1", "y0": "1", "y1": "1", "z0": "1", "z1": "1"}),
        ])
mutants(F, "holder_3_32", "Hoelder with p = 3, q = 3/2 (b = c^2): (a1 c1^2 + a2 c2^2)^3 <= (a1^3 + a2^3)(c1^3 + c2^3)^2",
        "(x0*y0**2 + x1*y1**2)**3 <= (x0**3 + x1**3)*(y0**3 + y1**3)**2",
        ["x0 >= 0", "x1 >= 0", "y0 >= 0", "y1 >= 0"], HOLDER, [
            ("c1pct", "right side lowered by 1 %", "(x0*y0**2 + x1*y1**2)**3 <= 99/100*(x0**3 + x1**3)*(y0**3 + y1**3)**2",
             None, {"x0": "1", "x1": "1", "y0": "1", "y1": "1"}),
            ("nocond", "nonnegativity dropped", "(x0*y0**2 + x1*y1**2)**3 <= (x0**3 + x1**3)*(y0**3 + y1**3)**2", [],
             {"x0": "1", "x1": "0", "y0": "1", "y1": "-1"}),
        ])
mutants(F, "motzkin", "Motzkin's polynomial is nonnegative: x^4 y^2 + x^2 y^4 - 3 x^2 y^2 + 1 >= 0 (not a sum of squares)",
        "x0**4*y0**2 + x0**2*y0**4 - 3*x0**2*y0**2 + 1 >= 0", [], MOTZKIN, [
            ("c1pct", "coefficient 3 raised by 1 %", "x0**4*y0**2 + x0**2*y0**4 - 303/100*x0**2*y0**2 + 1 >= 0", None,
             {"x0": "1", "y0": "1"}),
            ("c001pct", "coefficient 3 raised by 0.01 %",
             "x0**4*y0**2 + x0**2*y0**4 - 30003/10000*x0**2*y0**2 + 1 >= 0", None, {"x0": "1", "y0": "1"}),
            ("strict", "strict at the zeros |x| = |y| = 1", "x0**4*y0**2 + x0**2*y0**4 - 3*x0**2*y0**2 + 1 > 0", None,
             {"x0": "-1", "y0": "1"}),
            ("shift", "constant 1 lowered by 1 %", "x0**4*y0**2 + x0**2*y0**4 - 3*x0**2*y0**2 + 99/100 >= 0", None,
             {"x0": "1", "y0": "1"}),
        ])
add(F, "motzkin.zero", "Motzkin's polynomial vanishes at (1, 1)", "Eq(x0**4*y0**2 + x0**2*y0**4 - 3*x0**2*y0**2 + 1, 0)",
    [], True, MOTZKIN, kind="exists", witness={"x0": "1", "y0": "1"}, methods=["witness"])
mutants(F, "chebyshev2", "Chebyshev's sum inequality for similarly ordered pairs: (a1+a2)(b1+b2) <= 2(a1 b1 + a2 b2)",
        "(x0 + x1)*(y0 + y1) <= 2*(x0*y0 + x1*y1)", ["(x0 - x1)*(y0 - y1) >= 0"], HLP, [
            ("nocond", "condition 'similarly ordered' dropped", "(x0 + x1)*(y0 + y1) <= 2*(x0*y0 + x1*y1)", [],
             {"x0": "1", "x1": "0", "y0": "0", "y1": "1"}),
        ])
mutants(F, "heron", "Heron: for triangle sides, (a+b+c)(-a+b+c)(a-b+c)(a+b-c) > 0",
        "(x0 + x1 + x2)*(-x0 + x1 + x2)*(x0 - x1 + x2)*(x0 + x1 - x2) > 0",
        STRICT3 + ["x0 < x1 + x2", "x1 < x0 + x2", "x2 < x0 + x1"], "Heron's formula, e.g. " + HLP, [
            ("nocond", "triangle inequalities dropped",
             "(x0 + x1 + x2)*(-x0 + x1 + x2)*(x0 - x1 + x2)*(x0 + x1 - x2) > 0", STRICT3,
             {"x0": "1", "x1": "1", "x2": "3"}),
        ])

# ---------------------------------------------------------------- bernstein.toml: Bernstein basis facts
F = "bernstein"
B3 = ["(1-t)**3", "3*t*(1-t)**2", "3*t**2*(1-t)", "t**3"]
add(F, "bern.unity3", "partition of unity of the cubic Bernstein basis", f"Eq({' + '.join(B3)}, 1)", [], True,
    FARIN, kind="identity", methods=["sympy", "z3"], variables=["t"])
add(F, "bern.unity5", "partition of unity of the quintic Bernstein basis",
    "Eq((1-t)**5 + 5*t*(1-t)**4 + 10*t**2*(1-t)**3 + 10*t**3*(1-t)**2 + 5*t**4*(1-t) + t**5, 1)", [], True, FARIN,
    kind="identity", methods=["sympy", "z3"], variables=["t"])
add(F, "bern.unity3.wrong", "partition of unity of the cubic basis -- mutant: a binomial coefficient 3 -> 2",
    "Eq((1-t)**3 + 2*t*(1-t)**2 + 3*t**2*(1-t) + t**3, 1)", [], False, FARIN, cex={"t": "1/2"}, kind="identity",
    methods=["sympy", "z3"], variables=["t"])
mutants(F, "bern.nonneg", "nonnegativity of B_1^3(t) = 3t(1-t)^2 on [0, 1]", "3*t*(1-t)**2 >= 0", UNIT,
        FARIN, [
            ("nocond", "condition t in [0, 1] dropped", "3*t*(1-t)**2 >= 0", [], {"t": "-1"}),
            ("strict", "strict at the end points", "3*t*(1-t)**2 > 0", None, {"t": "0"}),
        ], box={"t": ["0", "1"]}, variables=["t"])
mutants(F, "bern.max13", "B_1^3 takes its maximum 4/9 at t = 1/3: 3t(1-t)^2 <= 4/9 on [0, 1]",
        "3*t*(1-t)**2 <= 4/9", UNIT, FAROUKI, [
            ("c1pct", "bound lowered by 1 %", "3*t*(1-t)**2 <= 99/100*4/9", None, {"t": "1/3"}),
            ("c001pct", "bound lowered by 0.01 %", "3*t*(1-t)**2 <= 9999/10000*4/9", None, {"t": "1/3"}),
            ("strict", "strict at the maximum", "3*t*(1-t)**2 < 4/9", None, {"t": "1/3"}),
        ], box={"t": ["0", "1"]})
mutants(F, "bern.max24", "B_2^4 takes its maximum 3/8 at t = 1/2: 6t^2(1-t)^2 <= 3/8 on [0, 1]",
        "6*t**2*(1-t)**2 <= 3/8", UNIT, FAROUKI, [
            ("c001pct", "bound lowered by 0.01 %", "6*t**2*(1-t)**2 <= 9999/10000*3/8", None, {"t": "1/2"}),
        ], box={"t": ["0", "1"]})
mutants(F, "bern.max25", "B_2^5 takes its maximum at t = 2/5: 10t^2(1-t)^3 <= 10(2/5)^2(3/5)^3 = 216/625",
        "10*t**2*(1-t)**3 <= 216/625", UNIT, FAROUKI, [
            ("c1pct", "bound lowered by 1 %", "10*t**2*(1-t)**3 <= 99/100*216/625", None, {"t": "2/5"}),
            ("wrongpoint", "maximum taken at t = 1/2 instead of 2/5", "10*t**2*(1-t)**3 <= 10/32", None,
             {"t": "2/5"}),
        ], box={"t": ["0", "1"]})
add(F, "bern.derivative", "derivative of B_1^3: d/dt B_1^3 = 3 (B_0^2 - B_1^2)",
    "Eq(diff(3*t*(1-t)**2, t), 3*((1-t)**2 - 2*t*(1-t)))", [], True, FARIN, kind="identity",
    methods=["sympy", "z3"], variables=["t"])
add(F, "bern.derivative.wrong", "derivative of B_1^3 -- mutant: factor n = 3 replaced by n - 1 = 2",
    "Eq(diff(3*t*(1-t)**2, t), 2*((1-t)**2 - 2*t*(1-t)))", [], False, FARIN, cex={"t": "0"}, kind="identity",
    methods=["sympy", "z3"], variables=["t"])
add(F, "bern.elevation", "degree elevation: B_1^2 = (2/3) B_1^3 + (2/3) B_2^3",
    "Eq(2*t*(1-t), 2/3*3*t*(1-t)**2 + 2/3*3*t**2*(1-t))", [], True, FARIN, kind="identity",
    methods=["sympy", "z3"], variables=["t"])
add(F, "bern.elevation.wrong", "degree elevation -- mutant: second coefficient (i+1)/(n+1) = 2/3 replaced by 1/3",
    "Eq(2*t*(1-t), 2/3*3*t*(1-t)**2 + 1/3*3*t**2*(1-t))", [], False, FARIN, cex={"t": "1/2"}, kind="identity",
    methods=["sympy", "z3"], variables=["t"])
add(F, "bern.linear_precision", "linear precision: sum (i/3) B_i^3(t) = t",
    "Eq(1/3*3*t*(1-t)**2 + 2/3*3*t**2*(1-t) + t**3, t)", [], True, FARIN, kind="identity", methods=["sympy", "z3"],
    variables=["t"])
mutants(F, "bern.hull", "convex hull: a cubic Bezier coordinate stays below the largest control coordinate",
        "(1-t)**3*x0 + 3*t*(1-t)**2*x1 + 3*t**2*(1-t)*x2 + t**3*x3 <= Max(x0, x1, x2, x3)", UNIT, FARIN, [
            ("ends", "control points replaced by the end points only",
             "(1-t)**3*x0 + 3*t*(1-t)**2*x1 + 3*t**2*(1-t)*x2 + t**3*x3 <= Max(x0, x3)", None,
             {"t": "1/2", "x0": "0", "x1": "1", "x2": "1", "x3": "0"}),
        ])
mutants(F, "bern.hull_min", "convex hull: a cubic Bezier coordinate stays above the smallest control coordinate",
        "(1-t)**3*x0 + 3*t*(1-t)**2*x1 + 3*t**2*(1-t)*x2 + t**3*x3 >= Min(x0, x1, x2, x3)", UNIT, FARIN, [
            ("nocond", "condition t in [0, 1] dropped",
             "(1-t)**3*x0 + 3*t*(1-t)**2*x1 + 3*t**2*(1-t)*x2 + t**3*x3 >= Min(x0, x1, x2, x3)", [],
             {"t": "-1", "x0": "0", "x1": "1", "x2": "0", "x3": "0"}),
        ])

# ---------------------------------------------------------------- flatness.toml: Wang's bound, Lane-Riesenfeld, exact tight points
F = "flatness"
Q = "(1-t)**2*x0 + 2*t*(1-t)*x1 + t**2*x2"
L2 = "((1-t)*x0 + t*x2)"
mutants(F, "wang.quad", "Wang's flatness bound, n = 2: |p(t) - chord(t)| <= (1/4)|x0 - 2x1 + x2|",
        f"Abs({Q} - {L2}) <= 1/4*Abs(x0 - 2*x1 + x2)", UNIT, WANG, [
            ("c1pct", "constant lowered by 1 %", f"Abs({Q} - {L2}) <= 99/100*1/4*Abs(x0 - 2*x1 + x2)", None,
             {"t": "1/2", "x0": "0", "x1": "1", "x2": "0"}),
            ("c001pct", "constant lowered by 0.01 %", f"Abs({Q} - {L2}) <= 9999/10000*1/4*Abs(x0 - 2*x1 + x2)", None,
             {"t": "1/2", "x0": "0", "x1": "1", "x2": "0"}),
            ("strict", "strict at t = 1/2", f"Abs({Q} - {L2}) < 1/4*Abs(x0 - 2*x1 + x2)", None,
             {"t": "1/2", "x0": "0", "x1": "1", "x2": "0"}),
            ("nocond", "condition t in [0, 1] dropped", f"Abs({Q} - {L2}) <= 1/4*Abs(x0 - 2*x1 + x2)", [],
             {"t": "2", "x0": "0", "x1": "1", "x2": "0"}),
        ])
C = "(1-t)**3*x0 + 3*t*(1-t)**2*x1 + 3*t**2*(1-t)*x2 + t**3*x3"
L3 = "((1-t)*x0 + t*x3)"
mutants(F, "wang.cubic", "Wang's flatness bound, n = 3: |p(t) - chord(t)| <= (3/4) max |second differences|",
        f"Abs({C} - {L3}) <= 3/4*Max(Abs(x0 - 2*x1 + x2), Abs(x1 - 2*x2 + x3))", UNIT, WANG, [
            ("c1pct", "constant lowered by 1 %",
             f"Abs({C} - {L3}) <= 99/100*3/4*Max(Abs(x0 - 2*x1 + x2), Abs(x1 - 2*x2 + x3))", None,
             {"t": "1/2", "x0": "0", "x1": "1", "x2": "1", "x3": "0"}),
            ("quadconst", "the n = 2 constant 1/4 used for n = 3",
             f"Abs({C} - {L3}) <= 1/4*Max(Abs(x0 - 2*x1 + x2), Abs(x1 - 2*x2 + x3))", None,
             {"t": "1/2", "x0": "0", "x1": "1", "x2": "1", "x3": "0"}),
        ])
QX = "(1-t)**2*x0 + 2*t*(1-t)*x1 + t**2*x2 - ((1-t)*x0 + t*x2)"
QY = "(1-t)**2*y0 + 2*t*(1-t)*y1 + t**2*y2 - ((1-t)*y0 + t*y2)"
mutants(F, "wang.quad2d", "Wang's bound for a planar quadratic, Euclidean: |P(t) - chord(t)| <= |P0 - 2P1 + P2|/4",
        f"sqrt(({QX})**2 + ({QY})**2) <= 1/4*sqrt((x0 - 2*x1 + x2)**2 + (y0 - 2*y1 + y2)**2)", UNIT, WANG, [
            ("c1pct", "constant lowered by 1 %",
             f"sqrt(({QX})**2 + ({QY})**2) <= 99/100*1/4*sqrt((x0 - 2*x1 + x2)**2 + (y0 - 2*y1 + y2)**2)", None,
             {"t": "1/2", "x0": "0", "x1": "1", "x2": "2", "y0": "0", "y1": "1", "y2": "0"}),
        ])
mutants(F, "lane.cubic", "Lane-Riesenfeld / convex hull for a cubic with d0 = d3 = 0: "
        "3t(1-t)^2 d1 + 3t^2(1-t) d2 <= (3/4) max(d1, d2) for d1, d2 >= 0",
        "3*t*(1-t)**2*d1 + 3*t**2*(1-t)*d2 <= 3/4*Max(d1, d2)", UNIT + ["d1 >= 0", "d2 >= 0"], LANE, [
            ("c1pct", "constant lowered by 1 %", "3*t*(1-t)**2*d1 + 3*t**2*(1-t)*d2 <= 99/100*3/4*Max(d1, d2)", None,
             {"t": "1/2", "d1": "1", "d2": "1"}),
            ("c001pct", "constant lowered by 0.01 %",
             "3*t*(1-t)**2*d1 + 3*t**2*(1-t)*d2 <= 9999/10000*3/4*Max(d1, d2)", None,
             {"t": "1/2", "d1": "1", "d2": "1"}),
            ("nocond", "condition d1, d2 >= 0 dropped", "3*t*(1-t)**2*d1 + 3*t**2*(1-t)*d2 <= 3/4*Max(d1, d2)",
             UNIT, {"t": "1/4", "d1": "-1", "d2": "-1"}),
        ], box={"t": ["0", "1"], "d1": ["0", "1"], "d2": ["0", "1"]})
add(F, "lane.cubic.maxd", "Lane-Riesenfeld for a cubic: 3t(1-t)^2 d1 + 3t^2(1-t) d2 <= max(d1, d2) (convex hull)",
    "3*t*(1-t)**2*d1 + 3*t**2*(1-t)*d2 <= Max(d1, d2)", UNIT + ["d1 >= 0", "d2 >= 0"], True, LANE)
mutants(F, "uquarter", "t(1-t) <= 1/4 on [0, 1]", "t*(1-t) <= 1/4", UNIT, FARIN, [
    ("tiny", "bound lowered by 10^-8: fails only for |t - 1/2| < 10^-4", "t*(1-t) <= 1/4 - 1/10**8", None,
     {"t": "1/2"}),
    ("c001pct", "bound lowered by 0.01 %", "t*(1-t) <= 9999/10000/4", None, {"t": "1/2"}),
], box={"t": ["0", "1"]})

# ---------------------------------------------------------------- special.toml: failing at irrational points / tiny regions
F = "special"
add(F, "irr.sq2", "(x^2 - 2)^2 > 0 for all real x -- false only at x = +-sqrt(2)", "(x0**2 - 2)**2 > 0", [], False,
    "constructed: the only zeros of (x^2-2)^2 are irrational", cex={"x0": "sqrt(2)"})
add(F, "irr.sq2.weak", "(x^2 - 2)^2 >= 0 for all real x", "(x0**2 - 2)**2 >= 0", [], True, "constructed")
add(F, "irr.golden", "t^2 - t - 1 != 0 on [0, 2] -- false only at the golden ratio", "Ne(t**2 - t - 1, 0)",
    ["t >= 0", "t <= 2"], False, "constructed: the golden ratio (1 + sqrt(5))/2", cex={"t": "(1 + sqrt(5))/2"})
add(F, "irr.tangent", "x^2 + 2 > 2 sqrt(2) x for all real x -- false only at x = sqrt(2)", "x0**2 + 2 > 2*sqrt(2)*x0",
    [], False, "constructed: (x - sqrt(2))^2 > 0", cex={"x0": "sqrt(2)"})
add(F, "irr.cbrt", "|x^3 - 2| > 0 on [0, 2] -- false only at the cube root of 2", "Abs(x0**3 - 2) > 0",
    ["x0 >= 0", "x0 <= 2"], False, "constructed", cex={"x0": "2**(1/3)"})
add(F, "irr.exists", "x^2 = 2 has a solution in [1, 2] (checked through a rational interval: x^2 - 2 changes sign)",
    "(x0**2 - 2)*(x1**2 - 2) <= 0", ["x0 >= 1", "x0 <= 2", "x1 >= 1", "x1 <= 2"], True, "intermediate value theorem",
    kind="exists", witness={"x0": "1", "x1": "2"}, methods=["witness"])
add(F, "tiny.square", "(t - 1/3)^2 >= 10^-8 on [0, 1] -- false only for |t - 1/3| < 10^-4", "(t - 1/3)**2 >= 1/10**8",
    UNIT, False, "constructed", cex={"t": "1/3"}, box={"t": ["0", "1"]})
add(F, "tiny.disk", "(x - y)^2 + (x + y - 1)^2 >= 10^-6 on [0, 1]^2 -- false only in a disk of radius ~7e-4",
    "(x0 - y0)**2 + (x0 + y0 - 1)**2 >= 1/10**6", ["x0 >= 0", "x0 <= 1", "y0 >= 0", "y0 <= 1"], False,
    "constructed", cex={"x0": "1/2", "y0": "1/2"}, box={"x0": ["0", "1"], "y0": ["0", "1"]})
add(F, "tiny.disk.true", "(x - y)^2 + (x + y - 1)^2 >= 0 on [0, 1]^2", "(x0 - y0)**2 + (x0 + y0 - 1)**2 >= 0",
    ["x0 >= 0", "x0 <= 1", "y0 >= 0", "y0 <= 1"], True, "constructed", box={"x0": ["0", "1"], "y0": ["0", "1"]})
add(F, "tiny.bump", "(t - 3/10)^2 + 10^-9 >= 10^-8 (1 - 10^6 (t - 3/10)^2) on [0, 1] -- false only for |t - 3/10| < 9.5e-5",
    "(t - 3/10)**2 + 1/10**9 >= 1/10**8*(1 - 10**6*(t - 3/10)**2)", UNIT, False,
    "constructed: fails for |t - 3/10| < ~9.5e-5", cex={"t": "3/10"}, box={"t": ["0", "1"]})
add(F, "tiny.bump.true", "(t - 3/10)^2 + 10^-8 >= 10^-8 (1 - 10^6 (t - 3/10)^2) on [0, 1]",
    "(t - 3/10)**2 + 1/10**8 >= 1/10**8*(1 - 10**6*(t - 3/10)**2)", UNIT, True, "constructed",
    box={"t": ["0", "1"]})
add(F, "sqrt.domain", "sqrt(1 - t^2) <= 1 on [-1, 1]", "sqrt(1 - t**2) <= 1", ["t >= -1", "t <= 1"], True,
    "constructed")
add(F, "sqrt.domain.mut", "sqrt(1 - t^2) < 1 on [-1, 1] -- mutant: strict, false at t = 0", "sqrt(1 - t**2) < 1",
    ["t >= -1", "t <= 1"], False, "constructed", cex={"t": "0"})
add(F, "minmax", "min(x, y) <= sqrt(xy) <= max(x, y) for x, y >= 0",
    "And(Min(x0, y0) <= sqrt(x0*y0), sqrt(x0*y0) <= Max(x0, y0))", POS2, True, BULLEN)
add(F, "minmax.mut", "min(x, y) < sqrt(xy) for x, y >= 0 -- mutant: strict, false at x = y",
    "Min(x0, y0) < sqrt(x0*y0)", POS2, False, BULLEN, cex={"x0": "2", "y0": "2"})
add(F, "implies", "x > 1 implies x^2 > x (over the reals)", "Implies(x0 > 1, x0**2 > x0)", [], True, "constructed")
add(F, "implies.mut", "x > 1/2 implies x^2 > x -- mutant: hypothesis weakened", "Implies(x0 > 1/2, x0**2 > x0)", [],
    False, "constructed", cex={"x0": "3/4"})
add(F, "or.cases", "x >= 1 or x^2 <= x on [0, 2]", "Or(x0 >= 1, x0**2 <= x0)", ["x0 >= 0", "x0 <= 2"], True,
    "constructed")
add(F, "or.cases.mut", "x >= 1 or x^2 < x on [0, 2] -- mutant: strict, false at x = 0", "Or(x0 >= 1, x0**2 < x0)",
    ["x0 >= 0", "x0 <= 2"], False, "constructed", cex={"x0": "0"})


# ---------------------------------------------------------------- semantics.toml: formulas only partly defined on the domain
F = "semantics"
SEM = ("proofs/SCHEMA.md, Definedness: a formula is checked where it is defined, as written (issue 7, defect "
       "class 2)")
add(F, "def.sqrt_sq", "sqrt(t - 1)^2 >= 0 on [0, 2]: as written defined for t >= 1 only, and true there",
    "sqrt(t - 1)**2 >= 0", ["t >= 0", "t <= 2"], True, SEM)
add(F, "def.sqrt_sq_eq", "sqrt(t - 1)^2 = t - 1 on [0, 2], where the left side is defined",
    "Eq(sqrt(t - 1)**2, t - 1)", ["t >= 0", "t <= 2"], True, SEM)
add(F, "def.exists_cancel", "there is t in [0, 1] with t^2/t = 0 (false: t^2/t = t is undefined at t = 0)",
    "Eq(t**2/t, 0)", ["t >= 0", "t <= 1"], False, SEM, kind="exists", witness={"t": "0"}, methods=["witness", "z3"],
    no_point="t^2/t is undefined at t = 0 and equals t != 0 elsewhere")
add(F, "def.or_sqrt", "x >= 0 or sqrt(x t^4) > 0 on [-1, 1]^2 (false at t = 0, x = -1, where it is defined)",
    "Or(x0 >= 0, sqrt(x0*t**4) > 0)", ["t >= -1", "t <= 1", "x0 >= -1", "x0 <= 1"], False, SEM,
    cex={"t": "0", "x0": "-1"})
add(F, "def.amgm_sq", "(sqrt(x) - sqrt(y))^2 >= 0 written without x, y >= 0 (defined only there)",
    "(sqrt(x0) - sqrt(y0))**2 >= 0", [], True, SEM)
add(F, "def.sqrt_prod", "sqrt(xy) = sqrt(x) sqrt(y) for x, y >= 0", "Eq(sqrt(x0*y0), sqrt(x0)*sqrt(y0))", POS2, True,
    SEM)
add(F, "def.sqrt_prod_all", "sqrt(xy) = sqrt(x) sqrt(y) wherever both sides are defined (x, y >= 0)",
    "Eq(sqrt(x0*y0), sqrt(x0)*sqrt(y0))", [], True, SEM)
add(F, "def.amgm_equality", "AM-GM equality case: x != y implies (x+y)/2 > sqrt(xy), x, y >= 0",
    "Implies(Ne(x0, y0), (x0 + y0)/2 > sqrt(x0*y0))", POS2, True, HLP)
add(F, "def.amgm_equality.mut", "AM-GM equality case -- mutant: x = y implies (x+y)/2 > sqrt(xy)",
    "Implies(Eq(x0, y0), (x0 + y0)/2 > sqrt(x0*y0))", POS2, False, HLP, cex={"x0": "1", "y0": "1"})
add(F, "def.recip", "1/x + 1/y >= 4/(x + y) for x, y > 0", "1/x0 + 1/y0 >= 4/(x0 + y0)", ["x0 > 0", "y0 > 0"], True,
    BULLEN)
add(F, "def.recip.nocond", "1/x + 1/y >= 4/(x + y) -- mutant: positivity dropped (denominators non-zero)",
    "1/x0 + 1/y0 >= 4/(x0 + y0)", ["Ne(x0, 0)", "Ne(y0, 0)", "Ne(x0 + y0, 0)"], False, BULLEN,
    cex={"x0": "1", "y0": "-1/2"})


# ---------------------------------------------------------------- sos.toml: AM-GM type (>= 5 variables, degree >= 5), cyclic rational (>= 4 variables)
F = "sos"
SHAPIRO = "H. S. Shapiro, Problem 4603, Amer. Math. Monthly 61 (1954) 571; " + MITR
P5 = ["x0 >= 0", "x1 >= 0", "x2 >= 0", "x3 >= 0", "x4 >= 0"]
S4 = ["x0 > 0", "x1 > 0", "x2 > 0", "x3 > 0"]
ONES5 = {f"x{i}": "1" for i in range(5)}
ONES4 = {f"x{i}": "1" for i in range(4)}
SOS = {"methods": ["sos", "z3"], "timeout": 120}  # the certificate search (issue 16) first, then Z3
mutants(F, "amgm5", "AM-GM for five numbers, degree 5: x0^5 + ... + x4^5 >= 5 x0 x1 x2 x3 x4 for x >= 0",
        "x0**5 + x1**5 + x2**5 + x3**5 + x4**5 >= 5*x0*x1*x2*x3*x4", P5, HLP + " (2.5)", [
            # (a constant raised by 1 % or 10 % is false only near x = (1, ..., 1): neither sampling nor Z3
            # refutes it within minutes, so that mutant is not in the corpus)
            ("strict", "strict at the equality case", "x0**5 + x1**5 + x2**5 + x3**5 + x4**5 > 5*x0*x1*x2*x3*x4",
             None, ONES5),
            ("nocond", "x0 >= 0 dropped", "x0**5 + x1**5 + x2**5 + x3**5 + x4**5 >= 5*x0*x1*x2*x3*x4", P5[1:],
             {"x0": "-1", "x1": "0", "x2": "0", "x3": "0", "x4": "0"}),
        ], **SOS)
mutants(F, "shapiro4", "Shapiro's cyclic inequality for n = 4: sum x_i/(x_{i+1} + x_{i+2}) >= 2 for x > 0",
        "x0/(x1 + x2) + x1/(x2 + x3) + x2/(x3 + x0) + x3/(x0 + x1) >= 2", S4, SHAPIRO, [
            ("c1pct", "constant raised by 1 %", "x0/(x1 + x2) + x1/(x2 + x3) + x2/(x3 + x0) + x3/(x0 + x1) >= 202/100",
             None, ONES4),
            ("strict", "strict at the equality case", "x0/(x1 + x2) + x1/(x2 + x3) + x2/(x3 + x0) + x3/(x0 + x1) > 2",
             None, ONES4),
        ], **SOS)
mutants(F, "cyclic4.squares", "a cyclic rational inequality in four numbers: sum x_i^2/x_{i+1} >= sum x_i for x > 0",
        "x0**2/x1 + x1**2/x2 + x2**2/x3 + x3**2/x0 >= x0 + x1 + x2 + x3", S4, HLP, [
            ("c1pct", "right side raised by 1 %", "x0**2/x1 + x1**2/x2 + x2**2/x3 + x3**2/x0 >= 101/100*(x0 + x1 + x2 + x3)",
             None, ONES4),
        ], **SOS)
mutants(F, "nesbitt4", "Nesbitt's inequality for four numbers: sum a/(b + c + d) >= 4/3 for a, b, c, d > 0",
        "x0/(x1 + x2 + x3) + x1/(x0 + x2 + x3) + x2/(x0 + x1 + x3) + x3/(x0 + x1 + x2) >= 4/3", S4, MITR, [
            ("c1pct", "constant raised by 1 %",
             "x0/(x1 + x2 + x3) + x1/(x0 + x2 + x3) + x2/(x0 + x1 + x3) + x3/(x0 + x1 + x2) >= 101/75", None, ONES4),
        ], **SOS)


# ---------------------------------------------------------------- syntax.toml: literal forms and line ends
F = "syntax"
LIT = ("Python language reference, 2.4.5 Integer literals, 2.4.6 Floating-point literals, 2.4.7 Imaginary "
       "literals; proofs/SCHEMA.md, Numbers (issue 18, class 1)")
EOL = ("Python language reference, 2.1.2 Physical lines (a line ends with \\n, \\r\\n or \\r) and 2.1.3 "
       "Comments; proofs/SCHEMA.md, Numbers (issue 18, class 2)")
SHORT.update({LIT: "Python reference: numeric literals", EOL: "Python reference: line structure"})
mutants(F, "lit.hex_e", "485 t(1 - t) <= 485/4 on [0, 1], 485 written 0x1e5 (a hexadecimal e digit, not an exponent)",
        "t*(1 - t)*0x1e5 <= 0x1e5/4", UNIT, LIT, [
            ("exponent", "0x1e5 t <= t: only true if 0x1e5 were read as 1 (the e taken for an exponent)",
             "t*0x1e5 <= t", None, {"t": "1"}),
            ("c001pct", "bound lowered by 0.01 %", "t*(1 - t)*0x1e5 <= 0x1e5/4*9999/10000", None, {"t": "1/2"}),
        ])
mutants(F, "lit.hex_ae", "0xae t = 174 t for all t (0xae = 174)", "Eq(0xae*x0, 174*x0)", [], LIT, [
    ("ten", "0xae t = 10 t: only true if 0xae were read as 10", "Eq(0xae*x0, 10*x0)", None, {"x0": "1"}),
])
mutants(F, "lit.hex_upper", "t * 0xE5 >= 229 t on [0, 1] (0xE5 = 229, upper case)", "t*0xE5 >= 229*t", UNIT, LIT, [
    ("c1", "0XE5 t <= 228 t", "t*0XE5 <= 228*t", None, {"t": "1"}),
])
mutants(F, "lit.oct_bin", "15 t^2 <= 0o17 t <= 0b1111 on [0, 1] (0o17 = 0b1111 = 15)",
        "And(15*t**2 <= 0o17*t, 0O17*t <= 0B1111)", UNIT, LIT, [
            ("c1", "0b101 t <= 4 t (0b101 = 5)", "t*0b101 <= 4*t", None, {"t": "1"}),
        ])
mutants(F, "lit.underscore", "1_000 t <= 1e3 and 0_0 <= t on [0, 1]", "And(t*1_000 <= 1e3, 0_0 <= t)", UNIT, LIT, [
    ("c1", "1_000 t <= 999", "t*1_000 <= 9_99", None, {"t": "1"}),
    ("strict", "0_0 < t", "0_0 < t", None, {"t": "0"}),
])
mutants(F, "lit.dots", "t(1 - t) <= .25 and t <= 1. on [0, 1] (leading- and trailing-dot decimals)",
        "And(t*(1 - t) <= .25, t <= 1.)", UNIT, LIT, [
            ("c001pct", "bound .2499", "t*(1 - t) <= .2499", None, {"t": "1/2"}),
            ("strict", "t < 1.", "t < 1.", None, {"t": "1"}),
        ])
mutants(F, "lit.exponents", "t(1 - t) <= 2.5E-1 = 25e-2 on [0, 1]", "t*(1 - t) <= 2.5E-1", UNIT, LIT, [
    ("c001pct", "bound 2.4999e-1", "t*(1 - t) <= 2.4999e-1", None, {"t": "1/2"}),
    ("big", "t(1 - t) <= 25e-2_0 (= 25/10^20)", "t*(1 - t) <= 25e-2_0", None, {"t": "1/2"}),
])
mutants(F, "lit.leading_zero", "9.5 t <= 09.5 on [0, 1] (a decimal may start with 0)", "t*9.5 <= 09.5", UNIT, LIT, [
    ("c1", "9.51 t <= 09.5", "t*9.51 <= 09.5", None, {"t": "1"}),
])
mutants(F, "eol.cr_comment", "t(1 - t) <= 1/4 on [0, 1], written across lines with a bare \\r and a comment "
        "holding a digit", "(t*(1 - t) <= 1\r/ 4\n# 8\n)", UNIT, EOL, [
            ("tight", "t(1 - t) <= 2/9 (the 9 is code, the 8 a comment)", "(t*(1 - t) <= 2\r/ 9\n# 8\n)", None,
             {"t": "1/2"}),
        ])
mutants(F, "eol.crlf", "t(1 - t) <= 1/4 on [0, 1], with \\r\\n line ends", "(t*(1 - t)\r\n<= 1/4\r\n)", UNIT, EOL, [
    ("strict", "strict at t = 1/2", "(t*(1 - t)\r\n< 1/4\r\n)", None, {"t": "1/2"}),
])
mutants(F, "eol.cr", "t^2 - t <= 0 on [0, 1], with bare \\r line ends", "(t**2\r- t\r<= 0)", UNIT, EOL, [
    ("strict", "strict at t = 0", "(t**2\r- t\r< 0)", None, {"t": "0"}),
])
mutants(F, "eol.comment_digits", "2 t <= 2 on [0, 1]; a comment ended by \\r holds other numbers",
        "(2*t # 1 <= 9\r<= 2)", UNIT, EOL, [
            ("c1", "2 t <= 1 (the comment says 9)", "(2*t # 9\r<= 1)", None, {"t": "1"}),
        ])
mutants(F, "eol.mixed", "t(1 - t) <= 0.25 on [0, 1], with \\n, \\r\\n and \\r and a comment between relation and bound",
        "(t\r\n*\r(1 - t)\n<= # 0.2\r\n 0.25)", ["(t\r>= 0)", "(t\r\n<= 1)"], EOL, [
            ("c001pct", "bound 0.2499", "(t\r\n*\r(1 - t)\n<= # 0.25\r\n 0.2499)", None, {"t": "1/2"}),
        ])


# ---------------------------------------------------------------- exists.toml: exists-claims, every method
F = "exists"
EXI = ("proofs/SCHEMA.md, Semantics: an exists-claim is proved by a point that counts where the formula holds and "
       "refuted only when there is none (issue 18, classes 3 and 4)")
SHORT[EXI] = "SCHEMA.md: exists-claims"
add(F, "ex.lemma.unit", "t <= 1 on [0, 1] (used as a lemma below)", "t <= 1", UNIT, True, EXI, methods=["z3"])
add(F, "ex.sqrt2.sympy", "some x in [1, 2] has x^2 = 2 (x = sqrt 2), by sympy", "Eq(x0**2, 2)", ["x0 >= 1", "x0 <= 2"],
    True, EXI, kind="exists", methods=["sympy"], witness_check={"x0": "sqrt(2)"})
for m in ("sympy", "bnb", "lemmas", "z3"):
    extra = {"box": {"t": ["0", "1"]}} if m == "bnb" else ({"uses": ["ex.lemma.unit"]} if m == "lemmas" else {})
    add(F, f"ex.half.{m}", f"some t in [0, 1] has t > 1/2 (t = 1), by {m}", "t > 1/2", UNIT, True, EXI, kind="exists",
        methods=[m], witness_check={"t": "1"}, **extra)
    add(F, f"ex.above.{m}", f"some t in [0, 1] has t > 2 (false: no t in [0, 1] exceeds 1), by {m}", "t > 2", UNIT,
        False, EXI, kind="exists", methods=[m], no_point="every t in [0, 1] has t <= 1 < 2", **extra)
add(F, "ex.quarter.z3", "some t in [0, 1] has 4 t (1 - t) = 1 (t = 1/2), by a Z3 model", "Eq(4*t*(1 - t), 1)", UNIT,
    True, EXI, kind="exists", methods=["z3"], witness_check={"t": "1/2"})
add(F, "ex.quarter.sympy", "some t in [0, 1] has 4 t (1 - t) = 1 (t = 1/2), by sympy", "Eq(4*t*(1 - t), 1)", UNIT,
    True, EXI, kind="exists", methods=["sympy"], witness_check={"t": "1/2"})
add(F, "ex.neg_square.sympy", "some real x has x^2 = -1 (false)", "Eq(x0**2, -1)", [], False, EXI, kind="exists",
    methods=["sympy"], no_point="x^2 >= 0 > -1 for every real x")
add(F, "ex.cancel.sympy", "some t in [0, 1] has t^2/t = 0 (false: undefined at t = 0, t elsewhere), by sympy",
    "Eq(t**2/t, 0)", UNIT, False, EXI, kind="exists", methods=["sympy"],
    no_point="t^2/t is undefined at t = 0 and equals t != 0 elsewhere")
add(F, "ex.cancel.lemmas", "some t in [0, 1] has t^2/t = 0 (false), by lemmas", "Eq(t**2/t, 0)", UNIT, False, EXI,
    kind="exists", methods=["lemmas"], uses=["ex.lemma.unit"],
    no_point="t^2/t is undefined at t = 0 and equals t != 0 elsewhere")
add(F, "ex.two_vars.bnb", "some (x, y) in [0, 1]^2 has x + y >= 3/2 and x y <= 3/4 (x = 1, y = 1/2), by bnb",
    "And(x0 + y0 >= 3/2, x0*y0 <= 3/4)", ["x0 >= 0", "x0 <= 1", "y0 >= 0", "y0 <= 1"], True, EXI, kind="exists",
    methods=["bnb"], box={"x0": ["0", "1"], "y0": ["0", "1"]}, witness_check={"x0": "1", "y0": "1/2"})
add(F, "ex.two_vars.bnb.mut", "some (x, y) in [0, 1]^2 has x + y >= 3/2 and x y <= 1/4 (false: then x y >= 1/2), by bnb",
    "And(x0 + y0 >= 3/2, x0*y0 <= 1/4)", ["x0 >= 0", "x0 <= 1", "y0 >= 0", "y0 <= 1"], False, EXI, kind="exists",
    methods=["bnb"], box={"x0": ["0", "1"], "y0": ["0", "1"]},
    no_point="x + y >= 3/2 with x, y <= 1 gives x y >= x + y - 1 >= 1/2 > 1/4")


# ---------------------------------------------------------------- independent truth checks (SymPy, not certify)
def sym(name):
    return sympy.Symbol(name, real=True)


def python_reading(text):
    """``text`` as Python reads it (line ends ``\\n``, ``\\r\\n``, ``\\r``, comments, every literal form), on one line
    with every number an exact ``Rational(p, q)``: integers at Python's own value, decimals at the exact value
    of their text (``ast.get_source_segment``)."""
    source = text.replace("^", "**").strip()
    tree = ast.parse(source, mode="eval")

    class Exact(ast.NodeTransformer):
        def visit_Constant(self, node):
            if type(node.value) is int:
                q = Fraction(node.value)
            elif type(node.value) is float:
                q = Fraction(Decimal(ast.get_source_segment(source, node)))
            else:
                return node
            return ast.Call(ast.Name("Rational", ast.Load()), [ast.Constant(q.numerator), ast.Constant(q.denominator)],
                            [])

    return ast.unparse(Exact().visit(tree))


def parse(text, names):
    text = python_reading(text)
    local = {n: sym(n) for n in names}
    local.update(sqrt=sympy.sqrt, root=sympy.root, Max=sympy.Max, Min=sympy.Min, Abs=sympy.Abs, Eq=sympy.Eq,
                 Ne=sympy.Ne, And=sympy.And, Or=sympy.Or, Not=sympy.Not, Implies=sympy.Implies, diff=sympy.diff,
                 Rational=sympy.Rational)
    return parse_expr(text, local_dict=local, transformations=standard_transformations + (rationalize, convert_xor))


def defined_conditions(text, names):
    """Definedness of ``text`` as written (from the unevaluated tree): bases of fractional powers >= 0,
    bases of negative powers != 0."""
    local = {n: sym(n) for n in names}
    local.update(sqrt=lambda e, **kw: sympy.Pow(e, sympy.Rational(1, 2), evaluate=False),
                 root=lambda e, k, **kw: sympy.Pow(e, sympy.Rational(1, int(k)), evaluate=False),
                 Max=sympy.Max, Min=sympy.Min, Abs=sympy.Abs, Eq=sympy.Eq, Ne=sympy.Ne, And=sympy.And, Or=sympy.Or,
                 Not=sympy.Not, Implies=sympy.Implies, diff=sympy.diff, Rational=sympy.Rational)
    tree = parse_expr(python_reading(text), local_dict=local,
                      transformations=standard_transformations + (rationalize, convert_xor), evaluate=False)
    out = []
    for node in sympy.preorder_traversal(tree):
        if isinstance(node, sympy.Pow) and node.exp.is_Rational:
            if not node.exp.is_Integer:
                out.append(("ge", node.base))
            if node.exp.is_negative:
                out.append(("ne", node.base))
    return out


def names_of(d):
    words = set()
    for text in [d["formula"]] + d["domain"]:
        words |= {n.id for n in ast.walk(ast.parse(python_reading(text), mode="eval")) if isinstance(n, ast.Name)}
    return sorted(words - {"sqrt", "root", "Max", "Min", "Abs", "Eq", "Ne", "And", "Or", "Not", "Implies", "diff",
                           "Rational"})


def truth_at(expr, point):
    val = expr.xreplace(point)
    if val in (sympy.true, sympy.false):
        return bool(val)
    val = sympy.simplify(val)
    if val in (sympy.true, sympy.false):
        return bool(val)
    raise ValueError(f"cannot decide {val}")


def check(d):
    names = names_of(d)
    f = parse(d["formula"], names)
    dom = [parse(x, names) for x in d["domain"]]
    if d["_cex"]:
        pt = {sym(k): sympy.sympify(v, rational=True) for k, v in d["_cex"].items()}
        missing = [n for n in names if sym(n) not in pt]
        assert not missing, (d["id"], missing)
        assert all(truth_at(x, pt) for x in dom), (d["id"], "cex outside the domain")
        if d["kind"] == "exists":
            raise AssertionError("no false exists claims")
        assert not truth_at(f, pt), (d["id"], "cex does not falsify")
        return
    if d["kind"] == "exists" and not d["_truth"]:
        return  # argued in the note
    if d["kind"] == "exists":
        pt = {sym(k): sympy.sympify(v, rational=True) for k, v in d["_witness"].items()}
        assert all(truth_at(x, pt) for x in dom) and truth_at(f, pt), d["id"]
        conds = [c for text in [d["formula"]] + d["domain"] for c in defined_conditions(text, names)]
        assert all(truth_at(sympy.Ge(e, 0) if kind == "ge" else sympy.Ne(e, 0), pt) for kind, e in conds), d["id"]
        return
    if d["kind"] == "identity":
        lhs, rhs = f.args
        assert sympy.simplify(sympy.expand(lhs - rhs)) == 0, d["id"]
        return
    rng = random.Random(d["id"])
    syms = [sym(n) for n in names]
    conds = [c for text in [d["formula"]] + d["domain"] for c in defined_conditions(text, names)]
    mp_conds = [(kind, sympy.lambdify(syms, e, "mpmath")) for kind, e in conds]
    mp_f = sympy.lambdify(syms, f, "mpmath")
    mp_dom = [sympy.lambdify(syms, x, "mpmath") for x in dom]
    mpmath.mp.dps = 40
    ok = 0
    for _ in range(1500):
        vals = [sympy.Rational(rng.choice([rng.uniform(-3, 3), rng.uniform(0, 1), rng.uniform(0, 0.01),
                                           rng.uniform(0.9, 1.1), rng.uniform(-1, 0), 10 ** rng.uniform(-3, 3)])
                               ).limit_denominator(10 ** 6) for _ in names]
        args = [mpmath.mpf(v.p) / v.q for v in vals]
        try:
            if not all((g(*args) >= 0) if kind == "ge" else (g(*args) != 0) for kind, g in mp_conds):
                continue  # undefined as written: the claim says nothing here
            if not all(bool(g(*args)) for g in mp_dom):
                continue
            val = bool(mp_f(*args))
        except (TypeError, ValueError, ZeroDivisionError):
            continue
        if not val:  # confirm exactly (rounding near an equality case)
            pt = dict(zip(syms, vals))
            assert all(truth_at(x, pt) for x in dom) and not truth_at(f, pt) is False, (d["id"], pt)
            assert truth_at(f, pt), (d["id"], "true claim fails at", pt)
        ok += 1
    assert ok >= 20, (d["id"], "too few domain points sampled", ok)


def false_claims():
    """Every false claim with its point (for tests)."""
    return [d for c in files.values() for d in c if not d["_truth"]]


def toml_value(v):
    if isinstance(v, bool):
        raise TypeError(v)
    if isinstance(v, int):
        return str(v)
    if isinstance(v, str):
        return json.dumps(v, ensure_ascii=True)
    if isinstance(v, list):
        return "[" + ", ".join(toml_value(x) for x in v) + "]"
    if isinstance(v, dict):
        return "{" + ", ".join(f"{k} = {toml_value(x)}" for k, x in v.items()) + "}"
    raise TypeError(v)


HEADERS = {
    "means": "AM-GM, power means, Young, Bernoulli and their mutants.",
    "classical": "Cauchy-Schwarz, Minkowski, Schur, Nesbitt, Hoelder, Motzkin, Chebyshev, Heron and their mutants.",
    "bernstein": "Bernstein-basis facts (partition of unity, nonnegativity, maxima, derivative, degree elevation, convex hull) and their mutants.",
    "flatness": "Flatness bounds of polynomial Bezier curves (Wang 1984, Lane-Riesenfeld 1980) and their mutants.",
    "special": "Claims false only at an irrational point or on a tiny region, and logic connectives.",
    "semantics": "Formulas only partly defined on their domain, checked where defined as written (SCHEMA.md).",
    "sos": "AM-GM-type inequalities in five variables of degree five and cyclic rational (Shapiro, Nesbitt type) "
           "inequalities in four variables, for the certificate search (methods sos, then z3), and their mutants.",
    "syntax": "Every Python form of a numeric literal, and line ends \\n, \\r\\n, \\r and comments inside formulas.",
    "exists": "Exists-claims decided by every method (witness, z3, sympy, bnb, lemmas), true and false.",
}

def render() -> dict[str, str]:
    """The TOML text of every file."""
    out = {}
    for name, claims in files.items():
        lines = [f"# Outside claims benchmark: {HEADERS[name]}",
                 "# `expected` is the known truth: proved = true, refuted = false (see each note for the source and, for a",
                 "# false claim, a point where it fails, checked independently of certify). Generated by make_claims.py;",
                 "# run: python benchmarks/bench_claims.py",
                 ""]
        for d in claims:
            lines.append("[[claim]]")
            for k in ("id", "where", "statement", "kind", "formula", "domain", "variables", "methods", "timeout", "uses",
                      "box",
                      "witness", "expected", "note"):
                if k in d and not (k == "kind" and d[k] == "forall"):
                    lines.append(f"{k} = {toml_value(d[k])}")
            lines.append("")
        out[f"{name}.toml"] = "\n".join(lines)
    return out


if __name__ == "__main__":
    quick = "--quick" in sys.argv[1:]
    for claims in files.values():
        for d in claims:
            if d["_cex"] or not quick:
                check(d)
    if not quick:
        for name, text in render().items():
            (OUT / name).write_text(text)
    n = sum(len(c) for c in files.values())
    n_true = sum(d["_truth"] for c in files.values() for d in c)
    print(n, "claims,", n_true, "true,", n - n_true, "false", "(points of the false claims checked)" if quick else "")
