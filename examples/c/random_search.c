/* An external optimiser in 60 lines: a seeded random search over the case study's genes, driving
 * shellgrid through its gene interface only (counts, gene ranges, batch evaluation). */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>

#include "shellgrid.h"

static const char *CONFIG =
    "{\"surface\": {\"builtin\": \"case-study\"},"
    " \"genes\": [{\"name\": \"length\", \"min\": 1800, \"max\": 2000},"
    "  {\"name\": \"angle\", \"min\": 0, \"max\": 60},"
    "  {\"name\": \"dx\", \"min\": -1, \"max\": 1, \"relative_to_length\": true},"
    "  {\"name\": \"dy\", \"min\": -1, \"max\": 1, \"relative_to_length\": true}],"
    " \"objectives\": [\"length_cov\"], \"constraints\": [{\"kind\": \"valid_grid\"}]}";

static double uniform(uint64_t *state) { /* 64-bit LCG (Knuth MMIX), top 53 bits */
    *state = *state * 6364136223846793005ULL + 1442695040888963407ULL;
    return (double)(*state >> 11) / 9007199254740992.0;
}

int main(void) {
    SgProblem *problem = NULL;
    if (sg_problem_new_json(CONFIG, NULL, &problem) != SG_OK) {
        fprintf(stderr, "problem: %s\n", sg_last_error_message());
        return 1;
    }
    size_t n_genes = 0, n_obj = 0, n_con = 0;
    sg_problem_counts(problem, &n_genes, &n_obj, &n_con);
    enum { ROWS = 32 };
    double *genes = malloc(ROWS * n_genes * sizeof(double));
    double *objectives = malloc(ROWS * n_obj * sizeof(double));
    double *constraints = malloc(ROWS * (n_con ? n_con : 1) * sizeof(double));
    int32_t status[ROWS];
    uint64_t rng = 42;
    for (size_t r = 0; r < ROWS; r++) {
        for (size_t g = 0; g < n_genes; g++) {
            SgGeneInfo info = sg_gene_info_default();
            sg_problem_gene_info(problem, g, &info);
            genes[r * n_genes + g] = info.min + (info.max - info.min) * uniform(&rng);
        }
    }
    int rc = sg_problem_evaluate_batch(problem, genes, ROWS, n_genes, objectives, constraints, status, NULL, NULL);
    size_t best = ROWS;
    for (size_t r = 0; r < ROWS; r++) {
        int feasible = status[r] == SG_OK && (n_con == 0 || constraints[r * n_con] <= 0.0);
        if (feasible && (best == ROWS || objectives[r * n_obj] < objectives[best * n_obj])) {
            best = r;
        }
    }
    if (rc == SG_OK && best < ROWS) {
        printf("best of %d random designs: length CoV %.4f at l = %.1f, alpha = %.2f, dx = %.3f l, dy = %.3f l\n",
               ROWS, objectives[best * n_obj], genes[best * n_genes], genes[best * n_genes + 1],
               genes[best * n_genes + 2], genes[best * n_genes + 3]);
    }
    free(genes);
    free(objectives);
    free(constraints);
    sg_problem_free(problem);
    return rc == SG_OK && best < ROWS ? 0 : 1;
}
