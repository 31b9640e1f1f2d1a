/* Steps shared by the server pool tests (loopback and network namespaces):
 * a client's work checked against the in-process solve, the pool as a
 * client sees it, and where clients were placed. */
#ifndef FVS_TEST_POOL_CHECK_H
#define FVS_TEST_POOL_CHECK_H

#include "flexvlm_client.h"

/* Opens json and sends 3 loads requests (undeformed, the same again, a flow
 * change), each compared with the in-process solve (FVT_CHECK); counts the
 * requests in *n_sent and keeps the largest relative gamma difference. */
void fvpc_work(fvc_client *c, const char *json, int *n_sent, double *worst_gamma);
/* Number of servers c sees now (their statuses in pool[0..max)). */
int fvpc_pool_size(fvc_client *c, fvc_server_info *pool, int max);
/* Waits until c sees exactly want servers (and, if peers_each >= 0, each
 * reports that many peers); pool needs room for 8. */
int fvpc_wait_pool(fvc_client *c, int want, int peers_each, double timeout, fvc_server_info *pool);
/* How many of the n clients are placed on server id. */
int fvpc_count_on(fvc_client **cl, int n, const char *id);

#endif
