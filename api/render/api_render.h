/* api_render.h - an answer in another form: CSV (RFC 4180) and SVG figures of every endpoint. */
#ifndef API_RENDER_H
#define API_RENDER_H

#include "../request/api_request.h"

/* ---- Other forms of an answer (api_render.c, api_csv.c, api_svg.c) -------------------------- */

/* What a renderer has: the request as parsed and decoded, and the JSON answer as parsed. */
typedef struct {
    api_endpoint ep;
    const cJSON *request, *answer;
    const api_limits *lim;
} api_render_input;

/* The values of M_F and Q_c = M_F - M_v - M_d at the answer's trajectory instants, for a plan
 * answer to a plan (or inverse) request; NULL arrays (and false) without a trajectory. Arena. */
bool api_render_loads(const api_render_input *in, const cJSON *plan, const cJSON *plan_request,
                      double scale, api_arena *arena, double **control, double **comfort,
                      size_t *n);

/* s as XML character data or attribute text (& < > " escaped), appended to b; as an RFC 4180
 * field, quoted (quotes doubled) when it holds a comma, quote or line break (api_render_text.c). */
void api_svg_text(api_buf *b, const char *s);
void api_csv_text(api_buf *b, const char *s);

/* A gearbox answer's matrix (api_render_gearbox.c): one CSV row per matrix row; an SVG of shifts
 * by figures, each cell coloured by the share of its limit used. False when memory ran out. */
bool api_gearbox_csv(const cJSON *answer, api_buf *out);
bool api_gearbox_svg(const cJSON *answer, api_buf *out);

/* CSV and SVG of a 200 answer into out; false (out untouched) when memory ran out. */
bool api_render_csv(const api_render_input *in, api_buf *out);
bool api_render_svg(const api_render_input *in, api_buf *out);

#endif
