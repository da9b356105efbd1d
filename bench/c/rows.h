/* The timed rows for one scalar type: included twice by bench.c, with P (the generated
 * header's prefix, e.g. pga3df) and T (float or double) defined.  Every row is a noinline
 * function over the arrays of its scalar; rows listed in ROWS_<T> are run interleaved. */
#define CAT_(a, b) a##_##b
#define CAT(a, b) CAT_(a, b)
#define F(x) CAT(P, x)
#define V(x) CAT(x, T)
#define STR_(x) #x
#define STR(x) STR_(x)
/* a row table entry: its function and the function's symbol */
#define ROW(row, form, fn) {row, form, V(fn), STR(V(fn))}

typedef struct {
    F(motor) M, *ms, *ma, *mb, *mo;
    F(point) *p, *po;
    F(line) *l, *lo;
    F(plane) *q, *qo;
    T *x, *y, *z, *ox, *oy, *oz;
    T *lf[6], *lof[6], *qf[4], *qof[4], *mf[8], *maf[8], *mbf[8], *mof[8];
    T A[12];
    size_t n;
} V(data);

static V(data) V(D);

static F(motor) V(rand_motor)(void)
{
    /* rotor (cos, sin axis) times translator (1, t/2): normalized by construction */
    F(motor) r, t;
    double ax = rnd(), ay = rnd(), az = rnd(), an = sqrt(ax * ax + ay * ay + az * az) + 1e-9;
    double phi = rnd() * 0.3;
    r.s = (T)cos(phi / 2); r.e23 = (T)(sin(phi / 2) * ax / an);
    r.e31 = (T)(sin(phi / 2) * ay / an); r.e12 = (T)(sin(phi / 2) * az / an);
    r.e01 = r.e02 = r.e03 = r.e0123 = 0;
    t.s = 1; t.e23 = t.e31 = t.e12 = 0; t.e0123 = 0;
    t.e01 = (T)(rnd() / 2); t.e02 = (T)(rnd() / 2); t.e03 = (T)(rnd() / 2);
    return F(gp_motor_motor)(r, t);
}

#define ALLOC(ptr, count) ((ptr) = stream_alloc((count) * sizeof *(ptr)))

static void V(setup)(size_t n)
{
    V(data) *d = &V(D);
    size_t i;
    int k;
    F(point) b, o;
    d->n = n;
    ALLOC(d->ms, n); ALLOC(d->ma, n); ALLOC(d->mb, n); ALLOC(d->mo, n);
    ALLOC(d->p, n); ALLOC(d->po, n); ALLOC(d->l, n); ALLOC(d->lo, n);
    ALLOC(d->q, n); ALLOC(d->qo, n);
    ALLOC(d->x, n); ALLOC(d->y, n); ALLOC(d->z, n);
    ALLOC(d->ox, n); ALLOC(d->oy, n); ALLOC(d->oz, n);
    for (k = 0; k < 6; ++k) { ALLOC(d->lf[k], n); ALLOC(d->lof[k], n); }
    for (k = 0; k < 4; ++k) { ALLOC(d->qf[k], n); ALLOC(d->qof[k], n); }
    for (k = 0; k < 8; ++k) {
        ALLOC(d->mf[k], n); ALLOC(d->maf[k], n); ALLOC(d->mbf[k], n); ALLOC(d->mof[k], n);
    }
    rng_state = 12345;
    d->M = V(rand_motor)();
    for (i = 0; i < n; ++i) {
        d->ms[i] = V(rand_motor)(); d->ma[i] = V(rand_motor)(); d->mb[i] = V(rand_motor)();
        d->p[i].e123 = 1; d->p[i].e032 = (T)rnd(); d->p[i].e013 = (T)rnd();
        d->p[i].e021 = (T)rnd();
        d->x[i] = d->p[i].e032; d->y[i] = d->p[i].e013; d->z[i] = d->p[i].e021;
        d->l[i].e23 = (T)rnd(); d->l[i].e31 = (T)rnd(); d->l[i].e12 = (T)rnd();
        d->l[i].e01 = (T)rnd(); d->l[i].e02 = (T)rnd(); d->l[i].e03 = (T)rnd();
        d->q[i].e0 = (T)rnd(); d->q[i].e1 = (T)rnd(); d->q[i].e2 = (T)rnd();
        d->q[i].e3 = (T)rnd();
        for (k = 0; k < 6; ++k) d->lf[k][i] = ((T *)&d->l[i])[k];
        for (k = 0; k < 4; ++k) d->qf[k][i] = ((T *)&d->q[i])[k];
        for (k = 0; k < 8; ++k) {
            d->mf[k][i] = ((T *)&d->ms[i])[k];
            d->maf[k][i] = ((T *)&d->ma[i])[k];
            d->mbf[k][i] = ((T *)&d->mb[i])[k];
        }
    }
    /* the hand-written reference x' = R x + t, from the kernel on the origin and e_j */
    b.e123 = 1; b.e032 = 0; b.e013 = 0; b.e021 = 0;
    o = F(motor_on_unit_point)(d->M, b);
    d->A[3] = o.e032; d->A[7] = o.e013; d->A[11] = o.e021;
    for (k = 0; k < 3; ++k) {
        F(point) c;
        c.e123 = 1; c.e032 = k == 0; c.e013 = k == 1; c.e021 = k == 2;
        o = F(motor_on_unit_point)(d->M, c);
        d->A[k] = o.e032 - d->A[3]; d->A[4 + k] = o.e013 - d->A[7];
        d->A[8 + k] = o.e021 - d->A[11];
    }
}

/* -- the reference: hand 3x4 affine loop over structure-of-arrays -------------------------- */
__attribute__((noinline)) static void V(affine_kernel)(const T *A, size_t n,
    const T *restrict x, const T *restrict y, const T *restrict z,
    T *restrict ox, T *restrict oy, T *restrict oz)
{
    const T r00 = A[0], r01 = A[1], r02 = A[2], t0 = A[3];
    const T r10 = A[4], r11 = A[5], r12 = A[6], t1 = A[7];
    const T r20 = A[8], r21 = A[9], r22 = A[10], t2 = A[11];
    size_t i;
    for (i = 0; i < n; ++i) {
        const T a = x[i], b = y[i], c = z[i];
        ox[i] = r00 * a + r01 * b + r02 * c + t0;
        oy[i] = r10 * a + r11 * b + r12 * c + t1;
        oz[i] = r20 * a + r21 * b + r22 * c + t2;
    }
}

static double V(affine_soa)(void)
{
    V(data) *d = &V(D);
    V(affine_kernel)(d->A, d->n, d->x, d->y, d->z, d->ox, d->oy, d->oz);
    return (double)d->ox[d->n / 2] + d->oz[d->n - 1];
}

/* -- pgagen, array of structs (the kernels' own types) ------------------------------------ */
__attribute__((noinline)) static double V(points_batch_aos)(void)
{
    V(data) *d = &V(D);
    F(motor_on_unit_point_batch)(d->M, d->p, d->po, d->n);
    return (double)d->po[d->n / 2].e032 + d->po[d->n - 1].e021;
}

__attribute__((noinline)) static double V(points_single)(void)
{
    V(data) *d = &V(D);
    const F(motor) M = d->M;
    size_t i;
    for (i = 0; i < d->n; ++i) d->po[i] = F(motor_on_unit_point)(M, d->p[i]);
    return (double)d->po[d->n / 2].e032 + d->po[d->n - 1].e021;
}

__attribute__((noinline)) static double V(motor_per_point_aos)(void)
{
    V(data) *d = &V(D);
    size_t i;
    for (i = 0; i < d->n; ++i) d->po[i] = F(motor_on_unit_point)(d->ms[i], d->p[i]);
    return (double)d->po[d->n / 2].e032 + d->po[d->n - 1].e021;
}

__attribute__((noinline)) static double V(motor_motor_aos)(void)
{
    V(data) *d = &V(D);
    size_t i;
    for (i = 0; i < d->n; ++i) d->mo[i] = F(gp_motor_motor)(d->ma[i], d->mb[i]);
    return (double)d->mo[d->n / 2].s + d->mo[d->n - 1].e0123;
}

__attribute__((noinline)) static double V(motor_motor_chain)(void)
{
    V(data) *d = &V(D);
    F(motor) m = d->M;
    size_t i;
    for (i = 0; i < d->n; ++i) m = F(gp_motor_motor)(m, d->ma[i]);
    return (double)m.s + m.e0123;
}

__attribute__((noinline)) static double V(lines_single)(void)
{
    V(data) *d = &V(D);
    const F(motor) M = d->M;
    size_t i;
    for (i = 0; i < d->n; ++i) d->lo[i] = F(motor_on_line)(M, d->l[i]);
    return (double)d->lo[d->n / 2].e01 + d->lo[d->n - 1].e12;
}

__attribute__((noinline)) static double V(planes_single)(void)
{
    V(data) *d = &V(D);
    const F(motor) M = d->M;
    size_t i;
    for (i = 0; i < d->n; ++i) d->qo[i] = F(motor_on_plane)(M, d->q[i]);
    return (double)d->qo[d->n / 2].e0 + d->qo[d->n - 1].e3;
}

#include "rows_soa.h"
#include "rows_simd.h"

static const row_t V(ROWS)[] = {
    ROW("affine_soa", "hand-soa", affine_soa),
    ROW("points_batch", "aos", points_batch_aos),
    ROW("points_single", "aos", points_single),
    ROW("motor_per_point", "aos", motor_per_point_aos),
    ROW("motor_motor", "aos", motor_motor_aos),
    ROW("motor_motor_chain", "scalar", motor_motor_chain),
    ROW("lines_batch", "aos-loop", lines_single),
    ROW("lines_single", "aos", lines_single),
    ROW("planes_batch", "aos-loop", planes_single),
    SOA_ROWS
    SIMD_ROWS
};

#undef F
#undef V
#undef CAT
#undef CAT_
#undef STR
#undef STR_
#undef ROW
#undef ALLOC
#undef SOA_ROWS
#undef SIMD_ROWS
