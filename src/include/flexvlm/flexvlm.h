/* libflexvlm: vortex-lattice aerodynamics of flexible wings (VLM4FW method). */
#ifndef FLEXVLM_H
#define FLEXVLM_H

#ifdef __cplusplus
extern "C" {
#endif

#define FLEXVLM_VERSION_MAJOR 0
#define FLEXVLM_VERSION_MINOR 1
#define FLEXVLM_VERSION_PATCH 0
#define FLEXVLM_VERSION_STRING "0.1.0"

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

#ifdef __cplusplus
}
#endif

#endif
