/* The flutter sweeps of a --flutter run on the monitor topic (FlutterStatus):
 * one message per speed through fvc_flutter_progress, and the final one of
 * each analysis with its flutter and divergence points. The link's client
 * and case handle are read at each call, because the link may have moved to
 * another server (or re-opened the case) since the last one. The monitor is
 * an observer: a message that cannot be published is a warning, never a
 * failure of the run. */
#ifndef FLEXVLM_COSIM_FLUTTER_MONITOR_H
#define FLEXVLM_COSIM_FLUTTER_MONITOR_H

#include "cosim_link.h"

typedef struct {
    fvcosim_link *link;
    const char *program;        /* prefix of the warning */
    /* Labels of the analyses in the order fv_flutter_analysis_case_run runs
     * them: the case's own (matched, deformed or undeformed), then the
     * undeformed one of a compare. */
    const char *runs[2];
    int n_runs, run;
    int last_index;             /* of the latest speed, -1 before the first */
    fvc_flutter_ctx pub;
    int warned;
} fvcosim_flutter_monitor;

void fvcosim_flutter_monitor_init(fvcosim_flutter_monitor *fm, fvcosim_link *link, const fv_case *c,
                                  const char *program);
/* The same for --gust: runs "gust-deformed" / "gust-undeformed" (and
 * "gust-undeformed" of a compare), one message per step of the analysis
 * (fv_gust_analysis_opts.progress), then fvcosim_gust_monitor_done. */
void fvcosim_gust_monitor_init(fvcosim_flutter_monitor *fm, fvcosim_link *link, const fv_case *c,
                               const char *program);
/* The final message of run k (0 the case's, 1 the compare's) of n_steps steps. */
void fvcosim_gust_monitor_done(fvcosim_flutter_monitor *fm, int k, int n_steps, int n_modes);
/* fv_flutter_progress_fn; ctx: the fvcosim_flutter_monitor. A speed index
 * that does not follow the previous one starts the next analysis. */
void fvcosim_flutter_monitor_progress(void *ctx, int index, int n_speeds, double speed, const double *damping,
                                      const double *omega, int n_modes);
/* The final messages: und NULL when the case has no compare run. */
void fvcosim_flutter_monitor_results(fvcosim_flutter_monitor *fm, const fv_flutter_result *main_res,
                                     const fv_flutter_result *und);

#endif
