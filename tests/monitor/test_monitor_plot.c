/* The monitor's span-load plot from runs built here (no DDS): flexible
 * loads are drawn at the undeformed stations (the data's abscissae reach the
 * rigid tip station, not the bent wing's shorter y), both axes start at 0,
 * the legend is inside the frame, and two clients of one case with the same
 * rigid loading get one rigid curve naming both (a third case its own).
 * gnuplot renders the script (PNG and SVG). */
#include "monitor_plot.h"
#include "monitor_runs.h"
#include "fvtest.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

enum { NS = 10 };

static void add(mon_runs *runs, const char *hex, const char *client, const char *case_name, int inc,
                double scale_y, double scale_load)
{
    static fvc_iteration_sample s;
    memset(&s, 0, sizeof s);
    snprintf(s.client_hex, sizeof s.client_hex, "%s", hex);
    snprintf(s.client_name, sizeof s.client_name, "%s", client);
    snprintf(s.case_name, sizeof s.case_name, "%s", case_name);
    s.case_handle = 1;
    s.increment = inc;
    s.n_increments = 1;
    s.iteration = inc;
    s.residual = inc ? 1e-8 : NAN;
    s.CL = 0.5;
    s.converged = 1;
    s.n_strips = NS;
    for (int k = 0; k < NS; k++) {
        double y0 = 0.35 * (k + 0.5) / NS;
        s.strip_y[k] = scale_y * y0;
        s.strip_load[k] = scale_load * sqrt(1.0 - (y0 / 0.35) * (y0 / 0.35));
    }
    int is_new;
    FVT_CHECK(mon_runs_add(runs, &s, &is_new) != NULL && is_new);
}

static int count(const char *text, const char *what)
{
    int n = 0;
    for (const char *p = text; p && (p = strstr(p, what)); p += strlen(what))
        n++;
    return n;
}

int main(void)
{
    mon_runs runs = {0};
    add(&runs, "aa", "beam", "wing", 0, 1.0, 1.0);
    add(&runs, "aa", "beam", "wing", 1, 0.8, 0.9);     /* bent: strips at 0.8 y */
    add(&runs, "bb", "ccx", "wing", 0, 1.0, 1.0);      /* same case, same rigid loads */
    add(&runs, "bb", "ccx", "wing", 1, 0.85, 0.95);
    add(&runs, "cc", "beam", "other", 0, 1.0, 1.2);    /* another case */
    add(&runs, "cc", "beam", "other", 1, 0.9, 1.1);
    FVT_CHECK(runs.n_runs == 3);

    char dir[] = "/tmp/fvmonplotXXXXXX", path[256], msg[512];
    FVT_CHECK(mkdtemp(dir) != NULL);
    int rc = mon_write_plots(&runs, dir, "gnuplot", msg, sizeof msg);
    if (rc)
        fprintf(stderr, "plots: %s\n", msg);
    FVT_CHECK(rc == 0);

    snprintf(path, sizeof path, "%s/span_load.gp", dir);
    char *gp = fvt_read_file(path);
    FVT_CHECK(gp != NULL);
    printf("%s", gp ? gp : "");
    /* Two rigid curves per terminal (PNG, SVG): one for "wing" naming both clients, one for "other". */
    FVT_CHECK(count(gp, "title \"rigid:") == 2 * 2);
    FVT_CHECK(count(gp, "rigid: wing / beam, wing / ccx\"") == 2);
    FVT_CHECK(count(gp, "rigid: other / beam\"") == 2);
    FVT_CHECK(count(gp, "set yrange [0:*]") == 2 && count(gp, "set xrange [0:*]") == 2);
    FVT_CHECK(count(gp, "set key inside") == 2 && count(gp, "key outside") == 0);
    free(gp);

    /* The flexible block of the bent wing reaches the undeformed last station. */
    snprintf(path, sizeof path, "%s/span_load.dat", dir);
    FILE *f = fopen(path, "r");
    double y, load, ymax = 0;
    char line[256];
    int block = 0, in_block0 = 1;
    while (f && fgets(line, sizeof line, f)) {
        if (line[0] == '\n') {
            block += in_block0;
            in_block0 = 0;
            continue;
        }
        if (block == 0 && sscanf(line, "%lf %lf", &y, &load) == 2 && y > ymax)
            ymax = y;
    }
    if (f)
        fclose(f);
    printf("last flexible station %.6f m (undeformed %.6f, deformed %.6f)\n", ymax, 0.35 * 9.5 / NS,
           0.8 * 0.35 * 9.5 / NS);
    FVT_NEAR(ymax, 0.35 * 9.5 / NS, 1e-9);

    struct stat st;
    snprintf(path, sizeof path, "%s/span_load.png", dir);
    FVT_CHECK(stat(path, &st) == 0 && st.st_size > 1000);
    snprintf(path, sizeof path, "%s/span_load.svg", dir);
    FVT_CHECK(stat(path, &st) == 0 && st.st_size > 1000);

    mon_runs_free(&runs);
    char cmd[300];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
    FVT_CHECK(system(cmd) == 0);
    return fvt_finish("monitor_plot");
}
