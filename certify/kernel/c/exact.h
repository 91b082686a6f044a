/* Exact floats for the C kernels, written once: whether a rational coordinate is exactly a float (the test of
 * certify.intersection.floats and certify.arrangement.screen._point), and the exact ball states of floats
 * (certify.kernel.balls.state, float_state). */
#ifndef CERTIFY_EXACT_H
#define CERTIFY_EXACT_H
#include <Python.h>
#include <math.h>

/* x = n / d (n, d the attributes `num`, `den` of x: an fmpq's p and q, or numerator and denominator) with
 * |n| <= 2^53 and d > 0 a power of two <= 2^62 is a float (the quotient is exact): 1 with *v = n / d; 0 when
 * not so (or n, d do not fit 64 bits); -1 on an error (exception set). */
static int exact_float(PyObject *x, PyObject *num, PyObject *den, double *v) {
    PyObject *p = PyObject_GetAttr(x, num), *q = p ? PyObject_GetAttr(x, den) : NULL;
    int out = -1;
    if (p && q) {
        int of1 = 0, of2 = 0;
        long long n = PyLong_AsLongLongAndOverflow(p, &of1), d = PyLong_AsLongLongAndOverflow(q, &of2);
        if (PyErr_Occurred()) out = -1;
        else if (of1 || of2) out = 0;
        else if (d > 0 && d <= (1LL << 62) && !(d & (d - 1)) && n >= -(1LL << 53) && n <= (1LL << 53)) {
            *v = (double)n / (double)d;
            out = 1;
        } else out = 0;
    }
    Py_XDECREF(p);
    Py_XDECREF(q);
    return out;
}

/* An exact float v (at most 53 significant bits, as every float) as Arb normalises it: v = m 2^e with m odd
 * (m = e = 0 for v = 0): the state of arb(v) at 53 bits (certify.kernel.balls.state). */
static void mantissa_exponent(double v, long long *m, long long *e) {
    if (v == 0.0) {
        *m = 0;
        *e = 0;
        return;
    }
    int k;
    double f = frexp(v, &k); /* v = f 2^k, 1/2 <= |f| < 1 */
    long long man = (long long)ldexp(f, 53);
    long long exp = (long long)k - 53;
    int tz = __builtin_ctzll((unsigned long long)(man < 0 ? -man : man));
    *m = man / (1LL << tz);
    *e = exp + tz;
}

/* The state of certify.kernel.balls.float_state(m, r) (m, r finite, r >= 0): the midpoint m exactly, the radius
 * r rounded up to 29 significant bits, each as (mantissa, exponent) with an odd mantissa (0, 0 for 0). */
#define CERTIFY_RAD_BITS 29
static void float_state(double m, double r, long long *out) {
    mantissa_exponent(m, &out[0], &out[1]);
    if (r == 0.0) {
        out[2] = out[3] = 0;
        return;
    }
    int k;
    double f = frexp(r, &k), x = ldexp(f, CERTIFY_RAD_BITS);
    long long man = (long long)x;
    if ((double)man != x) man++;
    int tz = __builtin_ctzll((unsigned long long)man);
    out[2] = man >> tz;
    out[3] = (long long)k - CERTIFY_RAD_BITS + tz;
}
#endif
