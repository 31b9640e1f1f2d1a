/* One protocol version: FLEXVLM_PROTOCOL_VERSION of the public client header
 * is PROTOCOL_VERSION of idl/flexvlm_types.idl (read from the file here, and
 * the generated constant), fvc_protocol_version() returns it, a real
 * flexvlm-server publishes it in its status, accepts a hello of that
 * version and refuses one above and one below it, saying which side to
 * upgrade. And one library version: the generated macros, fv_version() and
 * project(VERSION) of CMakeLists.txt (passed in as FV_PROJECT_VERSION). */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "driver.h"
#include "flexvlm_client.h"
#include "flexvlm_types.h"
#include "fvtest.h"

static unsigned idl_protocol_version(void)
{
    const char *src = getenv("FLEXVLM_SOURCE_DIR");
    char path[1024];
    snprintf(path, sizeof path, "%s/idl/flexvlm_types.idl", src ? src : ".");
    char *text = fvt_read_file(path);
    if (!text)
        return 0;
    const char *key = "const unsigned long PROTOCOL_VERSION =";
    const char *p = strstr(text, key);
    unsigned v = p ? (unsigned)strtoul(p + strlen(key), NULL, 10) : 0;
    free(text);
    return v;
}

/* A hello of version v: FV_ERR_INVALID naming both versions and the side to upgrade. */
static void refused(unsigned v, const char *upgrade)
{
    fvc_options o;
    fvc_options_init(&o);
    o.name = "protocol-test";
    o.protocol_version = v;
    fvc_client *c = NULL;
    fv_error err;
    fv_error_clear(&err);
    int rc = fvc_connect(&o, &c, &err);
    printf("hello of protocol %u: rc %d: %s\n", v, rc, err.msg);
    char want[128];
    snprintf(want, sizeof want, "client speaks %u, server sdk-protocol speaks %u; upgrade the %s", v,
             FLEXVLM_PROTOCOL_VERSION, upgrade);
    FVT_CHECK(rc == FV_ERR_INVALID);
    FVT_CHECK(strstr(err.msg, "protocol version mismatch") != NULL);
    FVT_CHECK(strstr(err.msg, want) != NULL);
    FVT_CHECK(c == NULL);
    fvc_disconnect(c);
}

int main(void)
{
    fvp_test_env(199);
    unsigned idl = idl_protocol_version();
    printf("protocol: idl file %u, generated %u, FLEXVLM_PROTOCOL_VERSION %u, fvc_protocol_version() %u\n", idl,
           (unsigned)flexvlm_PROTOCOL_VERSION, FLEXVLM_PROTOCOL_VERSION, fvc_protocol_version());
    FVT_CHECK(idl >= 1);
    FVT_CHECK(idl == FLEXVLM_PROTOCOL_VERSION);
    FVT_CHECK(flexvlm_PROTOCOL_VERSION == FLEXVLM_PROTOCOL_VERSION);
    FVT_CHECK(fvc_protocol_version() == FLEXVLM_PROTOCOL_VERSION);

    char v[64];
    snprintf(v, sizeof v, "%d.%d.%d", FLEXVLM_VERSION_MAJOR, FLEXVLM_VERSION_MINOR, FLEXVLM_VERSION_PATCH);
    printf("version: project %s, macros %s, FLEXVLM_VERSION_STRING %s, fv_version() %s, number %d\n",
           FV_PROJECT_VERSION, v, FLEXVLM_VERSION_STRING, fv_version(), FLEXVLM_VERSION_NUMBER);
    FVT_CHECK(strcmp(v, FV_PROJECT_VERSION) == 0);
    FVT_CHECK(strcmp(FLEXVLM_VERSION_STRING, FV_PROJECT_VERSION) == 0);
    FVT_CHECK(strcmp(fv_version(), FV_PROJECT_VERSION) == 0);
    FVT_CHECK(FLEXVLM_VERSION_NUMBER ==
              FLEXVLM_VERSION_MAJOR * 10000 + FLEXVLM_VERSION_MINOR * 100 + FLEXVLM_VERSION_PATCH);

    fvp_child srv;
    FVT_CHECK(fvd_start_server(&srv, "sdk-protocol", NULL));
    fvc_client *c = fvd_connect("protocol-good", 30.0);
    FVT_CHECK(c != NULL);
    if (c) {
        fvc_server_info st;
        fv_error err;
        FVT_CHECK(fvc_server_status(c, &st, 1, 5.0, &err) == 0);
        printf("server %s: version %s, protocol %u\n", st.server_id, st.version, st.protocol_version);
        FVT_CHECK(st.protocol_version == FLEXVLM_PROTOCOL_VERSION);
        FVT_CHECK(strcmp(st.version, FLEXVLM_VERSION_STRING) == 0);
        fvc_disconnect(c);
    }
    refused(FLEXVLM_PROTOCOL_VERSION + 1, "server");
    refused(FLEXVLM_PROTOCOL_VERSION - 1, "client");
    int rc = fvd_stop_server(&srv);
    printf("server exit status %d\n", rc);
    FVT_CHECK(rc == 0);
    return fvt_finish("protocol version");
}
