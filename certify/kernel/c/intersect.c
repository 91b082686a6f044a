/* The float filter of certify.intersect in C: the algorithm of floatsearch.py (read its docstring for
 * the soundness argument), with the same float operations in the same order, so that both give the
 * same Outcome; and the rigorous Krawczyk test in float64 ball arithmetic of floatproof.py (read its
 * docstring for the argument: the ball operations, the lemma behind up(), the Krawczyk theorem), again
 * operation for operation, so that both prove the same boxes with the same floats. Built by `pip install` when a C compiler is present (optional: floatsearch.py is the
 * fallback). Compile without contraction of a*b+c into fused multiply-adds (-ffp-contract=off): the
 * error analysis and the equality with numpy assume every operation is rounded separately. */
#define PY_SSIZE_T_CLEAN
#include <Python.h>
#include "fp.h"
#include "exact.h"
#include <math.h>
#include <stdlib.h>
#include <string.h>

#define NMAX CERTIFY_MAX_DEGREE /* degree cap (certify.kernel.backend; the caller's Python path beyond) */

typedef struct { double m, r; } Ball;

typedef struct {
    int n;
    Ball c[NMAX + 1];  /* coefficient balls (c_i, e) */
    Ball dd[NMAX];     /* balls of n (n - 1) (c_{i+2} - 2 c_{i+1} + c_i) */
} BallPoly;

typedef struct {
    int n, poly, code;
    double flat;         /* polynomial flat factor */
    double e0, ew0, dxy, dw;
    int nthr;
    double thr[8];
    double bx[NMAX + 1], bxd[NMAX], by[NMAX + 1], byd[NMAX], bw[NMAX + 1], bwd[NMAX];
    BallPoly bp[3];  /* X, Y, W (W unused for a polynomial curve: W = 1) */
} Curve;

typedef struct {
    double t0, t1;
    double gen;
    long off;  /* offset of X, Y, W (3 (n+1) doubles) and x, y (2 (n+1)) in the curve's storage */
    long kid;  /* index of the left child, -1 when not split yet */
    /* geometry */
    int valid, resolved, flat;
    double ex, xlo, xhi, ylo, yhi, x0, y0, vx, vy, av, cmin, cmax, cerr;
} Piece;

typedef struct {
    Curve c;
    Piece *p;
    long np, capp;
    double *d; /* per piece: X, Y, W, x, y, each n+1 */
    long nd, capd;
} Table;

/* the error model (certify.kernel.fp, via the generated fp.h) */
static const double P_SAFE = CERTIFY_SAFE, P_U = CERTIFY_U, P_ETA = CERTIFY_ETA, P_GAMMA2 = CERTIFY_GAMMA2;
static double P_FLAT, P_MINW, P_RESOLVE, P_CLAIM;
static long P_MAXALIVE;
static const double SPLITS[7] = {1.0 / 16, 1.0 / 8, 1.0 / 4, 1.0 / 2, 3.0 / 4, 7.0 / 8, 15.0 / 16};

static int grow(void **buf, long *cap, long need, size_t size) {
    if (need <= *cap) return 0;
    long c = *cap ? *cap : 64;
    while (c < need) c *= 2;
    void *nb = realloc(*buf, (size_t)c * size);
    if (!nb) return -1;
    *buf = nb;
    *cap = c;
    return 0;
}

static long stride(const Table *T) { return 5L * (T->c.n + 1); }

static double *X_of(Table *T, long i) { return T->d + T->p[i].off; }

static void geometry(Table *T, long i) {
    Curve *c = &T->c;
    Piece *P = &T->p[i];
    int n = c->n, m = n + 1, k;
    double *X = X_of(T, i), *Y = X + m, *W = Y + m, *x = W + m, *y = x + m;
    double e = (c->e0 + P->gen * c->dxy) * P_SAFE;
    int valid = P->gen * n <= CERTIFY_MAX_LEVELS; /* deeper pieces: the error bounds do not hold */
    double ex;
    if (c->poly) {
        for (k = 0; k < m; k++) { x[k] = X[k]; y[k] = Y[k]; }
        ex = valid ? e : INFINITY;
    } else {
        double ew = (c->ew0 + P->gen * c->dw) * P_SAFE;
        double mx = 0;
        for (k = 0; k < m; k++) if (!(W[k] - ew > 0)) valid = 0;
        for (k = 0; k < m; k++) {
            x[k] = X[k] / W[k];
            y[k] = Y[k] / W[k];
        }
        if (valid) {
            for (k = 0; k < m; k++) {
                double ax = fmax(fabs(x[k]), fabs(y[k]));
                double den = W[k] - ew;
                double v = (e + ax * ew) / den + P_U * ax;
                if (k == 0 || v > mx) mx = v;
            }
            ex = mx * P_SAFE + P_ETA;
        } else {
            ex = INFINITY;
        }
    }
    P->valid = valid;
    P->ex = ex;
    if (!valid) {
        P->xlo = P->ylo = -INFINITY;
        P->xhi = P->yhi = INFINITY;
        P->resolved = P->flat = 0;
        return;
    }
    double xmin = x[0], xmax = x[0], ymin = y[0], ymax = y[0];
    for (k = 1; k < m; k++) {
        if (x[k] < xmin) xmin = x[k];
        if (x[k] > xmax) xmax = x[k];
        if (y[k] < ymin) ymin = y[k];
        if (y[k] > ymax) ymax = y[k];
    }
    P->xlo = nextafter(xmin - ex, -INFINITY);
    P->xhi = nextafter(xmax + ex, INFINITY);
    P->ylo = nextafter(ymin - ex, -INFINITY);
    P->yhi = nextafter(ymax + ex, INFINITY);
    double x0 = x[0], y0 = y[0], vx = x[n] - x0, vy = y[n] - y0;
    P->x0 = x0; P->y0 = y0; P->vx = vx; P->vy = vy;
    P->av = fabs(vx) + fabs(vy);
    double cmin = 0, cmax = 0, smax = 0, dm = 0;
    for (k = 0; k < m; k++) {
        double dx = x[k] - x0, dy = y[k] - y0;
        double cc = vx * dy - vy * dx;
        double S = fabs(vx) * fabs(dy) + fabs(vy) * fabs(dx);
        if (k == 0 || cc < cmin) cmin = cc;
        if (k == 0 || cc > cmax) cmax = cc;
        if (k == 0 || S > smax) smax = S;
        if (k == 0 || fabs(cc) > dm) dm = fabs(cc);
    }
    P->cmin = cmin; P->cmax = cmax;
    P->cerr = (P->av * ex + 4 * P_U * smax + 2 * P_ETA) * P_SAFE;
    double v2 = vx * vx + vy * vy;
    double extent = fmax(P->xhi - P->xlo, P->yhi - P->ylo);
    P->resolved = (ex * P_RESOLVE <= extent) && (P->t1 - P->t0 >= P_MINW);
    double factor;
    if (c->poly) {
        factor = c->flat;
    } else if (c->code == 0 || n < 2) {
        factor = 1.0;
    } else {
        double inner = W[1];
        for (k = 2; k < n; k++) if (W[k] > inner) inner = W[k];
        double kk = fmax(W[0], W[n]) * inner / (W[0] * W[n]) * (pow(2.0, n - 1) - 1);
        factor = fmin(kk / (1 + kk), 1.0);
    }
    P->flat = (v2 > 0) && (factor * dm <= P_FLAT * v2);
}

static long add_piece(Table *T, double t0, double t1, double gen) {
    if (grow((void **)&T->p, &T->capp, T->np + 1, sizeof(Piece))) return -1;
    if (grow((void **)&T->d, &T->capd, T->nd + stride(T), sizeof(double))) return -1;
    Piece *P = &T->p[T->np];
    memset(P, 0, sizeof(Piece));
    P->t0 = t0; P->t1 = t1; P->gen = gen; P->off = T->nd; P->kid = -1;
    T->nd += stride(T);
    return T->np++;
}

/* split piece i (once): children at kid, kid + 1 */
static int split(Table *T, long i) {
    Curve *c = &T->c;
    int n = c->n, m = n + 1, k, r, q;
    double sig = 0.5;
    {
        double *W = X_of(T, i) + 2 * m;
        if (!c->poly) {
            double w0 = W[0], wn = W[n];
            double rr = wn / w0;
            int idx = 0;
            for (k = 0; k < c->nthr; k++) idx += rr < c->thr[k];
            sig = (w0 > 0 && wn > 0) ? SPLITS[idx] : 0.5;
        }
    }
    double t0 = T->p[i].t0, t1 = T->p[i].t1, gen = T->p[i].gen + 1;
    double tm = t0 + sig * (t1 - t0);
    long L = add_piece(T, t0, tm, gen);
    if (L < 0) return -1;
    long R = add_piece(T, tm, t1, gen);
    if (R < 0) return -1;
    T->p[i].kid = L;
    double rs = 1.0 - sig;
    double row[NMAX + 1];
    int ncomp = c->poly ? 2 : 3;
    for (q = 0; q < ncomp; q++) {
        double *src = X_of(T, i) + q * m, *dl = X_of(T, L) + q * m, *dr = X_of(T, R) + q * m;
        for (k = 0; k < m; k++) row[k] = src[k];
        dl[0] = row[0];
        dr[n] = row[n];
        for (r = 1; r <= n; r++) {
            for (k = 0; k + r <= n; k++) row[k] = rs * row[k] + sig * row[k + 1];
            dl[r] = row[0];
            dr[n - r] = row[n - r];
        }
    }
    if (c->poly) { /* W = 1 */
        for (k = 0; k < m; k++) { X_of(T, L)[2 * m + k] = 1.0; X_of(T, R)[2 * m + k] = 1.0; }
    }
    geometry(T, L);
    geometry(T, R);
    return 0;
}

static double bern(const double *cf, int m, double t) {
    int i;
    if (m == 0) return cf[0];
    double r = 1.0 - t, u, acc, base;
    if (t <= 0.5) {
        u = t / r;
        acc = cf[m];
        for (i = 1; i <= m; i++) acc = acc * u + cf[m - i];
        base = r;
    } else {
        u = r / t;
        acc = cf[0];
        for (i = 1; i <= m; i++) acc = acc * u + cf[i];
        base = t;
    }
    double p = base;
    for (i = 0; i < m - 1; i++) p = p * base;
    return acc * p;
}

static void values(const Curve *c, double t, double *v) {
    int n = c->n;
    v[0] = bern(c->bx, n, t);
    v[1] = bern(c->by, n, t);
    v[3] = bern(c->bxd, n - 1, t);
    v[4] = bern(c->byd, n - 1, t);
    if (c->poly) {
        v[2] = 1.0;
        v[5] = 0.0;
    } else {
        v[2] = bern(c->bw, n, t);
        v[5] = bern(c->bwd, n - 1, t);
    }
}

static int newton(const Curve *A, const Curve *B, double *pt, double *ps, double wa, double wb) {
    double t = *pt, s = *ps, et = 1e-14 + 1e-9 * wa, es = 1e-14 + 1e-9 * wb, last = INFINITY;
    double va[6], vb[6];
    int k;
    for (k = 0; k < 10; k++) {
        values(A, t, va);
        values(B, s, vb);
        double xa = va[0], ya = va[1], wwa = va[2], dxa = va[3], dya = va[4], dwa = va[5];
        double xb = vb[0], yb = vb[1], wwb = vb[2], dxb = vb[3], dyb = vb[4], dwb = vb[5];
        double f0 = xa * wwb - xb * wwa, f1 = ya * wwb - yb * wwa;
        double a = dxa * wwb - xb * dwa, b = xa * dwb - dxb * wwa;
        double c = dya * wwb - yb * dwa, d = ya * dwb - dyb * wwa;
        double det = a * d - b * c;
        double scale = (fabs(a) + fabs(c)) * (fabs(b) + fabs(d));
        if (!(fabs(det) > 1e-14 * scale) || scale == 0) return 0;
        double dt = (d / det) * f0 + (-b / det) * f1;
        double ds = (-c / det) * f0 + (a / det) * f1;
        t = t - dt;
        s = s - ds;
        if (!(isfinite(t) && isfinite(s))) return 0;
        if (fabs(dt) <= et && fabs(ds) <= es) {
            *pt = t;
            *ps = s;
            return 1;
        }
        double size = fabs(dt) / wa + fabs(ds) / wb;
        if (k >= 2 && size > 0.25 * last) return 0;
        last = size;
    }
    return 0;
}

static double radius(const Curve *c, double t, double width) {
    if (c->poly) return width;
    double W = bern(c->bw, c->n, t), dW = bern(c->bwd, c->n - 1, t);
    if (dW != 0 && W > 0) return fmin(width, 0.25 * W / fabs(dW));
    return width;
}

static void jacobian(const Curve *A, const Curve *B, double t, double s, double *J) {
    double va[6], vb[6];
    values(A, t, va);
    values(B, s, vb);
    double xa = va[0], ya = va[1], wwa = va[2], dxa = va[3], dya = va[4], dwa = va[5];
    double xb = vb[0], yb = vb[1], wwb = vb[2], dxb = vb[3], dyb = vb[4], dwb = vb[5];
    J[0] = dxa * wwb - xb * dwa;
    J[1] = xa * dwb - dxb * wwa;
    J[2] = dya * wwb - yb * dwa;
    J[3] = ya * dwb - dyb * wwa;
}

static int contracting(const Curve *A, const Curve *B, double t, double s, double rt, double rs) {
    double J[4];
    int p, q;
    jacobian(A, B, t, s, J);
    double a = J[0], b = J[1], c = J[2], d = J[3];
    double det = a * d - b * c;
    if (det == 0 || !isfinite(det)) return 0;
    double y00 = d / det, y01 = -b / det, y10 = -c / det, y11 = a / det;
    for (p = 0; p < 2; p++)
        for (q = 0; q < 2; q++) {
            double dt = p ? rt : -rt, ds = q ? rs : -rs;
            jacobian(A, B, t + dt, s + ds, J);
            a = J[0]; b = J[1]; c = J[2]; d = J[3];
            double m00 = 1 - (y00 * a + y01 * c), m01 = -(y00 * b + y01 * d);
            double m10 = -(y10 * a + y11 * c), m11 = 1 - (y10 * b + y11 * d);
            double qt = fabs(m00) + fabs(m01) * (rs / rt);
            double qs = fabs(m10) * (rt / rs) + fabs(m11);
            if (!(qt <= 0.25 && qs <= 0.25)) return 0;
        }
    return 1;
}

typedef struct { double tlo, thi, slo, shi, t, s; } Claim;

/* ---- rigorous Krawczyk in float64 ball arithmetic (floatproof.py) ---------------------------------- */

static const double UP_C = CERTIFY_UP_C, UP_K = CERTIFY_UP_K, JUMP = 0x1p-40;
#define TIGHTEN 4
static const Ball BONE = {1.0, 0.0}, BZERO = {0.0, 0.0};

static double up(double x) { return (x + UP_C) * UP_K; }

static Ball mkball(double m, double r) {
    Ball b;
    b.m = m;
    b.r = r;
    return b;
}

static Ball badd(Ball a, Ball b) {
    double m = a.m + b.m;
    return mkball(m, up((a.r + b.r) + P_U * fabs(m)));
}

static Ball bsub(Ball a, Ball b) {
    double m = a.m - b.m;
    return mkball(m, up((a.r + b.r) + P_U * fabs(m)));
}

static Ball bmul(Ball a, Ball b) {
    double m = a.m * b.m;
    return mkball(m, up(((fabs(a.m) * b.r + a.r * fabs(b.m)) + a.r * b.r) + (P_U * fabs(m) + P_ETA)));
}

static void ballpoly_init(BallPoly *P, const double *c, int n, double e) {
    int i;
    Ball k = mkball((double)(n * (n - 1)), 0.0);
    P->n = n;
    for (i = 0; i <= n; i++) P->c[i] = mkball(c[i], e);
    for (i = 0; i + 2 <= n; i++)
        P->dd[i] = bmul(k, bsub(bsub(P->c[i + 2], P->c[i + 1]), bsub(P->c[i + 1], P->c[i])));
}

/* p(m), p'(m), p(T), p'(T) for the ball T = (m, r) */
static void ballpoly_at(const BallPoly *P, double m, double r, Ball *v, Ball *d, Ball *V, Ball *D) {
    int n = P->n, len = n + 1, i;
    Ball row[NMAX + 1];
    Ball T = mkball(m, 0.0), R = bsub(BONE, T), dv = BZERO, p2 = BZERO, rad = mkball(0.0, r);
    for (i = 0; i < len; i++) row[i] = P->c[i];
    while (len > 1) {
        if (len == 2) dv = bmul(mkball((double)n, 0.0), bsub(row[1], row[0]));
        for (i = 0; i < len - 1; i++) row[i] = badd(bmul(R, row[i]), bmul(T, row[i + 1]));
        len--;
    }
    *v = row[0];
    if (n >= 2) {
        Ball Tb = mkball(m, r), Rb = bsub(BONE, Tb);
        len = n - 1;
        for (i = 0; i < len; i++) row[i] = P->dd[i];
        while (len > 1) {
            for (i = 0; i < len - 1; i++) row[i] = badd(bmul(Rb, row[i]), bmul(Tb, row[i + 1]));
            len--;
        }
        p2 = row[0];
    }
    *d = dv;
    *D = badd(dv, bmul(p2, rad));
    *V = badd(*v, bmul(*D, rad));
}

/* point values (x, y, w), box values (X, Y, W) and box derivatives (X', Y', W') of a curve */
static void ballcurve_at(const Curve *c, double m, double r, Ball *pt, Ball *box, Ball *dbox) {
    Ball d;
    ballpoly_at(&c->bp[0], m, r, &pt[0], &d, &box[0], &dbox[0]);
    ballpoly_at(&c->bp[1], m, r, &pt[1], &d, &box[1], &dbox[1]);
    if (c->poly) {
        pt[2] = BONE;
        box[2] = BONE;
        dbox[2] = BZERO;
    } else {
        ballpoly_at(&c->bp[2], m, r, &pt[2], &d, &box[2], &dbox[2]);
    }
}

static int kstep(const Curve *A, const Curve *B, double mt, double rt, double ms, double rs, const double *Y,
                 Ball *kt, Ball *ks) {
    Ball pa[3], Ta[3], Da[3], pb[3], Tb[3], Db[3];
    ballcurve_at(A, mt, rt, pa, Ta, Da);
    ballcurve_at(B, ms, rs, pb, Tb, Db);
    Ball f0 = bsub(bmul(pa[0], pb[2]), bmul(pb[0], pa[2]));
    Ball f1 = bsub(bmul(pa[1], pb[2]), bmul(pb[1], pa[2]));
    Ball j00 = bsub(bmul(Da[0], Tb[2]), bmul(Tb[0], Da[2]));
    Ball j01 = bsub(bmul(Ta[0], Db[2]), bmul(Db[0], Ta[2]));
    Ball j10 = bsub(bmul(Da[1], Tb[2]), bmul(Tb[1], Da[2]));
    Ball j11 = bsub(bmul(Ta[1], Db[2]), bmul(Db[1], Ta[2]));
    Ball y00 = mkball(Y[0], 0.0), y01 = mkball(Y[1], 0.0), y10 = mkball(Y[2], 0.0), y11 = mkball(Y[3], 0.0);
    Ball g0 = badd(bmul(y00, f0), bmul(y01, f1));
    Ball g1 = badd(bmul(y10, f0), bmul(y11, f1));
    Ball m00 = bsub(BONE, badd(bmul(y00, j00), bmul(y01, j10)));
    Ball n01 = badd(bmul(y00, j01), bmul(y01, j11));
    Ball n10 = badd(bmul(y10, j00), bmul(y11, j10));
    Ball m11 = bsub(BONE, badd(bmul(y10, j01), bmul(y11, j11)));
    Ball Rt = mkball(0.0, rt), Rs = mkball(0.0, rs);
    *kt = bsub(badd(bsub(mkball(mt, 0.0), g0), bmul(m00, Rt)), bmul(n01, Rs));
    *ks = badd(bsub(bsub(mkball(ms, 0.0), g1), bmul(n10, Rt)), bmul(m11, Rs));
    int wpos = Ta[2].m > Ta[2].r && Tb[2].m > Tb[2].r;
    int inside = up(fabs(kt->m - mt) + kt->r) < rt && up(fabs(ks->m - ms) + ks->r) < rs;
    return wpos && inside;
}

static double lo_of(Ball b) { return nextafter(b.m - b.r, -INFINITY); }
static double hi_of(Ball b) { return nextafter(b.m + b.r, INFINITY); }

static Ball ball_of(double lo, double hi) {
    double m = 0.5 * lo + 0.5 * hi, a = hi - m, b = m - lo;
    return mkball(m, up(a > b ? a : b));
}

static void meet(double lo, double hi, Ball k, double *nlo, double *nhi) {
    double klo = lo_of(k), khi = hi_of(k);
    *nlo = klo > lo ? klo : lo;
    *nhi = khi < hi ? khi : hi;
}

static int inverse(const double *J, double *Y) {
    double a = J[0], b = J[1], c = J[2], d = J[3];
    double det = a * d - b * c;
    double scale = (fabs(a) + fabs(c)) * (fabs(b) + fabs(d));
    if (!(fabs(det) > 1e-14 * scale) || scale == 0 || det != det) return 0;
    Y[0] = d / det;
    Y[1] = -b / det;
    Y[2] = -c / det;
    Y[3] = a / det;
    return 1;
}

/* the curve moved by (-cx, -cy) (floatproof.BallCurve.moved): balls of X_i - cx W_i, Y_i - cy W_i; only the
 * fields ballcurve_at reads are set */
static void moved(const Curve *c, double cx, double cy, Curve *out) {
    int i, k, n = c->n;
    double v[2] = {cx, cy};
    Ball kk = mkball((double)(n * (n - 1)), 0.0);
    out->n = n;
    out->poly = c->poly;
    if (!c->poly) out->bp[2] = c->bp[2];
    for (k = 0; k < 2; k++) {
        BallPoly *P = &out->bp[k];
        P->n = n;
        for (i = 0; i <= n; i++)
            P->c[i] = c->poly ? bsub(c->bp[k].c[i], mkball(v[k], 0.0))
                              : bsub(c->bp[k].c[i], bmul(mkball(v[k], 0.0), c->bp[2].c[i]));
        for (i = 0; i + 2 <= n; i++)
            P->dd[i] = bmul(kk, bsub(bsub(P->c[i + 2], P->c[i + 1]), bsub(P->c[i + 1], P->c[i])));
    }
}

/* both curves moved by the float point of A at t (floatproof._near); 0 (not moved) when it is not finite */
static int near(const Curve *A, const Curve *B, double t, Curve *An, Curve *Bn) {
    Ball pt[3], box[3], dbox[3];
    ballcurve_at(A, t, 0.0, pt, box, dbox);
    double cx = pt[0].m / pt[2].m, cy = pt[1].m / pt[2].m;
    if (!(isfinite(cx) && isfinite(cy))) return 0;
    moved(A, cx, cy, An);
    moved(B, cx, cy, Bn);
    return 1;
}

/* prove the claim box; out: 16 floats (see floatproof.prove). 1 when proved. */
static int prove(const Curve *A, const Curve *B, const Claim *C, double *out) {
    double J[4], Y[4], t = C->t, s = C->s, a1, a2, rt, rs, elo, ehi, flo, fhi;
    Ball kt, ks;
    int k;
    jacobian(A, B, t, s, J);
    if (!inverse(J, Y)) return 0;
    a1 = t - C->tlo; a2 = C->thi - t;
    rt = up(a1 > a2 ? a1 : a2);
    a1 = s - C->slo; a2 = C->shi - s;
    rs = up(a1 > a2 ? a1 : a2);
    if (!kstep(A, B, t, rt, s, rs, Y, &kt, &ks)) return 0;
    meet(lo_of(mkball(t, rt)), hi_of(mkball(t, rt)), kt, &elo, &ehi);
    meet(lo_of(mkball(s, rs)), hi_of(mkball(s, rs)), ks, &flo, &fhi);
    if (ehi - elo > 2 * JUMP || fhi - flo > 2 * JUMP) {
        Ball jt = mkball(t, JUMP), js = mkball(s, JUMP);
        if (elo < lo_of(jt) && hi_of(jt) < ehi && flo < lo_of(js) && hi_of(js) < fhi) {
            if (kstep(A, B, t, JUMP, s, JUMP, Y, &kt, &ks)) {
                meet(lo_of(jt), hi_of(jt), kt, &elo, &ehi);
                meet(lo_of(js), hi_of(js), ks, &flo, &fhi);
            }
        }
    }
    Curve An, Bn;
    const Curve *A1 = A, *B1 = B;
    if (near(A, B, ball_of(elo, ehi).m, &An, &Bn)) { A1 = &An; B1 = &Bn; }
    for (k = 0; k < TIGHTEN; k++) {
        Ball bt = ball_of(elo, ehi), bs = ball_of(flo, fhi);
        double nlo, nhi, mlo, mhi;
        kstep(A1, B1, bt.m, bt.r, bs.m, bs.r, Y, &kt, &ks);
        if (!(isfinite(kt.m) && isfinite(kt.r) && isfinite(ks.m) && isfinite(ks.r))) break;
        meet(elo, ehi, kt, &nlo, &nhi);
        meet(flo, fhi, ks, &mlo, &mhi);
        if (!(nlo <= nhi && mlo <= mhi)) break;
        int progress = (nhi - nlo) < 0.75 * (ehi - elo) || (mhi - mlo) < 0.75 * (fhi - flo);
        elo = nlo; ehi = nhi; flo = mlo; fhi = mhi;
        if (!progress) break;
    }
    {
        Ball bt = ball_of(elo, ehi), bs = ball_of(flo, fhi), pt[3], box[3], dbox[3];
        out[0] = elo; out[1] = ehi; out[2] = flo; out[3] = fhi;
        ballcurve_at(A, bt.m, bt.r, pt, box, dbox);
        for (k = 0; k < 3; k++) { out[4 + 2 * k] = box[k].m; out[5 + 2 * k] = box[k].r; }
        ballcurve_at(B, bs.m, bs.r, pt, box, dbox);
        for (k = 0; k < 3; k++) { out[10 + 2 * k] = box[k].m; out[11 + 2 * k] = box[k].r; }
    }
    return 1;
}

static int strip_prune(Table *TA, long i, Table *TB, long j) {
    Piece *A = &TA->p[i], *B = &TB->p[j];
    if (!(A->valid && B->valid)) return 0;
    int m = TB->c.n + 1, k;
    double *x = X_of(TB, j) + 3 * m, *y = x + m;
    double vx = A->vx, vy = A->vy, x0 = A->x0, y0 = A->y0;
    double lo = 0, hi = 0, smax = 0;
    for (k = 0; k < m; k++) {
        double dx = x[k] - x0, dy = y[k] - y0;
        double c = vx * dy - vy * dx;
        double S = fabs(vx) * fabs(dy) + fabs(vy) * fabs(dx);
        if (k == 0 || c < lo) lo = c;
        if (k == 0 || c > hi) hi = c;
        if (k == 0 || S > smax) smax = S;
    }
    double err_b = (A->av * B->ex + 4 * P_U * smax + 2 * P_ETA) * P_SAFE;
    double margin = (A->cerr + err_b) * P_SAFE;
    return ((lo - A->cmax) > margin) || ((A->cmin - hi) > margin);
}

static int inside(double t0, double t1, double s0, double s1, const Claim *C, long nc) {
    long k;
    for (k = 0; k < nc; k++)
        if (C[k].tlo <= t0 && t1 <= C[k].thi && C[k].slo <= s0 && s1 <= C[k].shi) return 1;
    return 0;
}

static int depth_of(double w) {
    int e;
    double m = frexp(w, &e);
    return -e + (m == 0.5);
}

static int read_list(PyObject *o, double *out, int cap, int *len) {
    PyObject *seq = PySequence_Fast(o, "expected a sequence of floats");
    if (!seq) return -1;
    Py_ssize_t n = PySequence_Fast_GET_SIZE(seq), k;
    if (n > cap) {
        Py_DECREF(seq);
        PyErr_SetString(PyExc_ValueError, "degree too high for the kernel");
        return -1;
    }
    for (k = 0; k < n; k++) {
        out[k] = PyFloat_AsDouble(PySequence_Fast_GET_ITEM(seq, k));
        if (out[k] == -1.0 && PyErr_Occurred()) {
            Py_DECREF(seq);
            return -1;
        }
    }
    *len = (int)n;
    Py_DECREF(seq);
    return 0;
}

/* curve spec: (n, poly, code, flat, e0, ew0, dxy, dw, thresholds, X, Y, W or None, bv, bd) with bv, bd
 * the binomials C(n, i) and n C(n-1, i) as floats (floats.binomials): the tables of bern() are their
 * products with the coefficients, computed here as floats.bernstein_tables does */
static PyObject *tuple_of(int n, const double *v) {
    PyObject *t = PyTuple_New(n);
    int k;
    if (!t) return NULL;
    for (k = 0; k < n; k++) PyTuple_SET_ITEM(t, k, PyFloat_FromDouble(v[k]));
    return t;
}

static int append_tuple(PyObject *list, int n, const double *v) {
    PyObject *t = tuple_of(n, v);
    if (!t) return -1;
    int r = PyList_Append(list, t);
    Py_DECREF(t);
    return r;
}

static void tables(const double *c, int n, const double *bv, const double *bd, double *val, double *der) {
    int i;
    for (i = 0; i <= n; i++) val[i] = bv[i] * c[i];
    for (i = 0; i < n; i++) der[i] = bd[i] * (c[i + 1] - c[i]);
}

static int parse_curve(PyObject *spec, Table *T) {
    Curve *c = &T->c;
    PyObject *thr, *X, *Y, *W, *bvo, *bdo;
    int len, k, m;
    double bv[NMAX + 1], bd[NMAX];
    if (!PyArg_ParseTuple(spec, "iiidddddOOOOOO", &c->n, &c->poly, &c->code, &c->flat, &c->e0, &c->ew0,
                          &c->dxy, &c->dw, &thr, &X, &Y, &W, &bvo, &bdo))
        return -1;
    if (c->n < 1 || c->n > NMAX) {
        PyErr_SetString(PyExc_ValueError, "degree out of the kernel's range");
        return -1;
    }
    m = c->n + 1;
    if (read_list(thr, c->thr, 8, &c->nthr)) return -1;
    if (read_list(bvo, bv, NMAX + 1, &len) || len != m || read_list(bdo, bd, NMAX, &len) || len != c->n) {
        if (!PyErr_Occurred()) PyErr_SetString(PyExc_ValueError, "binomial tables of the wrong length");
        return -1;
    }
    long r = add_piece(T, 0.0, 1.0, 0.0);
    if (r < 0) {
        PyErr_NoMemory();
        return -1;
    }
    double *d = X_of(T, r);
    if (read_list(X, d, NMAX + 1, &len) || len != m) goto bad;
    if (read_list(Y, d + m, NMAX + 1, &len) || len != m) goto bad;
    if (c->poly) {
        for (k = 0; k < m; k++) d[2 * m + k] = 1.0;
    } else {
        if (read_list(W, d + 2 * m, NMAX + 1, &len) || len != m) goto bad;
        tables(d + 2 * m, c->n, bv, bd, c->bw, c->bwd);
    }
    tables(d, c->n, bv, bd, c->bx, c->bxd);
    tables(d + m, c->n, bv, bd, c->by, c->byd);
    ballpoly_init(&c->bp[0], d, c->n, c->e0);
    ballpoly_init(&c->bp[1], d + m, c->n, c->e0);
    if (!c->poly) ballpoly_init(&c->bp[2], d + 2 * m, c->n, c->ew0);
    geometry(T, r);
    return 0;
bad:
    if (!PyErr_Occurred()) PyErr_SetString(PyExc_ValueError, "coefficient lists of the wrong length");
    return -1;
}

typedef struct { long pairs, box, strip, excl, newton, claims, sub, levels; } Stats;

/* The level loop of the float search on the root pieces of TA, TB; the claims are appended to *pC (its first
 * *pnc entries: the exclusion boxes). Stubborn and leftover pairs are appended to the lists stub and left;
 * when these are NULL (the batch) the search stops at the first such pair, or at the pair budget, and
 * returns 1. Returns 0 when done, -1 on an error (exception set). */
static int search_core(Table *TA_, Table *TB_, double leaf_w, int cap, Claim **pC, long *pnc, long *capc,
                       PyObject *left, PyObject *stub, int *budget, Stats *st) {
#define TA (*TA_)
#define TB (*TB_)
#define C (*pC)
#define nc (*pnc)
    long *ia = NULL, *ib = NULL, *na = NULL, *nb = NULL, np = 0, capn = 0, capl = 0;
    char *alive = NULL;
    long capa = 0;
    int ret = 0;
    if (grow((void **)&ia, &capn, 1, sizeof(long)) || grow((void **)&ib, &capl, 1, sizeof(long))) goto nomem;
    ia[0] = 0; ib[0] = 0; np = 1;
    while (np > 0) {
        long k;
        if (PyErr_CheckSignals()) goto fail;
        st->levels++;
        st->pairs += np;
        if (grow((void **)&alive, &capa, np, 1)) goto nomem;
        for (k = 0; k < np; k++) {
            Piece *A = &TA.p[ia[k]], *B = &TB.p[ib[k]];
            alive[k] = 0;
            if (inside(A->t0, A->t1, B->t0, B->t1, C, nc)) { st->excl++; continue; }
            if (A->xhi < B->xlo || B->xhi < A->xlo || A->yhi < B->ylo || B->yhi < A->ylo) { st->box++; continue; }
            if (strip_prune(&TA, ia[k], &TB, ib[k]) || strip_prune(&TB, ib[k], &TA, ia[k])) { st->strip++; continue; }
            alive[k] = 1;
        }
        int added = 0;
        for (k = 0; k < np; k++) {
            if (!alive[k]) continue;
            Piece *A = &TA.p[ia[k]], *B = &TB.p[ib[k]];
            if (!(A->flat && B->flat)) continue;
            double ax = A->x0, ay = A->y0, avx = A->vx, avy = A->vy;
            double bx = B->x0, by = B->y0, bvx = B->vx, bvy = B->vy;
            double det = bvx * avy - avx * bvy, u = 0.5, v = 0.5;
            if (det * det > 1e-24 * ((avx * avx + avy * avy) * (bvx * bvx + bvy * bvy))) {
                double rx = bx - ax, ry = by - ay;
                u = (bvx * ry - bvy * rx) / det;
                v = (avx * ry - avy * rx) / det;
                u = fmin(fmax(u, -0.5), 1.5);
                v = fmin(fmax(v, -0.5), 1.5);
            }
            double a0 = A->t0, a1 = A->t1, b0 = B->t0, b1 = B->t1, wa = a1 - a0, wb = b1 - b0;
            double t = a0 + u * wa, s = b0 + v * wb;
            st->newton++;
            if (!newton(&TA.c, &TB.c, &t, &s, wa, wb)) continue;
            if (!(a0 - wa <= t && t <= a1 + wa && b0 - wb <= s && s <= b1 + wb)) continue;
            long q, dup = 0;
            for (q = 0; q < nc; q++)
                if (C[q].tlo <= t && t <= C[q].thi && C[q].slo <= s && s <= C[q].shi) { dup = 1; break; }
            if (dup) continue;
            double rt = radius(&TA.c, t, wa) * P_CLAIM, rs = radius(&TB.c, s, wb) * P_CLAIM;
            int tries;
            for (tries = 0; tries < 3; tries++) {
                if (contracting(&TA.c, &TB.c, t, s, rt, rs)) break;
                rt = rt / 4;
                rs = rs / 4;
            }
            if (grow((void **)&C, capc, nc + 1, sizeof(Claim))) goto nomem;
            C[nc].tlo = t - rt; C[nc].thi = t + rt; C[nc].slo = s - rs; C[nc].shi = s + rs;
            C[nc].t = t; C[nc].s = s;
            nc++;
            st->claims++;
            added = 1;
        }
        if (added) {
            for (k = 0; k < np; k++) {
                Piece *A = &TA.p[ia[k]], *B = &TB.p[ib[k]];
                if (alive[k] && inside(A->t0, A->t1, B->t0, B->t1, C, nc)) { alive[k] = 0; st->excl++; }
            }
        }
        /* stubborn, leftovers, children */
        long nn = 0, capnn = 0, capnl = 0;
        na = NULL; nb = NULL;
        long cuts = 0;
        for (k = 0; k < np; k++) {
            if (!alive[k]) continue;
            long i = ia[k], j = ib[k];
            Piece *A = &TA.p[i], *B = &TB.p[j];
            if (!(A->valid && A->resolved && B->valid && B->resolved)) {
                double v[4] = {A->t0, A->t1, B->t0, B->t1};
                if (!stub) { ret = 1; goto out; }
                if (append_tuple(stub, 4, v)) goto fail;
                continue;
            }
            double wa = A->t1 - A->t0, wb = B->t1 - B->t0;
            int spa = wa > leaf_w && depth_of(wa) < cap, spb = wb > leaf_w && depth_of(wb) < cap;
            if (!spa && !spb) {
                double v[8] = {A->t0, A->t1, B->t0, B->t1, fmax(A->xlo, B->xlo), fmin(A->xhi, B->xhi),
                               fmax(A->ylo, B->ylo), fmin(A->yhi, B->yhi)};
                if (!left) { ret = 1; goto out; }
                if (append_tuple(left, 8, v)) goto fail;
                continue;
            }
            long ka[2], kb[2];
            int ca = 1, cb = 1, x, y;
            ka[0] = i;
            kb[0] = j;
            if (spa) {
                if (TA.p[i].kid < 0) {
                    if (split(&TA, i)) goto nomem;
                    cuts++;
                }
                ka[0] = TA.p[i].kid; ka[1] = ka[0] + 1; ca = 2;
            }
            if (spb) {
                if (TB.p[j].kid < 0) {
                    if (split(&TB, j)) goto nomem;
                    cuts++;
                }
                kb[0] = TB.p[j].kid; kb[1] = kb[0] + 1; cb = 2;
            }
            for (x = 0; x < ca; x++)
                for (y = 0; y < cb; y++) {
                    if (grow((void **)&na, &capnn, nn + 1, sizeof(long)) ||
                        grow((void **)&nb, &capnl, nn + 1, sizeof(long)))
                        goto nomem;
                    na[nn] = ka[x];
                    nb[nn] = kb[y];
                    nn++;
                }
        }
        st->sub += cuts;
        free(ia);
        free(ib);
        ia = na; ib = nb; np = nn; capn = capnn; capl = capnl;
        na = nb = NULL;
        if (np > P_MAXALIVE) {
            *budget = 1;
            if (!stub) { ret = 1; goto out; }
            for (k = 0; k < np; k++) {
                Piece *A = &TA.p[ia[k]], *B = &TB.p[ib[k]];
                double v[4] = {A->t0, A->t1, B->t0, B->t1};
                if (append_tuple(stub, 4, v)) goto fail;
            }
            break;
        }
    }
    goto out;
nomem:
    PyErr_NoMemory();
fail:
    ret = -1;
out:
    free(ia); free(ib); free(na); free(nb); free(alive);
    return ret;
#undef TA
#undef TB
#undef C
#undef nc
}

static PyObject *py_search(PyObject *self, PyObject *args) {
    (void)self;
    PyObject *specA, *specB, *excl;
    double leaf_w;
    int cap;
    Table TA, TB;
    memset(&TA, 0, sizeof TA);
    memset(&TB, 0, sizeof TB);
    Claim *C = NULL;
    long nc = 0, capc = 0;
    PyObject *claims = NULL, *left = NULL, *stub = NULL, *proofs = NULL, *res = NULL;
    int do_prove = 0;
    Stats st;
    memset(&st, 0, sizeof st);
    int budget = 0;
    if (!PyArg_ParseTuple(args, "OOdiOdddld|p", &specA, &specB, &leaf_w, &cap, &excl,
                          &P_FLAT, &P_MINW, &P_RESOLVE, &P_MAXALIVE, &P_CLAIM, &do_prove))
        return NULL;
    if (parse_curve(specA, &TA) || parse_curve(specB, &TB)) goto fail;
    {
        PyObject *seq = PySequence_Fast(excl, "exclude must be a sequence");
        if (!seq) goto fail;
        Py_ssize_t k, n = PySequence_Fast_GET_SIZE(seq);
        for (k = 0; k < n; k++) {
            double v[4];
            int len;
            if (read_list(PySequence_Fast_GET_ITEM(seq, k), v, 4, &len) || len != 4) {
                Py_DECREF(seq);
                if (!PyErr_Occurred()) PyErr_SetString(PyExc_ValueError, "exclusion boxes have 4 numbers");
                goto fail;
            }
            if (grow((void **)&C, &capc, nc + 1, sizeof(Claim))) { Py_DECREF(seq); PyErr_NoMemory(); goto fail; }
            C[nc].tlo = v[0]; C[nc].thi = v[1]; C[nc].slo = v[2]; C[nc].shi = v[3];
            C[nc].t = C[nc].s = NAN;
            nc++;
        }
        Py_DECREF(seq);
    }
    long n_init = nc;
    claims = PyList_New(0);
    left = PyList_New(0);
    stub = PyList_New(0);
    proofs = PyList_New(0);
    if (!claims || !left || !stub || !proofs) goto fail;
    if (search_core(&TA, &TB, leaf_w, cap, &C, &nc, &capc, left, stub, &budget, &st)) goto fail;
    {
        long k;
        for (k = n_init; k < nc; k++) {
            double v[6] = {C[k].t, C[k].s, C[k].tlo, C[k].thi, C[k].slo, C[k].shi};
            if (append_tuple(claims, 6, v)) goto fail;
            if (do_prove) {
                double out[16];
                if (PyErr_CheckSignals()) goto fail;
                if (prove(&TA.c, &TB.c, &C[k], out)) {
                    if (append_tuple(proofs, 16, out)) goto fail;
                } else if (PyList_Append(proofs, Py_None)) {
                    goto fail;
                }
            }
        }
    }
    res = Py_BuildValue("(OOOOO{s:l,s:l,s:l,s:l,s:l,s:l,s:l,s:l})", claims, left, stub, budget ? Py_True : Py_False,
                        proofs,
                        "float_pairs", st.pairs, "float_pruned_box", st.box, "float_pruned_strip", st.strip,
                        "float_excluded", st.excl, "float_newton", st.newton, "float_claims", st.claims,
                        "float_subdivisions", st.sub, "float_levels", st.levels);
    goto done;
fail:
    res = NULL;
done:
    Py_XDECREF(claims);
    Py_XDECREF(left);
    Py_XDECREF(stub);
    Py_XDECREF(proofs);
    free(TA.p); free(TA.d); free(TB.p); free(TB.d);
    free(C);
    return res;
}

/* floatpairs.direct_records without the record's curve numbers (the same float tests, in the same order): the
 * states (t, s, x, y) of each inner zero of a CROSSINGS pair (certify.kernel.balls.float_state of its
 * proved.float_enclosure balls and of its proved.point_floats point), or None where those records need the Arb
 * path. A new reference, NULL on an error. */
static const double MAG = 1.0 + 0x1p-25, TWICE = 2.0000001;

static PyObject *direct_states(const Claim *C, double (*outs)[16], long nc, double tol) {
    PyObject *out = PyList_New(0);
    double (*seen)[4] = malloc((size_t)(nc ? nc : 1) * sizeof *seen);
    long q, ns = 0;
    if (!out || !seen) { Py_XDECREF(out); free(seen); return PyErr_NoMemory(); }
    for (q = 0; q < nc; q++) {
        const double *o = outs[q];
        if (!(o[0] > 0.0 && o[1] < 1.0 && o[2] > 0.0 && o[3] < 1.0)) continue;
        Ball bt = ball_of(o[0], o[1]), bs = ball_of(o[2], o[3]);
        double wt = bt.r * MAG, ws = bs.r * MAG;
        double e[4] = {nextafter(bt.m - wt, -INFINITY), nextafter(bt.m + wt, INFINITY),
                       nextafter(bs.m - ws, -INFINITY), nextafter(bs.m + ws, INFINITY)};
        int ok = C[q].tlo <= e[0] && e[1] <= C[q].thi && C[q].slo <= e[2] && e[3] <= C[q].shi;
        ok = ok && e[0] >= 0.0 && e[1] <= 1.0 && e[2] >= 0.0 && e[3] <= 1.0;
        ok = ok && bt.r * TWICE < tol && bs.r * TWICE < tol;
        for (long u = 0; ok && u < ns; u++)
            ok = e[1] < seen[u][0] || seen[u][1] < e[0] || e[3] < seen[u][2] || seen[u][3] < e[2];
        long long st[16];
        float_state(bt.m, bt.r, st);
        float_state(bs.m, bs.r, st + 4);
        for (int c = 0; ok && c < 2; c++) { /* proved.point_floats: a's or b's ball, the narrower in floats */
            int kk = 2 * c, have = 0;
            double bw = 0, bm = 0, br = 0, bwm = 0, bwr = 0;
            for (int side = 0; side < 2; side++) {
                const double *p = o + 4 + 6 * side;
                double m = p[kk], r = p[kk + 1], wm = p[4], wr = p[5];
                if (wm > wr) {
                    double width = (r + fabs(m) * wr / (wm - wr)) / (wm - wr);
                    if (!have || width < bw) { have = 1; bw = width; bm = m; br = r; bwm = wm; bwr = wr; }
                }
            }
            ok = have && bwm == 1.0 && bwr == 0.0 && isfinite(bm) && isfinite(br);
            if (ok) float_state(bm, br, st + 8 + 4 * c);
        }
        if (!ok) { Py_DECREF(out); free(seen); Py_RETURN_NONE; }
        memcpy(seen[ns++], e, sizeof e);
        PyObject *z = Py_BuildValue("((LLLL)(LLLL)(LLLL)(LLLL))", st[0], st[1], st[2], st[3], st[4], st[5], st[6],
                                    st[7], st[8], st[9], st[10], st[11], st[12], st[13], st[14], st[15]);
        if (!z || PyList_Append(out, z)) { Py_XDECREF(z); Py_DECREF(out); free(seen); return NULL; }
        Py_DECREF(z);
    }
    free(seen);
    return out;
}

/* batch(specs, ia, ib, leaf_w, cap, flat, min_width, resolve, max_alive, claim_scale, float_box[, tol]) -> (status, found):
 * the float search with proofs (py_search with prove, no exclusions) of every pair (specs[ia[k]], specs[ib[k]]),
 * ia, ib int64 buffers, each pair decided at once. status (bytes, one per pair): 0 "apart" (every pair of pieces
 * pruned, by the rigorous float enclosures, and every claim proved to hold its only zero outside [0, 1]^2);
 * 1 "crossings" (no stubborn or leftover pair, the budget not hit, every claim proved, its zero's enclosure
 * inside (0, 1)^2 and at most float_box wide, or outside [0, 1]^2: as Proved.take_proof accepts it without Arb);
 * 2 "undecided" (anything else: the caller's per-pair path decides). found: (k, claims, proofs, direct) of the
 * pairs of status 1, claims and proofs as py_search returns them, direct the pair's direct_states when the
 * optional last argument tol is given (> 0), else None. */
static PyObject *py_batch(PyObject *self, PyObject *args) {
    (void)self;
    PyObject *specs, *seq = NULL, *status = NULL, *found = NULL, *res = NULL, *cl = NULL, *pr = NULL;
    Py_buffer ba, bb;
    double leaf_w, float_box;
    int cap;
    Table TA, TB;
    Claim *C = NULL;
    long capc = 0, lastA = -1, lastB = -1, k, n, nspec;
    memset(&TA, 0, sizeof TA);
    memset(&TB, 0, sizeof TB);
    double tol = 0.0; /* > 0: also the direct record states of each CROSSINGS pair (direct_states) */
    if (!PyArg_ParseTuple(args, "Oy*y*didddldd|d", &specs, &ba, &bb, &leaf_w, &cap, &P_FLAT, &P_MINW, &P_RESOLVE,
                          &P_MAXALIVE, &P_CLAIM, &float_box, &tol))
        return NULL;
    if (ba.len != bb.len || ba.len % 8) {
        PyErr_SetString(PyExc_ValueError, "ia, ib: int64 buffers of one length");
        goto fail;
    }
    seq = PySequence_Fast(specs, "specs must be a sequence");
    if (!seq) goto fail;
    nspec = (long)PySequence_Fast_GET_SIZE(seq);
    n = (long)(ba.len / 8);
    const long long *ia = ba.buf, *ib = bb.buf;
    status = PyBytes_FromStringAndSize(NULL, n);
    found = PyList_New(0);
    if (!status || !found) goto fail;
    char *sp = PyBytes_AS_STRING(status);
    for (k = 0; k < n; k++) {
        long i = (long)ia[k], j = (long)ib[k], nc = 0, q;
        int budget = 0, r, s = 1;
        Stats st;
        if (i < 0 || i >= nspec || j < 0 || j >= nspec) {
            PyErr_SetString(PyExc_IndexError, "a pair index outside the specs");
            goto fail;
        }
        if ((k & 255) == 0 && PyErr_CheckSignals()) goto fail;
        if (i != lastA) {
            TA.np = TA.nd = 0;
            lastA = -1;
            if (parse_curve(PySequence_Fast_GET_ITEM(seq, i), &TA)) goto fail;
            lastA = i;
        } else { /* the same curve: back to its root piece */
            TA.np = 1; TA.nd = stride(&TA); TA.p[0].kid = -1;
        }
        if (j != lastB) {
            TB.np = TB.nd = 0;
            lastB = -1;
            if (parse_curve(PySequence_Fast_GET_ITEM(seq, j), &TB)) goto fail;
            lastB = j;
        } else {
            TB.np = 1; TB.nd = stride(&TB); TB.p[0].kid = -1;
        }
        memset(&st, 0, sizeof st);
        r = search_core(&TA, &TB, leaf_w, cap, &C, &nc, &capc, NULL, NULL, &budget, &st);
        if (r < 0) goto fail;
        if (r == 1) s = 2;
        int inside_any = 0;
        double (*outs)[16] = NULL;
        if (s == 1 && nc) {
            outs = malloc((size_t)nc * sizeof *outs);
            if (!outs) { PyErr_NoMemory(); goto fail; }
            for (q = 0; q < nc && s == 1; q++) {
                double *o = outs[q];
                if (!prove(&TA.c, &TB.c, &C[q], o)) { s = 2; break; }
                if (o[0] > 0.0 && o[1] < 1.0 && o[2] > 0.0 && o[3] < 1.0) {
                    if (o[1] - o[0] > float_box || o[3] - o[2] > float_box) s = 2;
                    inside_any = 1;
                } else if (!(o[1] < 0.0 || o[0] > 1.0 || o[3] < 0.0 || o[2] > 1.0)) {
                    s = 2; /* the zero may sit on the boundary: exact end point tests */
                }
            }
        }
        if (s == 1 && !inside_any) s = 0;
        if (s == 1) {
            cl = PyList_New(0);
            pr = PyList_New(0);
            if (!cl || !pr) { free(outs); goto fail; }
            for (q = 0; q < nc; q++) {
                double v[6] = {C[q].t, C[q].s, C[q].tlo, C[q].thi, C[q].slo, C[q].shi};
                if (append_tuple(cl, 6, v) || append_tuple(pr, 16, outs[q])) { free(outs); goto fail; }
            }
            PyObject *direct = tol > 0.0 ? direct_states(C, outs, nc, tol) : (Py_INCREF(Py_None), Py_None);
            if (!direct) { free(outs); goto fail; }
            PyObject *item = Py_BuildValue("(lOON)", k, cl, pr, direct);
            Py_CLEAR(cl);
            Py_CLEAR(pr);
            if (!item || PyList_Append(found, item)) { Py_XDECREF(item); free(outs); goto fail; }
            Py_DECREF(item);
        }
        free(outs);
        sp[k] = (char)s;
    }
    res = Py_BuildValue("(OO)", status, found);
fail:
    Py_XDECREF(seq);
    Py_XDECREF(status);
    Py_XDECREF(found);
    Py_XDECREF(cl);
    Py_XDECREF(pr);
    PyBuffer_Release(&ba);
    PyBuffer_Release(&bb);
    free(TA.p); free(TA.d); free(TB.p); free(TB.d);
    free(C);
    return res;
}

/* floats.FloatCurve's fast path: prepare(points, weights) -> (n, poly, e, f, X, Y, W or None,
 * exy, ew, dxy, dw), or None when the fast path does not apply (a value outside [2^-500, 2^500], an overflow, a
 * float 0 of a nonzero rational). The same operations as floats._fast_data, in the same order. */
static PyObject *S_NUM, *S_DEN; /* interned attribute names */

static PyObject *py_prepare(PyObject *self, PyObject *args) {
    (void)self;
    PyObject *pts, *ws, *res = NULL, *lx = NULL, *ly = NULL, *lw = NULL;
    const double u = P_U, eta = P_ETA, safe = P_SAFE;
    double xs[NMAX + 1], ys[NMAX + 1], fw[NMAX + 1], xl[NMAX + 1], yl[NMAX + 1], wl[NMAX + 1];
    const double LOW = 0x1p-500, HIGH = 0x1p500;
    Py_ssize_t m, i;
    int poly = 1, e = 0, f = 0, k, exact;
    if (!PyArg_ParseTuple(args, "O!O!", &PyTuple_Type, &pts, &PyTuple_Type, &ws)) return NULL;
    m = PyTuple_GET_SIZE(ws);
    if (m < 2 || m > NMAX + 1 || PyTuple_GET_SIZE(pts) != m) Py_RETURN_NONE;
    for (i = 1; i < m; i++) {
        int eq = PyObject_RichCompareBool(PyTuple_GET_ITEM(ws, i), PyTuple_GET_ITEM(ws, 0), Py_EQ);
        if (eq < 0) return NULL;
        if (!eq) { poly = 0; break; }
    }
    exact = poly;
    for (i = 0; i < m; i++) {
        PyObject *p = PyTuple_GET_ITEM(pts, i);
        int c;
        if (!PyTuple_Check(p) || PyTuple_GET_SIZE(p) != 2) Py_RETURN_NONE;
        for (c = 0; c < 2 + (poly ? 0 : 1); c++) {
            PyObject *q = c < 2 ? PyTuple_GET_ITEM(p, c) : PyTuple_GET_ITEM(ws, i);
            double v;
            int r = 0;
            if (exact) { /* a float exactly: v is that float */
                r = exact_float(q, S_NUM, S_DEN, &v);
                if (r < 0) {
                    if (!PyErr_ExceptionMatches(PyExc_AttributeError)) return NULL;
                    PyErr_Clear();
                    r = 0;
                }
                exact = r;
            }
            if (!r) {
                PyObject *fl = PyNumber_Float(q);
                if (!fl) {
                    if (PyErr_ExceptionMatches(PyExc_OverflowError)) { PyErr_Clear(); Py_RETURN_NONE; }
                    return NULL;
                }
                v = PyFloat_AS_DOUBLE(fl);
                Py_DECREF(fl);
            }
            if (v != 0.0) {
                double a = v > 0.0 ? v : -v;
                if (!(LOW <= a && a <= HIGH)) Py_RETURN_NONE;
            } else {
                PyObject *zero = PyLong_FromLong(0);
                int z = PyObject_RichCompareBool(q, zero, Py_EQ);
                Py_DECREF(zero);
                if (z < 0) return NULL;
                if (!z) Py_RETURN_NONE;
            }
            if (c == 0) xs[i] = v; else if (c == 1) ys[i] = v; else fw[i] = v;
        }
    }
    {
        double mx = xs[0], mn = xs[0], my = ys[0], ny = ys[0], top, rel, relw = 4 * u, exy, ew = 0.0;
        for (i = 1; i < m; i++) {
            if (xs[i] > mx) mx = xs[i];
            if (xs[i] < mn) mn = xs[i];
            if (ys[i] > my) my = ys[i];
            if (ys[i] < ny) ny = ys[i];
        }
        top = mx; if (-mn > top) top = -mn; if (my > top) top = my; if (-ny > top) top = -ny;
        if (top != 0.0) frexp(top, &e);
        { /* floats.grain: the multiple of 64 at least e - 8 */
            int q = 8 - e, fq = q >= 0 ? q / 64 : -((-q + 63) / 64);
            e = -fq * 64;
        }
        if (poly) {
            for (i = 0; i < m; i++) { xl[i] = ldexp(xs[i], -e); yl[i] = ldexp(ys[i], -e); }
            rel = exact ? 0.0 : 4 * u;
        } else {
            double wmax = fw[0];
            for (i = 1; i < m; i++) if (fw[i] > wmax) wmax = fw[i];
            frexp(wmax, &f);
            k = -(e + f);
            for (i = 0; i < m; i++) { xl[i] = ldexp(fw[i] * xs[i], k); yl[i] = ldexp(fw[i] * ys[i], k); }
            rel = 10 * u;
        }
        mx = xl[0]; mn = xl[0]; my = yl[0]; ny = yl[0];
        for (i = 1; i < m; i++) {
            if (xl[i] > mx) mx = xl[i];
            if (xl[i] < mn) mn = xl[i];
            if (yl[i] > my) my = yl[i];
            if (yl[i] < ny) ny = yl[i];
        }
        top = mx; if (-mn > top) top = -mn; if (my > top) top = my; if (-ny > top) top = -ny;
        exy = (rel * top + 2 * eta) * safe;
        double g2 = P_GAMMA2, nn = (double)(m - 1), dxy, dw = 0.0;
        dxy = nn * g2 * (top + exy) * safe + (double)(2 * (m - 1)) * eta;
        if (!poly) {
            double wmax;
            for (i = 0; i < m; i++) wl[i] = ldexp(fw[i], -f);
            wmax = wl[0];
            for (i = 1; i < m; i++) if (wl[i] > wmax) wmax = wl[i];
            ew = (relw * wmax + 2 * eta) * safe;
            dw = nn * g2 * (wmax + ew) * safe + (double)(2 * (m - 1)) * eta;
        }
        lx = PyList_New(m); ly = PyList_New(m);
        if (!lx || !ly) goto fail;
        for (i = 0; i < m; i++) {
            PyList_SET_ITEM(lx, i, PyFloat_FromDouble(xl[i]));
            PyList_SET_ITEM(ly, i, PyFloat_FromDouble(yl[i]));
        }
        if (!poly) {
            lw = PyList_New(m);
            if (!lw) goto fail;
            for (i = 0; i < m; i++) PyList_SET_ITEM(lw, i, PyFloat_FromDouble(wl[i]));
        } else {
            lw = Py_None;
            Py_INCREF(lw);
        }
        res = Py_BuildValue("(niiiNNNdddd)", (Py_ssize_t)(m - 1), poly, e, f, lx, ly, lw, exy, ew, dxy, dw);
        return res;
    }
fail:
    Py_XDECREF(lx); Py_XDECREF(ly); Py_XDECREF(lw);
    return NULL;
}

/* line._separated: the float filter of a segment (points pa) against a curve (control points pb):
 * separated(pa, pb) -> True when certainly disjoint, False otherwise (also when a value is outside
 * [2^-500, 2^500] or converts to 0 while nonzero). The same tests as line._separated (see its module
 * docstring for the error bounds). */
static int to_floats(PyObject *pts, double *xy, Py_ssize_t *m) {
    Py_ssize_t i, n;
    if (!PyTuple_Check(pts)) return 0;
    n = PyTuple_GET_SIZE(pts);
    if (n < 2 || n > NMAX + 1) return 0;
    for (i = 0; i < n; i++) {
        PyObject *p = PyTuple_GET_ITEM(pts, i);
        int c;
        if (!PyTuple_Check(p) || PyTuple_GET_SIZE(p) != 2) return 0;
        for (c = 0; c < 2; c++) {
            PyObject *q = PyTuple_GET_ITEM(p, c), *fl = PyNumber_Float(q);
            double v;
            if (!fl) { PyErr_Clear(); return 0; }
            v = PyFloat_AS_DOUBLE(fl);
            Py_DECREF(fl);
            if (v != 0.0) {
                double a = v > 0.0 ? v : -v;
                if (!(0x1p-500 <= a && a <= 0x1p500)) return 0;
            } else {
                PyObject *zero = PyLong_FromLong(0);
                int z = PyObject_RichCompareBool(q, zero, Py_EQ);
                Py_DECREF(zero);
                if (z != 1) { PyErr_Clear(); return 0; }
            }
            xy[2 * i + c] = v;
        }
    }
    *m = n;
    return 1;
}

static int side(const double *P, const double *q, Py_ssize_t m, double orient) {
    double x0 = P[0], y0 = P[1], x1 = P[2], y1 = P[3], B = y1 - y0, D = x1 - x0;
    double SB = fabs(y1) + fabs(y0), SD = fabs(x1) + fabs(x0);
    int sd = 0, k;
    Py_ssize_t i;
    for (i = 0; i < m; i++) {
        double qx = q[2 * i], qy = q[2 * i + 1];
        double c = (qx - x0) * B - (qy - y0) * D;
        double bound = orient * ((fabs(qx) + fabs(x0)) * SB + (fabs(qy) + fabs(y0)) * SD);
        if (c > bound) k = 1;
        else if (-c > bound) k = -1;
        else return 0;
        if (sd && k != sd) return 0;
        sd = k;
    }
    return sd;
}

static PyObject *py_separated(PyObject *self, PyObject *args) {
    (void)self;
    PyObject *pa, *pb;
    const double u = P_U;
    double P[2 * (NMAX + 1)], Q[2 * (NMAX + 1)], box, orient;
    Py_ssize_t mp, mq, i;
    int k;
    if (!PyArg_ParseTuple(args, "OO", &pa, &pb)) return NULL;
    if (!to_floats(pa, P, &mp) || !to_floats(pb, Q, &mq) || mp != 2) Py_RETURN_FALSE;
    box = 8 * u;
    orient = 16 * u;
    for (k = 0; k < 2; k++) {
        double lp = INFINITY, hp = -INFINITY, lq = INFINITY, hq = -INFINITY;
        for (i = 0; i < mp; i++) {
            double v = P[2 * i + k], lo = v - box * fabs(v), hi = v + box * fabs(v);
            if (lo < lp) lp = lo;
            if (hi > hp) hp = hi;
        }
        for (i = 0; i < mq; i++) {
            double v = Q[2 * i + k], lo = v - box * fabs(v), hi = v + box * fabs(v);
            if (lo < lq) lq = lo;
            if (hi > hq) hq = hi;
        }
        if (hp < lq || hq < lp) Py_RETURN_TRUE;
    }
    if (side(P, Q, mq, orient)) Py_RETURN_TRUE;
    if (mq == 2 && side(Q, P, mp, orient)) Py_RETURN_TRUE;
    Py_RETURN_FALSE;
}

static PyMethodDef methods[] = {
    {"separated", py_separated, METH_VARARGS, "The float filter of certify.intersect.line, in C."},
    {"search", py_search, METH_VARARGS, "The float search of certify.intersect.floatsearch, in C."},
    {"batch", py_batch, METH_VARARGS, "The float search and proofs of many pairs, each decided (apart, crossings, undecided)."},
    {"prepare", py_prepare, METH_VARARGS, "The fast path of certify.intersect.floats.FloatCurve, in C."},
    {NULL, NULL, 0, NULL}};

static struct PyModuleDef module = {PyModuleDef_HEAD_INIT, "_cintersect", "Compiled float filter.", -1, methods};

PyMODINIT_FUNC PyInit__cintersect(void) {
    S_NUM = PyUnicode_InternFromString("numerator");
    S_DEN = PyUnicode_InternFromString("denominator");
    if (!S_NUM || !S_DEN) return NULL;
    return PyModule_Create(&module);
}
