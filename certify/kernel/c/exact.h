/* Whether a rational coordinate is exactly a float: the test of certify.intersection.floats (_EXACT,
 * _EXACT_DEN) and of certify.arrangement.screen._point, written once for the C kernels. */
#ifndef CERTIFY_EXACT_H
#define CERTIFY_EXACT_H
#include <Python.h>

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
#endif
