/* print_doubles.c - bit patterns in (16 hex digits a line), api_format_double of each out. */
#include "../../api/api.h"

#include <inttypes.h>
#include <stdio.h>
#include <string.h>

int main(void) {
    char line[64], out[API_DOUBLE_MAX];
    while (fgets(line, sizeof line, stdin) != NULL) {
        uint64_t bits;
        if (sscanf(line, "%" SCNx64, &bits) != 1) {
            return 2;
        }
        double v;
        memcpy(&v, &bits, sizeof v);
        size_t n = api_format_double(v, out);
        fwrite(out, 1, n, stdout);
        putchar('\n');
    }
    return 0;
}
