/* render_oracle.c - the fuzz oracle of the CSV and SVG forms: RFC 4180 rows, well-formed XML. */
#include "render_oracle.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* ---- CSV ------------------------------------------------------------------------------------- */

bool oracle_csv(const char *s, size_t n, const char **why, size_t *at) {
    size_t i = 0, fields = 0, header = 0, records = 0;
#define CSV_FAIL(w)                                                                                \
    do {                                                                                           \
        *why = (w);                                                                                \
        *at = i;                                                                                   \
        return false;                                                                              \
    } while (0)
    if (n == 0) {
        CSV_FAIL("empty: not even a header");
    }
    while (i < n) {
        if (s[i] == '"') { /* a quoted field: up to the quote not doubled */
            for (i++;; i++) {
                if (i >= n) {
                    CSV_FAIL("a quoted field does not end");
                }
                if (s[i] == '"') {
                    if (i + 1 < n && s[i + 1] == '"') {
                        i++;
                        continue;
                    }
                    i++;
                    break;
                }
            }
        } else {
            for (; i < n && s[i] != ',' && s[i] != '\r'; i++) {
                if (s[i] == '"' || s[i] == '\n') {
                    CSV_FAIL("a quote or line break in an unquoted field");
                }
            }
        }
        fields++;
        if (i < n && s[i] == ',') {
            i++;
            continue;
        }
        if (!(i + 1 < n && s[i] == '\r' && s[i + 1] == '\n')) {
            CSV_FAIL("a field not followed by a comma or CRLF");
        }
        i += 2;
        if (records++ == 0) {
            header = fields;
        } else if (fields != header) {
            CSV_FAIL("a record without the header's number of fields");
        }
        fields = 0;
    }
    return true;
#undef CSV_FAIL
}

/* ---- SVG: well-formed XML with finite coordinates ------------------------------------------ */

#define XML_MAX_DEPTH 64
#define XML_MAX_ATTRS 64

typedef struct {
    const char *s;
    size_t n, i;
    const char *why;
} reader;

static bool xml_fail(reader *r, const char *why) {
    r->why = why;
    return false;
}

static bool is_space(char c) {
    return c == ' ' || c == '\t' || c == '\n' || c == '\r';
}

static bool is_name_char(char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '-' ||
           c == '_' || c == ':' || c == '.';
}

static void skip_spaces(reader *r) {
    while (r->i < r->n && is_space(r->s[r->i])) {
        r->i++;
    }
}

/* A name at i: its length (0 when there is none). */
static size_t name(reader *r) {
    size_t start = r->i;
    if (r->i < r->n && (r->s[r->i] >= '0' && r->s[r->i] <= '9')) {
        return 0;
    }
    while (r->i < r->n && is_name_char(r->s[r->i])) {
        r->i++;
    }
    return r->i - start;
}

/* An entity or character reference at i ('&'): one of the five, or &#N; / &#xH;. */
static bool reference(reader *r) {
    static const char *const named[] = {"&amp;", "&lt;", "&gt;", "&quot;", "&apos;"};
    for (int k = 0; k < 5; k++) {
        size_t len = strlen(named[k]);
        if (r->n - r->i >= len && memcmp(r->s + r->i, named[k], len) == 0) {
            r->i += len;
            return true;
        }
    }
    if (r->n - r->i >= 4 && r->s[r->i + 1] == '#') {
        size_t j = r->i + 2;
        bool hex = r->s[j] == 'x';
        j += hex;
        size_t digits = 0;
        for (; j < r->n && (hex ? strchr("0123456789abcdefABCDEF", r->s[j]) != NULL
                                : (r->s[j] >= '0' && r->s[j] <= '9'));
             j++) {
            digits++;
        }
        if (digits > 0 && j < r->n && r->s[j] == ';') {
            r->i = j + 1;
            return true;
        }
    }
    return xml_fail(r, "an & that is no entity or character reference");
}

/* Whether an attribute places or sizes a shape, so that its numbers must be finite. */
static bool is_coordinate(const char *a, size_t len) {
    static const char *const names[] = {"x",  "y",  "x1", "y1",      "x2",       "y2",
                                        "cx", "cy", "r",  "width",   "height",   "points",
                                        "rx", "ry", "d",  "viewBox", "transform"};
    for (size_t k = 0; k < sizeof names / sizeof names[0]; k++) {
        if (strlen(names[k]) == len && memcmp(a, names[k], len) == 0) {
            return true;
        }
    }
    return len > 5 && memcmp(a, "data-", 5) == 0 &&
           !(len == 11 && memcmp(a, "data-series", 11) == 0);
}

/* Every number in v[0 .. len) reads back finite, and no word of it is nan or inf. */
static bool finite_numbers(reader *r, const char *v, size_t len) {
    char buf[1 << 12];
    for (size_t k = 0; k + 2 < len; k++) {
        char w[3] = {(char)(v[k] | 0x20), (char)(v[k + 1] | 0x20), (char)(v[k + 2] | 0x20)};
        if (memcmp(w, "nan", 3) == 0 || memcmp(w, "inf", 3) == 0) {
            return xml_fail(r, "a coordinate that is not a finite number (nan or inf)");
        }
    }
    for (size_t k = 0; k < len;) {
        char c = v[k];
        if (!((c >= '0' && c <= '9') || c == '-' || c == '+' || c == '.')) {
            k++;
            continue;
        }
        size_t m = 0;
        while (k < len && m + 1 < sizeof buf && strchr("0123456789+-.eE", v[k]) != NULL) {
            buf[m++] = v[k++];
        }
        buf[m] = '\0';
        char *end;
        double x = strtod(buf, &end);
        if (end != buf && !isfinite(x)) {
            return xml_fail(r, "a coordinate that overflows");
        }
    }
    return true;
}

/* The attributes of a start tag up to '>' or '/>': *empty says which. */
static bool attributes(reader *r, bool *empty) {
    const char *seen[XML_MAX_ATTRS];
    size_t seen_len[XML_MAX_ATTRS], count = 0;
    for (;;) {
        bool spaced = r->i < r->n && is_space(r->s[r->i]);
        skip_spaces(r);
        if (r->i >= r->n) {
            return xml_fail(r, "a start tag does not end");
        }
        if (r->s[r->i] == '>' || (r->s[r->i] == '/' && r->i + 1 < r->n && r->s[r->i + 1] == '>')) {
            *empty = r->s[r->i] == '/';
            r->i += *empty ? 2 : 1;
            return true;
        }
        const char *a = r->s + r->i;
        size_t len = name(r);
        if (len == 0 || !spaced) {
            return xml_fail(r, "an attribute without a name or the space before it");
        }
        for (size_t k = 0; k < count; k++) {
            if (seen_len[k] == len && memcmp(seen[k], a, len) == 0) {
                return xml_fail(r, "an attribute given twice");
            }
        }
        if (count < XML_MAX_ATTRS) {
            seen[count] = a;
            seen_len[count++] = len;
        }
        if (r->i + 1 >= r->n || r->s[r->i] != '=' ||
            (r->s[r->i + 1] != '"' && r->s[r->i + 1] != '\'')) {
            return xml_fail(r, "an attribute without =\"value\"");
        }
        char quote = r->s[r->i + 1];
        r->i += 2;
        size_t v = r->i;
        while (r->i < r->n && r->s[r->i] != quote) {
            if (r->s[r->i] == '<') {
                return xml_fail(r, "a < in an attribute value");
            }
            if (r->s[r->i] == '&') {
                if (!reference(r)) {
                    return false;
                }
                continue;
            }
            r->i++;
        }
        if (r->i >= r->n) {
            return xml_fail(r, "an attribute value does not end");
        }
        if (is_coordinate(a, len) && !finite_numbers(r, r->s + v, r->i - v)) {
            return false;
        }
        r->i++;
    }
}

bool oracle_svg(const char *s, size_t n, const char **why, size_t *at) {
    reader r = {.s = s, .n = n};
    const char *stack[XML_MAX_DEPTH];
    size_t stack_len[XML_MAX_DEPTH], depth = 0;
    bool root_done = false, ok = true;
    if (n >= 5 && memcmp(s, "<?xml", 5) == 0) {
        const char *end = NULL;
        for (size_t k = 5; k + 1 < n; k++) {
            if (s[k] == '?' && s[k + 1] == '>') {
                end = s + k + 2;
                break;
            }
        }
        if (end == NULL) {
            ok = xml_fail(&r, "the XML declaration does not end");
        } else {
            r.i = (size_t)(end - s);
        }
    }
    while (ok && r.i < r.n) {
        if (depth == 0) {
            skip_spaces(&r);
            if (r.i >= r.n) {
                break;
            }
            if (root_done || r.s[r.i] != '<') {
                ok = xml_fail(&r, root_done ? "something after the root element"
                                            : "text before the root element");
                break;
            }
        }
        char c = r.s[r.i];
        if (c == '&') {
            ok = reference(&r);
            continue;
        }
        if (c != '<') {
            if (c == '>') {
                ok = xml_fail(&r, "a > in text");
            }
            r.i++;
            continue;
        }
        r.i++;
        if (r.i < r.n && r.s[r.i] == '/') { /* an end tag: the innermost open one */
            r.i++;
            const char *nm = r.s + r.i;
            size_t len = name(&r);
            skip_spaces(&r);
            if (depth == 0 || len != stack_len[depth - 1] ||
                memcmp(nm, stack[depth - 1], len) != 0 || r.i >= r.n || r.s[r.i] != '>') {
                ok = xml_fail(&r, "an end tag that closes no open element of its name");
                break;
            }
            r.i++;
            root_done = --depth == 0;
            continue;
        }
        const char *nm = r.s + r.i;
        size_t len = name(&r);
        if (len == 0) {
            ok = xml_fail(&r, "a < that starts no tag");
            break;
        }
        if (depth == 0 && !(len == 3 && memcmp(nm, "svg", 3) == 0)) {
            ok = xml_fail(&r, "the root element is not svg");
            break;
        }
        bool empty = false;
        if (!attributes(&r, &empty)) {
            ok = false;
            break;
        }
        if (empty) {
            root_done = depth == 0;
            continue;
        }
        if (depth == XML_MAX_DEPTH) {
            ok = xml_fail(&r, "elements nested too deep");
            break;
        }
        stack[depth] = nm;
        stack_len[depth++] = len;
    }
    if (ok && (depth != 0 || !root_done)) {
        ok = xml_fail(&r, depth ? "elements left open at the end" : "no root element");
    }
    if (!ok) {
        *why = r.why;
        *at = r.i;
    }
    return ok;
}
