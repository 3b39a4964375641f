#include "hunting/version.h"

const char *hunting_version(void) { return HUNTING_VERSION_STRING; }

int hunting_version_number(void) { return HUNTING_VERSION_NUMBER; }
