/* api_json_parse.c - a checked JSON text into cJSON nodes, numbers exact without strtod mostly. */
#include "api_json.h"

#include <cjson/cJSON.h>
#include <limits.h>
#include <stdint.h>
#include <stdlib.h>
#include <math.h>
#include <string.h>

/*
 * The text has passed api_json_check, so nothing here can be malformed: strings are valid UTF-8
 * with valid escapes and surrogate pairs, numbers follow the grammar and are at most
 * API_MAX_NUMBER_LENGTH long, nesting is at most API_MAX_DEPTH. The tree is what
 * cJSON_ParseWithLength builds from the same text, node for node and bit for bit (a unit test
 * compares the two on generated documents and every example), in one pass and with numbers
 * converted by Clinger's fast path where it is exact: a significand below 2^53 and a power of
 * ten up to 10^22 are both exact doubles, so one multiplication or division rounds correctly.
 * Other numbers go to strtod, as cJSON's do.
 */

typedef struct {
    const char *s;
    size_t len, pos;
    int depth;   /* of the container being read */
    bool failed; /* out of memory */
} builder;

/*
 * Each assumption "api_json_check accepted it" is stated where it is made (SYNC_ASSERT, checked
 * in the test and fuzz builds): a byte read is inside the text, a literal is what its first
 * letter says, an escape is one of JSON's, a \u is four hex digits, a high surrogate has its low
 * one, a number is at most API_MAX_NUMBER_LENGTH long, nesting at most API_MAX_DEPTH. The one
 * that guards memory (the number's buffer) is also handled in the release build (NEVER).
 */

static void skip_ws(builder *b) {
    while (b->pos < b->len) {
        char c = b->s[b->pos];
        if (c != ' ' && c != '\t' && c != '\n' && c != '\r') {
            return;
        }
        b->pos++;
    }
}

static bool is_hex(char c) {
    return (c >= '0' && c <= '9') || ((c | 0x20) >= 'a' && (c | 0x20) <= 'f');
}

static unsigned hex4(const char *p) {
    unsigned v = 0;
    for (int i = 0; i < 4; i++) {
        char c = p[i];
        SYNC_ASSERT(is_hex(c));
        v = v * 16 + (unsigned)(c <= '9' ? c - '0' : (c | 0x20) - 'a' + 10);
    }
    return v;
}

static size_t put_utf8(char *out, unsigned long cp) {
    if (cp < 0x80) {
        out[0] = (char)cp;
        return 1;
    }
    if (cp < 0x800) {
        out[0] = (char)(0xC0 | (cp >> 6));
        out[1] = (char)(0x80 | (cp & 0x3F));
        return 2;
    }
    if (cp < 0x10000) {
        out[0] = (char)(0xE0 | (cp >> 12));
        out[1] = (char)(0x80 | ((cp >> 6) & 0x3F));
        out[2] = (char)(0x80 | (cp & 0x3F));
        return 3;
    }
    out[0] = (char)(0xF0 | (cp >> 18));
    out[1] = (char)(0x80 | ((cp >> 12) & 0x3F));
    out[2] = (char)(0x80 | ((cp >> 6) & 0x3F));
    out[3] = (char)(0x80 | (cp & 0x3F));
    return 4;
}

/* The string at pos (its opening quote) unescaped into cJSON memory; NULL when out of memory. */
static char *read_string(builder *b) {
    size_t start = ++b->pos, end = start;
    bool escaped = false;
    SYNC_ASSERT(end < b->len);
    while (b->s[end] != '"') {
        escaped |= b->s[end] == '\\';
        end += b->s[end] == '\\' ? 2 : 1;
        SYNC_ASSERT(end < b->len); /* the closing quote is inside the text */
    }
    b->pos = end + 1;
    char *out = cJSON_malloc(end - start + 1); /* escapes only shrink */
    if (out == NULL) {
        b->failed = true;
        return NULL;
    }
    if (!escaped) {
        memcpy(out, b->s + start, end - start);
        out[end - start] = '\0';
        return out;
    }
    size_t n = 0;
    for (size_t i = start; i < end; i++) {
        char c = b->s[i];
        if (c != '\\') {
            out[n++] = c;
            continue;
        }
        c = b->s[++i];
        SYNC_ASSERT(i < end && strchr("\"\\/bfnrtu", c) != NULL); /* one of JSON's escapes */
        switch (c) {
            case 'b':
                out[n++] = '\b';
                break;
            case 'f':
                out[n++] = '\f';
                break;
            case 'n':
                out[n++] = '\n';
                break;
            case 'r':
                out[n++] = '\r';
                break;
            case 't':
                out[n++] = '\t';
                break;
            case 'u': {
                SYNC_ASSERT(i + 4 < end);
                unsigned long cp = hex4(b->s + i + 1);
                i += 4;
                SYNC_ASSERT(cp != 0 &&
                            !(cp >= 0xDC00 && cp <= 0xDFFF)); /* no \u0000, no lone low */
                if (cp >= 0xD800 && cp <= 0xDBFF) { /* a high surrogate: its pair follows */
                    SYNC_ASSERT(i + 6 < end && b->s[i + 1] == '\\' && b->s[i + 2] == 'u');
                    unsigned long low = hex4(b->s + i + 3);
                    SYNC_ASSERT(low >= 0xDC00 && low <= 0xDFFF);
                    cp = 0x10000 + ((cp - 0xD800) << 10) + (low - 0xDC00);
                    i += 6;
                }
                n += put_utf8(out + n, cp);
                break;
            }
            default: /* \" \\ \/ */
                out[n++] = c;
                break;
        }
    }
    SYNC_ASSERT(n <= end - start); /* escapes only shrink: out holds end - start + 1 bytes */
    out[n] = '\0';
    return out;
}

static const double exact_pow10[23] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                       1e8,  1e9,  1e10, 1e11, 1e12, 1e13, 1e14, 1e15,
                                       1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};

/* Whether the 16 significant digits of an integer (sig, nsig of them, the rest zeros) exceed
 * 2^53 = 9007199254740992. */
static bool above_2_53(const char *sig, int nsig) {
    static const char two53[] = "9007199254740992";
    for (int i = 0; i < 16; i++) {
        char c = i < nsig ? sig[i] : '0';
        if (c != two53[i]) {
            return c > two53[i];
        }
    }
    return false;
}

/* The number at pos, as strtod reads it (correctly rounded); *flags gets API_JSON_FRACTION and
 * API_JSON_ABOVE_2_53 as its literal has them. */
static double read_number(builder *b, int *flags) {
    const char *p = b->s + b->pos, *end = b->s + b->len;
    const char *start = p;
    SYNC_ASSERT(p < end && (*p == '-' || (*p >= '0' && *p <= '9')));
    bool negative = *p == '-';
    p += negative;
    uint64_t m = 0;
    int digits = 0, exp10 = 0; /* significant digits in m; value = m * 10^exp10 */
    /* the literal's exact shape: where its first and last nonzero digits are, in powers of ten
     * before the exponent, and its first 16 significant digits */
    int n_int = 0, pos = 0, first_nz = -1, last_nz = -1, nsig = 0;
    char sig[16];
    for (; p < end && *p >= '0' && *p <= '9'; p++, pos++, n_int++) {
        if (*p != '0') {
            first_nz = first_nz < 0 ? pos : first_nz;
            last_nz = pos;
        }
        if (first_nz >= 0 && nsig < 16) {
            sig[nsig++] = *p;
        }
        if (digits < 19) {
            m = m * 10 + (uint64_t)(*p - '0');
            digits += m != 0;
        } else {
            exp10++;
            digits++;
        }
    }
    if (p < end && *p == '.') {
        for (p++; p < end && *p >= '0' && *p <= '9'; p++, pos++) {
            if (*p != '0') {
                first_nz = first_nz < 0 ? pos : first_nz;
                last_nz = pos;
            }
            if (first_nz >= 0 && nsig < 16) {
                sig[nsig++] = *p;
            }
            if (digits < 19) {
                m = m * 10 + (uint64_t)(*p - '0');
                digits += m != 0;
                exp10--;
            } else {
                digits++;
            }
        }
    }
    int e = 0;
    if (p < end && (*p == 'e' || *p == 'E')) {
        p++;
        bool eneg = *p == '-';
        p += *p == '-' || *p == '+';
        for (; p < end && *p >= '0' && *p <= '9'; p++) {
            e = e < 100000 ? e * 10 + (*p - '0') : e;
        }
        e = eneg ? -e : e;
    }
    b->pos = (size_t)(p - b->s);
    *flags = 0;
    if (last_nz >= 0) {
        /* the least significant nonzero digit stands for 10^(n_int - 1 - last_nz + e) */
        if (n_int - 1 - last_nz + e < 0) {
            *flags |= API_JSON_FRACTION;
        } else {
            int int_digits = n_int - first_nz + e; /* of the integer's value */
            if (int_digits > 16 || (int_digits == 16 && above_2_53(sig, nsig))) {
                *flags |= API_JSON_ABOVE_2_53;
            }
        }
    }
    if (m == 0) {
        return negative ? -0.0 : 0.0;
    }
    int k = exp10 + e;
    if (digits <= 19 && m <= (UINT64_C(1) << 53) && k >= -22 && k <= 22) {
        double v = (double)m;
        v = k >= 0 ? v * exact_pow10[k] : v / exact_pow10[-k];
        return negative ? -v : v;
    }
    char buf[API_MAX_NUMBER_LENGTH + 1]; /* the checker bounds its length */
    size_t n = (size_t)(p - start);
    if (NEVER(n > API_MAX_NUMBER_LENGTH)) {
        n = API_MAX_NUMBER_LENGTH; /* the checker refuses longer ones: never past the buffer */
    }
    memcpy(buf, start, n);
    buf[n] = '\0';
    return strtod(buf, NULL);
}

bool api_json_integral(const cJSON *n) {
    return cJSON_IsNumber(n) && (n->type & (API_JSON_FRACTION | API_JSON_ABOVE_2_53)) == 0 &&
           n->valuedouble == floor(n->valuedouble) && fabs(n->valuedouble) <= 9007199254740992.0;
}

static void append(cJSON *parent, cJSON *item) {
    if (parent->child == NULL) {
        parent->child = item;
        item->prev = item;
    } else {
        cJSON *last = parent->child->prev;
        last->next = item;
        item->prev = last;
        parent->child->prev = item;
    }
}

static cJSON *read_value(builder *b);

static cJSON *read_container(builder *b, bool object) {
    cJSON *node = object ? cJSON_CreateObject() : cJSON_CreateArray();
    if (node == NULL) {
        b->failed = true;
        return NULL;
    }
    char close = object ? '}' : ']';
    b->pos++;
    skip_ws(b);
    b->depth++;
    SYNC_ASSERT(b->depth <= API_MAX_DEPTH && b->pos < b->len);
    if (b->s[b->pos] == close) {
        b->depth--;
        b->pos++;
        return node;
    }
    for (;;) {
        char *key = NULL;
        skip_ws(b);
        if (object) {
            SYNC_ASSERT(b->pos < b->len && b->s[b->pos] == '"');
            key = read_string(b);
            skip_ws(b);
            SYNC_ASSERT(b->failed || (b->pos < b->len && b->s[b->pos] == ':'));
            b->pos++; /* ':' */
        }
        cJSON *item = b->failed ? NULL : read_value(b);
        if (item == NULL) {
            cJSON_free(key);
            cJSON_Delete(node);
            b->failed = true;
            return NULL;
        }
        item->string = key;
        append(node, item);
        skip_ws(b);
        SYNC_ASSERT(b->pos < b->len && (b->s[b->pos] == ',' || b->s[b->pos] == close));
        if (b->s[b->pos++] == close) {
            b->depth--;
            return node;
        }
    }
}

/* Whether the text at pos is the literal w (n bytes). */
static bool literal(const builder *b, const char *w, size_t n) {
    return b->pos + n <= b->len && memcmp(b->s + b->pos, w, n) == 0;
}

static cJSON *read_value(builder *b) {
    skip_ws(b);
    SYNC_ASSERT(b->pos < b->len);
    char c = b->s[b->pos];
    cJSON *node;
    switch (c) {
        case '{':
        case '[':
            return read_container(b, c == '{');
        case '"': {
            char *text = read_string(b);
            node = text != NULL ? cJSON_CreateNull() : NULL;
            if (node == NULL) {
                cJSON_free(text);
                break;
            }
            node->type = cJSON_String;
            node->valuestring = text;
            return node;
        }
        case 't':
            SYNC_ASSERT(literal(b, "true", 4));
            b->pos += 4;
            node = cJSON_CreateTrue();
            break;
        case 'f':
            SYNC_ASSERT(literal(b, "false", 5));
            b->pos += 5;
            node = cJSON_CreateFalse();
            break;
        case 'n':
            SYNC_ASSERT(literal(b, "null", 4));
            b->pos += 4;
            node = cJSON_CreateNull();
            break;
        default: {
            int flags;
            node = cJSON_CreateNumber(read_number(b, &flags));
            if (node != NULL) {
                node->type |= flags;
            }
            break;
        }
    }
    if (node == NULL) {
        b->failed = true;
    }
    return node;
}

cJSON *api_json_parse(const char *s, size_t len) {
    builder b = {.s = s, .len = len};
    cJSON *root = read_value(&b);
    if (!b.failed) {
        skip_ws(&b);
        SYNC_ASSERT(b.pos == len && b.depth == 0); /* one value, nothing after it */
    }
    return b.failed ? NULL : root;
}
