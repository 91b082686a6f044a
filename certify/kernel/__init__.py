"""The primitives every guarantee of certify rests on, each written once; they know nothing of the paper.

* :mod:`.numbers` — exact input: every accepted number form -> ``fmpq``;
* :mod:`.balls` — Arb balls: exact endpoints, (de)serialisation, outward floats and decimal text, safe powers;
* :mod:`.fp` — the float64 error model (u, eta, gamma_k, outward rounding, float balls); the C kernels'
  constants are generated from it;
* :mod:`.bernstein` — de Casteljau, evaluation, basis change, degree elevation, hodograph (fmpq, Arb, float,
  numpy);
* :mod:`.roots` — real-root isolation and real algebraic numbers;
* :mod:`.backend` — the one place that picks a C kernel or its Python fallback, and the degree limit.

Nothing is imported here: ``import certify.kernel.fp`` loads only what it needs.
"""
