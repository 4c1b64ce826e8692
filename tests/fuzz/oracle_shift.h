/* oracle_shift.h - what a 200 of /v1/shift must mean, for the fuzz harness (fuzz_api.c). */

static double shift_num(const cJSON *o, const char *k) {
    const cJSON *v = cJSON_GetObjectItemCaseSensitive(o, k);
    if (!cJSON_IsNumber(v)) {
        fprintf(stderr, "oracle: %s is not a number\n", k);
        abort();
    }
    return v->valuedouble;
}

/* The positions where the phases end, summed as the contract says (and the solver does). */
static void shift_positions(const api_request *req, double ends[7]) {
    const sync_shift_spec *s = &req->shift->spec;
    double xc = s->cone_gap, xb = xc + s->blocker_gap, xd = xb + s->blocker_depth + s->dog_gap;
    ends[0] = xc;
    ends[1] = xb;
    ends[2] = xb;
    ends[3] = xb + s->blocker_depth;
    ends[4] = xd;
    ends[5] = xd + 2.0 * s->dog_depth;
    ends[6] = s->travel;
}

static bool shift_has_warning(const cJSON *answer, const char *code) {
    const cJSON *w;
    cJSON_ArrayForEach(w, cJSON_GetObjectItemCaseSensitive(answer, "warnings")) {
        const cJSON *c = cJSON_GetObjectItemCaseSensitive(w, "code");
        if (cJSON_IsString(c) && strcmp(c->valuestring, code) == 0) {
            return true;
        }
    }
    return false;
}

static void oracle_shift(const cJSON *answer, const cJSON *request, const api_limits *lim) {
    static const char *const nullable[] = {"force",
                                           "time",
                                           "second_bump",
                                           "share",
                                           "index_time",
                                           "grip_time",
                                           "safety",
                                           "clash",
                                           "synchronization",
                                           "t_s_static",
                                           "speed_residual",
                                           "gradient",
                                           "safety_min",
                                           "bump_probability",
                                           "stall_probability",
                                           "peak",
                                           "impulse",
                                           NULL};
    no_stray_null(answer, nullable, true, false);
    api_request_ctx c;
    api_request req;
    api_ctx_init(&c, lim, "");
    static const char *const extra[] = {"shift"};
    c.dec.extra = extra;
    c.dec.n_extra = 1;
    if (!api_decode_request(&c.dec, request, API_KIND_PLAN, &req) || req.shift == NULL) {
        fail_oracle("a 200 for a shift that does not decode", 0, 0);
    }
    const char *outcome = cJSON_GetObjectItemCaseSensitive(answer, "outcome")->valuestring;
    bool engaged = strcmp(outcome, "engaged") == 0, clash = strcmp(outcome, "clash") == 0;
    if (!engaged && !clash && strcmp(outcome, "not_engaged") != 0) {
        fail_oracle("an unknown outcome", 0, 0);
    }
    if (clash != shift_has_warning(answer, "clash") ||
        engaged == shift_has_warning(answer, "not_engaged")) {
        fail_oracle("warnings disagree with the outcome", clash, engaged);
    }
    /* phases 1.. in order, without a gap, each ending where its geometry says */
    double ends[7], t = 0.0, x = 0.0, horizon = req.opt.horizon;
    shift_positions(&req, ends);
    const cJSON *p, *phases = cJSON_GetObjectItemCaseSensitive(answer, "phases");
    int k = 0, n = cJSON_GetArraySize(phases);
    cJSON_ArrayForEach(p, phases) {
        k++;
        if ((int)shift_num(p, "phase") != k || shift_num(p, "start") != t ||
            shift_num(p, "x_start") != x || shift_num(p, "end") < t || shift_num(p, "x_end") < x ||
            shift_num(p, "end") > horizon) {
            fail_oracle("phases not contiguous in time and travel", k, shift_num(p, "start"));
        }
        /* every phase but one the horizon cut short ends at its own position */
        bool finished = k < n || engaged || clash;
        if (k > 7 || (finished && shift_num(p, "x_end") != ends[k - 1])) {
            fail_oracle("a phase ends elsewhere than its position", k, shift_num(p, "x_end"));
        }
        if (!(shift_num(p, "peak_force") >= -1e300)) {
            fail_oracle("a phase peak not finite", k, 0);
        }
        t = shift_num(p, "end");
        x = shift_num(p, "x_end");
    }
    if (k == 0 || shift_num(answer, "shift_time") != t || (engaged && (k != 7 || x != ends[6]))) {
        fail_oracle("shift_time or the end of travel", shift_num(answer, "shift_time"), t);
    }
    /* phase 3 is a plan: its t_s is the phase's duration, its final speed r'w' */
    const cJSON *sync = cJSON_GetObjectItemCaseSensitive(answer, "synchronization");
    if (cJSON_IsObject(sync)) {
        const cJSON *plan = cJSON_GetObjectItemCaseSensitive(sync, "plan");
        const cJSON *speed = cJSON_GetObjectItemCaseSensitive(sync, "speed");
        const cJSON *p3 = cJSON_GetArrayItem(phases, 2);
        double ts = shift_num(plan, "t_s"), dur = shift_num(p3, "end") - shift_num(p3, "start");
        if (fabs(ts - dur) > 4.0 * DBL_EPSILON * shift_num(p3, "end") ||
            shift_num(plan, "speed_final") !=
                shift_num(speed, "gear_step") * shift_num(speed, "omega")) {
            fail_oracle("phase 3 is not its plan", ts, dur);
        }
    }
    /* the trajectory: in time order, the sleeve never going back, every row inside its phase */
    const cJSON *tr = cJSON_GetObjectItemCaseSensitive(answer, "trajectory");
    if (tr != NULL) {
        const cJSON *ts = cJSON_GetObjectItemCaseSensitive(tr, "t");
        const cJSON *xs = cJSON_GetObjectItemCaseSensitive(tr, "x");
        const cJSON *ph = cJSON_GetObjectItemCaseSensitive(tr, "phase");
        double tp = 0.0, xp = 0.0;
        int pp = 1;
        for (const cJSON *a = ts->child, *b = xs->child, *q = ph->child; a && b && q;
             a = a->next, b = b->next, q = q->next) {
            int ip = (int)q->valuedouble;
            const cJSON *row = cJSON_GetArrayItem(phases, ip - 1);
            if (a->valuedouble < tp || b->valuedouble < xp || ip < pp || row == NULL ||
                b->valuedouble < shift_num(row, "x_start") ||
                b->valuedouble > shift_num(row, "x_end") ||
                a->valuedouble < shift_num(row, "start") ||
                a->valuedouble > shift_num(row, "end")) {
                fail_oracle("a trajectory row out of order or outside its phase", a->valuedouble,
                            b->valuedouble);
            }
            tp = a->valuedouble, xp = b->valuedouble, pp = ip;
        }
    }
    const cJSON *dist = cJSON_GetObjectItemCaseSensitive(answer, "second_bump_distribution");
    if (dist != NULL) {
        double total = 0;
        const cJSON *cnt;
        cJSON_ArrayForEach(cnt, cJSON_GetObjectItemCaseSensitive(dist, "counts")) {
            if (strcmp(cnt->string, "stall") != 0) {
                total += cnt->valuedouble;
            }
        }
        const cJSON *prob = cJSON_GetObjectItemCaseSensitive(dist, "bump_probability");
        if (total != shift_num(dist, "samples") ||
            (cJSON_IsNumber(prob) && !(prob->valuedouble >= 0 && prob->valuedouble <= 1))) {
            fail_oracle("the distribution's counts or probability", total,
                        shift_num(dist, "samples"));
        }
    }
    api_ctx_free(&c);
}
