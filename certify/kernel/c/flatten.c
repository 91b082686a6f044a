/* The float filter of certify.flatten in C: the greedy search of methods.py and a rigorous float test of
 * each piece it settles on (read certify/flatten/floatfilter.py for the error analysis and the soundness
 * argument; the bounds below are numbered as there). Built by `pip install` when a C compiler is present
 * (optional: without it flattening runs the Arb path of methods.py). Compile without contraction of a*b+c
 * into fused multiply-adds (-ffp-contract=off): the error analysis assumes every operation is rounded
 * separately, to nearest. */
#define PY_SSIZE_T_CLEAN
#include <Python.h>
#include "fp.h"
#include <math.h>
#include <string.h>

#define NMAX CERTIFY_MAX_DEGREE /* degree cap (certify.kernel.backend; the caller's Python path beyond) */
#define LMAX 4  /* homogeneous coordinates: X, Y, (Z), (W) */
#define BOXMAX 32

static const double U = CERTIFY_U;       /* unit roundoff, round to nearest */
static const double ETA = CERTIFY_ETA;   /* smallest subnormal */
static const double SAFE = CERTIFY_SAFE; /* covers the rounding of the error bounds themselves (B7) */

typedef struct {
    int n, dim, poly, L;
    double H[LMAX][NMAX + 1]; /* float homogeneous Bernstein coefficients of the prepared curve */
    double R;                 /* >= max_i |x_i|, the translated control points (exact bound) */
    double gam;               /* >= gamma_{3n+1} = (3n+1)u / (1 - (3n+1)u) */
    double eps;               /* the level: an exact float <= eps */
    double tight;             /* pieces are certified down to estimate (1 + tight) when the budget allows */
    int budget;               /* boxes of the float certificate */
    int bits;                 /* significant bits of a greedy step minus one (BITS of methods.py) */
} Curve;

/* -- directed bounds from round-to-nearest results (B7): |fl(z) - z| <= u |fl(z)| + eta ------------ */
static double up1(double s) { return s + fabs(s) * 0x1p-52 + ETA; }
static double dn1(double s) { return s - fabs(s) * 0x1p-52 - ETA; }

/* -- blossom: control points of the curve restricted to [a, b] (B1) -------------------------------- */
static void blossom(const Curve *C, double a, double b, double out[LMAX][NMAX + 1]) {
    int n = C->n, k, r, i, j;
    double sa = 1.0 - a, sb = 1.0 - b;
    double lev[NMAX + 1][NMAX + 1], tmp[NMAX + 1];
    for (k = 0; k < C->L; k++) {
        for (i = 0; i <= n; i++) lev[0][i] = C->H[k][i];
        for (r = 1; r <= n; r++)
            for (i = 0; i <= n - r; i++) lev[r][i] = sa * lev[r - 1][i] + a * lev[r - 1][i + 1];
        for (j = 0; j <= n; j++) {
            for (i = 0; i <= j; i++) tmp[i] = lev[n - j][i];
            for (r = 1; r <= j; r++)
                for (i = 0; i <= j - r; i++) tmp[i] = sb * tmp[i] + b * tmp[i + 1];
            out[k][j] = tmp[0];
        }
    }
}

/* -- the float estimate of the optimal criterion (estimate.optimal, the same operations) ------------ */
static const double SAMPLES[3] = {0.25, 0.5, 0.75};

static void basis_at(int n, double t, double *out) {
    double s = 1 - t, p = 1.0, c = 1.0;
    int j;
    for (j = 0; j <= n; j++) { /* C(n, j), exact in a double for n <= 16 */
        out[j] = c;
        c = c * (n - j) / (j + 1);
    }
    for (j = 0; j <= n; j++) { out[j] *= p; p *= t; }
    p = 1.0;
    for (j = n; j >= 0; j--) { out[j] *= p; p *= s; }
}

static double radius(const Curve *C, double h[LMAX][NMAX + 1], const double *A) {
    double best = 0.0;
    int j, k;
    for (j = 0; j <= C->n; j++) {
        double wj = C->poly ? 1.0 : h[C->dim][j], s = 0.0;
        for (k = 0; k < C->dim; k++) {
            double d = h[k][j] / wj - A[k];
            s += d * d;
        }
        s = sqrt(s);
        if (s > best) best = s;
    }
    return best;
}

static double ratio_at(int n, const double *a, const double *W, double t) {
    double row[NMAX + 1], num = 0.0, den = 0.0;
    int j;
    basis_at(n, t, row);
    for (j = 0; j <= n; j++) {
        num += row[j] * a[j];
        den += row[j] * (W ? W[j] : 1.0);
    }
    return num / den;
}

static void estimate(const Curve *C, double h[LMAX][NMAX + 1], double *value, double *arg) {
    int n = C->n, dim = C->dim, j, k;
    const double *W = C->poly ? NULL : h[dim];
    double A[3], v[3], vv = 0.0, a[NMAX + 1];
    for (k = 0; k < dim; k++) {
        A[k] = W ? h[k][0] / W[0] : h[k][0];
        v[k] = (W ? h[k][n] / W[n] : h[k][n]) - A[k];
    }
    for (k = 0; k < dim; k++) vv += v[k] * v[k];
    if (!(vv > 0)) {
        *value = radius(C, h, A);
        *arg = 0.5;
        return;
    }
    double inv = 1 / sqrt(vv);
    a[0] = a[n] = 0.0;
    if (dim == 2) {
        double ka = A[0] * v[1] - A[1] * v[0];
        for (j = 1; j < n; j++)
            a[j] = fabs(h[0][j] * v[1] - h[1][j] * v[0] - (W ? W[j] : 1.0) * ka) * inv;
    } else {
        double k0 = A[1] * v[2] - A[2] * v[1], k1 = A[2] * v[0] - A[0] * v[2], k2 = A[0] * v[1] - A[1] * v[0];
        for (j = 1; j < n; j++) {
            double wj = W ? W[j] : 1.0, x = h[0][j], y = h[1][j], z = h[2][j];
            double p = y * v[2] - z * v[1] - wj * k0, q = z * v[0] - x * v[2] - wj * k1,
                   r = x * v[1] - y * v[0] - wj * k2;
            a[j] = sqrt(p * p + q * q + r * r) * inv;
        }
    }
    if (n == 2) {
        if (!W) { *value = a[1] / 2; *arg = 0.5; }
        else { *value = a[1] / (W[1] + sqrt(W[0] * W[2])); *arg = 1 / (1 + sqrt(W[2] / W[0])); }
        return;
    }
    double vals[3];
    for (k = 0; k < 3; k++) vals[k] = ratio_at(n, a, W, SAMPLES[k]);
    int m = 0;
    for (k = 1; k < 3; k++) if (vals[k] > vals[m]) m = k;
    double best = vals[m], at = SAMPLES[m], t;
    if (m == 1) {
        double den = vals[0] - 2 * vals[1] + vals[2];
        if (!(den < 0)) { *value = best; *arg = at; return; }
        t = SAMPLES[1] + (vals[0] - vals[2]) / (2 * den) * 0.25;
    } else {
        t = m == 0 ? SAMPLES[0] / 2 : (1 + SAMPLES[2]) / 2;
    }
    double f = ratio_at(n, a, W, t);
    if (f > best) { best = f; at = t; }
    *value = best;
    *arg = at;
}

/* -- the float estimate of a piece's deviation from its segment (vectorised.estimates, steering the error
 * ball): 15 samples, then the vertex of the parabola through the best one and its neighbours ---------- */
static double seg_dist(const Curve *C, double h[LMAX][NMAX + 1], const double *A, const double *v, double vv,
                       double t) {
    double row[NMAX + 1], P[3] = {0, 0, 0}, w = 0.0, s = 0.0, d = 0.0;
    int n = C->n, dim = C->dim, j, k;
    basis_at(n, t, row);
    for (j = 0; j <= n; j++) {
        for (k = 0; k < dim; k++) P[k] += row[j] * h[k][j];
        w += row[j] * (C->poly ? 1.0 : h[dim][j]);
    }
    for (k = 0; k < dim; k++) {
        P[k] = (C->poly ? P[k] : P[k] / w) - A[k];
        s += P[k] * v[k];
    }
    s = vv > 0 ? s / vv : 0.0;
    s = s < 0 ? 0.0 : (s > 1 ? 1.0 : s);
    for (k = 0; k < dim; k++) {
        double x = P[k] - s * v[k];
        d += x * x;
    }
    return sqrt(d);
}

static void deviation_estimate(const Curve *C, double h[LMAX][NMAX + 1], double *value, double *arg) {
    int n = C->n, dim = C->dim, k, i, m = 0;
    double A[3], v[3], vv = 0.0, d[15];
    for (k = 0; k < dim; k++) {
        A[k] = C->poly ? h[k][0] : h[k][0] / h[dim][0];
        v[k] = (C->poly ? h[k][n] : h[k][n] / h[dim][n]) - A[k];
        vv += v[k] * v[k];
    }
    for (i = 0; i < 15; i++) {
        d[i] = seg_dist(C, h, A, v, vv, (i + 1) / 16.0);
        if (d[i] > d[m]) m = i;
    }
    int c = m < 1 ? 1 : (m > 13 ? 13 : m);
    double a0 = d[c - 1], b0 = d[c], c0 = d[c + 1], den = a0 - 2 * b0 + c0;
    double shift = den < 0 ? (a0 - c0) / (2 * den) : 0.0;
    shift = shift < -1 ? -1 : (shift > 1 ? 1 : shift);
    double t = (c + 1) / 16.0 + shift / 16.0;
    t = t < 1e-6 ? 1e-6 : (t > 1 - 1e-6 ? 1 - 1e-6 : t);
    double dt = seg_dist(C, h, A, v, vv, t);
    if (dt > d[m]) { *value = dt; *arg = t; }
    else { *value = d[m]; *arg = (m + 1) / 16.0; }
}

/* -- the rigorous float test (B2-B6) ---------------------------------------------------------------- */
typedef struct {
    double lo, hi;   /* parameter box [lo, hi] inside the piece */
    double q[LMAX][NMAX + 1]; /* its control points, point form (x_j = X_j / W_j) */
    double eq;       /* bound of |q - exact| for every coordinate of every control point (B2) */
    int ok;
    double cmax2;    /* upper bound of max_j |c_j|^2 over the box (B4), filled by measure() */
} Box;

/* control points of the box in point form, with their error bound (B1, B2); 0 if a weight is not
 * certainly positive (never for positive weights unless the data are absurd) */
static int make_box(const Curve *C, double lo, double hi, Box *bx) {
    double h[LMAX][NMAX + 1];
    int n = C->n, dim = C->dim, j, k;
    blossom(C, lo, hi, h);
    bx->lo = lo;
    bx->hi = hi;
    double g = C->gam, absn = 4.0 * (n + 1) * ETA, eq = 0.0;
    for (j = 0; j <= n; j++) {
        if (C->poly) {
            for (k = 0; k < dim; k++) bx->q[k][j] = h[k][j];
            double e = g * C->R + absn; /* B1 with Sum |X_i| beta_i <= R */
            if (!(e < INFINITY)) return 0;
            if (e > eq) eq = e;
        } else {
            double w = h[dim][j];
            double ew = g * w / (1 - g) + absn;         /* B1: |W - w| <= gamma W, W <= w / (1 - gamma) */
            double ex = g * C->R * w / (1 - g) + absn;  /* B1: |X - x| <= gamma R W */
            if (!(w > 0x1p-900 && w - ew > 0)) return 0; /* (absn / w is then covered by SAFE) */
            for (k = 0; k < dim; k++) {
                double x = h[k][j] / w;
                bx->q[k][j] = x;
                double ax = fabs(x) * (1 + 2 * U);
                double e = (ex + ax * ew) / (w - ew) + U * fabs(x) + ETA; /* B2 */
                if (!(e < INFINITY)) return 0;
                if (e > eq) eq = e;
            }
        }
    }
    bx->eq = eq * SAFE;
    return 1;
}

typedef struct {
    double A[3], v[3], ev[3], eA, vvlo, vvhi;
} Chord;

static int make_chord(const Curve *C, const Box *first, const Box *last, Chord *ch) {
    int k, dim = C->dim, n = C->n;
    double eA = first->eq, eB = last->eq, vvlo = 0.0, vvhi = 0.0;
    for (k = 0; k < dim; k++) {
        ch->A[k] = first->q[k][0];
        ch->v[k] = last->q[k][n] - ch->A[k];
        ch->ev[k] = (eA + eB + U * fabs(ch->v[k]) + ETA) * SAFE; /* B3 */
        double lo = dn1(fabs(ch->v[k]) - ch->ev[k]);
        double hi = up1(fabs(ch->v[k]) + ch->ev[k]);
        if (lo > 0) vvlo = dn1(vvlo + dn1(lo * lo));
        vvhi = up1(vvhi + up1(hi * hi));
    }
    ch->eA = eA;
    ch->vvlo = vvlo;
    ch->vvhi = vvhi;
    return vvlo > 0;
}

/* upper bounds over the box of |c_j|^2 (into bx->cmax2) and of the overshoot o|v| (returned), B4-B5 */
static double measure(const Curve *C, const Chord *ch, Box *bx) {
    int n = C->n, dim = C->dim, j, k;
    double cm2 = 0.0, om = 0.0;
    for (j = 0; j <= n; j++) {
        double r[3], er[3];
        for (k = 0; k < dim; k++) {
            r[k] = bx->q[k][j] - ch->A[k];
            er[k] = (bx->eq + ch->eA + U * fabs(r[k]) + ETA) * SAFE; /* B3 */
        }
        double c2 = 0.0, p, ep;
        const double *v = ch->v, *ev = ch->ev;
        if (dim == 2) {
            double m1 = r[0] * v[1], m2 = r[1] * v[0];
            double c = m1 - m2;
            /* B4: |r0 v1 - r1 v0 - c| */
            double ec = (er[0] * (fabs(v[1]) + ev[1]) + fabs(r[0]) * ev[1] + er[1] * (fabs(v[0]) + ev[0]) +
                         fabs(r[1]) * ev[0] + 3 * U * (fabs(m1) + fabs(m2)) + 4 * ETA) * SAFE;
            double cu = up1(fabs(c) + ec);
            c2 = up1(cu * cu);
        } else {
            static const int I[3][2] = {{1, 2}, {2, 0}, {0, 1}};
            for (k = 0; k < 3; k++) {
                int i1 = I[k][0], i2 = I[k][1];
                double m1 = r[i1] * v[i2], m2 = r[i2] * v[i1];
                double c = m1 - m2;
                double ec = (er[i1] * (fabs(v[i2]) + ev[i2]) + fabs(r[i1]) * ev[i2] +
                             er[i2] * (fabs(v[i1]) + ev[i1]) + fabs(r[i2]) * ev[i1] +
                             3 * U * (fabs(m1) + fabs(m2)) + 4 * ETA) * SAFE;
                double cu = up1(fabs(c) + ec);
                c2 = up1(c2 + up1(cu * cu));
            }
        }
        if (!(c2 >= 0 && c2 < INFINITY)) c2 = INFINITY; /* NaN never passes for a small value */
        if (c2 > cm2) cm2 = c2;
        /* B5: p = r . v with its error; overshoot candidates -p and p - |v|^2 */
        p = 0.0;
        ep = 0.0;
        double sabs = 0.0;
        for (k = 0; k < dim; k++) {
            double m = r[k] * v[k];
            p += m;
            sabs += fabs(m);
            ep += er[k] * (fabs(v[k]) + ev[k]) + fabs(r[k]) * ev[k];
        }
        ep = (ep + (dim + 1) * U * sabs + 4 * ETA) * SAFE;
        double o1 = up1(ep - p);                /* >= -p */
        double o2 = up1(up1(p + ep) - ch->vvlo); /* >= p - |v|^2 */
        if (!(o1 < INFINITY) || !(o2 < INFINITY)) om = INFINITY;
        if (o1 > om) om = o1;
        if (o2 > om) om = o2;
    }
    bx->cmax2 = cm2;
    return om;
}

/* B6: from max |c|^2 and the overshoot, an upper bound of the distance of the piece from its segment */
static double deviation_bound(const Chord *ch, double cm2, double om) {
    double num = up1(cm2 + up1(om * om));
    double d = up1(num / ch->vvlo);
    return up1(sqrt(d));
}

/* certify [a, b]: 1 and *U (an exact float >= the deviation of the piece from its segment, <= eps)
 * when proved; 0 when its bound stays above eps; -1 when the float test does not apply (a chord too
 * short to bound away from 0, e.g. a closed curve, or a weight not certainly positive) */
static int certify(const Curve *C, double a, double b, double hint, double target, double *Uout, int *nboxes) {
    Box boxes[BOXMAX];
    int nb = 0, i;
    double split = (hint > 0.02 && hint < 0.98) ? a + hint * (b - a) : -1.0;
    if (split > a && split < b) {
        if (!make_box(C, a, split, &boxes[0]) || !make_box(C, split, b, &boxes[1])) return -1;
        nb = 2;
    } else {
        if (!make_box(C, a, b, &boxes[0])) return -1;
        nb = 1;
    }
    Chord ch;
    if (!make_chord(C, &boxes[0], &boxes[nb - 1], &ch)) return -1;
    double om_box[BOXMAX];
    for (i = 0; i < nb; i++) om_box[i] = measure(C, &ch, &boxes[i]);
    for (;;) {
        double cm2 = 0.0, om = 0.0;
        int worst = 0;
        for (i = 0; i < nb; i++) {
            if (boxes[i].cmax2 > cm2) { cm2 = boxes[i].cmax2; worst = i; }
            if (om_box[i] > om) om = om_box[i];
        }
        double dev = deviation_bound(&ch, cm2, om);
        if ((dev <= target && dev <= C->eps) || nb >= C->budget || nb >= BOXMAX) {
            *nboxes = nb;
            if (dev <= C->eps) { *Uout = dev; return 1; }
            return 0;
        }
        /* split the box holding the largest |c_j| at its midpoint (any float strictly inside) */
        Box *w = &boxes[worst];
        double lo = w->lo, hi = w->hi, mid = lo + 0.5 * (hi - lo);
        if (!(mid > lo && mid < hi)) {
            *nboxes = nb;
            if (dev <= C->eps) { *Uout = dev; return 1; }
            return 0;
        }
        /* keep the boxes in parameter order (the chord uses the first and last) */
        for (i = nb; i > worst + 1; i--) { boxes[i] = boxes[i - 1]; om_box[i] = om_box[i - 1]; }
        if (!make_box(C, lo, mid, &boxes[worst]) || !make_box(C, mid, hi, &boxes[worst + 1])) return -1;
        nb++;
        om_box[worst] = measure(C, &ch, &boxes[worst]);
        om_box[worst + 1] = measure(C, &ch, &boxes[worst + 1]);
    }
}

/* -- the greedy search (methods._search, _next_step, _snap, _grid) ---------------------------------- */
static double snap(const Curve *C, double x, double rem) {
    if (x >= rem) return rem;
    int e;
    double m = frexp(x, &e);
    return ldexp(floor(m * ldexp(1.0, C->bits + 1)), e - C->bits - 1);
}

static double grid(const Curve *C, double step) {
    int e;
    frexp(step, &e);
    return ldexp(1.0, e - C->bits - 1);
}

typedef struct { double step, ratio, value, arg; int set; double h[LMAX][NMAX + 1]; } Eval;

static double next_step(const Curve *C, double s, double r, const Eval *lo, const Eval *hi) {
    double RES = ldexp(1.0, -C->bits), x;
    if (r <= 1e-12) x = 4 * s;
    else if (!isfinite(r)) x = s / 16;
    else x = s * fmin(4.0, fmax(1.0 / 16, pow(r, -0.5)));
    if (lo->set && hi->set) {
        double s0 = lo->step, r0 = lo->ratio, s1 = hi->step, r1 = hi->ratio;
        if (!(s0 < x && x < s1)) {
            if (r0 > 0 && isfinite(r1) && r1 > r0) {
                double slope = log(r1 / r0) / log(s1 / s0);
                x = s0 * exp(-log(r0) / slope);
            }
            if (!(s0 < x && x < s1)) x = (s0 + s1) / 2;
        }
    }
    return x * (1 - RES / 2);
}

/* the end parameter of the step from a: 1 when the step reaches the end, else fl(a + step) (any float in
 * (a, 1) is a valid end: the piece certified is [a, b] for this b); -1 when there is none */
static double end_of(double a, double step, double rem) {
    if (step >= rem) return 1.0;
    double b = a + step;
    if (!(b > a && b < 1.0)) return -1.0;
    return b;
}

static int evaluate(const Curve *C, double a, double step, double rem, Eval *ev) {
    double b = end_of(a, step, rem);
    if (b < 0) return 0;
    blossom(C, a, b, ev->h);
    estimate(C, ev->h, &ev->value, &ev->arg);
    ev->step = step;
    ev->ratio = ev->value / C->eps;
    ev->set = 1;
    return 1;
}

/* one greedy step from a: 1 with the piece found, 0 to hand the vertex to the Arb path */
static int greedy_step(const Curve *C, double a, double guess, double *bout, double *Uout, Eval *kept,
                       long *evals, int *nboxes, long *backoffs) {
    double rem = 1.0 - a;
    Eval lo, hi, cur;
    lo.set = hi.set = 0;
    double step = snap(C, fmin(guess, rem), rem);
    int it;
    for (it = 0; it < 64; it++) {
        if (!evaluate(C, a, step, rem, &cur)) return 0;
        (*evals)++;
        int ok = cur.value <= C->eps;
        if (ok) {
            if (!lo.set || step > lo.step) lo = cur;
            if (step >= rem) break;
        } else if (!hi.set || step < hi.step) hi = cur;
        if (lo.set && hi.set && hi.step - lo.step <= grid(C, lo.step)) break;
        double nw = snap(C, next_step(C, step, cur.ratio, &lo, &hi), rem);
        if (ok && nw <= step + grid(C, step)) break;
        if (lo.set && nw <= lo.step) nw = lo.step + grid(C, lo.step);
        if (hi.set && nw >= hi.step) {
            nw = hi.step - grid(C, hi.step);
            if (lo.set && nw <= lo.step) break;
        }
        if (!(nw > 0)) break;
        step = nw;
    }
    if (!lo.set) return 0; /* no passing step found: the Arb path decides (it halves, backs off) */
    /* certify, shortening the step by grid units (doubling) until it passes (methods._certify_step) */
    double RES = ldexp(1.0, -C->bits);
    int back = 0, tries;
    step = lo.step;
    cur = lo;
    for (tries = 0; tries < 12; tries++) {
        double b = end_of(a, step, rem);
        if (b < 0) return 0;
        double target = C->eps;
        if (cur.value > 0 && cur.value * (1 + C->tight) < C->eps) target = cur.value * (1 + C->tight);
        int nb = 0;
        int ok = certify(C, a, b, cur.arg, target, Uout, &nb);
        *nboxes += nb;
        if (ok < 0) return 0; /* the float test does not apply: the Arb path */
        if (ok) {
            *bout = b;
            *kept = cur;
            return 1;
        }
        (*backoffs)++;
        if (step >= rem) step = snap(C, rem * (1 - RES), rem);
        else {
            double unit = grid(C, step) * ldexp(1.0, back);
            back++;
            step = step > unit ? step - unit : step / 2;
        }
        if (!evaluate(C, a, step, rem, &cur)) return 0;
        (*evals)++;
    }
    return 0;
}

/* greedy(H, n, dim, poly, R, gamma, eps, tight, budget, bits, a, guess, prev, maxpieces[, devs])
 * -> (status, a, guess, prev, [b], [U], [estimate], [argmax], [deviation estimate], [its argmax],
 *     bytes of piece coefficients, evals, boxes, backoffs)
 * status 0: reached 1; 1: the vertex a goes to the Arb path; 2: maxpieces pieces made (call again from a).
 * devs = 0: the deviation estimates are left out (empty lists; deviations() gives them later). */
static PyObject *py_greedy(PyObject *self, PyObject *args) {
    PyObject *Hobj;
    Curve C;
    double a, guess, prev;
    Py_ssize_t maxp;
    int devs = 1;
    if (!PyArg_ParseTuple(args, "Oiiiddddiidddn|i", &Hobj, &C.n, &C.dim, &C.poly, &C.R, &C.gam, &C.eps, &C.tight,
                          &C.budget, &C.bits, &a, &guess, &prev, &maxp, &devs))
        return NULL;
    if (C.n < 2 || C.n > NMAX || (C.dim != 2 && C.dim != 3)) {
        PyErr_SetString(PyExc_ValueError, "degree or dimension outside the kernel");
        return NULL;
    }
    C.L = C.dim + (C.poly ? 0 : 1);
    PyObject *seq = PySequence_Fast(Hobj, "H must be a sequence");
    if (!seq) return NULL;
    if (PySequence_Fast_GET_SIZE(seq) != C.L * (C.n + 1)) {
        Py_DECREF(seq);
        PyErr_SetString(PyExc_ValueError, "H has the wrong length");
        return NULL;
    }
    for (int k = 0; k < C.L; k++)
        for (int j = 0; j <= C.n; j++) {
            double x = PyFloat_AsDouble(PySequence_Fast_GET_ITEM(seq, k * (C.n + 1) + j));
            if (x == -1.0 && PyErr_Occurred()) { Py_DECREF(seq); return NULL; }
            C.H[k][j] = x;
        }
    Py_DECREF(seq);
    PyObject *bs = PyList_New(0), *us = PyList_New(0), *es = PyList_New(0), *ts = PyList_New(0);
    PyObject *dv = PyList_New(0), *dt = PyList_New(0);
    PyObject *hb = NULL;
    size_t per = (size_t)C.L * (C.n + 1);
    double *hbuf = NULL;
    Py_ssize_t count = 0, cap = 0;
    long evals = 0, boxes = 0, backoffs = 0;
    int status = 0;
    while (a < 1.0) {
        if (count >= maxp) { status = 2; break; }
        double b, Up;
        int nb = 0;
        Eval kept;
        if (!greedy_step(&C, a, guess, &b, &Up, &kept, &evals, &nb, &backoffs)) { status = 1; boxes += nb; break; }
        boxes += nb;
        if (count == cap) {
            cap = cap ? 2 * cap : 256;
            double *nbuf = PyMem_Realloc(hbuf, cap * per * sizeof(double));
            if (!nbuf) { PyMem_Free(hbuf); PyErr_NoMemory(); goto fail; }
            hbuf = nbuf;
        }
        for (int k = 0; k < C.L; k++) memcpy(hbuf + count * per + k * (C.n + 1), kept.h[k], (C.n + 1) * sizeof(double));
        PyObject *o;
        o = PyFloat_FromDouble(b); PyList_Append(bs, o); Py_DECREF(o);
        o = PyFloat_FromDouble(Up); PyList_Append(us, o); Py_DECREF(o);
        o = PyFloat_FromDouble(kept.value); PyList_Append(es, o); Py_DECREF(o);
        o = PyFloat_FromDouble(kept.arg); PyList_Append(ts, o); Py_DECREF(o);
        if (devs) {
            double dval, darg;
            deviation_estimate(&C, kept.h, &dval, &darg);
            o = PyFloat_FromDouble(dval); PyList_Append(dv, o); Py_DECREF(o);
            o = PyFloat_FromDouble(darg); PyList_Append(dt, o); Py_DECREF(o);
        }
        count++;
        double d = b - a; /* the step taken (as float(piece.b - piece.a) in methods.greedy) */
        guess = prev <= 0 ? d : d * fmin(2.0, fmax(0.5, d / prev));
        prev = d;
        a = b;
    }
    hb = PyBytes_FromStringAndSize((const char *)hbuf, (Py_ssize_t)(count * per * sizeof(double)));
    PyMem_Free(hbuf);
    if (!hb) goto fail;
    return Py_BuildValue("(iddd NNNNNN N lll)", status, a, guess, prev, bs, us, es, ts, dv, dt, hb, evals, boxes,
                         backoffs);
fail:
    Py_XDECREF(bs); Py_XDECREF(us); Py_XDECREF(es); Py_XDECREF(ts); Py_XDECREF(dv); Py_XDECREF(dt);
    return NULL;
}

/* certify_piece(H, n, dim, poly, R, gamma, eps, budget, a, b, hint, target) -> U or None: the float
 * test alone, for the tests */
static PyObject *py_certify(PyObject *self, PyObject *args) {
    PyObject *Hobj;
    Curve C;
    double a, b, hint, target;
    if (!PyArg_ParseTuple(args, "Oiiidddidddd", &Hobj, &C.n, &C.dim, &C.poly, &C.R, &C.gam, &C.eps, &C.budget,
                          &a, &b, &hint, &target))
        return NULL;
    if (C.n < 2 || C.n > NMAX || (C.dim != 2 && C.dim != 3) || !(0 <= a && a < b && b <= 1)) {
        PyErr_SetString(PyExc_ValueError, "bad arguments");
        return NULL;
    }
    C.L = C.dim + (C.poly ? 0 : 1);
    C.tight = 0;
    C.bits = 10;
    PyObject *seq = PySequence_Fast(Hobj, "H must be a sequence");
    if (!seq) return NULL;
    if (PySequence_Fast_GET_SIZE(seq) != C.L * (C.n + 1)) {
        Py_DECREF(seq);
        PyErr_SetString(PyExc_ValueError, "H has the wrong length");
        return NULL;
    }
    for (int k = 0; k < C.L; k++)
        for (int j = 0; j <= C.n; j++) C.H[k][j] = PyFloat_AsDouble(PySequence_Fast_GET_ITEM(seq, k * (C.n + 1) + j));
    Py_DECREF(seq);
    if (PyErr_Occurred()) return NULL;
    double Up;
    int nb;
    if (certify(&C, a, b, hint, target, &Up, &nb) == 1) return PyFloat_FromDouble(Up);
    Py_RETURN_NONE;
}

/* deviations(bytes of piece coefficients, n, dim, poly) -> ([deviation estimate], [its argmax]): those that
 * greedy() computes for each piece it keeps, from the same coefficients, later (for the error ball). */
static PyObject *py_deviations(PyObject *self, PyObject *args) {
    Py_buffer view;
    Curve C;
    if (!PyArg_ParseTuple(args, "y*iii", &view, &C.n, &C.dim, &C.poly)) return NULL;
    if (C.n < 1 || C.n > NMAX || (C.dim != 2 && C.dim != 3)) {
        PyBuffer_Release(&view);
        PyErr_SetString(PyExc_ValueError, "degree or dimension outside the kernel");
        return NULL;
    }
    C.L = C.dim + (C.poly ? 0 : 1);
    size_t per = (size_t)C.L * (C.n + 1);
    Py_ssize_t k = view.len / (Py_ssize_t)(per * sizeof(double)), i;
    PyObject *dv = PyList_New(k), *dt = PyList_New(k);
    if (!dv || !dt) { Py_XDECREF(dv); Py_XDECREF(dt); PyBuffer_Release(&view); return NULL; }
    const double *src = (const double *)view.buf;
    double h[LMAX][NMAX + 1];
    for (i = 0; i < k; i++) {
        for (int r = 0; r < C.L; r++) memcpy(h[r], src + i * per + r * (C.n + 1), (C.n + 1) * sizeof(double));
        double dval, darg;
        deviation_estimate(&C, h, &dval, &darg);
        PyList_SET_ITEM(dv, i, PyFloat_FromDouble(dval));
        PyList_SET_ITEM(dt, i, PyFloat_FromDouble(darg));
    }
    PyBuffer_Release(&view);
    return Py_BuildValue("(NN)", dv, dt);
}

/* -- the float vertex, fast: double-double Horner with a running error bound -----------------------
 * The exact coordinate is X(t) / W(t), X and W the integer power-basis rows (sum_m e_m t^m) at a float t in
 * [0, 1]. Guarantee: dd_quotient() returns 1 only with the double nearest to X / W, never at a tie (the
 * exact path decides ties, as Python's int / int: half to even); otherwise 0 and the caller takes the exact
 * path. Error analysis (round to nearest, u = 2^-53, eta = 2^-1074, no fused operations but fma()):
 * - coefficients: e_m 2^-sigma = ch_m + cl_m + d_m, ch_m = PyLong_AsDouble(e_m), cl_m the same of the integer
 *   e_m - ch_m, |d_m| <= u |cl_m| (correctly rounded; 2u |cl_m| is taken; 0 when e_m - ch_m has at most 53
 *   bits); sigma >= 0 an exact scaling
 *   by a power of two common to all rows (X / W unchanged) that keeps every coefficient below 2^501 and at or
 *   above 2^-524 when nonzero (no overflow, no subnormal).
 * - a Horner step acc' = acc t + c, acc = ah + al (reals), with p + pe = ah t (TwoProd by fma, exact when
 *   |p| >= 2^-960: the guard, else the exact path), s + se = p + ch (TwoSum, exact), q = fl(al t) (|q| >=
 *   2^-960 unless al = 0: the guard),
 *   r1 = fl(pe + q), r2 = fl(se + cl), r3 = fl(r1 + r2), ah' + al' = s + r3 (TwoSum, exact): then
 *   acc t + c - (ah' + al') = (al t - q) + (pe + q - r1) + (se + cl - r2) + (r1 + r2 - r3) + d, and
 *   |fl(z) - z| <= u |fl(z)| gives the running bound E' = E t + d + u (|q| + |r1| + |r2| + |r3|), plus
 *   2^-1000 (> 8 eta: the products E t and u |.| that may underflow) unless E = 0 and q = r1 = r2 = r3 = 0,
 *   when the step is exact (E stays 0 through exact steps: an exact zero, e.g. a coordinate 0 at t = 1, is
 *   seen as one).
 *   At t = 0, or when e_1 = ... = e_n = 0, the value is e_0 (ch_0 + cl_0 within d_0) without a step.
 * - the bounds E are sums and products of nonnegative floats: their computed value is at least the exact one
 *   times (1 - u)^depth, depth <= 3n + 6 per row (n <= NMAX = 64), and (1 - u)^-200 < 1 + 2^-40, hence the
 *   factor 1 + 2^-40 (and the absolute 2^-1000 terms for products that underflow).
 * - the quotient: W > 0 certainly (|wl| + E_W <= wh / 2); r a candidate (any double, 2^-960 <= |r| <= 2^1000);
 *   m+- = r + ml, ml = (next double from r towards +-inf - r) / 2 (exact: Sterbenz, then a halving of a normal
 *   number), the midpoints to the neighbours. F(m) = X - m W is evaluated as s1 + [t1 + xl - e1 - r wl
 *   - ml wh - ml wl], p1 + e1 = r wh (TwoProd, guarded as above), s1 + t1 = xh - p1 (TwoSum), the bracket
 *   in floats: |g - (xh + xl - m (wh + wl))| <= u (|a1| + |a3| + sum |z_i| + |g|) + 1.5 eta (a2 = ml wh is
 *   exact but for underflow; 2^-1000 is added), and |F(m) - that| <= E_X + |m| E_W (|m| <= |r| + |ml|). F(m+) < 0 < F(m-) proved (strictly) gives
 *   m- < X / W < m+, so r is the double nearest to X / W and no tie. */
static inline void two_sum(double a, double b, double *s, double *e) {
    double x = a + b, bb = x - a;
    *s = x;
    *e = (a - (x - bb)) + (b - bb);
}

static const double INFL = 1 + 0x1p-40;
static const double TINY = 0x1p-1000; /* > 8 eta, a normal number (subnormal operands are slow) */

/* X(t) = sum_m c_m t^m as vh + vl within *err; 0 when a guard fails */
static int dd_horner(const double *ch, const double *cl, const double *cd, int n, double t, double *vh,
                     double *vl, double *err) {
    double ah = ch[n], al = cl[n], E = cd[n];
    int m;
    for (m = n; m >= 1 && ch[m] == 0 && cl[m] == 0 && cd[m] == 0; m--) {
    }
    if (t == 0 || m == 0) { /* the value e_0 (a constant row: the weight of a polynomial curve) */
        ah = ch[0];
        al = cl[0];
        E = cd[0];
    } else {
        for (m = n - 1; m >= 0; m--) {
            double p = ah * t;
            if (ah != 0 && !(fabs(p) >= 0x1p-960)) return 0;
            double pe = fma(ah, t, -p), q = al * t, s, se;
            if (al != 0 && !(fabs(q) >= 0x1p-960)) return 0;
            two_sum(p, ch[m], &s, &se);
            double r1 = pe + q, r2 = se + cl[m], r3 = r1 + r2;
            two_sum(s, r3, &ah, &al);
            double sum = fabs(q) + fabs(r1) + fabs(r2) + fabs(r3);
            E = E * t + cd[m] + ((sum != 0 || E != 0) ? U * sum + TINY : 0.0);
        }
        E = E * INFL;
    }
    if (!(isfinite(ah) && isfinite(al) && isfinite(E))) return 0;
    *vh = ah;
    *vl = al;
    *err = E;
    return 1;
}

/* sign of X - m W, m = r + ml: 1 positive, -1 negative, 0 not proved */
static int dd_side(double xh, double xl, double ex, double wh, double wl, double ew, double r, double ml) {
    double p1 = r * wh;
    if (!(fabs(p1) >= 0x1p-960)) return 0;
    double e1 = fma(r, wh, -p1), s1, t1;
    two_sum(xh, -p1, &s1, &t1);
    double a1 = r * wl, a2 = ml * wh, a3 = ml * wl;
    double z1 = t1 + xl, z2 = z1 - e1, z3 = z2 - a1, z4 = z3 - a2, z5 = z4 - a3, g = s1 + z5;
    double B = U * (fabs(a1) + fabs(a3) + fabs(z1) + fabs(z2) + fabs(z3) + fabs(z4) + fabs(z5) + fabs(g)) +
               ex + (fabs(r) + fabs(ml)) * ew + TINY;
    B = B * INFL;
    if (!isfinite(g) || !isfinite(B)) return 0;
    return g > B ? 1 : (g < -B ? -1 : 0);
}

/* the double nearest to X / W when the enclosures prove it (1), else 0 (see the analysis above) */
static int dd_quotient(double xh, double xl, double ex, double wh, double wl, double ew, double *out) {
    if (!(wh > 0) || !(fabs(wl) + ew <= 0.5 * wh)) return 0;
    if (xh == 0 && xl == 0 && ex == 0) { /* X = 0 exactly: +0.0, as 0 / W in Python for W > 0 */
        *out = 0.0;
        return 1;
    }
    double q1 = xh / wh, p = q1 * wh, pe = fma(q1, wh, -p);
    double r = q1 + (((xh - p) - pe) + xl - q1 * wl) / wh;
    if (!(fabs(r) >= 0x1p-960 && fabs(r) <= 0x1p1000)) return 0;
    double up = (nextafter(r, INFINITY) - r) * 0.5, dn = (nextafter(r, -INFINITY) - r) * 0.5;
    if (dd_side(xh, xl, ex, wh, wl, ew, r, up) != -1) return 0;
    if (dd_side(xh, xl, ex, wh, wl, ew, r, dn) != 1) return 0;
    *out = r;
    return 1;
}

/* the rows as double-doubles (see the analysis): 1, 0 when they do not fit (the exact path), -1 on error */
static int dd_rows(PyObject *rs, int L, int n, double ch[][NMAX + 1], double cl[][NMAX + 1],
                   double cd[][NMAX + 1]) {
    int r, m, top = -2000;
    for (r = 0; r < L; r++) {
        PyObject *row = PySequence_Fast(PySequence_Fast_GET_ITEM(rs, r), "a row must be a sequence");
        if (!row) return -1;
        if (PySequence_Fast_GET_SIZE(row) != n + 1) {
            Py_DECREF(row);
            PyErr_SetString(PyExc_ValueError, "row length");
            return -1;
        }
        for (m = 0; m <= n; m++) {
            PyObject *e = PySequence_Fast_GET_ITEM(row, m);
            if (!PyLong_CheckExact(e)) { Py_DECREF(row); return 0; }
            double hi = PyLong_AsDouble(e);
            if (hi == -1.0 && PyErr_Occurred()) {
                Py_DECREF(row);
                if (PyErr_ExceptionMatches(PyExc_OverflowError)) { PyErr_Clear(); return 0; }
                return -1;
            }
            PyObject *h = PyLong_FromDouble(hi), *rem = h ? PyNumber_Subtract(e, h) : NULL;
            Py_XDECREF(h);
            if (!rem) { Py_DECREF(row); return -1; }
            double lo = PyLong_AsDouble(rem);
            int of = 0;
            long long v = PyLong_AsLongLongAndOverflow(rem, &of);
            Py_DECREF(rem);
            if ((lo == -1.0 || v == -1) && PyErr_Occurred()) { Py_DECREF(row); return -1; }
            int exact = !of && v <= (1LL << 53) && v >= -(1LL << 53);
            ch[r][m] = hi;
            cl[r][m] = lo;
            cd[r][m] = exact ? 0.0 : fabs(lo) * (2 * U);
            if (hi != 0) {
                int ex;
                frexp(hi, &ex);
                if (ex > top) top = ex;
            }
        }
        Py_DECREF(row);
    }
    int sigma = top > 500 ? top - 500 : 0;
    if (sigma)
        for (r = 0; r < L; r++)
            for (m = 0; m <= n; m++) {
                ch[r][m] = ldexp(ch[r][m], -sigma);
                cl[r][m] = ldexp(cl[r][m], -sigma);
                cd[r][m] = ldexp(cd[r][m], -sigma);
            }
    return 1;
}

/* the fast path for every vertex: its coordinates into buf, need[i] = 1 where the exact path must decide;
 * returns how many, or -1 on error */
static Py_ssize_t fast_vertices(PyObject *rs, int L, int n, const double *tv, Py_ssize_t k, double *buf,
                                char *need) {
    double ch[LMAX + 1][NMAX + 1], cl[LMAX + 1][NMAX + 1], cd[LMAX + 1][NMAX + 1];
    Py_ssize_t i, left = 0;
    int r, dim = L - 1;
    int ok = n <= NMAX ? dd_rows(rs, L, n, ch, cl, cd) : 0;
    if (ok < 0) return -1;
    if (!ok) {
        memset(need, 1, k);
        return k;
    }
    for (i = 0; i < k; i++) {
        double vh[LMAX + 1], vl[LMAX + 1], ve[LMAX + 1];
        int good = 1;
        for (r = L - 1; r >= 0 && good; r--) good = dd_horner(ch[r], cl[r], cd[r], n, tv[i], &vh[r], &vl[r], &ve[r]);
        for (r = 0; r < dim && good; r++)
            good = dd_quotient(vh[r], vl[r], ve[r], vh[dim], vl[dim], ve[dim], &buf[i * dim + r]);
        need[i] = !good;
        left += !good;
    }
    return left;
}

/* the exact path for the vertices with need[i]: Horner in Python integers over the common dyadic
 * denominator of those t, and Python's correctly rounded int / int (+-inf beyond the range) */
static int exact_vertices(PyObject *rs, int L, int n, const double *tv, Py_ssize_t k, const char *need,
                          double *buf) {
    PyObject **P = NULL, **cs = NULL, *zero = PyLong_FromLong(0);
    int dim = L - 1, m, r, S = 0, status = -1;
    Py_ssize_t i;
    long long *M = PyMem_Malloc((k ? k : 1) * sizeof(long long));
    int *z = PyMem_Malloc((k ? k : 1) * sizeof(int));
    P = PyMem_Calloc(k ? k : 1, sizeof(PyObject *));
    cs = PyMem_Calloc((size_t)L * (n + 1), sizeof(PyObject *));
    if (!zero || !M || !z || !P || !cs) { PyErr_NoMemory(); goto done; }
    for (i = 0; i < k; i++) { /* t = M 2^z, M odd (or 0) */
        if (!need[i]) continue;
        int e;
        double f = frexp(tv[i], &e);
        long long mm = (long long)ldexp(f, 53);
        int zz = e - 53;
        if (mm == 0) zz = 0;
        while (mm != 0 && (mm & 1) == 0) { mm >>= 1; zz++; }
        M[i] = mm;
        z[i] = zz;
        if (-zz > S) S = -zz;
    }
    for (i = 0; i < k; i++) {
        if (!need[i]) continue;
        PyObject *a = PyLong_FromLongLong(M[i]), *sh = PyLong_FromLong(S + z[i]);
        P[i] = (a && sh) ? PyNumber_Lshift(a, sh) : NULL;
        Py_XDECREF(a); Py_XDECREF(sh);
        if (!P[i]) goto done;
    }
    for (r = 0; r < L; r++) { /* cs[r][m] = e_rm << S (n - m) */
        PyObject *row = PySequence_Fast(PySequence_Fast_GET_ITEM(rs, r), "a row must be a sequence");
        if (!row) goto done;
        if (PySequence_Fast_GET_SIZE(row) != n + 1) { Py_DECREF(row); PyErr_SetString(PyExc_ValueError, "row length"); goto done; }
        for (m = 0; m <= n; m++) {
            PyObject *sh = PyLong_FromLongLong((long long)S * (n - m));
            cs[r * (n + 1) + m] = sh ? PyNumber_Lshift(PySequence_Fast_GET_ITEM(row, m), sh) : NULL;
            Py_XDECREF(sh);
            if (!cs[r * (n + 1) + m]) { Py_DECREF(row); goto done; }
        }
        Py_DECREF(row);
    }
    PyObject *vals[LMAX + 1];
    int constant[LMAX + 1];
    for (r = 0; r < L; r++) { /* rows of a constant (the weight row of a polynomial curve) */
        constant[r] = 1;
        for (m = 1; m <= n && constant[r]; m++) {
            int t = PyObject_IsTrue(cs[r * (n + 1) + m]);
            if (t < 0) goto done;
            if (t) constant[r] = 0;
        }
    }
    for (i = 0; i < k; i++) {
        if (!need[i]) continue;
        for (r = 0; r < L; r++) vals[r] = NULL;
        int bad = 0;
        for (r = 0; r < L && !bad; r++) {
            PyObject *acc;
            if (constant[r]) { /* e_r1 = ... = e_rn = 0: the value is e_r0 2^(nS) at every t */
                acc = cs[r * (n + 1)];
                Py_INCREF(acc);
                vals[r] = acc;
                continue;
            }
            acc = cs[r * (n + 1) + n];
            Py_INCREF(acc);
            for (m = n - 1; m >= 0; m--) {
                PyObject *prod = PyNumber_Multiply(acc, P[i]);
                Py_DECREF(acc);
                if (!prod) { acc = NULL; break; }
                acc = PyNumber_Add(prod, cs[r * (n + 1) + m]);
                Py_DECREF(prod);
                if (!acc) break;
            }
            vals[r] = acc;
            if (!acc) bad = 1;
        }
        if (bad) { for (r = 0; r < L; r++) Py_XDECREF(vals[r]); goto done; }
        PyObject *w = vals[L - 1];
        for (r = 0; r < dim; r++) {
            PyObject *q = PyNumber_TrueDivide(vals[r], w);
            double x;
            if (q) { x = PyFloat_AsDouble(q); Py_DECREF(q); }
            else if (PyErr_ExceptionMatches(PyExc_OverflowError)) {
                PyErr_Clear();
                int sx = PyObject_RichCompareBool(vals[r], zero, Py_GT), sw = PyObject_RichCompareBool(w, zero, Py_GT);
                x = (sx == sw) ? INFINITY : -INFINITY;
            } else { for (m = 0; m < L; m++) Py_XDECREF(vals[m]); goto done; }
            buf[i * dim + r] = x;
        }
        for (r = 0; r < L; r++) Py_XDECREF(vals[r]);
    }
    status = 0;
done:
    if (P) { for (i = 0; i < k; i++) Py_XDECREF(P[i]); PyMem_Free(P); }
    if (cs) { for (i = 0; i < (Py_ssize_t)L * (n + 1); i++) Py_XDECREF(cs[i]); PyMem_Free(cs); }
    PyMem_Free(M);
    PyMem_Free(z);
    Py_XDECREF(zero);
    return status;
}

/* vertices(rows, ts, n[, mode]) -> bytes of len(ts) * (len(rows) - 1) doubles: the points P(t) of a curve
 * given by its power-basis rows in Python integers (rows[k][m], the last row the weight), at floats t in
 * [0, 1], each coordinate the double nearest to the exact quotient (ties to even, as Python's int / int;
 * +-inf beyond the range). The double-double fast path (fast_vertices) settles a vertex when its enclosures
 * prove the rounding; the others take the exact path (exact_vertices). mode 1: the exact path for every
 * vertex; mode 2: the fast path alone, NaN for the coordinates of the vertices it leaves (for the tests). */
static PyObject *py_vertices(PyObject *self, PyObject *args) {
    PyObject *rows, *ts;
    int n, mode = 0;
    if (!PyArg_ParseTuple(args, "OOi|i", &rows, &ts, &n, &mode)) return NULL;
    PyObject *rs = PySequence_Fast(rows, "rows must be a sequence"), *tseq = NULL, *result = NULL;
    double *buf = NULL, *tv = NULL;
    char *need = NULL;
    if (!rs) goto done;
    tseq = PySequence_Fast(ts, "ts must be a sequence");
    if (!tseq) goto done;
    Py_ssize_t L = PySequence_Fast_GET_SIZE(rs), k = PySequence_Fast_GET_SIZE(tseq), i, left;
    if (L < 2 || n < 0) { PyErr_SetString(PyExc_ValueError, "bad rows"); goto done; }
    if (L > LMAX + 1) { PyErr_SetString(PyExc_ValueError, "too many rows"); goto done; }
    int dim = (int)L - 1;
    buf = PyMem_Malloc((k ? k : 1) * dim * sizeof(double));
    tv = PyMem_Malloc((k ? k : 1) * sizeof(double));
    need = PyMem_Malloc(k ? k : 1);
    if (!buf || !tv || !need) { PyErr_NoMemory(); goto done; }
    for (i = 0; i < k; i++) {
        double t = PyFloat_AsDouble(PySequence_Fast_GET_ITEM(tseq, i));
        if (t == -1.0 && PyErr_Occurred()) goto done;
        if (!(t >= 0 && t <= 1)) { PyErr_SetString(PyExc_ValueError, "t outside [0, 1]"); goto done; }
        tv[i] = t;
    }
    if (mode == 1) {
        memset(need, 1, k);
        left = k;
    } else {
        left = fast_vertices(rs, (int)L, n, tv, k, buf, need);
        if (left < 0) goto done;
    }
    if (mode == 2) {
        for (i = 0; i < k; i++)
            if (need[i])
                for (int r = 0; r < dim; r++) buf[i * dim + r] = NAN;
    } else if (left > 0 && exact_vertices(rs, (int)L, n, tv, k, need, buf) < 0)
        goto done;
    result = PyBytes_FromStringAndSize((const char *)buf, (Py_ssize_t)(k * dim * sizeof(double)));
done:
    PyMem_Free(buf);
    PyMem_Free(tv);
    PyMem_Free(need);
    Py_XDECREF(tseq);
    Py_XDECREF(rs);
    return result;
}

static PyMethodDef methods[] = {
    {"greedy", py_greedy, METH_VARARGS, "The greedy flattening with the float filter (see floatfilter.py)."},
    {"certify_piece", py_certify, METH_VARARGS, "The float test of one piece: an upper bound or None."},
    {"deviations", py_deviations, METH_VARARGS, "The deviation estimates of pieces, as greedy() makes them."},
    {"vertices", py_vertices, METH_VARARGS, "Curve points at dyadic floats, each coordinate rounded to nearest."},
    {NULL, NULL, 0, NULL}};

static struct PyModuleDef module = {PyModuleDef_HEAD_INIT, "_cflatten", NULL, -1, methods};

PyMODINIT_FUNC PyInit__cflatten(void) { return PyModule_Create(&module); }
