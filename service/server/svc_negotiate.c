/* svc_negotiate.c - which form an answer takes: ?format=, else the Accept header (RFC 9110). */
#include "svc_server.h"

#include <stdlib.h>
#include <string.h>
#include <strings.h>

/* The q of the most specific media range in accept that matches type/subtype (-1: none). */
static double quality(const char *accept, const char *type, const char *subtype) {
    double best = -1.0;
    int best_rank = -1;
    const char *p = accept;
    while (*p != '\0') {
        while (*p == ' ' || *p == '\t' || *p == ',') {
            p++;
        }
        const char *start = p;
        while (*p != '\0' && *p != ',' && *p != ';' && *p != ' ' && *p != '\t') {
            p++;
        }
        size_t len = (size_t)(p - start);
        const char *slash = memchr(start, '/', len);
        double q = 1.0;
        while (*p != '\0' && *p != ',') { /* parameters: only q matters */
            while (*p == ' ' || *p == '\t' || *p == ';') {
                p++;
            }
            if ((p[0] == 'q' || p[0] == 'Q') && p[1] == '=') {
                q = strtod(p + 2, NULL);
            }
            while (*p != '\0' && *p != ',' && *p != ';') {
                p++;
            }
        }
        if (slash == NULL || len == 0) {
            continue;
        }
        size_t tl = (size_t)(slash - start), sl = len - tl - 1;
        bool any_type = tl == 1 && start[0] == '*', any_sub = sl == 1 && slash[1] == '*';
        bool type_ok = any_type || (tl == strlen(type) && strncasecmp(start, type, tl) == 0);
        bool sub_ok =
            any_sub || (sl == strlen(subtype) && strncasecmp(slash + 1, subtype, sl) == 0);
        int rank = any_type ? 0 : any_sub ? 1 : 2;
        if (type_ok && sub_ok && rank > best_rank) {
            best_rank = rank;
            best = q;
        }
    }
    return best;
}

bool svc_negotiate(const char *accept, const char *format, api_format *out) {
    if (format != NULL) {
        return api_format_parse(format, out);
    }
    if (accept == NULL || *accept == '\0') {
        *out = API_FORMAT_JSON;
        return true;
    }
    static const struct {
        const char *type, *subtype;
        api_format fmt;
    } forms[3] = {{"application", "json", API_FORMAT_JSON},
                  {"text", "csv", API_FORMAT_CSV},
                  {"image", "svg+xml", API_FORMAT_SVG}};
    double best = 0.0;
    bool found = false;
    for (int i = 0; i < 3; i++) { /* ties go to the first: JSON, then CSV, then SVG */
        double q = quality(accept, forms[i].type, forms[i].subtype);
        if (q > best) {
            best = q;
            *out = forms[i].fmt;
            found = true;
        }
    }
    return found;
}
