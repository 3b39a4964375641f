/* Regression tests of issue 9 (no silent wrong number), one or more per
 * defect, named after it: D1 (a NaN first Lyapunov coefficient reported as
 * subcritical), D3 (file readers: out of memory taken for end of file,
 * unbounded lines), D4 (a NaN right-hand side passing the convergence test),
 * D6 (hx_fail formatting into the buffer it reads), D7 (NaN/inf matrices
 * reaching LAPACK).  Each fails on 0.2.0 (ac53bba). */
#define _POSIX_C_SOURCE 200809L
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include "testutil.h"
#include "hunting/hunting.h"
#include "alloc_fail.h"
#include "core/linalg.h"
#include "core/status.h"

#if defined(__SANITIZE_ADDRESS__)
#define HX_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define HX_ASAN 1
#endif
#endif

/* ---- helpers ------------------------------------------------------------ */

/* Number of non-overlapping occurrences of needle in hay. */
static int count_of(const char *hay, const char *needle)
{
    int k = 0;
    size_t ln = strlen(needle);
    for (const char *p = strstr(hay, needle); p; p = strstr(p + ln, needle)) k++;
    return k;
}

/* Redirect stderr (fd 2) to a temporary file; stderr_end returns the number
 * of bytes written to it meanwhile and restores fd 2. */
struct capture {
    int saved, fd;
    char path[64];
};

static void stderr_begin(struct capture *c)
{
    fflush(stderr);
    snprintf(c->path, sizeof c->path, "/tmp/hx-robust-stderr-XXXXXX");
    c->fd = mkstemp(c->path);
    assert_true(c->fd >= 0);
    c->saved = dup(2);
    assert_true(c->saved >= 0);
    assert_true(dup2(c->fd, 2) == 2);
}

static long stderr_end(struct capture *c)
{
    fflush(stderr);
    dup2(c->saved, 2);
    close(c->saved);
    struct stat st;
    long size = fstat(c->fd, &st) == 0 ? (long)st.st_size : -1;
    close(c->fd);
    unlink(c->path);
    return size;
}

/* The Hopf normal form x' = mu x - w y + (x^2 + y^2)(a x - b y),
 * y' = w x + mu y + (x^2 + y^2)(b x + a y): a Hopf point at mu = 0 with
 * l1 = 2 a / w (with <q, q> = 1, as in hopf.h), equilibrium at the origin for every mu. */
enum { NF_MU, NF_W, NF_A, NF_B };

static int nf_rhs(const double *x, const double *p, double *f, void *user)
{
    (void)user;
    double r2 = x[0] * x[0] + x[1] * x[1];
    f[0] = p[NF_MU] * x[0] - p[NF_W] * x[1] + r2 * (p[NF_A] * x[0] - p[NF_B] * x[1]);
    f[1] = p[NF_W] * x[0] + p[NF_MU] * x[1] + r2 * (p[NF_B] * x[0] + p[NF_A] * x[1]);
    return 0;
}

/* The exact Jacobian at the origin, NaN anywhere else: every evaluation the
 * equilibrium and the eigenvalues need is clean, and the first one of the
 * l1 step (finite differences of the Jacobian at shifted states) is NaN. */
static int nf_jac_nan_off_origin(const double *x, const double *p, double *jac, void *user)
{
    (void)user;
    int origin = x[0] == 0.0 && x[1] == 0.0;
    jac[0] = p[NF_MU];
    jac[1] = p[NF_W];
    jac[2] = -p[NF_W];
    jac[3] = p[NF_MU];
    if (!origin) jac[0] = NAN;
    return 0;
}

static hunting_system *normal_form(double mu)
{
    static const char *names[] = {"mu", "w", "a", "b"};
    double vals[] = {mu, 2.0, -1.0, 0.5};
    hunting_system *s = NULL;
    assert_ok(hunting_system_create(&s, 2, 4, names, vals, nf_rhs, NULL));
    return s;
}

/* ---- D1 ------------------------------------------------------------------- */

static hunting_system *wheelset_with(hunting_conicity *c)
{
    hunting_vehicle *v;
    hunting_flange *f;
    hunting_system *s;
    assert_ok(hunting_vehicle_create(&v));
    assert_ok(hunting_flange_create_by_name(&f, "exponential"));
    assert_ok(hunting_wheelset_create(&s, v, c, f, 40.0));
    hunting_vehicle_free(v);
    hunting_flange_free(f);
    return s;
}

/* The issue's case: a Gaussian width of 1e-103 mm makes lam''' = 0 * inf =
 * NaN at y = 0.  0.2.0 returned OK with l1 = NaN, type subcritical. */
static void D1_gaussian_overflow_fails_hopf_find(void **state)
{
    (void)state;
    hunting_conicity *c;
    const double a = 0.2, cm = 0.0, sm = 1e-103;
    assert_ok(hunting_conicity_create_gaussian(&c, 1, &a, &cm, &sm));
    double d[4];
    assert_status(hunting_conicity_eval(c, 0.0, d), HUNTING_ERANGE);
    hunting_system *s = wheelset_with(c);
    hunting_hopf_list *h = NULL;
    hunting_clear_error();
    int rc = hopf_find_ngrid(s, 0, 5.0, 150.0, NULL, 40, &h);
    if (rc == HUNTING_OK) {
        /* not acceptable unless every reported point is finite */
        for (size_t i = 0; i < hunting_hopf_count(h); i++) {
            double l1, dmu;
            assert_ok(hunting_hopf_lyapunov(h, i, &l1, NULL));
            assert_ok(hunting_hopf_transversality(h, i, &dmu));
            if (!isfinite(l1) || !isfinite(dmu))
                fail_msg("hunting_hopf_find returned OK with l1 = %g, mu' = %g", l1, dmu);
        }
        fail_msg("hunting_hopf_find returned OK on a conicity law that is not finite at y = 0");
    }
    assert_null(h);
    assert_true(strstr(hunting_last_error(), "conicity") != NULL);
    /* and the first Lyapunov coefficient directly */
    const double x0[4] = {0, 0, 0, 0};
    double om = 0, l1 = 0;
    hunting_clear_error();
    rc = hunting_lyapunov_first(s, x0, &om, &l1, NULL);
    assert_int_not_equal(rc, HUNTING_OK);
    assert_true(hunting_last_error()[0] != '\0');
    hunting_system_free(s);
    hunting_conicity_free(c);
}

/* A Jacobian callback that writes NaN during the l1 step: 0.2.0 returned OK
 * from hunting_hopf_find with l1 = mu' = NaN. */
static void D1_nan_jacobian_in_l1_step_fails(void **state)
{
    (void)state;
    hunting_system *s = normal_form(0.0);
    /* first the clean system: the oracle l1 = 2 a / w = -1 (<q, q> = 1, hopf.h) */
    const double x0[2] = {0, 0};
    double om, l1;
    assert_ok(hunting_lyapunov_first(s, x0, &om, &l1, NULL));
    assert_close(om, 2.0, 1e-9); /* finite-difference Jacobian: error below 1e-9 */
    assert_close(l1, -1.0, 1e-6);
    hunting_hopf_list *h = NULL;
    assert_ok(hopf_find_ngrid(s, NF_MU, -1.0, 1.5, NULL, 10, &h));
    assert_int_equal(hunting_hopf_count(h), 1);
    hunting_hopf_list_free(h);
    h = NULL;

    assert_ok(hunting_system_set_jacobian(s, nf_jac_nan_off_origin));
    assert_status(hunting_lyapunov_first(s, x0, &om, &l1, NULL), HUNTING_ENONFINITE);
    hunting_clear_error();
    int rc = hopf_find_ngrid(s, NF_MU, -1.0, 1.5, NULL, 10, &h);
    if (rc == HUNTING_OK) {
        double dmu = 0;
        int type = -1;
        l1 = 0;
        if (hunting_hopf_count(h) > 0) {
            hunting_hopf_lyapunov(h, 0, &l1, NULL);
            hunting_hopf_transversality(h, 0, &dmu);
            hunting_hopf_type(h, 0, &type);
        }
        fail_msg("hunting_hopf_find returned OK with %zu points (l1 = %g, mu' = %g, type %d)",
                 hunting_hopf_count(h), l1, dmu, type);
    }
    assert_int_equal(rc, HUNTING_ENONFINITE);
    assert_null(h);
    assert_true(strstr(hunting_last_error(), "not finite") != NULL);
    hunting_system_free(s);
}

/* ---- D3 ------------------------------------------------------------------- */

/* A new temporary file from template path (".../name-XXXXXX"), open for writing. */
static FILE *temp_file(char *path)
{
    int fd = mkstemp(path);
    assert_true(fd >= 0);
    FILE *fp = fdopen(fd, "w");
    assert_non_null(fp);
    return fp;
}

/* A line longer than the documented maximum is EPARSE naming the line (0.2.0
 * read it whole: the blanks made it a valid row). */
static void D3_line_longer_than_maximum_is_eparse(void **state)
{
    (void)state;
    char path[] = "/tmp/hx-robust-long-XXXXXX";
    FILE *fp = temp_file(path);
    fputs("0 0.5\n1 0.5", fp);
    for (int k = 0; k < HUNTING_CONICITY_MAX_LINE; k++) fputc(' ', fp);
    fputs("\n2 0.5\n", fp);
    fclose(fp);
    hunting_conicity *c = NULL;
    assert_status(hunting_conicity_load_table(&c, path, HUNTING_EXTRAPOLATE_LINEAR),
                  HUNTING_EPARSE);
    assert_null(c);
    assert_true(strstr(hunting_last_error(), ":2: line longer than") != NULL);
    /* the Gaussian reader shares it */
    fp = fopen(path, "w");
    assert_non_null(fp);
    fputs("# comment\n0.1 0 1 #", fp);
    for (int k = 0; k < HUNTING_CONICITY_MAX_LINE; k++) fputc('x', fp);
    fclose(fp); /* no final newline */
    assert_status(hunting_conicity_load_gaussian(&c, path), HUNTING_EPARSE);
    assert_true(strstr(hunting_last_error(), ":2: line longer than") != NULL);
    /* exactly the maximum is accepted */
    fp = fopen(path, "w");
    assert_non_null(fp);
    const char *row = "0.1 0 1";
    fputs(row, fp);
    for (size_t k = strlen(row); k < HUNTING_CONICITY_MAX_LINE; k++) fputc(' ', fp);
    fputs("\n", fp);
    fclose(fp);
    assert_ok(hunting_conicity_load_gaussian(&c, path));
    hunting_conicity_free(c);
    unlink(path);
}

/* table:/dev/zero: 0.2.0 read for 40 s, then said "no data lines". */
static void D3_dev_zero_fails_at_once(void **state)
{
    (void)state;
    hunting_conicity *c = NULL;
    assert_status(hunting_conicity_load_table(&c, "/dev/zero", HUNTING_EXTRAPOLATE_LINEAR),
                  HUNTING_EPARSE);
    assert_true(strstr(hunting_last_error(), "/dev/zero:1:") != NULL);
    assert_status(hunting_conicity_load_gaussian(&c, "/dev/zero"), HUNTING_EPARSE);
    assert_null(c);
}

/* Every allocation of a load made to fail in turn: each failure is ENOMEM,
 * never a shorter table; with no failure injected the model is complete. */
struct table_load {
    const char *path;
    hunting_conicity *c;
};

static int table_load_op(void *ctx)
{
    struct table_load *l = ctx;
    l->c = NULL;
    return hunting_conicity_load_table(&l->c, l->path, HUNTING_EXTRAPOLATE_LINEAR);
}

static void table_load_check(void *ctx, int injected)
{
    struct table_load *l = ctx;
    if (injected) {
        assert_null(l->c);
        return;
    }
    double d[4];
    /* the last row is there: lam(149 mm) = 0.2 + 0.0299 */
    assert_ok(hunting_conicity_eval(l->c, 0.149, d));
    assert_close(d[0], 0.2 + 1e-4 * 299, 1e-12);
    hunting_conicity_free(l->c);
}

static void D3_every_allocation_failure_is_enomem(void **state)
{
    (void)state;
    char path[] = "/tmp/hx-robust-rows-XXXXXX";
    FILE *fp = temp_file(path);
    fputs("y_mm, lambda\n", fp);
    const int nrows = 300; /* more than one growth of the row arrays */
    for (int i = 0; i < nrows; i++) fprintf(fp, "%d, %.17g\n", i - 150, 0.2 + 1e-4 * i);
    fclose(fp);
    struct table_load l = {path, NULL};
    int failures = hx_each_allocation_failure(table_load_op, table_load_check, &l, 200);
    assert_true(failures >= 4); /* line buffer, rows x2, lines x2, model, ... */
    unlink(path);
}

/* The issue's reproduction: out of address space while reading an endless
 * line.  0.2.0 took getline's ENOMEM for end of file and returned OK with the
 * rows read so far.  In a child process with RLIMIT_AS (not under ASan,
 * whose shadow memory needs the address space). */
static void D3_out_of_memory_is_not_end_of_file(void **state)
{
    (void)state;
#ifdef HX_ASAN
    skip();
#else
    char path[] = "/tmp/hx-robust-endless-XXXXXX";
    FILE *fp = temp_file(path);
    fputs("0 0.5\n1 0.5\n2 0.5\n", fp);
    static char blanks[1 << 16];
    memset(blanks, ' ', sizeof blanks);
    for (int k = 0; k < 64 * 16; k++) fwrite(blanks, 1, sizeof blanks, fp); /* 64 MiB line */
    fputs("3 0.5\n", fp);
    fclose(fp);
    pid_t pid = fork();
    assert_true(pid >= 0);
    if (pid == 0) {
        /* current address space + 16 MiB: enough for the reader, not for the line */
        long pages = 0;
        FILE *st = fopen("/proc/self/statm", "r");
        if (!st || fscanf(st, "%ld", &pages) != 1) _exit(3);
        fclose(st);
        struct rlimit rl;
        rl.rlim_cur = rl.rlim_max = (rlim_t)pages * (rlim_t)sysconf(_SC_PAGESIZE) + (16u << 20);
        if (setrlimit(RLIMIT_AS, &rl) != 0) _exit(3);
        hunting_conicity *c = NULL;
        int rc = hunting_conicity_load_table(&c, path, HUNTING_EXTRAPOLATE_LINEAR);
        _exit(rc == HUNTING_OK ? 1 : rc == HUNTING_EPARSE || rc == HUNTING_ENOMEM ? 0 : 2);
    }
    int status = 0;
    assert_true(waitpid(pid, &status, 0) == pid);
    unlink(path);
    assert_true(WIFEXITED(status));
    if (WEXITSTATUS(status) == 1) fail_msg("the load returned OK with the rows before the line");
    assert_int_equal(WEXITSTATUS(status), 0);
#endif
}

/* ---- D4 ------------------------------------------------------------------- */

static int nan_rhs(const double *x, const double *p, double *f, void *user)
{
    (void)p;
    (void)user;
    f[0] = x[0] - 1.0;
    f[1] = NAN;
    return 0;
}

static int identity_jac(const double *x, const double *p, double *jac, void *user)
{
    (void)x;
    (void)p;
    (void)user;
    jac[0] = 1;
    jac[1] = 0;
    jac[2] = 0;
    jac[3] = 1;
    return 0;
}

/* From x = (1, 0), f = (0, NaN) and ||f||_inf was fmax(0, NaN) = 0: 0.2.0
 * returned OK there, at a point that is no equilibrium. */
static void D4_equilibrium_nan_rhs(void **state)
{
    (void)state;
    hunting_system *s = NULL;
    assert_ok(hunting_system_create(&s, 2, 0, NULL, NULL, nan_rhs, NULL));
    assert_ok(hunting_system_set_jacobian(s, identity_jac));
    double x[2] = {1, 0};
    hunting_clear_error();
    int rc = hunting_equilibrium_solve(s, x);
    if (rc == HUNTING_OK) fail_msg("OK at x = (%g, %g) with f_2 = NaN", x[0], x[1]);
    assert_true(hunting_last_error()[0] != '\0');
    /* the norm itself */
    const double v[3] = {1.0, NAN, 2.0}, w[3] = {-3.0, 1.0, INFINITY};
    assert_true(isnan(hx_norm_inf(3, v)));
    assert_true(isinf(hx_norm_inf(3, w)));
    assert_true(hx_norm_inf(2, w) == 3.0);
    hunting_system_free(s);
}

/* ---- D6 ------------------------------------------------------------------- */

/* hx_fail(..., "%s", hunting_last_error()) read the buffer it wrote (0.2.0:
 * the cause was overwritten by the new prefix). */
static void D6_chained_message_keeps_cause(void **state)
{
    (void)state;
    hx_fail(HUNTING_ECONVERGE, "hunting_inner", "Newton did not converge in %d iterations", 50);
    int rc = hx_fail(HUNTING_ECONVERGE, "hunting_outer", "no cycle found near %s = %g: %s", "v",
                     53.7691, hunting_last_error());
    assert_int_equal(rc, HUNTING_ECONVERGE);
    assert_string_equal(hunting_last_error(), "hunting_outer: no cycle found near v = 53.7691: "
                                              "hunting_inner: Newton did not converge in 50 "
                                              "iterations");
    /* the same function twice: its name once */
    hx_fail(HUNTING_ECONVERGE, "hunting_cycles", "shooting failed");
    hx_fail(HUNTING_ECONVERGE, "hunting_cycles", "no cycle found near v = 1: %s",
            hunting_last_error());
    assert_string_equal(hunting_last_error(),
                        "hunting_cycles: no cycle found near v = 1: shooting failed");
    /* a cause passed on unchanged is not prefixed twice */
    hx_fail(HUNTING_EINVAL, "hunting_a", "bad");
    hx_fail(HUNTING_EINVAL, "hunting_a", "%s", hunting_last_error());
    assert_string_equal(hunting_last_error(), "hunting_a: bad");
    /* an empty cause leaves no dangling separator */
    hunting_clear_error();
    hx_fail(HUNTING_ECONVERGE, "hunting_b", "step failed: %s", hunting_last_error());
    assert_string_equal(hunting_last_error(), "hunting_b: step failed");
    /* a cause filling the buffer is truncated, not overrun */
    char big[600];
    memset(big, 'z', sizeof big - 1);
    big[sizeof big - 1] = '\0';
    hx_fail(HUNTING_EINVAL, "hunting_c", "%s", big);
    hx_fail(HUNTING_EINVAL, "hunting_d", "context: %s", hunting_last_error());
    assert_true(strncmp(hunting_last_error(), "hunting_d: context: hunting_c: zzz", 34) == 0);
    assert_true(strlen(hunting_last_error()) < 512);
}

static int fail_after_two(const double *x, const double *p, double *f, void *user)
{
    (void)user;
    f[0] = x[0] - p[0];
    return p[0] > 2.5 ? -7 : 0;
}

/* Through a public chaining site (equilibrium_follow): the callback's failure
 * appears once, after the context. */
static void D6_public_chain_names_cause_once(void **state)
{
    (void)state;
    static const char *names[] = {"a"};
    double a0 = 0.0;
    hunting_system *s = NULL;
    assert_ok(hunting_system_create(&s, 1, 1, names, &a0, fail_after_two, NULL));
    const double pv[4] = {1, 2, 3, 4};
    double xs[4];
    hunting_clear_error();
    int rc = hunting_equilibrium_follow(s, 0, 4, pv, NULL, xs);
    assert_int_equal(rc, HUNTING_ECALLBACK);
    const char *m = hunting_last_error();
    assert_true(strstr(m, "a = 3") != NULL);
    assert_int_equal(count_of(m, "the right-hand side callback returned -7"), 1);
    hunting_system_free(s);
}

/* ---- D7 ------------------------------------------------------------------- */

static int lin_rhs(const double *x, const double *p, double *f, void *user)
{
    (void)user;
    f[0] = x[1];
    f[1] = -x[0] - p[0] * x[1];
    f[2] = x[3];
    f[3] = -2.0 * x[2] - p[0] * x[3];
    return 0;
}

static int lin_jac_nan(const double *x, const double *p, double *jac, void *user)
{
    (void)x;
    (void)user;
    memset(jac, 0, 16 * sizeof *jac);
    jac[0 + 4 * 1] = 1;
    jac[1 + 4 * 0] = -1;
    jac[1 + 4 * 1] = -p[0];
    jac[2 + 4 * 3] = 1;
    jac[3 + 4 * 2] = -2;
    jac[3 + 4 * 3] = p[0] > 0.5 ? NAN : -p[0];
    return 0;
}

/* An eigenvalue sweep where the Jacobian turns NaN: 0.2.0 returned ELAPACK
 * ("dgeev info -5") and OpenBLAS printed "On entry to DGEBAL parameter number
 * 3 had an illegal value" on stderr. */
static void D7_nan_jacobian_never_reaches_lapack(void **state)
{
    (void)state;
    static const char *names[] = {"c"};
    double c0 = 0.1;
    hunting_system *s = NULL;
    assert_ok(hunting_system_create(&s, 4, 1, names, &c0, lin_rhs, NULL));
    assert_ok(hunting_system_set_jacobian(s, lin_jac_nan));
    const double pv[3] = {0.1, 0.3, 0.7};
    double re[12], im[12];
    struct capture cap;
    stderr_begin(&cap);
    hunting_clear_error();
    int rc = hunting_eigenvalue_sweep(s, 0, 3, pv, NULL, NULL, re, im);
    long printed = stderr_end(&cap);
    assert_int_equal(rc, HUNTING_ENONFINITE);
    assert_int_equal(printed, 0);
    assert_true(strstr(hunting_last_error(), "not finite") != NULL ||
                strstr(hunting_last_error(), "non-finite") != NULL);
    hunting_system_free(s);
}

/* The kernels themselves, small (plain C) and large (LAPACK) orders. */
static void D7_linalg_refuses_nonfinite_matrices(void **state)
{
    (void)state;
    static const size_t orders[] = {4, 20};
    struct capture cap;
    stderr_begin(&cap);
    for (int o = 0; o < 2; o++) {
        size_t n = orders[o];
        double *a = malloc(n * n * sizeof *a), *re = malloc(2 * n * sizeof *re), *im = re + n;
        double *w = malloc(hx_eig_work(n) * sizeof *w);
        double complex *z = malloc(n * n * sizeof *z);
        int *ipiv = malloc(n * sizeof *ipiv);
        assert_non_null(a);
        assert_non_null(re);
        assert_non_null(w);
        assert_non_null(z);
        assert_non_null(ipiv);
        const double bad[3] = {NAN, INFINITY, -INFINITY};
        for (int b = 0; b < 3; b++) {
            for (size_t k = 0; k < n * n; k++) a[k] = k % (n + 1) == 0 ? 2.0 : 0.1;
            a[n * n - 2] = bad[b];
            for (size_t k = 0; k < n * n; k++) z[k] = a[k];
            assert_int_equal(hx_eig(n, a, re, im, w), HUNTING_ENONFINITE);
            assert_int_equal(hx_lu(n, a, ipiv), HUNTING_ENONFINITE);
            assert_int_equal(hx_zlu(n, z, ipiv, 0), HUNTING_ENONFINITE);
            assert_int_equal(hx_zlu(n, z, ipiv, 1), HUNTING_ENONFINITE);
            assert_true(isnan(hx_det_scaled(n, a, ipiv, 1.0)));
            z[1] = CMPLX(0.0, bad[b]);
            z[n * n - 2] = 0.1;
            assert_int_equal(hx_zlu(n, z, ipiv, 0), HUNTING_ENONFINITE);
        }
        /* a clean matrix still works: diag 2, off-diagonal 0.1 */
        for (size_t k = 0; k < n * n; k++) a[k] = k % (n + 1) == 0 ? 2.0 : 0.1;
        assert_int_equal(hx_eig(n, a, re, im, w), HUNTING_OK);
        /* 1.9 I + 0.1 (ones): eigenvalues 1.9 + 0.1 n (once) and 1.9 */
        assert_close(re[0], 1.9 + 0.1 * (double)n, 1e-12);
        assert_close(re[n - 1], 1.9, 1e-12);
        free(a);
        free(re);
        free(w);
        free(z);
        free(ipiv);
    }
    long printed = stderr_end(&cap);
    assert_int_equal(printed, 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(D1_gaussian_overflow_fails_hopf_find),
        cmocka_unit_test(D1_nan_jacobian_in_l1_step_fails),
        cmocka_unit_test(D3_line_longer_than_maximum_is_eparse),
        cmocka_unit_test(D3_dev_zero_fails_at_once),
        cmocka_unit_test(D3_every_allocation_failure_is_enomem),
        cmocka_unit_test(D3_out_of_memory_is_not_end_of_file),
        cmocka_unit_test(D4_equilibrium_nan_rhs),
        cmocka_unit_test(D6_chained_message_keeps_cause),
        cmocka_unit_test(D6_public_chain_names_cause_once),
        cmocka_unit_test(D7_nan_jacobian_never_reaches_lapack),
        cmocka_unit_test(D7_linalg_refuses_nonfinite_matrices),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
