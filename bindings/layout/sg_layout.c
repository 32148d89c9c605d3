/* Prints the size of every C ABI struct and the offset of each of its fields, one per line:
 *   SgMeshInfo sizeof 120
 *   SgMeshInfo.struct_size 0
 * The binding test suites (bindings/python, bindings/csharp) compare these numbers with their own
 * struct declarations, so a header change that the bindings did not follow fails their tests.
 * Add one STRUCT line and one FIELD line per field for every new struct in include/shellgrid.h. */
#include <stddef.h>
#include <stdio.h>

#include "shellgrid.h"

#define STRUCT(T) printf("%s sizeof %zu\n", #T, sizeof(T))
#define FIELD(T, f) printf("%s.%s %zu\n", #T, #f, offsetof(T, f))

int main(void) {
    STRUCT(SgMeshInfo);
    FIELD(SgMeshInfo, struct_size);
    FIELD(SgMeshInfo, n_boundary_loops);
    FIELD(SgMeshInfo, n_vertices);
    FIELD(SgMeshInfo, n_faces);
    FIELD(SgMeshInfo, n_edges);
    FIELD(SgMeshInfo, n_boundary_edges);
    FIELD(SgMeshInfo, euler_characteristic);
    FIELD(SgMeshInfo, genus);
    FIELD(SgMeshInfo, area);
    FIELD(SgMeshInfo, bbox_min);
    FIELD(SgMeshInfo, bbox_max);
    FIELD(SgMeshInfo, edge_length_min);
    FIELD(SgMeshInfo, edge_length_mean);
    FIELD(SgMeshInfo, edge_length_max);

    STRUCT(SgBuiltinSurfaceInfo);
    FIELD(SgBuiltinSurfaceInfo, struct_size);
    FIELD(SgBuiltinSurfaceInfo, n_supports);
    FIELD(SgBuiltinSurfaceInfo, n_vertices);
    FIELD(SgBuiltinSurfaceInfo, n_faces);
    FIELD(SgBuiltinSurfaceInfo, model_unit_m);
    FIELD(SgBuiltinSurfaceInfo, grid_length);
    return 0;
}
