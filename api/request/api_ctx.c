/* api_ctx.c - one request's working state: its limits, arena, problems and decoder. */
#include "api_request.h"

void api_ctx_init(api_request_ctx *c, const api_limits *lim, const char *prefix) {
    api_ctx_init_buffer(c, lim, prefix, NULL, 0);
}

void api_ctx_init_buffer(api_request_ctx *c, const api_limits *lim, const char *prefix, void *buf,
                         size_t size) {
    c->lim = lim;
    api_arena_init_buffer(&c->arena, buf, size);
    api_problems_init(&c->probs, &c->arena, lim->max_problems);
    c->dec = (api_decoder){.arena = &c->arena, .problems = &c->probs, .limits = lim};
    api_buf_init(&c->dec.path);
    api_buf_puts(&c->dec.path, prefix);
    api_buf_reserve(&c->dec.path, 1);
}

int api_ctx_refuse(api_request_ctx *c, api_buf *out) {
    int status = c->arena.failed ? 503 : 422;
    if (status == 422) {
        api_problem_invalid(out, &c->probs);
    }
    api_ctx_free(c);
    return status;
}

void api_ctx_free(api_request_ctx *c) {
    api_buf_free(&c->dec.path);
    api_arena_free(&c->arena);
}
