/* The protocol version of the client library, as the public header states it
 * (FLEXVLM_PROTOCOL_VERSION) and as the wire contract defines it
 * (flexvlm_PROTOCOL_VERSION, generated from idl/flexvlm_types.idl). The
 * public header cannot include the generated idl header (it is not
 * installed), so the two are tied here: changing one without the other
 * fails the build. */
#include "flexvlm_client.h"
#include "flexvlm_types.h"

_Static_assert(FLEXVLM_PROTOCOL_VERSION == flexvlm_PROTOCOL_VERSION,
               "FLEXVLM_PROTOCOL_VERSION (flexvlm_client.h) differs from PROTOCOL_VERSION of idl/flexvlm_types.idl");

_Static_assert(FVC_STATUS_VERSION == flexvlm_STATUS_VERSION && FVC_STATUS_HANDSHAKE == flexvlm_STATUS_HANDSHAKE &&
                   FVC_STATUS_UNKNOWN_CASE == flexvlm_STATUS_UNKNOWN_CASE &&
                   FVC_STATUS_SHUTDOWN == flexvlm_STATUS_SHUTDOWN,
               "FVC_STATUS_* (flexvlm_client.h) differ from the STATUS_* of idl/flexvlm_types.idl");

unsigned fvc_protocol_version(void)
{
    return flexvlm_PROTOCOL_VERSION;
}
