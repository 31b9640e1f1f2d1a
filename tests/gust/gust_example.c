/* One reader and one writer of the edited gust example (gust_example.h) for
 * test_gust_cli and bench_gust, which each change other keys of it. */
#include "gust_example.h"
#include "fvtest.h"

#include <stdio.h>
#include <stdlib.h>

cJSON *gust_example_read(void)
{
    char src[1024];
    char *text = fvt_read_file(fvt_source_path("examples/gust_goland.json", src, sizeof src));
    cJSON *c = text ? cJSON_Parse(text) : NULL;
    free(text);
    return c;
}

int gust_example_write(cJSON *c, const char *path)
{
    char *out = cJSON_Print(c);
    cJSON_Delete(c);
    FILE *f = fopen(path, "w");
    int rc = f && out && fputs(out, f) >= 0 ? 0 : -1;
    if (f)
        fclose(f);
    free(out);
    return rc;
}
