#include "goland_case.h"

#include "fvtest.h"

#include <cjson/cJSON.h>
#include <stdio.h>
#include <stdlib.h>

/* edits_json (may be NULL): {"structure": {"elements": 20}, "wing": ...}
 * merged one level deep (objects member by member). */
int fvt_goland_case(const char *flutter_json, const char *edits_json, const char *path)
{
    return fvt_flutter_case("examples/goland.json", flutter_json, edits_json, path);
}

int fvt_flutter_case(const char *source, const char *flutter_json, const char *edits_json, const char *path)
{
    char src[1024];
    cJSON *root = fvt_load_json(fvt_source_path(source, src, sizeof src));
    cJSON *fl = flutter_json ? cJSON_Parse(flutter_json) : NULL;
    cJSON *ed = edits_json ? cJSON_Parse(edits_json) : NULL;
    int rc = -1;
    if (!root || (flutter_json && !fl) || (edits_json && !ed))
        goto done;
    if (fl) {
        cJSON_AddItemToObject(root, "flutter", fl);
        fl = NULL;
    }
    for (cJSON *e = ed ? ed->child : NULL; e; e = e->next) {
        cJSON *t = cJSON_GetObjectItemCaseSensitive(root, e->string);
        if (t && cJSON_IsObject(t) && cJSON_IsObject(e)) {
            for (cJSON *m = e->child; m; m = m->next)
                if (cJSON_GetObjectItemCaseSensitive(t, m->string))
                    cJSON_ReplaceItemInObjectCaseSensitive(t, m->string, cJSON_Duplicate(m, 1));
                else
                    cJSON_AddItemToObject(t, m->string, cJSON_Duplicate(m, 1));
        } else {
            cJSON_DeleteItemFromObjectCaseSensitive(root, e->string);
            cJSON_AddItemToObject(root, e->string, cJSON_Duplicate(e, 1));
        }
    }
    char *text = cJSON_Print(root);
    FILE *f = text ? fopen(path, "w") : NULL;
    if (f) {
        rc = fputs(text, f) < 0 ? -1 : 0;
        if (fclose(f) != 0)
            rc = -1;
    }
    free(text);
done:
    cJSON_Delete(root);
    cJSON_Delete(fl);
    cJSON_Delete(ed);
    return rc;
}
