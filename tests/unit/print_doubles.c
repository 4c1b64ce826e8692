/* print_doubles.c - reads 16-hex-digit bit patterns, one per line, prints api_format_double of each. */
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
