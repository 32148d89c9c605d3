/* Validate a roof mesh through the shellgrid C ABI.
 *
 * Build (from the repository root, after `cargo build --release`):
 *   cc -std=c11 -Wall -Iinclude examples/c/validate.c -Ltarget/release -lshellgrid -lm \
 *      -Wl,-rpath,"$PWD/target/release" -o validate && ./validate
 *
 * Shows the ABI's patterns: status codes with sg_last_error_message, a struct filled by its
 * sg_*_default function, and count-then-copy outputs into buffers the caller allocates. */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>

#include "shellgrid.h"

/* Prints a failed call's status name and message; returns 1 so callers can `return fail(...)`. */
static int fail(const char *what, int32_t status) {
    fprintf(stderr, "%s failed: %s: %s\n", what, sg_status_name(status), sg_last_error_message());
    return 1;
}

static void print_info(const char *name, const SgMeshInfo *info) {
    printf("%s: %llu vertices, %llu faces, %llu edges, %u boundary loop(s), Euler characteristic %lld\n", name,
           (unsigned long long)info->n_vertices, (unsigned long long)info->n_faces,
           (unsigned long long)info->n_edges, info->n_boundary_loops, (long long)info->euler_characteristic);
}

int main(void) {
    if (sg_abi_version() != SG_ABI_VERSION) {
        fprintf(stderr, "libshellgrid ABI %u, header ABI %d\n", sg_abi_version(), SG_ABI_VERSION);
        return 1;
    }
    printf("shellgrid %s\n", sg_version());

    /* 1. Your own mesh: a unit square as two triangles (xyz per vertex, 3 indices per face). */
    const double xyz[] = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0};
    const uint32_t tri[] = {0, 1, 2, 0, 2, 3};
    SgMeshInfo info = sg_mesh_info_default();
    int32_t status = sg_mesh_validate(xyz, 4, tri, 2, &info);
    if (status != SG_OK) {
        return fail("sg_mesh_validate", status);
    }
    print_info("square", &info);

    /* 2. An invalid mesh: the second triangle is wound the other way. */
    const uint32_t flipped[] = {0, 1, 2, 0, 3, 2};
    status = sg_mesh_validate(xyz, 4, flipped, 2, &info);
    printf("flipped square: %s: %s\n", sg_status_name(status), sg_last_error_message());

    /* 3. A built-in roof, copied out count-then-copy: query the sizes, allocate, copy. */
    const char *name = "case-study";
    size_t n_vertices = 0, n_tri = 0;
    status = sg_builtin_surface_mesh(name, NULL, 0, NULL, 0, &n_vertices, &n_tri);
    if (status != SG_OK) {
        return fail("sg_builtin_surface_mesh (size query)", status);
    }
    double *roof_xyz = malloc(3 * n_vertices * sizeof *roof_xyz);
    uint32_t *roof_tri = malloc(3 * n_tri * sizeof *roof_tri);
    if (roof_xyz == NULL || roof_tri == NULL) {
        free(roof_xyz);
        free(roof_tri);
        return 1;
    }
    status = sg_builtin_surface_mesh(name, roof_xyz, 3 * n_vertices, roof_tri, 3 * n_tri, &n_vertices, &n_tri);
    if (status == SG_OK) {
        status = sg_mesh_validate(roof_xyz, n_vertices, roof_tri, n_tri, &info);
    }
    free(roof_xyz);
    free(roof_tri);
    if (status != SG_OK) {
        return fail("validating the case-study roof", status);
    }
    print_info(name, &info);
    printf("  bbox x %.0f..%.0f, y %.0f..%.0f (mm), edges %.0f..%.0f mm\n", info.bbox_min[0], info.bbox_max[0],
           info.bbox_min[1], info.bbox_max[1], info.edge_length_min, info.edge_length_max);
    return 0;
}
