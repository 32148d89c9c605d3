/* sg_grid_analyze: the grid's structural analysis equals the mesh-level analysis of the same nodes. */
#include <stdlib.h>

#include "harness.h"

int main(void) {
    size_t nv = 0, nt = 0;
    CHECK_STATUS(sg_builtin_surface_mesh("saddle", NULL, 0, NULL, 0, &nv, &nt), SG_OK);
    double *xyz = malloc(3 * nv * sizeof(double));
    uint32_t *tri = malloc(3 * nt * sizeof(uint32_t));
    CHECK_STATUS(sg_builtin_surface_mesh("saddle", xyz, 3 * nv, tri, 3 * nt, &nv, &nt), SG_OK);
    SgSurfaceParams sp = sg_surface_params_default();
    SgSurface *surface = NULL;
    CHECK_STATUS(sg_surface_new(xyz, nv, tri, nt, &sp, &surface), SG_OK);
    SgGridParams gp = sg_grid_params_default();
    gp.length = 1.4;
    SgGrid *grid = NULL;
    CHECK_STATUS(sg_grid_new(surface, &gp, &grid), SG_OK);

    SgStructureParams params = sg_structure_params_default();
    SgFrameResult r = sg_frame_result_default();
    SgFrameAnalysis *analysis = NULL;
    CHECK_STATUS(sg_grid_analyze(grid, &params, &r, &analysis), SG_OK);
    CHECK(r.strain_energy_j > 0.0 && isfinite(r.strain_energy_j));
    CHECK(fabs(r.strain_energy_j - r.element_energy_j) <= 1e-9 * r.strain_energy_j);
    CHECK(r.equilibrium_residual < 1e-8);
    CHECK(analysis != NULL);
    SgFrameResult again = sg_frame_result_default();
    CHECK_STATUS(sg_frame_analysis_result(analysis, &again), SG_OK);
    CHECK(again.strain_energy_j == r.strain_energy_j);
    sg_frame_analysis_free(analysis);

    /* The same nodes and triangles through the mesh-level entry point give the same energy. */
    size_t n_nodes = 0, n_tri = 0;
    CHECK_STATUS(sg_grid_nodes(grid, NULL, 0, &n_nodes), SG_OK);
    CHECK_STATUS(sg_grid_triangles(grid, NULL, 0, &n_tri), SG_OK);
    double *gx = malloc(3 * n_nodes * sizeof(double));
    uint32_t *gt = malloc(3 * n_tri * sizeof(uint32_t));
    CHECK_STATUS(sg_grid_nodes(grid, gx, 3 * n_nodes, &n_nodes), SG_OK);
    CHECK_STATUS(sg_grid_triangles(grid, gt, 3 * n_tri, &n_tri), SG_OK);
    SgFrameResult mesh_r = sg_frame_result_default();
    CHECK_STATUS(sg_frame_analyze_mesh(gx, n_nodes, gt, n_tri, &params, &mesh_r), SG_OK);
    CHECK(mesh_r.strain_energy_j == r.strain_energy_j);
    free(gx);
    free(gt);

    /* Without a handle; then errors. */
    CHECK_STATUS(sg_grid_analyze(grid, &params, &r, NULL), SG_OK);
    CHECK_STATUS(sg_grid_analyze(NULL, &params, &r, NULL), SG_ERR_NULL_POINTER);
    CHECK_STATUS(sg_grid_analyze(grid, NULL, &r, NULL), SG_ERR_NULL_POINTER);
    CHECK_STATUS(sg_grid_analyze(grid, &params, NULL, NULL), SG_ERR_NULL_POINTER);
    SgFrameResult small = sg_frame_result_default();
    small.struct_size = 4;
    CHECK_STATUS(sg_grid_analyze(grid, &params, &small, NULL), SG_ERR_STRUCT_SIZE);
    SgStructureParams bad = sg_structure_params_default();
    bad.youngs_modulus = -1.0;
    CHECK_STATUS(sg_grid_analyze(grid, &bad, &r, NULL), SG_ERR_FRAME_MATERIAL);
    bad = sg_structure_params_default();
    bad.load_kn_m2 = NAN;
    CHECK(sg_grid_analyze(grid, &bad, &r, NULL) != SG_OK);

    sg_grid_free(grid);
    sg_surface_free(surface);
    free(xyz);
    free(tri);
    return sg_test_summary();
}
