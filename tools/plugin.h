/* hunting command-line tool: user models loaded from a shared object
 * (--system PATH.so[:ARGS]). */
#ifndef HUNTING_TOOLS_PLUGIN_H
#define HUNTING_TOOLS_PLUGIN_H

#include <hunting/hunting.h>

/* The function a plugin exports (C linkage):
 *   int hunting_user_system(hunting_system **out, const char *args);
 * It builds the system (for instance with hunting_system_create) and returns
 * 0 (HUNTING_OK), or a non-zero status.  args is the text after the first
 * ':' of the --system argument, verbatim ("" when there is none). */
#define CLI_PLUGIN_SYMBOL "hunting_user_system"
typedef int (*cli_user_system_fn)(hunting_system **out, const char *args);

/* Load the plugin named by spec ("PATH" or "PATH:ARGS") and build its
 * system.  The shared object stays loaded until plugin_unload (the system's
 * callbacks live in it).  Returns an exit code (CLI_EXIT_*) after a message
 * naming the file on failure. */
int plugin_load(const char *spec, hunting_system **out);
/* Unload the shared object (after every system from it is freed). */
void plugin_unload(void);

#endif
