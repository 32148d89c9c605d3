/* Minimal test harness for the C ABI tests: every test_*.c includes this, defines its checks in
 * main() and ends with `return sg_test_summary();`, which prints "N passed, N failed". */
#ifndef SG_TEST_HARNESS_H
#define SG_TEST_HARNESS_H

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "shellgrid.h"

static int sg_test_passed = 0;
static int sg_test_failed = 0;

/* Records one check; prints the failing expression with file and line. */
#define CHECK(cond)                                                                     \
    do {                                                                                \
        if (cond) {                                                                     \
            sg_test_passed++;                                                           \
        } else {                                                                        \
            sg_test_failed++;                                                           \
            fprintf(stderr, "FAIL %s:%d: %s\n", __FILE__, __LINE__, #cond);             \
        }                                                                               \
    } while (0)

/* Checks that `expr` returns status `code`; on mismatch prints both names and the last message. */
#define CHECK_STATUS(expr, code)                                                        \
    do {                                                                                \
        int32_t sg_status_ = (expr);                                                    \
        if (sg_status_ == (code)) {                                                     \
            sg_test_passed++;                                                           \
        } else {                                                                        \
            sg_test_failed++;                                                           \
            fprintf(stderr, "FAIL %s:%d: %s returned %s, expected %s (%s)\n", __FILE__, \
                    __LINE__, #expr, sg_status_name(sg_status_), sg_status_name(code),  \
                    sg_last_error_message());                                           \
        }                                                                               \
    } while (0)

/* Checks that the last error message contains `needle`. */
#define CHECK_MESSAGE_CONTAINS(needle) CHECK(strstr(sg_last_error_message(), (needle)) != NULL)

static int sg_test_summary(void) {
    printf("%d passed, %d failed\n", sg_test_passed, sg_test_failed);
    return sg_test_failed == 0 ? 0 : 1;
}

#endif
