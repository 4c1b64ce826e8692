/* render_oracle.h - what a CSV or SVG answer must be, whatever the request: the fuzz oracle. */
#ifndef RENDER_ORACLE_H
#define RENDER_ORACLE_H

#include <stdbool.h>
#include <stddef.h>

/*
 * RFC 4180 as syncplan writes it: records end with CRLF, fields are separated by commas and
 * quoted (quotes doubled) when they hold a comma, quote or line break, and every record has as
 * many fields as the header. False with *why (static text) and *at (byte) when not.
 */
bool oracle_csv(const char *s, size_t n, const char **why, size_t *at);

/*
 * Well-formed XML (one root element, tags balanced and named alike, attributes quoted and
 * unique, only the five predefined entities and character references, nothing but white
 * space after the root), whose root is <svg>, and whose coordinates are finite: every number
 * in the attributes that place or size a shape (x, y, x1..y2, cx, cy, r, width, height, points,
 * transform, data-*) reads back finite, and no attribute holds "nan" or "inf".
 */
bool oracle_svg(const char *s, size_t n, const char **why, size_t *at);

#endif
