/* The Goland gust case of examples/gust_goland.json as the CLI tests and the
 * gust benchmark change it: read as a cJSON tree, edited by the caller, then
 * written where `flexvlm gust` reads it. */
#ifndef FV_TEST_GUST_EXAMPLE_H
#define FV_TEST_GUST_EXAMPLE_H

#include <cjson/cJSON.h>

/* examples/gust_goland.json parsed; NULL if it could not be read. */
cJSON *gust_example_read(void);
/* c printed to path and deleted: 0, or -1 when it could not be written. */
int gust_example_write(cJSON *c, const char *path);

#endif
