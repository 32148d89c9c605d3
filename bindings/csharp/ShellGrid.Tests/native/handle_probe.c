/* A stand-in C object with the shellgrid handle conventions (`_new` with an out pointer, `_free(NULL)` a no-op,
 * int32_t status), so the C# tests can check the ShellGridHandle marshalling pattern before the real
 * handles (SgMesh, SgSurface, SgGrid) exist. Built by bindings/csharp/run_tests.sh as libsg_handle_probe.so. */
#include <stdatomic.h>
#include <stdint.h>
#include <stdlib.h>

typedef struct Probe {
    int32_t value;
} Probe;

static atomic_int frees;

int32_t probe_new(int32_t value, Probe **out) {
    if (out == NULL) {
        return 1;
    }
    Probe *p = malloc(sizeof *p);
    if (p == NULL) {
        return 5;
    }
    p->value = value;
    *out = p;
    return 0;
}

int32_t probe_value(const Probe *p, int32_t *value) {
    if (p == NULL || value == NULL) {
        return 1;
    }
    *value = p->value;
    return 0;
}

void probe_free(Probe *p) {
    if (p != NULL) {
        atomic_fetch_add(&frees, 1);
        free(p);
    }
}

int32_t probe_free_count(void) { return atomic_load(&frees); }
