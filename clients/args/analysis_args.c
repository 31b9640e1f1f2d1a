/* One table for the options `flexvlm flutter` and `flexvlm gust` share, so
 * that their names, metavars and help read the same (analysis_args.h). */
#include "analysis_args.h"

#include <string.h>

#define MAX_OPTIONS 16

fva_result fva_parse_analysis(const fva_analysis_spec *as, int argc, char **argv, fva_analysis_args *a)
{
    memset(a, 0, sizeof *a);
    a->gnuplot = "gnuplot";
    fva_option opts[MAX_OPTIONS] = {
        {.name = "--json", .kind = FVA_STRING, .target = &a->json_path, .metavar = "FILE", .help = as->json_help},
        {.name = "--out", .kind = FVA_STRING, .target = &a->out_dir, .metavar = "DIR", .help = as->out_help},
        {.name = "--gnuplot", .kind = FVA_STRING, .target = &a->gnuplot, .metavar = "PROGRAM",
         .help = "gnuplot executable for the plots (default: gnuplot from PATH)"},
    };
    int n = 3;
    for (int i = 0; as->extra && as->extra[i].kind != FVA_END && n < MAX_OPTIONS - 2; i++)
        opts[n++] = as->extra[i];
    opts[n++] = (fva_option){.name = "--quiet", .kind = FVA_FLAG, .target = &a->quiet, .help = "no progress lines"};
    opts[n] = (fva_option){.kind = FVA_END};
    const fva_positional pos[] = {{"CASE.json", &a->case_path, 1}, {NULL, NULL, 0}};
    const fva_spec spec = {.program = as->program, .synopsis = "CASE.json [options]", .about = as->about,
                           .positional = pos, .groups = {opts}};
    return fva_parse(&spec, argc, argv);
}
