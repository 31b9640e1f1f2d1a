/* Topic QoS and partition naming of the wire contract (see flexvlm_wire.h).
 * Kept next to the IDL because both sides must agree on them exactly. */
#include "flexvlm_wire.h"
#include "flexvlm/io.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static dds_qos_t *reliable_base(void)
{
    dds_qos_t *q = dds_create_qos();
    dds_qset_reliability(q, DDS_RELIABILITY_RELIABLE, DDS_SECS(10));
    return q;
}

dds_qos_t *fvw_qos_request(void)
{
    dds_qos_t *q = reliable_base();
    dds_qset_durability(q, DDS_DURABILITY_VOLATILE);
    dds_qset_history(q, DDS_HISTORY_KEEP_ALL, 0);
    /* Keyless topic: one instance holding at most this many pending requests
     * per reader; a full reader exerts back-pressure on reliable writers. */
    dds_qset_resource_limits(q, 1024, 1, 1024);
    return q;
}

dds_qos_t *fvw_qos_reply(void)
{
    dds_qos_t *q = reliable_base();
    dds_qset_durability(q, DDS_DURABILITY_TRANSIENT_LOCAL);
    dds_qset_history(q, DDS_HISTORY_KEEP_LAST, FVW_REPLY_DEPTH);
    dds_qset_resource_limits(q, 4 * FVW_REPLY_DEPTH, 4, FVW_REPLY_DEPTH);
    return q;
}

dds_qos_t *fvw_qos_presence(void)
{
    dds_qos_t *q = reliable_base();
    dds_qset_durability(q, DDS_DURABILITY_TRANSIENT_LOCAL);
    dds_qset_history(q, DDS_HISTORY_KEEP_LAST, 1);
    dds_qset_liveliness(q, DDS_LIVELINESS_AUTOMATIC, DDS_SECS(FVW_LEASE_SEC));
    return q;
}

/* Monitor topics: TRANSIENT_LOCAL with `depth` samples per instance. */
static dds_qos_t *qos_history(int depth, int instances)
{
    dds_qos_t *q = reliable_base();
    dds_qset_durability(q, DDS_DURABILITY_TRANSIENT_LOCAL);
    dds_qset_history(q, DDS_HISTORY_KEEP_LAST, depth);
    dds_qset_resource_limits(q, instances * depth, instances, depth);
    /* What a late-joining reader gets from a TRANSIENT_LOCAL writer is set
     * by the durability service history (default KEEP_LAST 1), not by the
     * history above: without this a late monitor sees one sample per run. */
    dds_qset_durability_service(q, 0, DDS_HISTORY_KEEP_LAST, depth, instances * depth, instances, depth);
    return q;
}

dds_qos_t *fvw_qos_iteration(void) { return qos_history(FVW_ITERATION_DEPTH, 256); }

dds_qos_t *fvw_qos_flutter(void) { return qos_history(FVW_FLUTTER_DEPTH, 64); }

void fvw_id_hex(const uint8_t id[16], char hex[33])
{
    static const char digits[] = "0123456789abcdef";
    for (int i = 0; i < 16; i++) {
        hex[2 * i] = digits[id[i] >> 4];
        hex[2 * i + 1] = digits[id[i] & 15];
    }
    hex[32] = '\0';
}

int fvw_name_check(const char *what, const char *v, int allow_empty, fv_error *err)
{
    if (!v || (!*v && !allow_empty))
        return fv_fail(err, FV_ERR_INVALID, "%s: must not be empty", what);
    size_t n = strlen(v);
    if (n > FVW_NAME_MAX)
        return fv_fail(err, FV_ERR_INVALID, "%s: %zu characters, at most %d are allowed (it becomes part of a DDS "
                       "partition name)", what, n, FVW_NAME_MAX);
    for (const char *p = v; *p; p++) {
        unsigned char ch = (unsigned char)*p;
        if (ch == '*' || ch == '?' || ch == '[' || ch == ']' || ch == '\\' || ch < 0x20 || ch == 0x7f)
            return fv_fail(err, FV_ERR_INVALID,
                           "%s: character %d (%s%c%s, code %d) is not allowed: it becomes part of a DDS partition "
                           "name, where * ? [ ] \\ are wildcards or escapes (one name would match several "
                           "services or servers) and control characters have no place", what, (int)(p - v),
                           ch >= 0x20 && ch != 0x7f ? "'" : "", ch >= 0x20 && ch != 0x7f ? ch : '?',
                           ch >= 0x20 && ch != 0x7f ? "'" : "", (int)ch);
    }
    return FV_OK;
}

int fvw_service_check(fv_error *err)
{
    const char *s = getenv("FLEXVLM_SERVICE");
    return s && *s ? fvw_name_check("FLEXVLM_SERVICE", s, 0, err) : FV_OK;
}

const char *fvw_service(void)
{
    const char *s = getenv("FLEXVLM_SERVICE");
    if (!s || !*s)
        return NULL;
    fv_error ignored;
    /* A program that forgot fvw_service_check must not fall back to the
     * default partition (another service) nor match several: a name that
     * fails the check maps to a partition no valid name can produce. */
    return fvw_name_check("FLEXVLM_SERVICE", s, 0, &ignored) ? FVW_INVALID_SERVICE : s;
}

void fvw_client_partition(const uint8_t id[16], char buf[FVW_PARTITION_LEN])
{
    char hex[33];
    fvw_id_hex(id, hex);
    const char *svc = fvw_service();
    snprintf(buf, FVW_PARTITION_LEN, "%s.client.%s", svc ? svc : "flexvlm", hex);
}

void fvw_server_partition(const char *server_id, char buf[FVW_PARTITION_LEN])
{
    const char *svc = fvw_service();
    snprintf(buf, FVW_PARTITION_LEN, "%s.server.%s", svc ? svc : "flexvlm", server_id);
}

/* A publisher (subscriber = 0) or a subscriber in one partition, or in the
 * default partition for none: the two differ in the one create call. */
static dds_entity_t in_partition(dds_entity_t participant, const char *partition, int subscriber)
{
    dds_qos_t *q = NULL;
    if (partition) {
        q = dds_create_qos();
        dds_qset_partition1(q, partition);
    }
    dds_entity_t e = subscriber ? dds_create_subscriber(participant, q, NULL) : dds_create_publisher(participant, q, NULL);
    if (q)
        dds_delete_qos(q);
    return e;
}

dds_entity_t fvw_publisher(dds_entity_t participant, const char *partition)
{
    return in_partition(participant, partition, 0);
}

dds_entity_t fvw_subscriber(dds_entity_t participant, const char *partition)
{
    return in_partition(participant, partition, 1);
}

int fvw_domain_id(int requested, const char *requested_name, dds_domainid_t *out, fv_error *err)
{
    if (requested >= 0) {
        if (requested > FVW_DOMAIN_MAX)
            return fv_fail(err, FV_ERR_INVALID,
                           "%s: domain id %d is above %d (its RTPS ports would exceed 65535)",
                           requested_name ? requested_name : "domain_id", requested, FVW_DOMAIN_MAX);
        *out = (dds_domainid_t)requested;
        return FV_OK;
    }
    const char *env = getenv("FLEXVLM_DOMAIN_ID");
    if (!env || !*env) {
        *out = DDS_DOMAIN_DEFAULT;
        return FV_OK;
    }
    int d = 0;
    int rc = fv_parse_int(env, "FLEXVLM_DOMAIN_ID", 0, 1L << 30, &d, err);
    if (rc)
        return rc;
    if (d > FVW_DOMAIN_MAX)
        return fv_fail(err, FV_ERR_INVALID,
                       "FLEXVLM_DOMAIN_ID: domain id %d is above %d (its RTPS ports would exceed 65535)", d,
                       FVW_DOMAIN_MAX);
    *out = (dds_domainid_t)d;
    return FV_OK;
}

int fvw_participant_error(dds_domainid_t dom, dds_return_t rc, fv_error *err)
{
    const char *uri = getenv("CYCLONEDDS_URI");
    char d[32];
    if (dom == DDS_DOMAIN_DEFAULT)
        snprintf(d, sizeof d, "the default domain");
    else
        snprintf(d, sizeof d, "domain %u", (unsigned)dom);
    return fv_fail(err, FV_ERR_EXTERNAL,
                   "dds: cannot create a participant in %s: %s (CYCLONEDDS_URI %s%.200s%s: a missing file, "
                   "invalid XML or a network interface that does not exist?)",
                   d, dds_strretcode(rc), uri ? "= \"" : "is not set", uri ? uri : "", uri ? "\"" : "");
}
