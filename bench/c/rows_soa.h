/* The structure-of-arrays rows (pgagen's <k>_soa / <k>_batch_soa of <prefix>_soa.h), included
 * by rows.h with P and T defined; SOA_ROWS lists them for the row table. */
__attribute__((noinline)) static double V(points_batch_soa)(void)
{
    V(data) *d = &V(D);
    F(motor_on_unit_point_batch_soa)(d->M, d->n, d->x, d->y, d->z, d->ox, d->oy, d->oz);
    return (double)d->ox[d->n / 2] + d->oz[d->n - 1];
}

__attribute__((noinline)) static double V(motor_per_point_soa)(void)
{
    V(data) *d = &V(D);
    T **m = d->mf;
    F(motor_on_unit_point_soa)(d->n, m[0], m[1], m[2], m[3], m[4], m[5], m[6], m[7],
                               d->x, d->y, d->z, d->ox, d->oy, d->oz);
    return (double)d->ox[d->n / 2] + d->oz[d->n - 1];
}

__attribute__((noinline)) static double V(motor_motor_soa)(void)
{
    V(data) *d = &V(D);
    T **a = d->maf, **b = d->mbf, **o = d->mof;
    F(gp_motor_motor_soa)(d->n, a[0], a[1], a[2], a[3], a[4], a[5], a[6], a[7],
                          b[0], b[1], b[2], b[3], b[4], b[5], b[6], b[7],
                          o[0], o[1], o[2], o[3], o[4], o[5], o[6], o[7]);
    return (double)o[0][d->n / 2] + o[7][d->n - 1];
}

__attribute__((noinline)) static double V(lines_batch_soa)(void)
{
    V(data) *d = &V(D);
    T **l = d->lf, **o = d->lof;
    F(motor_on_line_batch_soa)(d->M, d->n, l[0], l[1], l[2], l[3], l[4], l[5],
                               o[0], o[1], o[2], o[3], o[4], o[5]);
    return (double)o[3][d->n / 2] + o[2][d->n - 1];
}

__attribute__((noinline)) static double V(planes_batch_soa)(void)
{
    V(data) *d = &V(D);
    T **q = d->qf, **o = d->qof;
    F(motor_on_plane_batch_soa)(d->M, d->n, q[0], q[1], q[2], q[3], o[0], o[1], o[2], o[3]);
    return (double)o[0][d->n / 2] + o[3][d->n - 1];
}

#define SOA_ROWS \
    ROW("points_batch", "soa", points_batch_soa), \
    ROW("motor_per_point", "soa", motor_per_point_soa), \
    ROW("motor_motor", "soa", motor_motor_soa), \
    ROW("lines_batch", "soa", lines_batch_soa), \
    ROW("planes_batch", "soa", planes_batch_soa),
