/* Built only for its compile and link commands (record_command.sh): a
 * program that links the client library as a structural client does. */
#include <flexvlm/flexvlm_client.h>

int main(void)
{
    fvc_options o;
    fvc_options_init(&o);
    return o.domain_id == -1 ? 0 : 1;
}
