/* The option parser itself (clients/args/fvargs.c) on argument vectors:
 * values set, --name=value, "--" ending the options, last value wins,
 * the open lower bound, required options and positionals, a value that is
 * an option refused, and the coupling overrides applied to a case and
 * re-validated. */
#include "coupling_opts.h"
#include "fvargs.h"
#include "fvtest.h"
#include "report.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

typedef struct {
    const char *path, *out;
    double w;
    int n, flag, choice;
} targets;

static const char *const COLOURS[] = {"red", "green", NULL};

static fva_result parse(targets *t, int argc, char **argv)
{
    memset(t, 0, sizeof *t);
    t->w = NAN;
    t->n = -1;
    t->choice = -1;
    const fva_option opts[] = {
        {.name = "--out", .kind = FVA_STRING, .target = &t->out, .metavar = "DIR", .flags = FVA_REQUIRED},
        {.name = "--w", .kind = FVA_DOUBLE, .target = &t->w, .lo = 0, .hi = 2, .flags = FVA_LO_OPEN},
        {.name = "--n", .kind = FVA_INT, .target = &t->n, .lo = 1, .hi = 10},
        {.name = "--flag", .kind = FVA_FLAG, .target = &t->flag},
        {.name = "--colour", .kind = FVA_CHOICE, .target = &t->choice, .choices = COLOURS},
        {.kind = FVA_END},
    };
    const fva_positional pos[] = {{"CASE", &t->path, 1}, {NULL, NULL, 0}};
    const fva_spec spec = {.program = "test_args", .positional = pos, .groups = {opts}};
    return fva_parse(&spec, argc, argv);
}

#define ARGV(...) (char *[]){"prog", __VA_ARGS__, NULL}
#define ARGC(...) ((int)(sizeof((char *[]){"prog", __VA_ARGS__}) / sizeof(char *)))
#define PARSE(t, ...) parse(t, ARGC(__VA_ARGS__), ARGV(__VA_ARGS__))

int main(void)
{
    targets t;
    FVT_CHECK(PARSE(&t, "c.json", "--out", "o", "--w=1.5", "--n", "3", "--flag", "--colour", "green") == FVA_PARSED);
    FVT_CHECK(t.path && !strcmp(t.path, "c.json") && !strcmp(t.out, "o"));
    FVT_CHECK(t.w == 1.5 && t.n == 3 && t.flag == 1 && t.choice == 1);
    FVT_CHECK(PARSE(&t, "--out", "a", "--out", "b", "--", "-x.json") == FVA_PARSED);
    FVT_CHECK(!strcmp(t.out, "b") && !strcmp(t.path, "-x.json"));
    FVT_CHECK(isnan(t.w) && t.n == -1 && t.choice == -1);
    FVT_CHECK(PARSE(&t, "c", "--out", "o", "--w", "2") == FVA_PARSED && t.w == 2.0);

    FVT_CHECK(PARSE(&t, "c", "--out", "o", "--w", "0") == FVA_BAD_USAGE);   /* open bound */
    FVT_CHECK(PARSE(&t, "c", "--out", "o", "--w", "2.0001") == FVA_BAD_USAGE);
    FVT_CHECK(PARSE(&t, "c", "--out", "o", "--w", "inf") == FVA_BAD_USAGE);
    FVT_CHECK(PARSE(&t, "c", "--out", "o", "--n", "11") == FVA_BAD_USAGE);
    FVT_CHECK(PARSE(&t, "c", "--out", "o", "--n", "3x") == FVA_BAD_USAGE);
    FVT_CHECK(PARSE(&t, "c", "--out", "o", "--n", "") == FVA_BAD_USAGE);
    FVT_CHECK(PARSE(&t, "c", "--out", "o", "--flag=1") == FVA_BAD_USAGE);
    FVT_CHECK(PARSE(&t, "c", "--out", "--flag") == FVA_BAD_USAGE);         /* a value that is an option */
    FVT_CHECK(PARSE(&t, "c", "--out", "o", "-x") == FVA_BAD_USAGE);
    FVT_CHECK(PARSE(&t, "c", "d", "--out", "o") == FVA_BAD_USAGE);         /* one positional only */
    FVT_CHECK(PARSE(&t, "--out", "o") == FVA_BAD_USAGE);                   /* positional required */
    FVT_CHECK(PARSE(&t, "c") == FVA_BAD_USAGE);                            /* --out required */
    FVT_CHECK(PARSE(&t, "c", "--colour", "blue", "--out", "o") == FVA_BAD_USAGE);
    FVT_CHECK(fva_exit_status(FVA_BAD_USAGE) == 2 && fva_exit_status(FVA_HELP_SHOWN) == 0);

    /* Coupling overrides: applied, then the case validated again. */
    fva_coupling k;
    fva_coupling_init(&k);
    fva_option table[FVA_COUPLING_TABLE_LEN];
    fva_coupling_table(&k, table);
    const char *case_path = NULL;
    const fva_positional pos[] = {{"CASE", &case_path, 1}, {NULL, NULL, 0}};
    const fva_spec spec = {.program = "test_args", .positional = pos, .groups = {table}};
    FVT_CHECK(fva_parse(&spec, ARGC("c", "--max-iterations", "7", "--relaxation", "0.25", "--acceleration",
                                    "iqn-ils", "--tolerance", "0"),
                        ARGV("c", "--max-iterations", "7", "--relaxation", "0.25", "--acceleration", "iqn-ils",
                             "--tolerance", "0")) == FVA_PARSED);
    fv_case c;
    fv_case_init(&c);
    c.coupling.min_iterations = 9;
    fv_error e;
    int rc = fva_coupling_apply(&k, &c, &e);
    FVT_CHECK(c.coupling.max_iterations == 7 && c.coupling.min_iterations == 7);
    FVT_CHECK(c.coupling.relaxation == 0.25 && c.coupling.acceleration == FV_ACCEL_IQN_ILS);
    FVT_CHECK(c.coupling.tolerance == 0.0 && c.coupling.increments == 1);
    (void)rc; /* the bare case has no wing: validation fails, but not on the coupling */
    FVT_CHECK(rc != FV_OK && !strstr(e.msg, "coupling"));
    fv_case_free(&c);

    /* Error lines name the program once, the context once. */
    char line[512];
    FVT_CHECK(!strcmp(fva_format_error("flexvlm beam", NULL, "beam: Newton failed", line, sizeof line),
                      "flexvlm beam: Newton failed"));
    FVT_CHECK(!strcmp(fva_format_error("flexvlm-beam", "c.json", "c.json: cannot open", line, sizeof line),
                      "flexvlm-beam: c.json: cannot open"));
    FVT_CHECK(!strcmp(fva_format_error("flexvlm-beam", "c.json", "coupling increment 1", line, sizeof line),
                      "flexvlm-beam: c.json: coupling increment 1"));
    FVT_CHECK(!strcmp(fva_format_error("flexvlm coupled", "c.json", "beamish: x", line, sizeof line),
                      "flexvlm coupled: c.json: beamish: x"));
    FVT_CHECK(!strcmp(fva_num("%.3f", NAN, line, sizeof line), "not computed"));
    FVT_CHECK(!strcmp(fva_num("%.3f", 0.5, line, sizeof line), "0.500"));
    return fvt_finish("args");
}
