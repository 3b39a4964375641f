/* Shared user data with a destructor (lib/core/userdata.h). */
#include <stdatomic.h>
#include <stdlib.h>

#include "core/alloc.h"
#include "core/userdata.h"

struct hx_userdata {
    atomic_size_t refs;
    void *user;
    void (*destroy)(void *);
};

struct hx_userdata *hx_userdata_new(void *user, void (*destroy)(void *))
{
    struct hx_userdata *u = hx_malloc(sizeof *u);
    if (u == NULL) return NULL;
    atomic_init(&u->refs, 1);
    u->user = user;
    u->destroy = destroy;
    return u;
}

struct hx_userdata *hx_userdata_ref(struct hx_userdata *u)
{
    if (u != NULL) atomic_fetch_add_explicit(&u->refs, 1, memory_order_relaxed);
    return u;
}

void hx_userdata_unref(struct hx_userdata *u)
{
    if (u == NULL) return;
    if (atomic_fetch_sub_explicit(&u->refs, 1, memory_order_acq_rel) != 1) return;
    if (u->destroy != NULL) u->destroy(u->user);
    free(u);
}

void hx_userdata_disown(struct hx_userdata *u) { free(u); }

void *hx_userdata_get(const struct hx_userdata *u) { return u != NULL ? u->user : NULL; }
