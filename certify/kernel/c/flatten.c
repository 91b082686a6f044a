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

/* greedy(H, n, dim, poly, R, gamma, eps, tight, budget, bits, a, guess, prev, maxpieces)
 * -> (status, a, guess, prev, [b], [U], [estimate], [argmax], [deviation estimate], [its argmax],
 *     bytes of piece coefficients, evals, boxes, backoffs)
 * status 0: reached 1; 1: the vertex a goes to the Arb path. */
static PyObject *py_greedy(PyObject *self, PyObject *args) {
    PyObject *Hobj;
    Curve C;
    double a, guess, prev;
    Py_ssize_t maxp;
    if (!PyArg_ParseTuple(args, "Oiiiddddiidddn", &Hobj, &C.n, &C.dim, &C.poly, &C.R, &C.gam, &C.eps, &C.tight,
                          &C.budget, &C.bits, &a, &guess, &prev, &maxp))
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
        if (count >= maxp) { status = 1; break; }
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
        double dval, darg;
        deviation_estimate(&C, kept.h, &dval, &darg);
        o = PyFloat_FromDouble(dval); PyList_Append(dv, o); Py_DECREF(o);
        o = PyFloat_FromDouble(darg); PyList_Append(dt, o); Py_DECREF(o);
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

static PyMethodDef methods[] = {
    {"greedy", py_greedy, METH_VARARGS, "The greedy flattening with the float filter (see floatfilter.py)."},
    {"certify_piece", py_certify, METH_VARARGS, "The float test of one piece: an upper bound or None."},
    {NULL, NULL, 0, NULL}};

static struct PyModuleDef module = {PyModuleDef_HEAD_INIT, "_cflatten", NULL, -1, methods};

PyMODINIT_FUNC PyInit__cflatten(void) { return PyModule_Create(&module); }
