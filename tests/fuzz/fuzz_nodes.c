/* libFuzzer harness: the .nod/.nod0 reader (fv_read_nodes, what
 * `flexvlm solve --nodes` and structural file exchanges read). The first
 * byte picks the node count the caller expects (1..64), the rest is the
 * file. An accepted file must fill exactly that many finite nodes; nothing
 * may be written past the caller's array (ASan guards it: the array is
 * allocated to the exact size). The reader takes a path, so the bytes go
 * through a private temporary file. */
#include "flexvlm/io.h"
#include "fuzz_check.h"

#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

static char path[256];

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    if (size < 1)
        return 0;
    if (!path[0]) {
        const char *tmp = getenv("TMPDIR");
        snprintf(path, sizeof path, "%s/fvfuzz-nodes-%ld.nod", tmp && *tmp ? tmp : "/tmp", (long)getpid());
    }
    int n = 1 + data[0] % 64;
    FILE *f = fopen(path, "wb");
    if (!f)
        return 0;
    fwrite(data + 1, 1, size - 1, f);
    fclose(f);
    double *xyz = malloc(sizeof(double) * 3 * (size_t)n);
    for (int i = 0; i < 3 * n; i++)
        xyz[i] = NAN;
    fv_error err;
    fv_error_clear(&err);
    int rc = fv_read_nodes(path, n, xyz, &err);
    if (rc == 0)
        FUZZ_CHECK(fuzz_all_finite(xyz, 3L * n));
    else
        FUZZ_CHECK(err.msg[0] != '\0');
    free(xyz);
    unlink(path);
    return 0;
}
