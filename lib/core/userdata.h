/* Internal: user data with a destructor, shared by the copies of a handle.
 *
 * The one ownership mechanism of the library for data a caller hands over
 * (hunting_system_set_user, hunting_conicity_create_callback,
 * hunting_flange_create_callback): a reference-counted block holding the
 * pointer and its destructor.  Copies of a handle take a reference; the
 * destructor runs once, when the last reference goes.  The count is atomic,
 * so copies may be made and freed from several threads. */
#ifndef HX_USERDATA_H
#define HX_USERDATA_H

struct hx_userdata;

/* A block owning `user` (destroy may be NULL: not owned, nothing to run);
 * NULL when memory runs out (the caller then still owns user). */
struct hx_userdata *hx_userdata_new(void *user, void (*destroy)(void *));
/* Another reference to u (u may be NULL); returns u. */
struct hx_userdata *hx_userdata_ref(struct hx_userdata *u);
/* Drop a reference (u may be NULL); the last one runs the destructor. */
void hx_userdata_unref(struct hx_userdata *u);
/* Free a block that was never shared without running its destructor (a
 * constructor that fails after hx_userdata_new: the caller keeps its data). */
void hx_userdata_disown(struct hx_userdata *u);
/* The pointer held (NULL for a NULL block). */
void *hx_userdata_get(const struct hx_userdata *u);

#endif
