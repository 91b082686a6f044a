/* The plain-Python screens of certify.arrangement.screen.SmallScreens (apart, monotone, joins_h1) in C:
 * the same float operations in the same order on the same floats, so both give the same answers (read the
 * module docstring of screen.py for what a proof means and why it is sound: float ball arithmetic with the
 * error model of certify/kernel/fp.py, the generated fp.h). Built by `pip install` when a C compiler is
 * present (optional: the Python methods are the fallback). Compile without contraction of a*b+c into fused
 * multiply-adds (-ffp-contract=off): every operation must be rounded separately. */
#define PY_SSIZE_T_CLEAN
#include <Python.h>
#include "fp.h"
#include "exact.h"
#include <math.h>

#define PAD 4 /* control points per curve row (certify.arrangement.screen.PAD) */

static const double U = CERTIFY_U, ETA = CERTIFY_ETA, UP_C = CERTIFY_UP_C, UP_K = CERTIFY_UP_K;

typedef struct {
    Py_ssize_t n;
    const double *xm, *xr, *ym, *yr;     /* (n, PAD) control-point balls */
    const double *hx, *hxr, *hy, *hyr;   /* (n, PAD - 1) hodograph balls P_{k+1} - P_k */
    const double *ux, *uy;               /* (n, PAD - 1) unit vectors of the hodograph midpoints */
    const long long *deg;                /* (n,) */
    const unsigned char *poly, *ok;
} Rows;

/* ball_lo of the projection d . v of one vector ball (screen._lo_dot) */
static inline double lo_dot(double dx, double dy, double vx, double vxr, double vy, double vyr) {
    double px = dx * vx;
    double pr = ((((fabs(dx) * vxr + 0.0) + 0.0) + (U * fabs(px) + ETA)) + UP_C) * UP_K;
    double qx = dy * vy;
    double qr = ((((fabs(dy) * vyr + 0.0) + 0.0) + (U * fabs(qx) + ETA)) + UP_C) * UP_K;
    double m = px + qx;
    double r = (((pr + qr) + U * fabs(m)) + UP_C) * UP_K;
    return nextafter(m - r, -INFINITY);
}

/* SmallScreens._half_plane over the hodographs of the curves ids[0..k) one after the other */
static int half_plane(const Rows *R, const Py_ssize_t *ids, int k) {
    for (int pass = 0; pass < 2; pass++) {
        const double *sx = pass == 0 ? R->ux : R->hx, *sy = pass == 0 ? R->uy : R->hy;
        double dx = 0.0, dy = 0.0;
        int first = 1;
        for (int a = 0; a < k; a++) {
            Py_ssize_t i = ids[a];
            long long real = R->deg[i];
            for (int j = 0; j < PAD - 1; j++) {
                double x = j < real ? sx[i * (PAD - 1) + j] : 0.0, y = j < real ? sy[i * (PAD - 1) + j] : 0.0;
                if (first) {
                    dx = x;
                    dy = y;
                    first = 0;
                } else {
                    dx = dx + x;
                    dy = dy + y;
                }
            }
        }
        int good = 1;
        for (int a = 0; a < k && good; a++) {
            Py_ssize_t i = ids[a];
            long long real = R->deg[i] < PAD - 1 ? R->deg[i] : PAD - 1;
            for (int j = 0; j < real; j++) {
                Py_ssize_t o = i * (PAD - 1) + j;
                if (!(lo_dot(dx, dy, R->hx[o], R->hxr[o], R->hy[o], R->hyr[o]) > 0)) {
                    good = 0;
                    break;
                }
            }
        }
        if (good) return 1;
    }
    return 0;
}

/* screen._range: (min ball_lo, max ball_hi) of n . P over a row's points; 0 on a NaN */
static int range(double dx, double dy, const Rows *R, Py_ssize_t i, double *lo, double *hi) {
    for (int k = 0; k < PAD; k++) {
        Py_ssize_t o = i * PAD + k;
        double px = dx * R->xm[o];
        double pr = ((((fabs(dx) * R->xr[o] + 0.0) + 0.0) + (U * fabs(px) + ETA)) + UP_C) * UP_K;
        double qx = dy * R->ym[o];
        double qr = ((((fabs(dy) * R->yr[o] + 0.0) + 0.0) + (U * fabs(qx) + ETA)) + UP_C) * UP_K;
        double m = px + qx;
        double r = (((pr + qr) + U * fabs(m)) + UP_C) * UP_K;
        double a = nextafter(m - r, -INFINITY), b = nextafter(m + r, INFINITY);
        if (a != a || b != b) return 0;
        if (k == 0) {
            *lo = a;
            *hi = b;
        } else {
            if (a < *lo) *lo = a;
            if (b > *hi) *hi = b;
        }
    }
    return 1;
}

/* SmallScreens._apart: one axis (centroid direction, then the edge normals of both polygons) separates */
static int apart(const Rows *R, Py_ssize_t i, Py_ssize_t j) {
    const double *xa = R->xm + i * PAD, *ya = R->ym + i * PAD, *xb = R->xm + j * PAD, *yb = R->ym + j * PAD;
    double nx[1 + 2 * PAD], ny[1 + 2 * PAD];
    nx[0] = (((xb[0] + xb[1]) + xb[2]) + xb[3]) / 4 - (((xa[0] + xa[1]) + xa[2]) + xa[3]) / 4;
    ny[0] = (((yb[0] + yb[1]) + yb[2]) + yb[3]) / 4 - (((ya[0] + ya[1]) + ya[2]) + ya[3]) / 4;
    int n = 1;
    for (int c = 0; c < 2; c++) {
        const double *xs = c == 0 ? xa : xb, *ys = c == 0 ? ya : yb;
        for (int k = 0; k < PAD; k++) {
            int l = (k + 1) % PAD;
            nx[n] = -(ys[l] - ys[k]);
            ny[n] = xs[l] - xs[k];
            n++;
        }
    }
    for (int a = 0; a < n; a++) {
        double alo, ahi, blo, bhi;
        if (!range(nx[a], ny[a], R, i, &alo, &ahi)) continue;
        if (!range(nx[a], ny[a], R, j, &blo, &bhi)) continue;
        if (ahi < blo || bhi < alo) return 1;
    }
    return 0;
}

/* ---- arguments: the arrays of CurveArrays (xm, xr, ym, yr, deg, poly, ok) and their number of rows ------ */

#define NBUF 7

typedef struct {
    Py_buffer b[NBUF];
    int got;
    double *scratch; /* the hodograph balls and unit vectors, 6 (n, PAD - 1) arrays */
    Rows R;
} Args;

static void release(Args *A) {
    for (int k = 0; k < A->got; k++) PyBuffer_Release(&A->b[k]);
    A->got = 0;
    PyMem_Free(A->scratch);
    A->scratch = NULL;
}

static const int ITEM[NBUF] = {8, 8, 8, 8, (int)sizeof(long long), 1, 1};
static const int PER[NBUF] = {PAD, PAD, PAD, PAD, 1, 1, 1};

static inline double up(double x) { return (x + UP_C) * UP_K; }

static int take(PyObject *arrays, Args *A) {
    A->got = 0;
    A->scratch = NULL;
    if (!PyTuple_Check(arrays) || PyTuple_GET_SIZE(arrays) != NBUF + 1) {
        PyErr_SetString(PyExc_TypeError, "expected (xm, xr, ym, yr, deg, poly, ok, n) of CurveArrays");
        return 0;
    }
    for (int k = 0; k < NBUF; k++) {
        if (PyObject_GetBuffer(PyTuple_GET_ITEM(arrays, k), &A->b[k], PyBUF_C_CONTIGUOUS) < 0) {
            release(A);
            return 0;
        }
        A->got++;
    }
    Py_ssize_t n = PyLong_AsSsize_t(PyTuple_GET_ITEM(arrays, NBUF));
    if (n < 0 && PyErr_Occurred()) {
        release(A);
        return 0;
    }
    for (int k = 0; k < NBUF; k++) {
        if (A->b[k].len != n * PER[k] * ITEM[k]) {
            release(A);
            PyErr_SetString(PyExc_ValueError, "array sizes do not match the number of curves");
            return 0;
        }
    }
    Py_ssize_t m = n * (PAD - 1);
    A->scratch = PyMem_Malloc((m ? 6 * m : 1) * sizeof(double));
    if (!A->scratch) {
        release(A);
        PyErr_NoMemory();
        return 0;
    }
    Rows *R = &A->R;
    R->n = n;
    R->xm = A->b[0].buf; R->xr = A->b[1].buf; R->ym = A->b[2].buf; R->yr = A->b[3].buf;
    R->deg = A->b[4].buf;
    R->poly = A->b[5].buf; R->ok = A->b[6].buf;
    double *hx = A->scratch, *hxr = hx + m, *hy = hxr + m, *hyr = hy + m, *ux = hyr + m, *uy = ux + m;
    R->hx = hx; R->hxr = hxr; R->hy = hy; R->hyr = hyr; R->ux = ux; R->uy = uy;
    return 1;
}

/* screen.SmallScreens: the hodograph balls by bsub (m = a - b, r = up((ar + br) + U |m|)) and the unit vectors
 * v / hypot(v) of their midpoints (numpy's hypot is the C library's), for the curves ids[0..m-1] only (a call
 * on a few pairs of a large job does not pay for all its curves) */
static void hodographs(Args *A, const Py_ssize_t *ids, Py_ssize_t m) {
    const Rows *R = &A->R;
    Py_ssize_t z = R->n * (PAD - 1);
    double *hx = A->scratch, *hxr = hx + z, *hy = hxr + z, *hyr = hy + z, *ux = hyr + z, *uy = ux + z;
    for (Py_ssize_t k = 0; k < m; k++) {
        Py_ssize_t i = ids[k];
        for (int j = 0; j < PAD - 1; j++) {
            Py_ssize_t o = i * PAD + j, h = i * (PAD - 1) + j;
            double vx = R->xm[o + 1] - R->xm[o], vy = R->ym[o + 1] - R->ym[o];
            hx[h] = vx;
            hxr[h] = up((R->xr[o + 1] + R->xr[o]) + U * fabs(vx));
            hy[h] = vy;
            hyr[h] = up((R->yr[o + 1] + R->yr[o]) + U * fabs(vy));
            double norm = hypot(vx, vy);
            ux[h] = vx / norm;
            uy[h] = vy / norm;
        }
    }
}

/* a list of curve indices, each in range */
static Py_ssize_t *indices(PyObject *seq, Py_ssize_t n, Py_ssize_t *len) {
    PyObject *fast = PySequence_Fast(seq, "indices must be a sequence");
    if (!fast) return NULL;
    Py_ssize_t m = PySequence_Fast_GET_SIZE(fast);
    Py_ssize_t *out = PyMem_Malloc((m ? m : 1) * sizeof(Py_ssize_t));
    if (!out) {
        Py_DECREF(fast);
        PyErr_NoMemory();
        return NULL;
    }
    for (Py_ssize_t k = 0; k < m; k++) {
        Py_ssize_t v = PyLong_AsSsize_t(PySequence_Fast_GET_ITEM(fast, k));
        if (v == -1 && PyErr_Occurred()) goto bad;
        if (v < 0 || v >= n) {
            PyErr_SetString(PyExc_IndexError, "curve index out of range");
            goto bad;
        }
        out[k] = v;
    }
    Py_DECREF(fast);
    *len = m;
    return out;
bad:
    Py_DECREF(fast);
    PyMem_Free(out);
    return NULL;
}

static PyObject *bools(const char *v, Py_ssize_t m) {
    PyObject *out = PyList_New(m);
    if (!out) return NULL;
    for (Py_ssize_t k = 0; k < m; k++) {
        PyObject *b = v[k] ? Py_True : Py_False;
        Py_INCREF(b);
        PyList_SET_ITEM(out, k, b);
    }
    return out;
}

static PyObject *py_monotone(PyObject *self, PyObject *args) {
    PyObject *arrays, *idx;
    if (!PyArg_ParseTuple(args, "OO", &arrays, &idx)) return NULL;
    Args A;
    if (!take(arrays, &A)) return NULL;
    Py_ssize_t m, *ii = indices(idx, A.R.n, &m);
    PyObject *out = NULL;
    if (ii) {
        char *v = PyMem_Malloc(m ? m : 1);
        if (v) {
            hodographs(&A, ii, m);
            for (Py_ssize_t k = 0; k < m; k++) {
                Py_ssize_t i = ii[k];
                long long d = A.R.deg[i];
                v[k] = A.R.poly[i] && d >= 2 && d <= PAD - 1 && half_plane(&A.R, &ii[k], 1);
            }
            out = bools(v, m);
            PyMem_Free(v);
        } else {
            PyErr_NoMemory();
        }
        PyMem_Free(ii);
    }
    release(&A);
    return out;
}

static PyObject *pairs(PyObject *args, int which) {
    PyObject *arrays, *ia, *ja;
    if (!PyArg_ParseTuple(args, "OOO", &arrays, &ia, &ja)) return NULL;
    Args A;
    if (!take(arrays, &A)) return NULL;
    Py_ssize_t m, m2, *ii = indices(ia, A.R.n, &m), *jj = ii ? indices(ja, A.R.n, &m2) : NULL;
    PyObject *out = NULL;
    if (jj && m != m2) PyErr_SetString(PyExc_ValueError, "index lists of different lengths");
    else if (jj) {
        char *v = PyMem_Malloc(m ? m : 1);
        if (v) {
            const Rows *R = &A.R;
            if (which == 1) {
                hodographs(&A, ii, m);
                hodographs(&A, jj, m);
            }
            for (Py_ssize_t k = 0; k < m; k++) {
                Py_ssize_t i = ii[k], j = jj[k];
                if (which == 0) {
                    v[k] = R->ok[i] && R->ok[j] && apart(R, i, j);
                } else {
                    Py_ssize_t ids[2] = {i, j};
                    v[k] = R->poly[i] && R->poly[j] && R->ok[i] && R->ok[j] && half_plane(R, ids, 2);
                }
            }
            out = bools(v, m);
            PyMem_Free(v);
        } else {
            PyErr_NoMemory();
        }
    }
    if (ii) PyMem_Free(ii);
    if (jj) PyMem_Free(jj);
    release(&A);
    return out;
}

static PyObject *py_apart(PyObject *self, PyObject *args) { return pairs(args, 0); }
static PyObject *py_joins(PyObject *self, PyObject *args) { return pairs(args, 1); }

/* ---- CurveArrays' rows: the control points as floats, exactly where the float holds the rational ---- */

/* one coordinate (an fmpq): 1 with *v = n / d when |n| <= 2^53 and d is a power of two <= 2^62 (the
 * quotient is then exact), 0 when the fast path does not apply, -1 on an error */
static PyObject *S_P, *S_Q, *S_POINTS, *S_WEIGHTS; /* interned attribute names */

static int coordinate(PyObject *x, double *v) { return exact_float(x, S_P, S_Q, v); }


/* rows(curves, point) -> (deg, poly, exact, xm, xr, ym, yr, ends): per curve its degree, whether its weights
 * are all equal, whether every coordinate is exact, the (n, PAD) arrays of CurveArrays: the coordinates
 * (the last point repeated; NaN for a degree above PAD - 1) and their radii, 0 for an exact curve, else
 * up(U |m| + ETA); and (n, 8) int64: for an exact curve the (mantissa, exponent) of x0, y0, xn, yn (zeros
 * otherwise). ``point(p)`` -> (x, y, exact) is screen._point, called for every point outside the fast
 * path, so the floats are the ones CurveArrays computes in Python. */
static PyObject *py_rows(PyObject *self, PyObject *args) {
    PyObject *curves, *slow;
    if (!PyArg_ParseTuple(args, "OO", &curves, &slow)) return NULL;
    PyObject *fast = PySequence_Fast(curves, "curves must be a sequence");
    if (!fast) return NULL;
    PyObject *last = NULL; /* the last point of the previous curve, with its floats and exactness */
    double last_x = 0.0, last_y = 0.0;
    int last_exact = 0;
    Py_ssize_t n = PySequence_Fast_GET_SIZE(fast);
    PyObject *deg = PyBytes_FromStringAndSize(NULL, n * (Py_ssize_t)sizeof(long long));
    PyObject *poly = PyBytes_FromStringAndSize(NULL, n), *exact = PyBytes_FromStringAndSize(NULL, n);
    PyObject *vals = PyBytes_FromStringAndSize(NULL, n * 2 * PAD * (Py_ssize_t)sizeof(double));
    if (!deg || !poly || !exact || !vals) goto fail;
    long long *dg = (long long *)PyBytes_AS_STRING(deg);
    char *pl = PyBytes_AS_STRING(poly), *ex = PyBytes_AS_STRING(exact);
    double *vs = (double *)PyBytes_AS_STRING(vals);
    for (Py_ssize_t i = 0; i < n; i++) {
        PyObject *c = PySequence_Fast_GET_ITEM(fast, i);
        PyObject *pts = PyObject_GetAttr(c, S_POINTS), *ws = pts ? PyObject_GetAttr(c, S_WEIGHTS) : NULL;
        if (!pts || !ws || !PyTuple_Check(pts) || !PyTuple_Check(ws)) {
            Py_XDECREF(pts);
            Py_XDECREF(ws);
            if (!PyErr_Occurred()) PyErr_SetString(PyExc_TypeError, "a curve's points and weights must be tuples");
            goto fail;
        }
        Py_ssize_t m = PyTuple_GET_SIZE(pts);
        double *row = vs + i * 2 * PAD;
        dg[i] = m - 1;
        pl[i] = 0;
        ex[i] = 0;
        if (m > PAD || m < 1) {
            for (int k = 0; k < 2 * PAD; k++) row[k] = NAN;
            Py_DECREF(pts);
            Py_DECREF(ws);
            continue;
        }
        int same = 1;
        PyObject *w0 = PyTuple_GET_ITEM(ws, 0);
        for (Py_ssize_t k = 1; k < PyTuple_GET_SIZE(ws) && same; k++) {
            int eq = PyObject_RichCompareBool(PyTuple_GET_ITEM(ws, k), w0, Py_EQ);
            if (eq < 0) {
                Py_DECREF(pts);
                Py_DECREF(ws);
                goto fail;
            }
            same = eq;
        }
        pl[i] = (char)same;
        int all = 1;
        for (Py_ssize_t k = 0; k < m; k++) {
            PyObject *pt = PyTuple_GET_ITEM(pts, k);
            if (k == 0 && pt == last) { /* consecutive segments share their joint point: read once */
                row[0] = last_x;
                row[1] = last_y;
                all = last_exact;
                continue;
            }
            int okx = -1, oky = -1;
            if (PyTuple_Check(pt) && PyTuple_GET_SIZE(pt) == 2) {
                okx = coordinate(PyTuple_GET_ITEM(pt, 0), &row[2 * k]);
                oky = okx < 0 ? -1 : coordinate(PyTuple_GET_ITEM(pt, 1), &row[2 * k + 1]);
            }
            if (okx < 0 || oky < 0) PyErr_Clear();
            if (okx != 1 || oky != 1) {
                PyObject *r = PyObject_CallOneArg(slow, pt);
                if (!r || !PyTuple_Check(r) || PyTuple_GET_SIZE(r) != 3) {
                    Py_XDECREF(r);
                    Py_DECREF(pts);
                    Py_DECREF(ws);
                    if (!PyErr_Occurred()) PyErr_SetString(PyExc_TypeError, "point() must give (x, y, exact)");
                    goto fail;
                }
                row[2 * k] = PyFloat_AsDouble(PyTuple_GET_ITEM(r, 0));
                row[2 * k + 1] = PyFloat_AsDouble(PyTuple_GET_ITEM(r, 1));
                int e = PyObject_IsTrue(PyTuple_GET_ITEM(r, 2));
                Py_DECREF(r);
                if (PyErr_Occurred()) {
                    Py_DECREF(pts);
                    Py_DECREF(ws);
                    goto fail;
                }
                all = all && e;
                if (k == m - 1) last_exact = e;
            } else if (k == m - 1) {
                last_exact = 1;
            }
        }
        Py_XDECREF(last); /* a strong reference: the object cannot be freed and its address reused */
        last = PyTuple_GET_ITEM(pts, m - 1);
        if (PyTuple_CheckExact(last)) {  /* immutable: the same object has the same values */
            Py_INCREF(last);
            last_x = row[2 * (m - 1)];
            last_y = row[2 * (m - 1) + 1];
        } else {
            last = NULL;
        }
        ex[i] = (char)all;
        for (Py_ssize_t k = m; k < PAD; k++) {
            row[2 * k] = row[2 * (m - 1)];
            row[2 * k + 1] = row[2 * (m - 1) + 1];
        }
        Py_DECREF(pts);
        Py_DECREF(ws);
    }
    Py_DECREF(fast);
    Py_XDECREF(last);
    last = NULL;
    PyObject *arr[4];
    for (int a = 0; a < 4; a++) arr[a] = PyBytes_FromStringAndSize(NULL, n * PAD * (Py_ssize_t)sizeof(double));
    if (!arr[0] || !arr[1] || !arr[2] || !arr[3]) {
        for (int a = 0; a < 4; a++) Py_XDECREF(arr[a]);
        fast = NULL;
        goto fail;
    }
    PyObject *ends = PyBytes_FromStringAndSize(NULL, n * 8 * (Py_ssize_t)sizeof(long long));
    if (!ends) {
        for (int a = 0; a < 4; a++) Py_DECREF(arr[a]);
        fast = NULL;
        goto fail;
    }
    long long *es = (long long *)PyBytes_AS_STRING(ends);
    for (Py_ssize_t i = 0; i < n; i++) { /* the states of the end points' coordinates of an exact curve */
        const double *row = vs + i * 2 * PAD;
        int last = (int)(dg[i] < PAD ? dg[i] : 0);
        double c[4] = {row[0], row[1], row[2 * last], row[2 * last + 1]};
        for (int k = 0; k < 4; k++) {
            long long m = 0, e = 0;
            if (ex[i]) mantissa_exponent(c[k], &m, &e);
            es[i * 8 + 2 * k] = m;
            es[i * 8 + 2 * k + 1] = e;
        }
    }
    double *xm = (double *)PyBytes_AS_STRING(arr[0]), *xr = (double *)PyBytes_AS_STRING(arr[1]);
    double *ym = (double *)PyBytes_AS_STRING(arr[2]), *yr = (double *)PyBytes_AS_STRING(arr[3]);
    for (Py_ssize_t i = 0; i < n; i++) {
        for (int k = 0; k < PAD; k++) {
            double x = vs[i * 2 * PAD + 2 * k], y = vs[i * 2 * PAD + 2 * k + 1];
            xm[i * PAD + k] = x;
            ym[i * PAD + k] = y;
            xr[i * PAD + k] = ex[i] ? 0.0 : ((U * fabs(x) + ETA) + UP_C) * UP_K;
            yr[i * PAD + k] = ex[i] ? 0.0 : ((U * fabs(y) + ETA) + UP_C) * UP_K;
        }
    }
    Py_DECREF(vals);
    return Py_BuildValue("(NNNNNNNN)", deg, poly, exact, arr[0], arr[1], arr[2], arr[3], ends);
fail:
    Py_XDECREF(last);
    Py_XDECREF(fast);
    Py_XDECREF(deg);
    Py_XDECREF(poly);
    Py_XDECREF(exact);
    Py_XDECREF(vals);
    return NULL;
}

static PyMethodDef methods[] = {
    {"rows", py_rows, METH_VARARGS, "CurveArrays' rows in C: rows(curves, point) -> (deg, poly, exact, xm, xr, ym, yr, ends)."},
    {"monotone", py_monotone, METH_VARARGS, "SmallScreens.monotone in C: monotone(arrays, idx) -> [bool]."},
    {"apart", py_apart, METH_VARARGS, "SmallScreens.apart in C: apart(arrays, ii, jj) -> [bool]."},
    {"joins_h1", py_joins, METH_VARARGS, "SmallScreens.joins_h1 in C: joins_h1(arrays, ii, jj) -> [bool]."},
    {NULL, NULL, 0, NULL}};

static struct PyModuleDef module = {PyModuleDef_HEAD_INIT, "_cscreen", "Compiled small-job screens.", -1, methods};

PyMODINIT_FUNC PyInit__cscreen(void) {
    S_P = PyUnicode_InternFromString("p");
    S_Q = PyUnicode_InternFromString("q");
    S_POINTS = PyUnicode_InternFromString("points");
    S_WEIGHTS = PyUnicode_InternFromString("weights");
    if (!S_P || !S_Q || !S_POINTS || !S_WEIGHTS) return NULL;
    return PyModule_Create(&module);
}
