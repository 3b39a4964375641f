/* hunting command-line tool: loading a user model from a shared object. */
#include "plugin.h"

#include "cli.h"

#include <dlfcn.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static void *plugin_handle;

int plugin_load(const char *spec, hunting_system **out)
{
    const char *colon = strchr(spec, ':');
    size_t len = colon != NULL ? (size_t)(colon - spec) : strlen(spec);
    const char *args = colon != NULL ? colon + 1 : "";
    char *path;
    void *sym;
    cli_user_system_fn make;
    int st;

    *out = NULL;
    if (len == 0) {
        fprintf(stderr, "hunting: --system: \"%.80s\" names no file (PATH.so[:ARGS])\n", spec);
        return CLI_EXIT_USAGE;
    }
    path = malloc(len + 3);
    if (path == NULL) {
        fprintf(stderr, "hunting: out of memory\n");
        return CLI_EXIT_NUMERIC;
    }
    /* dlopen searches the library path for a name without a '/': a file in
     * the working directory is meant. */
    if (memchr(spec, '/', len) == NULL) {
        memcpy(path, "./", 2);
        memcpy(path + 2, spec, len);
        path[len + 2] = '\0';
    } else {
        memcpy(path, spec, len);
        path[len] = '\0';
    }
    plugin_handle = dlopen(path, RTLD_NOW | RTLD_LOCAL);
    if (plugin_handle == NULL) {
        const char *e = dlerror();
        fprintf(stderr, "hunting: --system: cannot load \"%.80s\": %.200s\n", path,
                e != NULL ? e : "unknown error");
        free(path);
        return CLI_EXIT_USAGE;
    }
    sym = dlsym(plugin_handle, CLI_PLUGIN_SYMBOL);
    if (sym == NULL) {
        fprintf(stderr, "hunting: --system: \"%.80s\" does not export " CLI_PLUGIN_SYMBOL
                        "(hunting_system **out, const char *args)\n", path);
        free(path);
        plugin_unload();
        return CLI_EXIT_USAGE;
    }
    /* POSIX: a function pointer converts from the object pointer dlsym returns. */
    memcpy(&make, &sym, sizeof make);
    st = make(out, args);
    if (st != HUNTING_OK || *out == NULL) {
        const char *text = hunting_strerror(st);
        fprintf(stderr, "hunting: --system: " CLI_PLUGIN_SYMBOL " of \"%.80s\" with arguments "
                        "\"%.80s\" failed: status %d%s%s\n", path, args, st,
                text != NULL ? ", " : "", text != NULL ? text : "");
        hunting_system_free(*out);
        *out = NULL;
        free(path);
        plugin_unload();
        return CLI_EXIT_USAGE;
    }
    free(path);
    return CLI_EXIT_OK;
}

void plugin_unload(void)
{
    if (plugin_handle != NULL) {
        dlclose(plugin_handle);
        plugin_handle = NULL;
    }
}
