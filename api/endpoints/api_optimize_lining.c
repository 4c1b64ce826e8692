/* api_optimize_lining.c - /v1/optimize with a choice among named linings: one optimisation each. */
#include "api_optimize.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

/*
 * A lining variable {"parameter": actuation, "linings": [{"name", "friction", "limits"}, ...]}
 * is enumerated like an integer variable: for each lining, the request with its friction law at
 * actuation/cones/friction and its limits over actuation/limits (member by member), without the
 * lining variable, is optimised as any other request (this endpoint again, the same code), and
 * the best feasible lining's answer is the answer, with which lining won and what each gave.
 * Every optimisation shares the request's time budget.
 */

typedef struct {
    size_t at;             /* the lining variable's index in optimize/variables */
    const char *actuation; /* its pointer */
    const cJSON *linings;
    size_t n;
} lining_choice;

/* One optimisation: a gearbox's, or a plan's or shift's. */
static int optimize_one(const cJSON *root, const api_limits *lim, api_format fmt, api_buf *out) {
    return cJSON_GetObjectItemCaseSensitive(root, "synchronizers") != NULL
               ? api_optimize_gearbox(root, lim, fmt, out)
               : api_optimize_request(root, lim, fmt, out);
}

/* The lining variable of the request, if any; problems at their pointers (false: refused). */
static bool find_choice(api_problems *p, const cJSON *root, lining_choice *ch) {
    const cJSON *vars = cJSON_GetObjectItemCaseSensitive(
        cJSON_GetObjectItemCaseSensitive(root, "optimize"), "variables");
    size_t before = p->count, i = 0;
    const cJSON *v;
    ch->linings = NULL;
    const cJSON *list = cJSON_IsArray(vars) ? vars : NULL;
    cJSON_ArrayForEach(v, list) {
        const cJSON *l = cJSON_GetObjectItemCaseSensitive(v, "linings");
        char ptr[64];
        if (l == NULL) {
            i++;
            continue;
        }
        if (ch->linings != NULL) {
            snprintf(ptr, sizeof ptr, "/optimize/variables/%zu/linings", i);
            api_problem_add(p, ptr, "a second lining variable: one choice of lining a request");
            return false;
        }
        *ch = (lining_choice){.at = i, .linings = l};
        const cJSON *par = cJSON_GetObjectItemCaseSensitive(v, "parameter");
        const char *why = NULL;
        const cJSON *act =
            cJSON_IsString(par) ? api_pointer_resolve(root, par->valuestring, &why) : NULL;
        snprintf(ptr, sizeof ptr, "/optimize/variables/%zu/parameter", i);
        if (!cJSON_IsObject(act) ||
            !cJSON_IsObject(cJSON_GetObjectItemCaseSensitive(act, "cones"))) {
            api_problem_add(p, ptr,
                            "must point to an actuation with cones (\"/actuation\", "
                            "\"/synchronizers/0/actuation\"): the linings go into it");
        } else {
            ch->actuation = par->valuestring;
        }
        for (const cJSON *m = v->child; m != NULL; m = m->next) {
            if (strcmp(m->string, "parameter") != 0 && strcmp(m->string, "linings") != 0) {
                snprintf(ptr, sizeof ptr, "/optimize/variables/%zu/%s", i, m->string);
                api_problem_add(p, ptr,
                                "is not a member of a lining variable (parameter, linings)");
            }
        }
        int count = cJSON_GetArraySize(l);
        if (!cJSON_IsArray(l) || count < 1 || count > API_MAX_OPTIMIZE_LININGS) {
            snprintf(ptr, sizeof ptr, "/optimize/variables/%zu/linings", i);
            api_problem_add(p, ptr,
                            "must be an array of 1 to " SYNC_LIMIT_TEXT(
                                API_MAX_OPTIMIZE_LININGS) " linings ({\"name\", \"friction\", "
                                                          "\"limits\"})");
            return false;
        }
        ch->n = (size_t)count;
        size_t k = 0;
        const cJSON *x;
        cJSON_ArrayForEach(x, l) {
            const cJSON *name = cJSON_GetObjectItemCaseSensitive(x, "name");
            snprintf(ptr, sizeof ptr, "/optimize/variables/%zu/linings/%zu", i, k);
            if (!cJSON_IsObject(x)) {
                api_problem_add(p, ptr, "must be an object ({\"name\", \"friction\", \"limits\"})");
                k++;
                continue;
            }
            for (const cJSON *m = x->child; m != NULL; m = m->next) {
                if (strcmp(m->string, "name") && strcmp(m->string, "friction") &&
                    strcmp(m->string, "limits")) {
                    api_problem_add(p, ptr,
                                    "has %s, which is not a member of a lining (name, "
                                    "friction, limits)",
                                    m->string);
                }
            }
            if (!cJSON_IsString(name) || name->valuestring[0] == '\0' ||
                strlen(name->valuestring) > 64) {
                api_problem_add(p, ptr, "needs a name (a string of 1 to 64 bytes)");
            }
            for (const cJSON *y = l->child; y != x && cJSON_IsString(name); y = y->next) {
                const cJSON *other = cJSON_GetObjectItemCaseSensitive(y, "name");
                if (cJSON_IsString(other) && strcmp(other->valuestring, name->valuestring) == 0) {
                    api_problem_add(p, ptr, "has the name of an earlier lining");
                }
            }
            if (cJSON_GetObjectItemCaseSensitive(x, "friction") == NULL) {
                api_problem_add(p, ptr,
                                "needs its friction (a number or a law, as cones.friction)");
            }
            const cJSON *lim = cJSON_GetObjectItemCaseSensitive(x, "limits");
            if (lim != NULL && !cJSON_IsObject(lim)) {
                api_problem_add(p, ptr, "has limits that are not an object (as actuation.limits)");
            }
            k++;
        }
    }
    return p->count == before;
}

/* The request with lining k in place and the lining variable left out; NULL out of memory. */
static cJSON *with_lining(const cJSON *root, const lining_choice *ch, size_t k) {
    cJSON *copy = cJSON_Duplicate(root, true);
    if (copy == NULL) {
        return NULL;
    }
    const char *why;
    cJSON *act = (cJSON *)api_pointer_resolve(copy, ch->actuation, &why);
    cJSON *cones = cJSON_GetObjectItemCaseSensitive(act, "cones");
    const cJSON *lining = cJSON_GetArrayItem(ch->linings, (int)k);
    cJSON *friction = cJSON_Duplicate(cJSON_GetObjectItemCaseSensitive(lining, "friction"), true);
    bool ok = friction != NULL &&
              (cJSON_GetObjectItemCaseSensitive(cones, "friction")
                   ? cJSON_ReplaceItemInObjectCaseSensitive(cones, "friction", friction)
                   : cJSON_AddItemToObject(cones, "friction", friction));
    const cJSON *limits = cJSON_GetObjectItemCaseSensitive(lining, "limits");
    cJSON *own = cJSON_GetObjectItemCaseSensitive(act, "limits");
    if (ok && limits != NULL && own == NULL) {
        own = cJSON_AddObjectToObject(act, "limits");
        ok = own != NULL;
    }
    for (const cJSON *m = limits ? limits->child : NULL; ok && m != NULL; m = m->next) {
        cJSON *v = cJSON_Duplicate(m, true);
        ok = v != NULL && (cJSON_GetObjectItemCaseSensitive(own, m->string)
                               ? cJSON_ReplaceItemInObjectCaseSensitive(own, m->string, v)
                               : cJSON_AddItemToObject(own, m->string, v));
    }
    cJSON *vars = cJSON_GetObjectItemCaseSensitive(
        cJSON_GetObjectItemCaseSensitive(copy, "optimize"), "variables");
    cJSON_DeleteItemFromArray(vars, (int)ch->at);
    if (!ok) {
        cJSON_Delete(copy);
        return NULL;
    }
    return copy;
}

/* A pointer of lining k's own request as the client wrote it: its friction and limits at the
 * lining, its variables at their own indices. */
static void own_pointer(const lining_choice *ch, size_t k, const char *ptr, char *out,
                        size_t size) {
    size_t n = strlen(ch->actuation);
    const cJSON *lining = cJSON_GetArrayItem(ch->linings, (int)k);
    const cJSON *limits = cJSON_GetObjectItemCaseSensitive(lining, "limits");
    bool inside = strncmp(ptr, ch->actuation, n) == 0;
    char member[64] = "";
    if (inside && strncmp(ptr + n, "/limits/", 8) == 0) {
        size_t len = strcspn(ptr + n + 8, "/");
        snprintf(member, sizeof member, "%.*s", (int)(len < 63 ? len : 63), ptr + n + 8);
    }
    unsigned j;
    int used = 0;
    if (inside && strncmp(ptr + n, "/cones/friction", 15) == 0) {
        snprintf(out, size, "/optimize/variables/%zu/linings/%zu/friction%s", ch->at, k,
                 ptr + n + 15);
    } else if (member[0] != '\0' && cJSON_GetObjectItemCaseSensitive(limits, member) != NULL) {
        snprintf(out, size, "/optimize/variables/%zu/linings/%zu/limits/%s", ch->at, k,
                 ptr + n + 8);
    } else if (sscanf(ptr, "/optimize/variables/%u%n", &j, &used) == 1 && used > 0) {
        snprintf(out, size, "/optimize/variables/%u%s", j + (j >= ch->at), ptr + used);
    } else {
        snprintf(out, size, "%s", ptr);
    }
}

/* Lining k's refusal, its problems at the client's pointers, into c's problems; after the first
 * refused lining only those of the lining itself (the rest would repeat the first's). */
static void take_problems(api_request_ctx *c, const lining_choice *ch, size_t k, const cJSON *doc,
                          bool first) {
    char own[64];
    snprintf(own, sizeof own, "/optimize/variables/%zu/linings/%zu", ch->at, k);
    const cJSON *e;
    cJSON_ArrayForEach(e, cJSON_GetObjectItemCaseSensitive(doc, "errors")) {
        const cJSON *ptr = cJSON_GetObjectItemCaseSensitive(e, "pointer");
        const cJSON *detail = cJSON_GetObjectItemCaseSensitive(e, "detail");
        char at[256];
        own_pointer(ch, k, cJSON_IsString(ptr) ? ptr->valuestring : "", at, sizeof at);
        if (!first && strncmp(at, own, strlen(own)) != 0) {
            continue;
        }
        api_problem_add(&c->probs, at, "%s", cJSON_IsString(detail) ? detail->valuestring : "");
    }
}

/* Whether a refusal says only that no design of the box solved: the lining lost, no error. */
static bool none_solved(const cJSON *doc) {
    const cJSON *errors = cJSON_GetObjectItemCaseSensitive(doc, "errors");
    const cJSON *e = cJSON_GetArrayItem(errors, 0);
    const cJSON *ptr = cJSON_GetObjectItemCaseSensitive(e, "pointer");
    return cJSON_GetArraySize(errors) == 1 && cJSON_IsString(ptr) &&
           strcmp(ptr->valuestring, "/optimize/variables") == 0;
}

typedef struct {
    int status;
    cJSON *answer; /* the JSON answer (200) or problem document */
    bool feasible;
    double objective, violation, evaluations;
} lining_result;

static double num(const cJSON *d, const char *pointer) {
    const char *why;
    const cJSON *n = api_pointer_resolve(d, pointer, &why);
    return cJSON_IsNumber(n) ? n->valuedouble : (double)NAN;
}

/* The answer's lining members, after the winner's own: which won, and what each gave. */
static void lining_members(api_buf *out, const lining_choice *ch, const lining_result *res,
                           size_t best) {
    const cJSON *won =
        cJSON_GetObjectItemCaseSensitive(cJSON_GetArrayItem(ch->linings, (int)best), "name");
    api_buf_puts(out, ",\"lining\":{\"name\":");
    api_buf_string(out, won->valuestring, strlen(won->valuestring));
    api_buf_printf(out, ",\"index\":%zu,\"parameter\":", best);
    api_buf_string(out, ch->actuation, strlen(ch->actuation));
    api_buf_puts(out, "},\"linings\":[");
    for (size_t k = 0; k < ch->n; k++) {
        const cJSON *name =
            cJSON_GetObjectItemCaseSensitive(cJSON_GetArrayItem(ch->linings, (int)k), "name");
        api_buf_puts(out, k ? ",{\"name\":" : "{\"name\":");
        api_buf_string(out, name->valuestring, strlen(name->valuestring));
        const lining_result *r = &res[k];
        api_buf_printf(out, ",\"status\":%d,\"solved\":%s", r->status,
                       r->status == 200 ? "true" : "false");
        api_buf_printf(out, ",\"feasible\":%s", r->feasible ? "true" : "false");
        const char *keys[3] = {"objective", "violation", "evaluations"};
        double v[3] = {r->objective, r->violation, r->evaluations};
        for (int i = 0; i < 3; i++) {
            api_buf_printf(out, ",\"%s\":", keys[i]);
            if (isfinite(v[i])) {
                api_buf_number(out, v[i]);
            } else {
                api_buf_puts(out, "null");
            }
        }
        api_buf_putc(out, '}');
    }
    api_buf_puts(out, "]}");
}

int api_optimize_endpoint(const cJSON *root, const api_limits *lim, api_format fmt, api_buf *out) {
    api_request_ctx c;
    api_ctx_init(&c, lim, "");
    lining_choice ch = {0};
    if (!find_choice(&c.probs, root, &ch)) {
        return api_ctx_refuse(&c, out);
    }
    if (ch.linings == NULL) { /* one optimisation */
        api_ctx_free(&c);
        return optimize_one(root, lim, fmt, out);
    }
    const cJSON *objective = cJSON_GetObjectItemCaseSensitive(
        cJSON_GetObjectItemCaseSensitive(root, "optimize"), "objective");
    if (cJSON_IsArray(cJSON_GetObjectItemCaseSensitive(objective, "minimize"))) {
        api_problem_add(&c.probs, "/optimize/objective/minimize",
                        "must be one figure with a choice among linings: a Pareto front of two "
                        "objectives is drawn for one lining (send one request per lining)");
        return api_ctx_refuse(&c, out);
    }
    /* every lining's optimisation within the one budget of the request */
    api_limits shared = *lim;
    if (shared.deadline <= 0.0 && shared.max_request_seconds > 0.0) {
        shared.deadline = api_monotonic_s() + shared.max_request_seconds;
    }
    lining_result res[API_MAX_OPTIMIZE_LININGS];
    memset(res, 0, sizeof res);
    int status = 200;
    size_t best = SIZE_MAX;
    api_buf sub, won; /* each lining's answer; the best one's JSON text */
    api_buf_init(&sub);
    api_buf_init(&won);
    for (size_t k = 0; k < ch.n && status == 200; k++) {
        lining_result *r = &res[k];
        r->objective = r->violation = r->evaluations = NAN;
        cJSON *req = with_lining(root, &ch, k);
        sub.len = 0;
        sub.nonfinite = 0;
        r->status = req ? optimize_one(req, &shared, API_FORMAT_JSON, &sub) : 503;
        cJSON_Delete(req);
        r->answer = r->status != 503 && !sub.failed ? api_json_parse(sub.data, sub.len) : NULL;
        if (r->answer == NULL || r->status == 503) {
            status = 503;
        } else if (r->status == 200) {
            r->feasible = cJSON_IsTrue(cJSON_GetObjectItemCaseSensitive(r->answer, "feasible"));
            r->objective = num(r->answer, "/objective/value");
            r->violation = num(r->answer, "/violation");
            r->evaluations = num(r->answer, "/evaluations");
            const lining_result *b = best == SIZE_MAX ? NULL : &res[best];
            if (b == NULL || (r->feasible && !b->feasible) ||
                (r->feasible && b->feasible && r->objective < b->objective) ||
                (!r->feasible && !b->feasible && r->violation < b->violation)) {
                best = k;
                won.len = 0;
                api_buf_put(&won, sub.data, sub.len);
            }
        } else if (!none_solved(r->answer) &&
                   !(cJSON_IsString(cJSON_GetObjectItemCaseSensitive(r->answer, "type")) &&
                     strstr(cJSON_GetObjectItemCaseSensitive(r->answer, "type")->valuestring,
                            "work-limit") != NULL)) {
            /* the lining or the request is refused */
            take_problems(&c, &ch, k, r->answer, c.probs.count == 0);
        }
    }
    if (status == 200 && c.probs.count > 0) {
        status = api_ctx_refuse(&c, out);
    } else if (status == 200 && best == SIZE_MAX) {
        api_problem_add(&c.probs, "/optimize/variables",
                        "no design of any lining within the bounds could be solved (or the "
                        "time budget ended first): widen or move the bounds");
        status = api_ctx_refuse(&c, out);
    } else {
        if (status == 200 && fmt == API_FORMAT_JSON) { /* the winner's answer, then the linings */
            api_buf_put(out, won.data, won.len - 1);
            lining_members(out, &ch, res, best);
            status = out->failed || won.failed ? 503 : 200;
        } else if (status == 200) { /* CSV, SVG: the winner's own, solved again in that form */
            cJSON *req = with_lining(root, &ch, best);
            sub.len = 0;
            status = req ? optimize_one(req, &shared, fmt, &sub) : 503;
            cJSON_Delete(req);
            /* a bundle: its JSON answer (the winner's, as above) with the linings, then the rest */
            bool json = status == 200 && api_format_json(fmt) && sub.len >= won.len &&
                        won.len > 0 && memcmp(sub.data, won.data, won.len) == 0;
            if (json) {
                api_buf_put(out, won.data, won.len - 1);
                lining_members(out, &ch, res, best);
                api_buf_put(out, sub.data + won.len, sub.len - won.len);
            } else {
                api_buf_put(out, sub.data, sub.len);
            }
            status = out->failed || sub.failed ? 503 : status;
        }
        api_ctx_free(&c);
    }
    for (size_t k = 0; k < ch.n; k++) {
        cJSON_Delete(res[k].answer);
    }
    api_buf_free(&sub);
    api_buf_free(&won);
    return status;
}
