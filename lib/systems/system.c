/* The generic system handle: creation, parameters, checked evaluation. */
#include <stdlib.h>
#include <string.h>

#include "core/status.h"
#include "systems/system_impl.h"

static void system_release(hunting_system *s)
{
    if (!s) return;
    if (s->names)
        for (size_t i = 0; i < s->np; i++) free(s->names[i]);
    free(s->names);
    if (s->units)
        for (size_t i = 0; i < s->np; i++) free(s->units[i]);
    free(s->units);
    free(s->p);
    if (s->ops && s->ops->free_user) s->ops->free_user(s->user);
    hx_userdata_unref(s->ud);
    free(s);
}

void hunting_system_free(hunting_system *s) { system_release(s); }

static char *dup_string(const char *t)
{
    size_t len = strlen(t) + 1;
    char *c = malloc(len);
    if (c) memcpy(c, t, len);
    return c;
}

/* Shared constructor: validates names and values, copies them. */
static int system_new(const char *func, hunting_system **out, size_t n, size_t np,
                      const char *const *names, const double *values, hunting_rhs_fn rhs,
                      void *user, const struct hx_system_ops *ops)
{
    if (n == 0) return hx_fail(HUNTING_EDIM, func, "state dimension n must be >= 1");
    if (!rhs) return hx_fail(HUNTING_ENULL, func, "rhs is NULL");
    if (np > 0 && (!names || !values))
        return hx_fail(HUNTING_ENULL, func, "param_names or param_values is NULL with %zu parameters", np);
    for (size_t i = 0; i < np; i++) {
        if (!names[i] || !names[i][0])
            return hx_fail(HUNTING_EINVAL, func, "parameter %zu has an empty name", i);
        for (size_t j = 0; j < i; j++)
            if (strcmp(names[i], names[j]) == 0)
                return hx_fail(HUNTING_EINVAL, func, "parameter name \"%s\" is used twice", names[i]);
        if (!isfinite(values[i]))
            return hx_fail(HUNTING_ENONFINITE, func, "parameter %s = %g is not finite", names[i], values[i]);
    }
    hunting_system *s = calloc(1, sizeof *s);
    if (!s) return hx_fail(HUNTING_ENOMEM, func, "out of memory");
    s->n = n;
    s->np = np;
    s->rhs = rhs;
    s->user = user;
    s->ops = ops;
    s->names = calloc(np ? np : 1, sizeof *s->names);
    s->p = calloc(np ? np : 1, sizeof *s->p);
    if (!s->names || !s->p) {
        s->ops = NULL; /* the caller still owns user */
        system_release(s);
        return hx_fail(HUNTING_ENOMEM, func, "out of memory");
    }
    for (size_t i = 0; i < np; i++) {
        s->names[i] = dup_string(names[i]);
        if (!s->names[i]) {
            s->ops = NULL;
            system_release(s);
            return hx_fail(HUNTING_ENOMEM, func, "out of memory");
        }
        s->p[i] = values[i];
    }
    *out = s;
    return HUNTING_OK;
}

int hunting_system_create(hunting_system **out, size_t n, size_t nparams,
                          const char *const *param_names, const double *param_values,
                          hunting_rhs_fn rhs, void *user)
{
    HX_CHECK_NULL(out);
    *out = NULL;
    return system_new(__func__, out, n, nparams, param_names, param_values, rhs, user, NULL);
}

int hx_system_create_builtin(hunting_system **out, size_t n, size_t np,
                             const char *const *names, const double *values, hunting_rhs_fn rhs,
                             hunting_jacobian_fn jac, hunting_d2_fn d2, hunting_d3_fn d3,
                             void *user, const struct hx_system_ops *ops)
{
    int rc = system_new(__func__, out, n, np, names, values, rhs, user, ops);
    if (rc != HUNTING_OK) {
        if (ops && ops->free_user) ops->free_user(user);
        return rc;
    }
    (*out)->jac = jac;
    (*out)->d2 = d2;
    (*out)->d3 = d3;
    return HUNTING_OK;
}

int hunting_system_set_jacobian(hunting_system *s, hunting_jacobian_fn jac)
{
    HX_CHECK_NULL(s);
    s->jac = jac;
    return HUNTING_OK;
}

int hunting_system_set_d2(hunting_system *s, hunting_d2_fn d2)
{
    HX_CHECK_NULL(s);
    s->d2 = d2;
    return HUNTING_OK;
}

int hunting_system_set_d3(hunting_system *s, hunting_d3_fn d3)
{
    HX_CHECK_NULL(s);
    s->d3 = d3;
    return HUNTING_OK;
}

int hunting_system_copy(hunting_system **out, const hunting_system *src)
{
    HX_CHECK_NULL(out);
    *out = NULL;
    HX_CHECK_NULL(src);
    void *user = src->user;
    if (src->ops && src->ops->copy_user) {
        user = src->ops->copy_user(src->user);
        if (!user) return hx_fail(HUNTING_ENOMEM, __func__, "out of memory");
    }
    int rc = system_new(__func__, out, src->n, src->np, (const char *const *)src->names, src->p,
                        src->rhs, user, src->ops);
    if (rc != HUNTING_OK) {
        if (src->ops && src->ops->free_user) src->ops->free_user(user);
        return rc;
    }
    hunting_system *c = *out;
    c->jac = src->jac;
    c->d2 = src->d2;
    c->d3 = src->d3;
    c->ud = hx_userdata_ref(src->ud);
    if (src->units) {
        c->units = calloc(src->np ? src->np : 1, sizeof *c->units);
        for (size_t i = 0; c->units && i < src->np; i++)
            if (src->units[i] && !(c->units[i] = dup_string(src->units[i]))) {
                for (size_t k = 0; k < i; k++) free(c->units[k]);
                free(c->units);
                c->units = NULL;
            }
        if (!c->units) {
            system_release(c);
            *out = NULL;
            return hx_fail(HUNTING_ENOMEM, __func__, "out of memory");
        }
    }
    return HUNTING_OK;
}

void *hunting_system_user(const hunting_system *s)
{
    return (s && s->ops == NULL) ? s->user : NULL;
}

int hunting_system_set_user(hunting_system *s, void *user, void (*destroy)(void *))
{
    HX_CHECK_NULL(s);
    if (s->ops != NULL)
        return hx_fail(HUNTING_EINVAL, __func__,
                       "a built-in system's callbacks use their own data (no user data to set)");
    struct hx_userdata *ud = NULL;
    if (destroy != NULL && !(ud = hx_userdata_new(user, destroy)))
        return hx_fail(HUNTING_ENOMEM, __func__, "out of memory");
    hx_userdata_unref(s->ud);
    s->ud = ud;
    s->user = user;
    return HUNTING_OK;
}

const char *hunting_system_param_unit(const hunting_system *s, size_t i)
{
    if (!s || i >= s->np) return NULL;
    if (s->ops && s->ops->param_unit) return s->ops->param_unit(i);
    return (s->units && s->units[i]) ? s->units[i] : "";
}

int hunting_system_set_param_unit(hunting_system *s, size_t i, const char *unit)
{
    HX_CHECK_NULL(s);
    HX_CHECK_NULL(unit);
    if (i >= s->np)
        return hx_fail(HUNTING_EINVAL, __func__, "parameter index %zu out of range (%zu parameters)",
                       i, s->np);
    if (s->ops != NULL)
        return hx_fail(HUNTING_EINVAL, __func__, "the units of a built-in system are fixed");
    if (!s->units && !(s->units = calloc(s->np, sizeof *s->units)))
        return hx_fail(HUNTING_ENOMEM, __func__, "out of memory");
    char *u = dup_string(unit);
    if (!u) return hx_fail(HUNTING_ENOMEM, __func__, "out of memory");
    free(s->units[i]);
    s->units[i] = u;
    return HUNTING_OK;
}

size_t hunting_system_dim(const hunting_system *s) { return s ? s->n : 0; }

size_t hunting_system_nparams(const hunting_system *s) { return s ? s->np : 0; }

const char *hunting_system_param_name(const hunting_system *s, size_t i)
{
    return (s && i < s->np) ? s->names[i] : NULL;
}

int hunting_system_param_index(const hunting_system *s, const char *name, size_t *i)
{
    HX_CHECK_NULL(s);
    HX_CHECK_NULL(name);
    HX_CHECK_NULL(i);
    for (size_t k = 0; k < s->np; k++)
        if (strcmp(s->names[k], name) == 0) {
            *i = k;
            return HUNTING_OK;
        }
    return hx_fail(HUNTING_EUNKNOWN, __func__, "no parameter named \"%s\"", name);
}

int hx_system_check_param(const hunting_system *s, const char *func, size_t i, double value)
{
    if (i >= s->np)
        return hx_fail(HUNTING_EINVAL, func, "parameter index %zu out of range (%zu parameters)", i, s->np);
    if (!isfinite(value))
        return hx_fail(HUNTING_ENONFINITE, func, "%s = %g is not finite", s->names[i], value);
    if (s->ops && s->ops->check_param) return s->ops->check_param(func, i, value);
    return HUNTING_OK;
}

int hunting_system_set_param(hunting_system *s, size_t i, double value)
{
    HX_CHECK_NULL(s);
    int rc = hx_system_check_param(s, __func__, i, value);
    if (rc != HUNTING_OK) return rc;
    s->p[i] = value;
    return HUNTING_OK;
}

int hunting_system_get_param(const hunting_system *s, size_t i, double *value)
{
    HX_CHECK_NULL(s);
    HX_CHECK_NULL(value);
    if (i >= s->np)
        return hx_fail(HUNTING_EINVAL, __func__, "parameter index %zu out of range (%zu parameters)", i, s->np);
    *value = s->p[i];
    return HUNTING_OK;
}

int hunting_system_set_param_by_name(hunting_system *s, const char *name, double value)
{
    size_t i;
    int rc = hunting_system_param_index(s, name, &i);
    return rc != HUNTING_OK ? rc : hunting_system_set_param(s, i, value);
}

int hunting_system_get_param_by_name(const hunting_system *s, const char *name, double *value)
{
    size_t i;
    int rc = hunting_system_param_index(s, name, &i);
    return rc != HUNTING_OK ? rc : hunting_system_get_param(s, i, value);
}

int hunting_system_has_derivative(const hunting_system *s, int order, int *has)
{
    HX_CHECK_NULL(s);
    HX_CHECK_NULL(has);
    switch (order) {
    case 1: *has = s->jac != NULL; return HUNTING_OK;
    case 2: *has = s->d2 != NULL; return HUNTING_OK;
    case 3: *has = s->d3 != NULL; return HUNTING_OK;
    default: return hx_fail(HUNTING_EINVAL, __func__, "derivative order %d is not 1, 2 or 3", order);
    }
}

/* ---- checked public evaluation ------------------------------------------------ */

static int check_out(const char *func, const char *what, const double *v, size_t n)
{
    for (size_t i = 0; i < n; i++)
        if (!isfinite(v[i]))
            return hx_fail(HUNTING_ENONFINITE, func, "%s[%zu] = %g is not finite (evaluation overflow?)",
                           what, i, v[i]);
    return HUNTING_OK;
}

/* Run an evaluation with a temporary workspace. */
#define WITH_WORK(s, expr)                                                         \
    do {                                                                           \
        double *work = malloc(hx_eval_work((s)->n) * sizeof *work);                \
        if (!work) return hx_fail(HUNTING_ENOMEM, __func__, "out of memory");      \
        rc = (expr);                                                               \
        free(work);                                                                \
    } while (0)

int hunting_system_rhs(const hunting_system *s, const double *x, double *f)
{
    HX_CHECK_NULL(s);
    HX_CHECK_NULL(x);
    HX_CHECK_NULL(f);
    int rc = hx_check_finite_vec(__func__, "x", x, s->n);
    if (rc == HUNTING_OK) rc = hx_eval_rhs(s, x, s->p, f);
    if (rc == HUNTING_OK) rc = check_out(__func__, "f", f, s->n);
    return rc;
}

int hunting_system_jacobian(const hunting_system *s, const double *x, double *jac)
{
    HX_CHECK_NULL(s);
    HX_CHECK_NULL(x);
    HX_CHECK_NULL(jac);
    int rc = hx_check_finite_vec(__func__, "x", x, s->n);
    if (rc != HUNTING_OK) return rc;
    WITH_WORK(s, hx_eval_jac(s, x, s->p, jac, work));
    if (rc == HUNTING_OK) rc = check_out(__func__, "jac", jac, s->n * s->n);
    return rc;
}

int hunting_system_d2(const hunting_system *s, const double *x, const double *u, const double *v,
                      double *out)
{
    HX_CHECK_NULL(s);
    HX_CHECK_NULL(x);
    HX_CHECK_NULL(u);
    HX_CHECK_NULL(v);
    HX_CHECK_NULL(out);
    int rc = hx_check_finite_vec(__func__, "x", x, s->n);
    if (rc == HUNTING_OK) rc = hx_check_finite_vec(__func__, "u", u, s->n);
    if (rc == HUNTING_OK) rc = hx_check_finite_vec(__func__, "v", v, s->n);
    if (rc != HUNTING_OK) return rc;
    WITH_WORK(s, hx_eval_d2(s, x, s->p, u, v, out, work));
    if (rc == HUNTING_OK) rc = check_out(__func__, "out", out, s->n);
    return rc;
}

int hunting_system_d3(const hunting_system *s, const double *x, const double *u, const double *v,
                      const double *w, double *out)
{
    HX_CHECK_NULL(s);
    HX_CHECK_NULL(x);
    HX_CHECK_NULL(u);
    HX_CHECK_NULL(v);
    HX_CHECK_NULL(w);
    HX_CHECK_NULL(out);
    int rc = hx_check_finite_vec(__func__, "x", x, s->n);
    if (rc == HUNTING_OK) rc = hx_check_finite_vec(__func__, "u", u, s->n);
    if (rc == HUNTING_OK) rc = hx_check_finite_vec(__func__, "v", v, s->n);
    if (rc == HUNTING_OK) rc = hx_check_finite_vec(__func__, "w", w, s->n);
    if (rc != HUNTING_OK) return rc;
    WITH_WORK(s, hx_eval_d3(s, x, s->p, u, v, w, out, work));
    if (rc == HUNTING_OK) rc = check_out(__func__, "out", out, s->n);
    return rc;
}
