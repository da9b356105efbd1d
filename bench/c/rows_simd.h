/* The explicit-SIMD rows (pgagen's <k>_simd of <prefix>_simd.h: the single-shot kernels on
 * vectors, same structs as the scalar kernels; a sandwich's in the linear form, whose
 * columns the compiler hoists out of a loop with a constant motor), included by rows.h with
 * P and T defined; SIMD_ROWS lists them for the row table. */
__attribute__((noinline)) static double V(points_single_simd)(void)
{
    V(data) *d = &V(D);
    const F(motor) M = d->M;
    size_t i;
    for (i = 0; i < d->n; ++i) d->po[i] = F(motor_on_unit_point_simd)(M, d->p[i]);
    return (double)d->po[d->n / 2].e032 + d->po[d->n - 1].e021;
}

__attribute__((noinline)) static double V(points_batch_simd)(void)
{
    V(data) *d = &V(D);
    F(motor_on_unit_point_batch_simd)(d->M, d->p, d->po, d->n);
    return (double)d->po[d->n / 2].e032 + d->po[d->n - 1].e021;
}

__attribute__((noinline)) static double V(planes_batch_simd)(void)
{
    V(data) *d = &V(D);
    F(motor_on_plane_batch_simd)(d->M, d->q, d->qo, d->n);
    return (double)d->qo[d->n / 2].e0 + d->qo[d->n - 1].e3;
}

__attribute__((noinline)) static double V(planes_single_simd)(void)
{
    V(data) *d = &V(D);
    const F(motor) M = d->M;
    size_t i;
    for (i = 0; i < d->n; ++i) d->qo[i] = F(motor_on_plane_simd)(M, d->q[i]);
    return (double)d->qo[d->n / 2].e0 + d->qo[d->n - 1].e3;
}

__attribute__((noinline)) static double V(motor_motor_simd)(void)
{
    V(data) *d = &V(D);
    size_t i;
    for (i = 0; i < d->n; ++i) d->mo[i] = F(gp_motor_motor_simd)(d->ma[i], d->mb[i]);
    return (double)d->mo[d->n / 2].s + d->mo[d->n - 1].e0123;
}

__attribute__((noinline)) static double V(motor_motor_chain_simd)(void)
{
    V(data) *d = &V(D);
    F(motor) m = d->M;
    size_t i;
    for (i = 0; i < d->n; ++i) m = F(gp_motor_motor_simd)(m, d->ma[i]);
    return (double)m.s + m.e0123;
}

__attribute__((noinline)) static double V(motor_motor_chain_fold)(void)
{
    V(data) *d = &V(D);
    const F(motor) m = F(gp_motor_motor_fold_simd)(d->M, d->ma, d->n);
    return (double)m.s + m.e0123;
}

__attribute__((noinline)) static double V(lines_single_simd)(void)
{
    V(data) *d = &V(D);
    const F(motor) M = d->M;
    size_t i;
    for (i = 0; i < d->n; ++i) d->lo[i] = F(motor_on_line_simd)(M, d->l[i]);
    return (double)d->lo[d->n / 2].e01 + d->lo[d->n - 1].e12;
}

#define SIMD_ROWS \
    ROW("points_batch", "simd-aos", points_batch_simd), \
    ROW("planes_batch", "simd-aos", planes_batch_simd), \
    ROW("points_single", "simd", points_single_simd), \
    ROW("planes_batch", "simd-loop", planes_single_simd), \
    ROW("lines_batch", "simd-loop", lines_single_simd), \
    ROW("motor_motor", "simd", motor_motor_simd), \
    ROW("motor_motor_chain", "simd", motor_motor_chain_simd), \
    ROW("motor_motor_chain", "simd-fold", motor_motor_chain_fold), \
    ROW("lines_single", "simd", lines_single_simd),
