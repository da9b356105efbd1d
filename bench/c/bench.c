/* pgagen bench: the C rows (driven by bench/harness.py, which generates pga3df.h / pga3dd.h).
 *
 *     bench N REPS
 *
 * Every row of both scalar types runs once to warm up, then REPS times interleaved (row after
 * row, rep after rep); each timed sample repeats the row until at least 2^20 elements were
 * processed and reports ns per element (CLOCK_MONOTONIC).  Output: one JSON object per row
 * and line, {"row", "form", "scalar", "n", "symbol", "ns": [per rep], "check"}.  */
#define _POSIX_C_SOURCE 200112L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include "pga3df.h"
#include "pga3dd.h"
#include "pga3df_soa.h"
#include "pga3dd_soa.h"
#include "pga3df_simd.h"
#include "pga3dd_simd.h"

/* a row: its name, form, function and that function's symbol (bench/insns.py finds its hot
 * loop in the binary by it) */
typedef struct { const char *row, *form; double (*run)(void); const char *symbol; } row_t;

static volatile double sink;
static unsigned long long rng_state;

static double rnd(void) /* uniform in [-1, 1) */
{
    rng_state = rng_state * 6364136223846793005ULL + 1442695040888963407ULL;
    return (double)(rng_state >> 11) * (2.0 / 9007199254740992.0) - 1.0;
}

/* Every array starts at its own offset within a 4 KiB page (a multiple of 64 bytes, 13 cache
 * lines apart): a load of one stream and a store of another then never share their low 12
 * address bits, so no row is slowed by 4K aliasing through where malloc happened to put it. */
static void *stream_alloc(size_t bytes)
{
    static size_t k;
    void *base = NULL;
    size_t offset = (k++ * 13 * 64) % 4096;
    if (posix_memalign(&base, 4096, bytes + offset) != 0) {
        fprintf(stderr, "out of memory\n");
        exit(1);
    }
    return (char *)base + offset;
}

static double now_ns(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec * 1e9 + (double)ts.tv_nsec;
}

#define P pga3df
#define T float
#include "rows.h"
#undef P
#undef T
#define P pga3dd
#define T double
#include "rows.h"
#undef P
#undef T

#define COUNT(a) (sizeof(a) / sizeof((a)[0]))

int main(int argc, char **argv)
{
    size_t n, inner, k, nf = COUNT(ROWS_float), nd = COUNT(ROWS_double), nr = nf + nd;
    int reps, r;
    double *ns, check;
    if (argc != 3) { fprintf(stderr, "usage: bench N REPS\n"); return 2; }
    n = (size_t)strtoul(argv[1], NULL, 10);
    reps = atoi(argv[2]);
    if (n < 4 || reps < 1) { fprintf(stderr, "bench: N >= 4, REPS >= 1\n"); return 2; }
    inner = n >= (1u << 20) ? 1 : ((1u << 20) + n - 1) / n;
    setup_float(n);
    setup_double(n);
    ns = calloc(nr * (size_t)reps, sizeof *ns);
    if (!ns) return 1;
    for (r = -1; r < reps; ++r) {
        for (k = 0; k < nr; ++k) {
            const row_t *row = k < nf ? &ROWS_float[k] : &ROWS_double[k - nf];
            size_t j;
            double t0 = now_ns(), t;
            for (j = 0; j < inner; ++j) sink += row->run();
            t = (now_ns() - t0) / (double)(inner * n);
            if (r >= 0) ns[k * (size_t)reps + (size_t)r] = t;
        }
    }
    for (k = 0; k < nr; ++k) {
        const row_t *row = k < nf ? &ROWS_float[k] : &ROWS_double[k - nf];
        check = row->run();
        printf("{\"row\": \"%s\", \"form\": \"%s\", \"scalar\": \"%s\", \"n\": %lu, "
               "\"symbol\": \"%s\", \"check\": %.9g, \"ns\": [", row->row, row->form,
               k < nf ? "float" : "double", (unsigned long)n, row->symbol, check);
        for (r = 0; r < reps; ++r)
            printf("%s%.6g", r ? ", " : "", ns[k * (size_t)reps + (size_t)r]);
        printf("]}\n");
    }
    free(ns);
    return sink != sink;
}
