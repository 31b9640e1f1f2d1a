/* SIGINT / SIGTERM in a structural client: the first one is remembered and
 * the run stops at its next aerodynamic request (the step in progress, an
 * aero reply or one structural solve, finishes; a ccx job runs in its own
 * process group and is not hit by the terminal's Ctrl-C), so the partial
 * summary and the checkpoint are written and the user is told how to
 * resume. The handler resets itself: a second Ctrl-C ends the process at
 * once. One flag per process, which is what a signal is. */
#include "cosim.h"

#include <signal.h>
#include <string.h>

static volatile sig_atomic_t g_signal;

static void on_signal(int sig) { g_signal = sig; }

void fvcosim_catch_signals(void)
{
    struct sigaction sa;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_signal;
    sa.sa_flags = SA_RESETHAND | SA_RESTART;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, NULL);
    sigaction(SIGTERM, &sa, NULL);
}

int fvcosim_signal(void) { return g_signal; }

const char *fvcosim_signal_name(int sig) { return sig == SIGINT ? "SIGINT" : sig == SIGTERM ? "SIGTERM" : "a signal"; }
