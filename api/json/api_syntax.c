/* api_syntax.c - a strict RFC 8259 checker run before cJSON, which is lenient where we are not. */
#include "api_json.h"

#include <stdint.h>

typedef struct {
    const unsigned char *s;
    size_t len, pos;
    api_syntax_error *err;
} scanner;

static bool fail(scanner *sc, const char *message) {
    sc->err->offset = sc->pos;
    sc->err->message = message;
    sc->err->too_deep = false;
    return false;
}

static void skip_ws(scanner *sc) {
    while (sc->pos < sc->len) {
        unsigned char c = sc->s[sc->pos];
        if (c != ' ' && c != '\t' && c != '\n' && c != '\r') {
            return;
        }
        sc->pos++;
    }
}

static int hex_value(unsigned char c) {
    if (c >= '0' && c <= '9') {
        return c - '0';
    }
    if (c >= 'a' && c <= 'f') {
        return c - 'a' + 10;
    }
    if (c >= 'A' && c <= 'F') {
        return c - 'A' + 10;
    }
    return -1;
}

/* Reads \uXXXX after the backslash and 'u' are consumed; -1 when malformed. */
static long read_u4(scanner *sc) {
    if (sc->len - sc->pos < 4) {
        return -1;
    }
    long v = 0;
    for (int i = 0; i < 4; i++) {
        int h = hex_value(sc->s[sc->pos + (size_t)i]);
        if (h < 0) {
            return -1;
        }
        v = v * 16 + h;
    }
    sc->pos += 4;
    return v;
}

/* Length of the valid UTF-8 sequence at pos, or 0 when invalid (RFC 3629). */
static size_t utf8_length(const scanner *sc) {
    const unsigned char *p = sc->s + sc->pos;
    size_t left = sc->len - sc->pos;
    unsigned char c = p[0];
    size_t n;
    unsigned char lo = 0x80, hi = 0xbf;
    if (c >= 0xc2 && c <= 0xdf) {
        n = 2;
    } else if (c >= 0xe0 && c <= 0xef) {
        n = 3;
        if (c == 0xe0) {
            lo = 0xa0;
        } else if (c == 0xed) {
            hi = 0x9f; /* no surrogates */
        }
    } else if (c >= 0xf0 && c <= 0xf4) {
        n = 4;
        if (c == 0xf0) {
            lo = 0x90;
        } else if (c == 0xf4) {
            hi = 0x8f;
        }
    } else {
        return 0;
    }
    if (left < n || p[1] < lo || p[1] > hi) {
        return 0;
    }
    for (size_t i = 2; i < n; i++) {
        if (p[i] < 0x80 || p[i] > 0xbf) {
            return 0;
        }
    }
    return n;
}

static bool scan_string(scanner *sc) {
    sc->pos++; /* opening quote */
    while (sc->pos < sc->len) {
        unsigned char c = sc->s[sc->pos];
        if (c == '"') {
            sc->pos++;
            return true;
        }
        if (c < 0x20) {
            return fail(sc, "control character in a string (escape it)");
        }
        if (c == '\\') {
            sc->pos++;
            if (sc->pos >= sc->len) {
                break;
            }
            unsigned char e = sc->s[sc->pos++];
            if (e == 'u') {
                size_t at = sc->pos - 2;
                long u = read_u4(sc);
                if (u < 0) {
                    sc->pos = at;
                    return fail(sc, "malformed \\u escape");
                }
                if (u == 0) {
                    sc->pos = at;
                    return fail(sc, "\\u0000 in a string is not supported");
                }
                if (u >= 0xdc00 && u <= 0xdfff) {
                    sc->pos = at;
                    return fail(sc, "lone low surrogate in a \\u escape");
                }
                if (u >= 0xd800 && u <= 0xdbff) {
                    long lo = -1;
                    if (sc->len - sc->pos >= 2 && sc->s[sc->pos] == '\\' &&
                        sc->s[sc->pos + 1] == 'u') {
                        sc->pos += 2;
                        lo = read_u4(sc);
                    }
                    if (lo < 0xdc00 || lo > 0xdfff) {
                        sc->pos = at;
                        return fail(sc, "lone high surrogate in a \\u escape");
                    }
                }
            } else if (e != '"' && e != '\\' && e != '/' && e != 'b' && e != 'f' && e != 'n' &&
                       e != 'r' && e != 't') {
                sc->pos -= 2;
                return fail(sc, "invalid escape in a string");
            }
            continue;
        }
        if (c >= 0x80) {
            size_t n = utf8_length(sc);
            if (n == 0) {
                return fail(sc, "invalid UTF-8");
            }
            sc->pos += n;
            continue;
        }
        sc->pos++;
    }
    return fail(sc, "unterminated string");
}

static bool is_digit(unsigned char c) {
    return c >= '0' && c <= '9';
}

static bool scan_number(scanner *sc) {
    size_t start = sc->pos;
    const unsigned char *s = sc->s;
    if (sc->pos < sc->len && s[sc->pos] == '-') {
        sc->pos++;
    }
    if (sc->pos >= sc->len || !is_digit(s[sc->pos])) {
        return fail(sc, "invalid number");
    }
    if (s[sc->pos] == '0') {
        sc->pos++;
        if (sc->pos < sc->len && is_digit(s[sc->pos])) {
            return fail(sc, "leading zero in a number");
        }
    } else {
        while (sc->pos < sc->len && is_digit(s[sc->pos])) {
            sc->pos++;
        }
    }
    if (sc->pos < sc->len && s[sc->pos] == '.') {
        sc->pos++;
        if (sc->pos >= sc->len || !is_digit(s[sc->pos])) {
            return fail(sc, "a decimal point must be followed by digits");
        }
        while (sc->pos < sc->len && is_digit(s[sc->pos])) {
            sc->pos++;
        }
    }
    if (sc->pos < sc->len && (s[sc->pos] == 'e' || s[sc->pos] == 'E')) {
        sc->pos++;
        if (sc->pos < sc->len && (s[sc->pos] == '+' || s[sc->pos] == '-')) {
            sc->pos++;
        }
        if (sc->pos >= sc->len || !is_digit(s[sc->pos])) {
            return fail(sc, "an exponent must have digits");
        }
        while (sc->pos < sc->len && is_digit(s[sc->pos])) {
            sc->pos++;
        }
    }
    if (sc->pos - start > API_MAX_NUMBER_LENGTH) {
        sc->pos = start;
        return fail(sc, "number literal longer than 63 characters");
    }
    return true;
}

static bool scan_literal(scanner *sc, const char *word, size_t n) {
    if (sc->len - sc->pos < n) {
        return fail(sc, "unexpected end of input");
    }
    for (size_t i = 0; i < n; i++) {
        if (sc->s[sc->pos + i] != (unsigned char)word[i]) {
            return fail(sc, "unexpected character");
        }
    }
    sc->pos += n;
    return true;
}

static bool scan_value(scanner *sc, int depth);

static bool scan_container(scanner *sc, int depth, bool object) {
    if (depth >= API_MAX_DEPTH) {
        fail(sc, "nesting deeper than 64 levels");
        sc->err->too_deep = true;
        return false;
    }
    unsigned char close = object ? '}' : ']';
    sc->pos++;
    skip_ws(sc);
    if (sc->pos < sc->len && sc->s[sc->pos] == close) {
        sc->pos++;
        return true;
    }
    for (;;) {
        if (object) {
            skip_ws(sc);
            if (sc->pos >= sc->len || sc->s[sc->pos] != '"') {
                return fail(sc, sc->pos >= sc->len ? "unexpected end of input"
                                                   : "expected a member name in quotes");
            }
            if (!scan_string(sc)) {
                return false;
            }
            skip_ws(sc);
            if (sc->pos >= sc->len || sc->s[sc->pos] != ':') {
                return fail(sc, "expected ':' after a member name");
            }
            sc->pos++;
        }
        if (!scan_value(sc, depth + 1)) {
            return false;
        }
        skip_ws(sc);
        if (sc->pos >= sc->len) {
            return fail(sc, "unexpected end of input");
        }
        unsigned char c = sc->s[sc->pos];
        if (c == ',') {
            sc->pos++;
            continue;
        }
        if (c == close) {
            sc->pos++;
            return true;
        }
        return fail(sc, object ? "expected ',' or '}'" : "expected ',' or ']'");
    }
}

static bool scan_value(scanner *sc, int depth) {
    skip_ws(sc);
    if (sc->pos >= sc->len) {
        return fail(sc, "unexpected end of input");
    }
    unsigned char c = sc->s[sc->pos];
    switch (c) {
        case '{':
            return scan_container(sc, depth, true);
        case '[':
            return scan_container(sc, depth, false);
        case '"':
            return scan_string(sc);
        case 't':
            return scan_literal(sc, "true", 4);
        case 'f':
            return scan_literal(sc, "false", 5);
        case 'n':
            return scan_literal(sc, "null", 4);
        default:
            if (c == '-' || is_digit(c)) {
                return scan_number(sc);
            }
            return fail(sc, c >= 0x80 ? "not JSON: unexpected byte" : "unexpected character");
    }
}

bool api_json_check(const char *s, size_t len, api_syntax_error *err) {
    scanner sc = {(const unsigned char *)s, len, 0, err};
    if (len >= 3 && sc.s[0] == 0xef && sc.s[1] == 0xbb && sc.s[2] == 0xbf) {
        return fail(&sc, "byte order mark before the JSON text");
    }
    if (!scan_value(&sc, 0)) {
        return false;
    }
    skip_ws(&sc);
    if (sc.pos != len) {
        return fail(&sc, "trailing bytes after the JSON value");
    }
    return true;
}
