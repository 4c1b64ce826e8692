/* oracle_optimize.h - what a 200 of /v1/optimize must mean, for the fuzz harness (fuzz_api.c). */
/* (num and member: oracle_gearbox.h's, included before this) */

/* Every value of a design (an array in variables' order) inside its variable's bounds. */
static void opt_in_bounds(const cJSON *values, const cJSON *vars) {
    const cJSON *x, *v = vars ? vars->child : NULL;
    cJSON_ArrayForEach(x, values) {
        if (v == NULL || !cJSON_IsNumber(x) || x->valuedouble < num(v, "min") ||
            x->valuedouble > num(v, "max")) {
            fail_oracle("optimize: a design outside its variables' bounds",
                        cJSON_IsNumber(x) ? x->valuedouble : 0, 0);
        }
        v = v->next;
    }
    if (v != NULL) {
        fail_oracle("optimize: a design with fewer values than variables", 0, 0);
    }
}

static double opt_objective(const cJSON *point, int k) {
    const cJSON *o = cJSON_GetArrayItem(cJSON_GetObjectItemCaseSensitive(point, "objectives"), k);
    if (!cJSON_IsNumber(o)) {
        fail_oracle("optimize: a front point without its two objectives", k, 0);
    }
    return o->valuedouble;
}

/* A front: its points non-dominated and counted, in bounds, the run counts consistent. */
static void oracle_front(const cJSON *answer) {
    static const char *const nullable[] = {"before", NULL};
    no_stray_null(answer, nullable, false, false);
    const cJSON *front = cJSON_GetObjectItemCaseSensitive(answer, "front");
    const cJSON *vars = cJSON_GetObjectItemCaseSensitive(answer, "variables"), *p, *q;
    if ((double)cJSON_GetArraySize(front) != num(answer, "count")) {
        fail_oracle("optimize: count is not the front's points", num(answer, "count"), 0);
    }
    cJSON_ArrayForEach(p, front) {
        opt_in_bounds(cJSON_GetObjectItemCaseSensitive(p, "variables"), vars);
        cJSON_ArrayForEach(q, front) {
            double a0 = opt_objective(q, 0), a1 = opt_objective(q, 1);
            double b0 = opt_objective(p, 0), b1 = opt_objective(p, 1);
            if (p != q && a0 <= b0 && a1 <= b1 && (a0 < b0 * (1 - 1e-9) || a1 < b1 * (1 - 1e-9)) &&
                (a0 < b0 - 1e-9 * fabs(b0) || a1 < b1 - 1e-9 * fabs(b1))) {
                fail_oracle("optimize: a front point dominated by another", b0, b1);
            }
        }
    }
    cJSON_ArrayForEach(p, cJSON_GetObjectItemCaseSensitive(answer, "ends")) {
        opt_in_bounds(cJSON_GetObjectItemCaseSensitive(p, "variables"), vars);
    }
    bool complete = cJSON_IsTrue(cJSON_GetObjectItemCaseSensitive(answer, "complete"));
    if (num(answer, "runs_made") > num(answer, "runs") ||
        complete != (num(answer, "runs_made") == num(answer, "runs"))) {
        fail_oracle("optimize: runs_made and complete disagree", num(answer, "runs_made"),
                    num(answer, "runs"));
    }
}

/* One objective: the optimum in bounds, a feasible answer meets every constraint, runs counted. */
static void oracle_optimize(const cJSON *answer) {
    if (cJSON_GetObjectItemCaseSensitive(answer, "front") != NULL) {
        oracle_front(answer);
        return;
    }
    static const char *const nullable[] = {"before",     "at_bound",       "gradient",
                                           "multiplier", "stationarity",   "bound_multiplier",
                                           "value",      "figures_before", NULL};
    no_stray_null(answer, nullable, true, false);
    const cJSON *v, *k;
    cJSON_ArrayForEach(v, cJSON_GetObjectItemCaseSensitive(answer, "variables")) {
        double x = num(v, "value");
        if (x < num(v, "min") || x > num(v, "max")) {
            fail_oracle("optimize: the optimum outside its bounds", x, num(v, "min"));
        }
    }
    bool feasible = cJSON_IsTrue(cJSON_GetObjectItemCaseSensitive(answer, "feasible"));
    cJSON_ArrayForEach(k, cJSON_GetObjectItemCaseSensitive(answer, "constraints")) {
        if (feasible && !cJSON_IsTrue(cJSON_GetObjectItemCaseSensitive(k, "met"))) {
            fail_oracle("optimize: feasible with a constraint not met", 0, 0);
        }
    }
    if (feasible != (num(answer, "violation") == 0.0) ||
        num(answer, "runs_made") > num(answer, "runs")) {
        fail_oracle("optimize: feasible and violation, or the runs, disagree",
                    num(answer, "violation"), num(answer, "runs_made"));
    }
}
