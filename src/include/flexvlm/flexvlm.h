/* libflexvlm: vortex-lattice aerodynamics of flexible wings (VLM4FW method). */
#ifndef FLEXVLM_H
#define FLEXVLM_H

/* FLEXVLM_VERSION_MAJOR/MINOR/PATCH/STRING, generated from project(VERSION)
 * into the build tree and installed next to this header. */
#include "flexvlm/version.h"

#include "error.h"
#include "case.h"
#include "mesh.h"
#include "results.h"
#include "solver.h"
#include "drag.h"
#include "structure.h"
#include "beam.h"
#include "io.h"
#include "coupling.h"
#include "dynamics.h"
#include "flutter.h"
#include "dlm.h"
#include "section_loads.h"
#include "load_cases.h"
#include "mapping.h"
#include "clock.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The version of the loaded library, "MAJOR.MINOR.PATCH" (static storage);
 * equals FLEXVLM_VERSION_STRING when headers and library match. */
const char *fv_version(void);

#ifdef __cplusplus
}
#endif

#endif
