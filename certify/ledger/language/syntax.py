"""The formula language's syntax: Python's ``ast`` over a whitelist, with resource limits.

A formula is parsed by :func:`ast.parse` and every node is checked *before anything is computed*:

* allowed: numbers (every Python integer and decimal literal form, read exactly from its token: see
  :func:`literal_values`), names, ``+ - * / **`` (``^`` is ``**``),
  unary ``-``/``+``, one comparison ``< <= > >=`` per relation, and calls of the functions in
  :data:`FUNCTIONS`;
* rejected with a message saying what to write instead: Python ``==`` / ``!=`` / ``is`` / ``in`` (they would be
  Python's structural equality), chained comparisons ``0 <= t <= 1``, ``and``/``or``/``not``/``&``/``|``/``~``,
  unknown functions and constants (``exp``, ``pi``, ``I``, ``oo``), anything else;
* limits: text length, node count, nesting depth, literal size, exponent and root index, the bit size of
  every rational constant and an estimate of the polynomial degree (:data:`LIMITS`).

:func:`check` returns the checked tree and the exact values of its literals; :mod:`.parsing` turns them into
SymPy.
"""
from __future__ import annotations

import ast
import io
import math
import tokenize
from decimal import Decimal
from fractions import Fraction

from ...errors import InvalidClaimError

#: Functions of the language, with their number of arguments (min, max; None = any).
FUNCTIONS: dict[str, tuple[int, int | None]] = {
    "sqrt": (1, 1), "root": (2, 2), "Abs": (1, 1), "Min": (1, None), "Max": (1, None),
    "Rational": (1, 2), "diff": (2, 5),
    "Eq": (2, 2), "Ne": (2, 2), "And": (1, None), "Or": (1, None), "Not": (1, 1), "Implies": (2, 2),
}
LOGIC = ("And", "Or", "Not", "Implies")
RELATION_CALLS = ("Eq", "Ne")

#: Names that are SymPy / mathematical constants, not variables.
CONSTANTS = frozenset(["pi", "E", "I", "oo", "zoo", "nan", "inf", "infinity", "EulerGamma", "Catalan",
                       "GoldenRatio", "TribonacciConstant"])

#: Resource limits, each checked on the syntax tree before anything is computed.
LIMITS = {
    "text": 20_000,  # characters of one formula
    "nodes": 5_000,  # syntax-tree nodes of one formula
    "depth": 48,  # nesting depth (150 nested sqrt( is refused)
    "literal_digits": 100,  # digits of one numeric literal
    "exponent": 100,  # |k| of a power x**k or x**(k/q) of a non-constant base (t**2000 is refused)
    "root_index": 32,  # q of root(x, q) and x**(p/q)
    "constant_bits": 4096,  # bits of numerator and denominator of any rational constant
    "degree": 200,  # estimated polynomial degree of one formula
}

_COMPARE = {ast.Lt: "<", ast.LtE: "<=", ast.Gt: ">", ast.GtE: ">="}
_ARITH = {ast.Add: "+", ast.Sub: "-", ast.Mult: "*", ast.Div: "/", ast.Pow: "**"}


def _err(where: str, msg: str) -> InvalidClaimError:
    return InvalidClaimError(f"{where}: {msg}")


def show(text: str) -> str:
    """``text`` quoted for a message, shortened when long."""
    return repr(text if len(text) <= 80 else text[:60] + " ... " + text[-15:])


def _python_error(exc: Exception, text: str) -> str:
    """A message for an error of Python's own parser."""
    msg = exc.msg if isinstance(exc, SyntaxError) else str(exc)
    if isinstance(exc, (RecursionError, MemoryError)) or "nested" in msg or "recursion" in msg:
        return (f"formula too large or nested too deeply for Python's parser (limits: {LIMITS['nodes']} "
                f"syntax nodes, {LIMITS['depth']} levels) in {show(text)}")
    if "digits" in msg:
        return f"numeric literal too large (the limit is {LIMITS['literal_digits']} digits) in {show(text)}"
    return f"cannot parse {show(text)}: {msg}"


def supported() -> str:
    """The supported function names, for messages."""
    return ", ".join(FUNCTIONS)


def source_text(text: str) -> str:
    """The text Python parses: ``^`` is the power ``**``, the line ends ``\\r\\n`` and ``\\r`` are ``\\n`` (as
    Python's tokenizer reads them), surrounding blanks dropped."""
    return text.replace("^", "**").replace("\r\n", "\n").replace("\r", "\n").strip()


#: ``(lineno, col_offset)`` of a numeric literal's node -> its exact value
Literals = dict[tuple[int, int], Fraction]


def check(text: str, where: str) -> tuple[ast.expr, Literals]:
    """Parse ``text`` with Python's parser and check it against the language and the limits; return the
    checked tree and the exact values of its numeric literals (:func:`literal_values`)."""
    if len(text) > LIMITS["text"]:
        raise _err(where, f"formula too long ({len(text)} characters; the limit is {LIMITS['text']})")
    if not text.strip():
        raise _err(where, "empty formula")
    source = source_text(text)
    try:
        tree = ast.parse(source, mode="eval")
    except (SyntaxError, ValueError, RecursionError, MemoryError) as exc:
        raise _err(where, _python_error(exc, text)) from None
    literals = literal_values(source, tree.body, where)
    _Checker(source, literals, where).visit_tree(tree.body)
    return tree.body, literals


def literal_values(source: str, tree: ast.expr, where: str) -> Literals:
    """The exact value of every numeric literal of ``tree`` (parsed from ``source``), by position.

    The literals are read from the ``NUMBER`` tokens of Python's tokenizer, which come in the order of the
    literal nodes in the text; each token's reading is checked against the value Python's parser gave its
    node, so a token is never paired with another literal."""
    nodes = sorted((n for n in ast.walk(tree) if isinstance(n, ast.Constant) and type(n.value) in (int, float, complex)),
                   key=lambda n: (n.lineno, n.col_offset))
    try:
        tokens = [tok.string for tok in tokenize.generate_tokens(io.StringIO(source).readline)
                  if tok.type == tokenize.NUMBER]
    except (tokenize.TokenError, SyntaxError) as exc:
        raise _err(where, f"cannot read the numeric literals of {show(source)}: {exc}") from None
    if len(tokens) != len(nodes):
        raise _err(where, f"cannot read the numeric literals of {show(source)} ({len(tokens)} number tokens for "
                          f"{len(nodes)} literals)")
    return {(node.lineno, node.col_offset): number_value(token, node.value, where)
            for node, token in zip(nodes, tokens)}


def number_value(token: str, python_value: int | float | complex, where: str) -> Fraction:
    """The exact value of the numeric literal ``token`` (the text of a ``NUMBER`` token), which Python's parser
    read as ``python_value``: an integer in any base, or a decimal (``2.97`` = 297/100, ``1e-3`` = 1/1000).

    Refused: imaginary literals, and literals of more than ``LIMITS["literal_digits"]`` digits (in their own
    base, underscores and prefix not counted) or with a decimal exponent beyond that limit."""
    shown = token if len(token) <= 30 else token[:30] + "..."
    if isinstance(python_value, complex):
        raise _err(where, f"imaginary literal {shown} is not a real number")
    plain = token.replace("_", "").lower()
    if isinstance(python_value, int):
        digits, exponent = len(plain[2:] if plain[:2] in ("0x", "0o", "0b") else plain), 0
    else:
        mantissa, _, exp = plain.partition("e")
        digits = sum(c.isdigit() for c in mantissa) + len(exp.lstrip("+-"))
        exponent = int(exp) if digits <= LIMITS["literal_digits"] and exp else 0
    limit = LIMITS["literal_digits"]
    if digits > limit or abs(exponent) > limit:
        raise _err(where, f"numeric literal {shown} too large (the limit is {limit} digits, and exponents of at "
                          f"most {limit})")
    if isinstance(python_value, int):
        value = Fraction(int(plain, 0))
        same = value == python_value
    else:
        value = Fraction(Decimal(plain))
        same = float(plain) == python_value
    if not same:
        raise _err(where, f"cannot read the numeric literal {shown}")
    return value


class _Checker:
    """Walks a syntax tree once: whitelist, limits, exact constant values and a degree estimate."""

    def __init__(self, source: str, literals: Literals, where: str):
        self.text = source
        self.literals = literals
        self.where = where
        self.nodes = 0

    def fail(self, msg: str):
        raise _err(self.where, f"{msg} in {show(self.text)}")

    def visit_tree(self, node: ast.expr) -> None:
        self.visit(node, 1)

    def visit(self, node: ast.AST, depth: int) -> tuple[Fraction | None, int]:
        """``(exact value if a rational constant else None, estimated degree)``; raises on bad input."""
        self.nodes += 1
        if self.nodes > LIMITS["nodes"]:
            self.fail(f"formula too large (more than {LIMITS['nodes']} syntax nodes)")
        if depth > LIMITS["depth"]:
            self.fail(f"formula nested too deeply (more than {LIMITS['depth']} levels)")
        method = getattr(self, "visit_" + type(node).__name__, None)
        if method is None:
            self.fail(_unsupported(node))
        value, degree = method(node, depth + 1)
        if degree > LIMITS["degree"]:
            self.fail(f"estimated degree {degree} exceeds the limit {LIMITS['degree']}")
        return value, degree

    # leaves ---------------------------------------------------------------------------------------------
    def visit_Constant(self, node: ast.Constant, depth):
        if isinstance(node.value, bool):
            return None, 0
        if type(node.value) not in (int, float):
            self.fail(f"unsupported literal {node.value!r}")
        return self.literals[node.lineno, node.col_offset], 0

    def visit_Name(self, node: ast.Name, depth):
        name = node.id
        if name in FUNCTIONS:
            self.fail(f"function {name!r} used without arguments")
        if name in CONSTANTS:
            self.fail(f"unsupported constant {name!r} (the language has exact rationals only; functions: "
                      f"{supported()})")
        if name.startswith("_"):
            self.fail(f"identifier {name!r} not allowed")
        return None, 1

    # arithmetic -----------------------------------------------------------------------------------------
    def visit_UnaryOp(self, node: ast.UnaryOp, depth):
        if isinstance(node.op, ast.Not):
            self.fail("Python 'not' is not part of the language (write Not(...))")
        if isinstance(node.op, ast.Invert):
            self.fail("'~' is not part of the language (write Not(...))")
        value, degree = self.visit(node.operand, depth)
        if value is not None and isinstance(node.op, ast.USub):
            value = -value
        return value, degree

    def visit_BinOp(self, node: ast.BinOp, depth):
        op = type(node.op)
        if op in (ast.BitAnd, ast.BitOr):
            self.fail("'&' and '|' are not part of the language (write And(...), Or(...))")
        if op not in _ARITH:
            self.fail(f"operator {type(node.op).__name__} is not part of the language")
        if op is ast.Pow:
            a, da = self.visit(node.left, depth)
            return self.power(a, da, node.right, depth)
        first, rest = chain(node)  # a long sum / product is one level, not one level per term
        value, degree = self.visit(first, depth)
        for op, operand in rest:
            b, db = self.visit(operand, depth)
            if op is ast.Div and b == 0:
                self.fail("division by zero")
            if value is not None and b is not None:
                value = {ast.Add: value.__add__, ast.Sub: value.__sub__, ast.Mult: value.__mul__,
                         ast.Div: value.__truediv__}[op](b)
            else:
                value = None
            degree = max(degree, db) if op in (ast.Add, ast.Sub) else degree + db
            value = self.sized(value)
            if degree > LIMITS["degree"]:
                self.fail(f"estimated degree {degree} exceeds the limit {LIMITS['degree']}")
        return value, degree

    def power(self, base: Fraction | None, dbase: int, exp_node: ast.expr, depth):
        exp, dexp = self.visit(exp_node, depth)
        if exp is None:
            if dexp == 0:
                self.fail("the exponent must be a rational number")
            if base is None or base <= 0:
                self.fail("a non-constant exponent needs a positive rational base (such as 2**n)")
            return None, 1
        limit = LIMITS["exponent"]
        if exp.denominator > LIMITS["root_index"]:
            self.fail(f"root index {exp.denominator} of the exponent {exp} exceeds the limit "
                      f"{LIMITS['root_index']}")
        if base is None:
            if abs(exp.numerator) > limit:
                self.fail(f"exponent {exp} exceeds the limit {limit} (|k| <= {limit} in x**k)")
            return None, math.ceil(abs(exp) * max(dbase, 1)) if dbase else 0
        if base == 0 and exp < 0:
            self.fail("0 to a negative power")
        if base < 0 and exp.denominator != 1:
            self.fail(f"({base})**({exp}) is not a real number")
        bits = int(abs(exp.numerator) * math.log2(max(abs(base.numerator), base.denominator, 2))) + 1
        if bits > LIMITS["constant_bits"]:
            self.fail(f"constant ({base})**({exp}) too large (about {bits} bits; the limit is "
                      f"{LIMITS['constant_bits']})")
        if exp.denominator == 1:
            return self.sized(base ** exp.numerator), 0
        return None, 0  # an irrational (or not yet known rational) constant

    def sized(self, value: Fraction | None) -> Fraction | None:
        if value is not None:
            bits = max(value.numerator.bit_length(), value.denominator.bit_length())
            if bits > LIMITS["constant_bits"]:
                self.fail(f"rational constant too large ({bits} bits; the limit is {LIMITS['constant_bits']})")
        return value

    # relations and calls --------------------------------------------------------------------------------
    def visit_Compare(self, node: ast.Compare, depth):
        ops = node.ops
        for op in ops:
            if isinstance(op, ast.Eq):
                self.fail("Python '==' is structural equality, not an equation: write Eq(a, b)")
            if isinstance(op, ast.NotEq):
                self.fail("Python '!=' is structural inequality: write Ne(a, b)")
            if isinstance(op, (ast.Is, ast.IsNot, ast.In, ast.NotIn)):
                self.fail(f"Python '{_OPNAMES[type(op)]}' is not part of the language (use Eq/Ne, <, <=, >, >=)")
        if len(ops) > 1:
            self.fail("chained comparison: write two constraints (two domain items, or And(a <= b, b <= c))")
        da = self.visit(node.left, depth)[1]
        db = self.visit(node.comparators[0], depth)[1]
        return None, max(da, db)

    def visit_Call(self, node: ast.Call, depth):
        if not isinstance(node.func, ast.Name):
            self.fail("only calls of the language's functions are allowed")
        name = node.func.id
        if name not in FUNCTIONS:
            kind = "constant" if name in CONSTANTS else "function"
            self.fail(f"unsupported {kind} {name!r} (supported: {supported()})")
        if node.keywords:
            self.fail(f"{name}(...) takes no keyword arguments")
        lo, hi = FUNCTIONS[name]
        n = len(node.args)
        if n < lo or (hi is not None and n > hi):
            want = f"{lo}" if lo == hi else (f"at least {lo}" if hi is None else f"{lo} to {hi}")
            self.fail(f"{name}(...) takes {want} argument(s), got {n}")
        for a in node.args:
            if isinstance(a, ast.Starred):
                self.fail("'*' arguments are not allowed")
        if name == "root":
            return self.root_call(node, depth)
        if name == "diff":
            return self.diff_call(node, depth)
        vals = [self.visit(a, depth) for a in node.args]
        if name == "Rational":
            if any(v is None for v, _ in vals):
                self.fail("Rational(p, q) needs rational constants")
            if len(vals) == 2 and vals[1][0] == 0:
                self.fail("Rational(p, 0): division by zero")
            return self.sized(vals[0][0] / (vals[1][0] if len(vals) == 2 else 1)), 0
        if name == "sqrt":
            v, d = vals[0]
            if v is not None and v < 0:
                self.fail(f"sqrt({v}) is not a real number")
            return None, math.ceil(d / 2)
        return None, max(d for _, d in vals)

    def root_call(self, node: ast.Call, depth):
        v, d = self.visit(node.args[0], depth)
        k, _ = self.visit(node.args[1], depth)
        if k is None or k.denominator != 1 or k < 1:
            self.fail("root(x, k) needs a positive integer k")
        if k > LIMITS["root_index"]:
            self.fail(f"root index {k} exceeds the limit {LIMITS['root_index']}")
        if v is not None and v < 0 and k > 1:
            self.fail(f"root({v}, {k}) is not a real number (the principal root needs x >= 0)")
        return None, math.ceil(d / int(k))

    def diff_call(self, node: ast.Call, depth):
        _, d = self.visit(node.args[0], depth)
        for a in node.args[1:]:
            if not isinstance(a, ast.Name) or a.id in FUNCTIONS or a.id in CONSTANTS:
                self.fail("diff(expr, x, ...) differentiates with respect to variable names")
            self.visit(a, depth)
        return None, d

    def visit_BoolOp(self, node, depth):
        self.fail("Python 'and'/'or' are not part of the language (write And(...), Or(...))")

    def visit_IfExp(self, node, depth):
        self.fail("'... if ... else ...' is not part of the language")


_GROUPS = ((ast.Add, ast.Sub), (ast.Mult, ast.Div))


def chain(node: ast.BinOp) -> tuple[ast.expr, list[tuple[type, ast.expr]]]:
    """A left-nested chain ``a + b - c + ...`` (or ``a * b / c ...``) as ``(a, [(Add, b), (Sub, c), ...])``."""
    group = next(g for g in _GROUPS if isinstance(node.op, g))
    rest = []
    while isinstance(node, ast.BinOp) and isinstance(node.op, group):
        rest.append((type(node.op), node.right))
        node = node.left
    return node, rest[::-1]


_OPNAMES = {ast.Is: "is", ast.IsNot: "is not", ast.In: "in", ast.NotIn: "not in"}


def _unsupported(node: ast.AST) -> str:
    kinds = {"Attribute": "attribute access", "Subscript": "subscripts", "Lambda": "lambda",
             "List": "lists", "Tuple": "tuples", "Dict": "dicts", "Set": "sets", "NamedExpr": "':='",
             "JoinedStr": "strings", "ListComp": "comprehensions", "GeneratorExp": "comprehensions",
             "Starred": "'*' arguments"}
    what = kinds.get(type(node).__name__, type(node).__name__)
    return f"{what} not allowed (the language is arithmetic, relations, And/Or/Not/Implies and {supported()})"
