/* oracle_gearbox.h - what a 200 of /v1/gearbox must mean, for the fuzz harness (fuzz_api.c). */

static const cJSON *member(const cJSON *n, const char *k) {
    return cJSON_GetObjectItemCaseSensitive(n, k);
}

static double num(const cJSON *n, const char *k) {
    const cJSON *v = member(n, k);
    if (!cJSON_IsNumber(v)) {
        fprintf(stderr, "oracle: no number %s\n", k);
        abort();
    }
    return v->valuedouble;
}

static const char *const gearbox_figures[] = {
    "t_s", "friction_work", "energy_per_area", "power_per_area_peak", "pressure_max", "safety_min"};
static const char *const plan_figures[] = {"/t_s",
                                           "/actuation/thermal/friction_work",
                                           "/actuation/thermal/energy_per_area",
                                           "/actuation/thermal/power_per_area_peak",
                                           "/actuation/thermal/pressure/max",
                                           "/actuation/blocking/safety_min"};

/* The answer asked again with "requests": true, each row's request answered by /v1/plan. */
static cJSON *with_requests(const cJSON *request, const api_limits *lim) {
    cJSON *again = cJSON_Duplicate(request, true);
    cJSON_DeleteItemFromObjectCaseSensitive(again, "requests");
    cJSON_AddTrueToObject(again, "requests");
    api_buf text;
    api_buf_init(&text);
    api_json_write(&text, again); /* numbers exactly as parsed */
    cJSON_Delete(again);
    api_response r;
    api_handle(API_GEARBOX, text.data, text.len, lim, &r);
    api_buf_free(&text);
    if (r.status != 200) {
        fail_oracle("gearbox: the same request with requests: true is refused", r.status, 0);
    }
    cJSON *a = cJSON_ParseWithLength(r.body.data, r.body.len);
    api_response_free(&r);
    return a;
}

/* Row r of the answer is what /v1/plan answers its request: status, figures, problem. */
static void row_is_its_plan(const cJSON *r, const api_limits *lim) {
    api_buf text;
    api_buf_init(&text);
    api_json_write(&text, member(r, "request"));
    api_response p;
    api_handle(API_PLAN, text.data, text.len, lim, &p);
    api_buf_free(&text);
    cJSON *plan = cJSON_ParseWithLength(p.body.data, p.body.len);
    if ((double)p.status != num(r, "status") && !(p.status == 422 && num(r, "status") == 422)) {
        fail_oracle("gearbox: a row's status is not its plan's", num(r, "status"), p.status);
    }
    if (p.status == 200) {
        for (int f = 0; f < 6; f++) {
            const char *why;
            const cJSON *want = api_pointer_resolve(plan, plan_figures[f], &why);
            const cJSON *got = member(r, gearbox_figures[f]);
            if (cJSON_IsNumber(want) != cJSON_IsNumber(got) ||
                (cJSON_IsNumber(got) && got->valuedouble != want->valuedouble)) {
                fail_oracle("gearbox: a row's figure is not its plan's", f, 0);
            }
        }
    } else {
        const cJSON *type = member(member(r, "error"), "type");
        if (!cJSON_IsString(type) || strcmp(type->valuestring, member(plan, "type")->valuestring)) {
            fail_oracle("gearbox: a refused row's problem is not its plan's", p.status, 0);
        }
    }
    cJSON_Delete(plan);
    api_response_free(&p);
}

/* The worst row of each figure is the worst of the rows it covers (sync NULL: all). */
static void check_worst(const cJSON *answer, const cJSON *worst, const char *sync) {
    const cJSON *rows = member(answer, "rows");
    for (int f = 0; f < 6; f++) {
        const cJSON *w = member(worst, gearbox_figures[f]), *r;
        bool any = false, safety = f == 5;
        double best = 0;
        cJSON_ArrayForEach(r, rows) {
            const cJSON *v = member(r, gearbox_figures[f]);
            if (num(r, "status") != 200 || !cJSON_IsNumber(v) ||
                (sync && strcmp(member(r, "synchronizer")->valuestring, sync) != 0)) {
                continue;
            }
            best = !any     ? v->valuedouble
                   : safety ? fmin(best, v->valuedouble)
                            : fmax(best, v->valuedouble);
            any = true;
        }
        if (any != !cJSON_IsNull(w) || (any && num(w, "value") != best) ||
            (any &&
             num(cJSON_GetArrayItem(rows, (int)num(w, "row")), gearbox_figures[f]) != best)) {
            fail_oracle("gearbox: a worst row is not the worst", f, best);
        }
    }
}

static void oracle_gearbox(const cJSON *answer, const cJSON *request, const api_limits *lim) {
    static const char *const nullable[] = {
        "oil_temperature", "viscosity",       "t_s",
        "friction_work",   "energy_per_area", "power_per_area_peak",
        "pressure_max",    "safety_min",      NULL};
    no_stray_null(answer, nullable, false, false);
    const cJSON *rows = member(answer, "rows"), *r, *counts = member(answer, "counts");
    double n = cJSON_GetArraySize(rows);
    if (n != num(counts, "rows") ||
        num(counts, "ok") + num(counts, "not_synchronized") + num(counts, "time_budget") != n) {
        fail_oracle("gearbox: counts do not add up to the rows", n, num(counts, "rows"));
    }
    /* kinematics: the free member ends at the held one's speed when the input has gone from
     * i_from to i_to times the output's */
    cJSON_ArrayForEach(r, rows) {
        double ratio[2] = {0, 0};
        const cJSON *s;
        cJSON_ArrayForEach(s, member(answer, "speeds")) {
            for (int k = 0; k < 2; k++) {
                if (strcmp(member(s, "name")->valuestring,
                           member(r, k ? "to" : "from")->valuestring) == 0) {
                    ratio[k] = num(s, "ratio");
                }
            }
        }
        const cJSON *sp = member(r, "speed");
        bool gear = strcmp(member(r, "synchronized")->valuestring, "gear") == 0;
        double free_w = num(sp, gear ? "gear" : "sleeve"), held = num(sp, gear ? "sleeve" : "gear");
        if (fabs(free_w - held * ratio[0] / ratio[1]) > 1e-12 * (fabs(free_w) + fabs(held)) ||
            num(sp, "difference") != num(sp, "gear") - num(sp, "sleeve") ||
            !(num(r, "reflected_inertia") > 0.0) || num(sp, "difference") == 0.0) {
            fail_oracle("gearbox: a row's speeds do not follow the ratios", free_w, held);
        }
    }
    check_worst(answer, member(member(answer, "worst"), "overall"), NULL);
    const cJSON *w;
    cJSON_ArrayForEach(w, member(member(answer, "worst"), "by_synchronizer")) {
        check_worst(answer, w, member(w, "synchronizer")->valuestring);
    }
    /* every row is /v1/plan's answer to its request, and asking for the requests changes nothing
     * else */
    cJSON *again = with_requests(request, lim);
    const cJSON *r2 = member(again, "rows")->child;
    /* rows the time budget left unsolved (a loaded machine) have no plan to compare with */
    bool budget = num(counts, "time_budget") > 0 || num(member(again, "counts"), "time_budget") > 0;
    cJSON_ArrayForEach(r, rows) {
        cJSON *a = cJSON_Duplicate(r, true), *b = cJSON_Duplicate(r2, true);
        cJSON_DeleteItemFromObjectCaseSensitive(a, "request");
        cJSON_DeleteItemFromObjectCaseSensitive(b, "request");
        if (!budget && !cJSON_Compare(a, b, true)) {
            fail_oracle("gearbox: requests: true changed a row", 0, 0);
        }
        cJSON_Delete(a);
        cJSON_Delete(b);
        const cJSON *q = member(r2, "request");
        double dw = fabs(num(member(r, "speed"), "difference"));
        double omega = num(member(q, "speed"), "omega");
        if (num(member(q, "inertia"), "sleeve") != num(r, "reflected_inertia") ||
            fabs(omega * (num(member(q, "speed"), "gear_step") - 1.0) - dw) >
                1e-12 * (dw + omega) ||
            fabs(num(member(q, "loads"), "vehicle")) != fabs(num(r, "drag_torque"))) {
            fail_oracle("gearbox: a row's request is not the documented mapping", dw, omega);
        }
        if (!budget) {
            row_is_its_plan(r2, lim);
        }
        r2 = r2->next;
    }
    cJSON_Delete(again);
}
