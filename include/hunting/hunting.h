/* libhunting: nonlinear stability analysis of railway wheelsets.
 * Umbrella header: include this one. */
#ifndef HUNTING_HUNTING_H
#define HUNTING_HUNTING_H

#include "export.h"
#include "version.h"
#include "error.h"
#include "options.h"
#include "system.h"
#include "vehicle.h"
#include "conicity.h"
#include "flange.h"
#include "wheelset.h"
#include "stability.h"
#include "hopf.h"
#include "integrate.h"
#include "cycles.h"
#include "cyclestate.h"
#include "report.h"
#include "twopar.h"
#include "profile.h"
#include "contact.h"
#include "geometry.h"
#include "life.h"

#endif
