/* sync_gearbox.c - a gear train checked as a tree of shafts; its speeds and reflected inertias. */
#include "sync_gearbox.h"

#include "sync_assert.h"

#include <math.h>
#include <stdint.h>

typedef struct {
    sync_gb_issue *out;
    size_t cap, count;
} issue_list;

static void add(issue_list *l, sync_gb_member member, size_t index, size_t side,
                sync_gb_field field, size_t field_index, sync_gb_reason reason) {
    if (l->count < l->cap) {
        l->out[l->count] = (sync_gb_issue){.member = member,
                                           .index = index,
                                           .side = side,
                                           .field = field,
                                           .field_index = field_index,
                                           .reason = reason,
                                           .other = SIZE_MAX,
                                           .other_side = SIZE_MAX};
    }
    l->count++;
}

/* A number that must be finite and >= 0 (or > 0 when positive). */
static void check_number(issue_list *l, sync_gb_member m, size_t index, size_t side,
                         sync_gb_field f, size_t fi, double x, bool positive) {
    if (!isfinite(x)) {
        add(l, m, index, side, f, fi, SYNC_GB_NOT_FINITE);
    } else if (positive ? !(x > 0.0) : !(x >= 0.0)) {
        add(l, m, index, side, f, fi, positive ? SYNC_GB_NOT_POSITIVE : SYNC_GB_NEGATIVE);
    }
}

static void check_axis(issue_list *l, sync_gb_member m, size_t index, sync_gb_field f,
                       const double *v, size_t n, bool nonnegative) {
    for (size_t i = 0; i < n; i++) {
        if (!isfinite(v[i])) {
            add(l, m, index, SIZE_MAX, f, i, SYNC_GB_NOT_FINITE);
        } else if (nonnegative && v[i] < 0.0) {
            add(l, m, index, SIZE_MAX, f, i, SYNC_GB_NEGATIVE);
        } else if (i > 0 && isfinite(v[i - 1]) && !(v[i] > v[i - 1])) {
            add(l, m, index, SIZE_MAX, f, i, SYNC_GB_NOT_INCREASING);
        }
    }
}

static void check_part(issue_list *l, sync_gb_member m, size_t index, const sync_part *p) {
    check_number(l, m, index, SIZE_MAX, SYNC_GB_FIELD_INERTIA, SIZE_MAX, p->inertia, false);
    const sync_drag *d = &p->drag;
    if (d->kind == SYNC_DRAG_VISCOUS) {
        check_number(l, m, index, SIZE_MAX, SYNC_GB_FIELD_DRAG_COEFFICIENT, SIZE_MAX,
                     d->coefficient, false);
    } else if (d->kind == SYNC_DRAG_TABLE) {
        if (d->n_temperature < 1 || d->n_speed < 1 || d->temperature == NULL || d->speed == NULL ||
            d->torque == NULL) {
            add(l, m, index, SIZE_MAX, SYNC_GB_FIELD_DRAG_TORQUE, SIZE_MAX, SYNC_GB_TABLE_SIZE);
            return;
        }
        if (d->n_temperature > SYNC_DRAG_TABLE_MAX_POINTS ||
            d->n_speed > SYNC_DRAG_TABLE_MAX_POINTS) {
            add(l, m, index, SIZE_MAX, SYNC_GB_FIELD_DRAG_TORQUE, SIZE_MAX, SYNC_GB_TOO_MANY);
            return;
        }
        check_axis(l, m, index, SYNC_GB_FIELD_DRAG_TEMPERATURE, d->temperature, d->n_temperature,
                   false);
        check_axis(l, m, index, SYNC_GB_FIELD_DRAG_SPEED, d->speed, d->n_speed, true);
        for (size_t i = 0; i < d->n_temperature * d->n_speed; i++) {
            check_number(l, m, index, SIZE_MAX, SYNC_GB_FIELD_DRAG_TORQUE, i, d->torque[i], false);
        }
    }
}

/* Every range and index; topology needs them all to hold. */
static void check_ranges(const sync_gearbox *gb, issue_list *l) {
    if (gb->n_shafts > SYNC_GEARBOX_MAX_SHAFTS) {
        add(l, SYNC_GB_SHAFT, 0, SIZE_MAX, SYNC_GB_FIELD_NONE, SIZE_MAX, SYNC_GB_TOO_MANY);
    }
    if (gb->n_gears > SYNC_GEARBOX_MAX_GEARS) {
        add(l, SYNC_GB_GEAR, 0, SIZE_MAX, SYNC_GB_FIELD_NONE, SIZE_MAX, SYNC_GB_TOO_MANY);
    }
    if (gb->n_meshes > SYNC_GEARBOX_MAX_MESHES) {
        add(l, SYNC_GB_MESH, 0, SIZE_MAX, SYNC_GB_FIELD_NONE, SIZE_MAX, SYNC_GB_TOO_MANY);
    }
    if (gb->n_synchronizers > SYNC_GEARBOX_MAX_SYNCHRONIZERS) {
        add(l, SYNC_GB_SYNCHRONIZER, 0, SIZE_MAX, SYNC_GB_FIELD_NONE, SIZE_MAX, SYNC_GB_TOO_MANY);
    }
    if (l->count > 0) {
        return; /* the arrays below are not to be walked */
    }
    for (size_t i = 0; i < gb->n_shafts; i++) {
        check_part(l, SYNC_GB_SHAFT, i, &gb->shafts[i]);
    }
    for (size_t i = 0; i < gb->n_gears; i++) {
        check_part(l, SYNC_GB_GEAR, i, &gb->gears[i].part);
        if (gb->gears[i].shaft >= gb->n_shafts) {
            add(l, SYNC_GB_GEAR, i, SIZE_MAX, SYNC_GB_FIELD_SHAFT, SIZE_MAX, SYNC_GB_INDEX);
        }
    }
    for (size_t i = 0; i < gb->n_meshes; i++) {
        for (size_t g = 0; g < 2; g++) {
            if (gb->meshes[i].gear[g] >= gb->n_gears) {
                add(l, SYNC_GB_MESH, i, g, SYNC_GB_FIELD_GEAR, SIZE_MAX, SYNC_GB_INDEX);
            }
        }
        check_number(l, SYNC_GB_MESH, i, SIZE_MAX, SYNC_GB_FIELD_RATIO, SIZE_MAX,
                     gb->meshes[i].ratio, true);
    }
    for (size_t i = 0; i < gb->n_synchronizers; i++) {
        const sync_gb_synchronizer *y = &gb->synchronizers[i];
        if (y->shaft >= gb->n_shafts) {
            add(l, SYNC_GB_SYNCHRONIZER, i, SIZE_MAX, SYNC_GB_FIELD_SHAFT, SIZE_MAX, SYNC_GB_INDEX);
        }
        if (y->sides < 1 || y->sides > 2) {
            add(l, SYNC_GB_SYNCHRONIZER, i, SIZE_MAX, SYNC_GB_FIELD_SIDES, SIZE_MAX, SYNC_GB_INDEX);
            continue;
        }
        for (size_t s = 0; s < y->sides; s++) {
            if (y->gear[s] >= gb->n_gears) {
                add(l, SYNC_GB_SYNCHRONIZER, i, s, SYNC_GB_FIELD_GEAR, SIZE_MAX, SYNC_GB_INDEX);
            }
        }
    }
    if (gb->input >= gb->n_shafts) {
        add(l, SYNC_GB_CLUTCH, 0, SIZE_MAX, SYNC_GB_FIELD_SHAFT, SIZE_MAX, SYNC_GB_INDEX);
    }
    if (gb->output >= gb->n_shafts) {
        add(l, SYNC_GB_OUTPUT, 0, SIZE_MAX, SYNC_GB_FIELD_SHAFT, SIZE_MAX, SYNC_GB_INDEX);
    }
    check_part(l, SYNC_GB_CLUTCH, 0, &gb->clutch_disc);
    check_number(l, SYNC_GB_OUTPUT, 0, SIZE_MAX, SYNC_GB_FIELD_INERTIA, SIZE_MAX,
                 gb->output_inertia, false);
}

size_t sync_gearbox_body_of_gear(const sync_gearbox *gb, size_t gear) {
    size_t body = gb->n_shafts;
    for (size_t j = 0; j < gear; j++) {
        body += gb->gears[j].free;
    }
    return gb->gears[gear].free ? body : gb->gears[gear].shaft;
}

static size_t find(size_t *parent, size_t x) {
    size_t steps = 0; /* the forest's depth is below its bodies: each step climbs one level */
    while (parent[x] != x) {
        steps++;
        SYNC_ASSERT(steps <= SYNC_GEARBOX_MAX_BODIES);
        parent[x] = parent[parent[x]];
        x = parent[x];
    }
    return x;
}

/* Speeds of the bodies reached from `root` over the forest's meshes, relative to the root's. */
static void spread(const sync_gearbox *gb, sync_gb_train *t, const bool *in_forest, size_t root,
                   sync_gb_end end) {
    size_t queue[SYNC_GEARBOX_MAX_BODIES], head = 0, tail = 0;
    t->end[root] = (unsigned char)end;
    t->rho[root] = 1.0;
    t->parent_mesh[root] = SIZE_MAX;
    queue[tail++] = root;
    while (head < tail) { /* each body enters the queue once, when its end is first set */
        SYNC_ASSERT(tail <= t->n_bodies && head < tail);
        size_t b = queue[head++];
        for (size_t m = 0; m < gb->n_meshes; m++) {
            if (!in_forest[m]) {
                continue;
            }
            const sync_gb_mesh *me = &gb->meshes[m];
            size_t p = t->body_of_gear[me->gear[0]], q = t->body_of_gear[me->gear[1]];
            double sign = me->internal ? 1.0 : -1.0;
            size_t next;
            double rho;
            if (p == b) { /* omega_1 = omega_0 * sign / ratio */
                next = q;
                rho = t->rho[b] * sign / me->ratio;
            } else if (q == b) {
                next = p;
                rho = t->rho[b] * sign * me->ratio;
            } else {
                continue;
            }
            if (t->end[next] == SYNC_END_NONE) {
                t->end[next] = (unsigned char)end;
                t->rho[next] = rho;
                t->parent_mesh[next] = m;
                queue[tail++] = next;
            }
        }
    }
}

/* The bodies, the forest of meshes (loops named), and the end each body turns with. */
static void solve_topology(const sync_gearbox *gb, sync_gb_train *t, issue_list *l) {
    t->n_bodies = gb->n_shafts;
    for (size_t i = 0; i < gb->n_shafts; i++) {
        t->inertia[i] = gb->shafts[i].inertia;
    }
    t->inertia[gb->input] += gb->clutch_disc.inertia;
    for (size_t j = 0; j < gb->n_gears; j++) {
        const sync_gb_gear *g = &gb->gears[j];
        if (g->free) {
            t->body_of_gear[j] = t->n_bodies;
            t->inertia[t->n_bodies++] = g->part.inertia;
        } else {
            t->body_of_gear[j] = g->shaft;
            t->inertia[g->shaft] += g->part.inertia;
        }
    }
    size_t parent[SYNC_GEARBOX_MAX_BODIES];
    bool in_forest[SYNC_GEARBOX_MAX_MESHES];
    for (size_t b = 0; b < t->n_bodies; b++) {
        parent[b] = b;
        t->end[b] = SYNC_END_NONE;
        t->rho[b] = 0.0;
        t->parent_mesh[b] = SIZE_MAX;
    }
    if (gb->input == gb->output) {
        add(l, SYNC_GB_CLUTCH, 0, SIZE_MAX, SYNC_GB_FIELD_SHAFT, SIZE_MAX, SYNC_GB_INPUT_IS_OUTPUT);
        return;
    }
    bool joined = false;
    for (size_t m = 0; m < gb->n_meshes; m++) {
        size_t p = t->body_of_gear[gb->meshes[m].gear[0]];
        size_t q = t->body_of_gear[gb->meshes[m].gear[1]];
        in_forest[m] = false;
        if (p == q) {
            add(l, SYNC_GB_MESH, m, SIZE_MAX, SYNC_GB_FIELD_NONE, SIZE_MAX, SYNC_GB_SAME_BODY);
        } else if (find(parent, p) == find(parent, q)) {
            add(l, SYNC_GB_MESH, m, SIZE_MAX, SYNC_GB_FIELD_NONE, SIZE_MAX, SYNC_GB_LOOP);
        } else {
            parent[find(parent, p)] = find(parent, q);
            in_forest[m] = true;
            if (!joined && find(parent, gb->input) == find(parent, gb->output)) {
                joined = true;
                add(l, SYNC_GB_MESH, m, SIZE_MAX, SYNC_GB_FIELD_NONE, SIZE_MAX,
                    SYNC_GB_ENDS_JOINED);
            }
        }
    }
    if (l->count > 0) {
        return;
    }
    spread(gb, t, in_forest, gb->input, SYNC_END_INPUT);
    spread(gb, t, in_forest, gb->output, SYNC_END_OUTPUT);
    for (size_t j = 0; j < gb->n_gears; j++) { /* a free gear names its own body */
        if (gb->gears[j].free && t->end[t->body_of_gear[j]] == SYNC_END_NONE) {
            add(l, SYNC_GB_GEAR, j, SIZE_MAX, SYNC_GB_FIELD_NONE, SIZE_MAX, SYNC_GB_UNDETERMINED);
        }
    }
    for (size_t i = 0; i < gb->n_shafts; i++) {
        if (t->end[i] == SYNC_END_NONE) {
            add(l, SYNC_GB_SHAFT, i, SIZE_MAX, SYNC_GB_FIELD_NONE, SIZE_MAX, SYNC_GB_UNDETERMINED);
        }
    }
}

/* Sum of J_k (rho_k / rho_ref)^2 over the bodies that turn with `end`. */
static double reflected(const sync_gb_train *t, sync_gb_end end, double rho_ref) {
    double sum = 0.0;
    for (size_t b = 0; b < t->n_bodies; b++) {
        if (t->end[b] == end && t->inertia[b] > 0.0) {
            double r = t->rho[b] / rho_ref;
            sum += t->inertia[b] * r * r;
        }
    }
    return sum;
}

static void solve_speeds(const sync_gearbox *gb, sync_gb_train *t, issue_list *l) {
    t->n_speeds = 0;
    for (size_t i = 0; i < gb->n_synchronizers; i++) {
        const sync_gb_synchronizer *y = &gb->synchronizers[i];
        for (size_t s = 0; s < y->sides; s++) {
            size_t sleeve = y->shaft, gear = t->body_of_gear[y->gear[s]];
            sync_gb_speed *sp = &t->speeds[t->n_speeds++];
            *sp = (sync_gb_speed){.synchronizer = i, .side = s};
            if (sleeve == gear) {
                add(l, SYNC_GB_SYNCHRONIZER, i, s, SYNC_GB_FIELD_GEAR, SIZE_MAX,
                    SYNC_GB_SIDE_SAME_BODY);
                continue;
            }
            if (t->end[sleeve] == t->end[gear]) {
                add(l, SYNC_GB_SYNCHRONIZER, i, s, SYNC_GB_FIELD_GEAR, SIZE_MAX,
                    SYNC_GB_SIDE_SAME_END);
                continue;
            }
            sp->gear_is_free = t->end[gear] == SYNC_END_INPUT;
            sp->free_body = sp->gear_is_free ? gear : sleeve;
            sp->held_body = sp->gear_is_free ? sleeve : gear;
            sp->rho_free = t->rho[sp->free_body];
            sp->rho_held = t->rho[sp->held_body];
            sp->ratio = sp->rho_held / sp->rho_free; /* rho_free w_in = rho_held w_out */
            sp->inertia_free = reflected(t, SYNC_END_INPUT, sp->rho_free);
            sp->inertia_held = reflected(t, SYNC_END_OUTPUT, sp->rho_held) +
                               gb->output_inertia / (sp->rho_held * sp->rho_held);
            if (!(isfinite(sp->ratio) && sp->ratio != 0.0 && isfinite(sp->inertia_free) &&
                  isfinite(sp->inertia_held))) {
                add(l, SYNC_GB_SYNCHRONIZER, i, s, SYNC_GB_FIELD_GEAR, SIZE_MAX, SYNC_GB_RANGE);
                continue;
            }
            if (!(sp->inertia_free > 0.0)) {
                add(l, SYNC_GB_SYNCHRONIZER, i, s, SYNC_GB_FIELD_GEAR, SIZE_MAX,
                    SYNC_GB_NO_FREE_INERTIA);
            }
            if (!(sp->inertia_held > 0.0)) {
                add(l, SYNC_GB_SYNCHRONIZER, i, s, SYNC_GB_FIELD_GEAR, SIZE_MAX,
                    SYNC_GB_NO_HELD_INERTIA);
            }
            for (size_t k = 0; k + 1 < t->n_speeds; k++) {
                const sync_gb_speed *o = &t->speeds[k];
                if (o->ratio != 0.0 &&
                    fabs(o->ratio - sp->ratio) <= SYNC_GEARBOX_SAME_RATIO * fabs(sp->ratio)) {
                    add(l, SYNC_GB_SYNCHRONIZER, i, s, SYNC_GB_FIELD_GEAR, SIZE_MAX,
                        SYNC_GB_SAME_RATIO);
                    if (l->count <= l->cap) {
                        l->out[l->count - 1].other = o->synchronizer;
                        l->out[l->count - 1].other_side = o->side;
                    }
                    break;
                }
            }
        }
    }
}

/* The forward speeds' sense from the first of them (or, with none, the reverse ones'); every
 * speed's ratio signed by it, and a side whose sense disagrees with its kind named. */
static void solve_sense(const sync_gearbox *gb, sync_gb_train *t, issue_list *l) {
    const sync_gb_speed *first[2] = {NULL, NULL}; /* of forward, reverse speeds */
    for (size_t k = 0; k < t->n_speeds; k++) {
        const sync_gb_speed *sp = &t->speeds[k];
        bool rev = gb->synchronizers[sp->synchronizer].reverse[sp->side];
        first[rev] = first[rev] != NULL ? first[rev] : sp;
    }
    t->sense = first[0] != NULL   ? (first[0]->ratio > 0 ? 1.0 : -1.0)
               : first[1] != NULL ? (first[1]->ratio > 0 ? -1.0 : 1.0)
                                  : 1.0;
    for (size_t k = 0; k < t->n_speeds; k++) {
        sync_gb_speed *sp = &t->speeds[k];
        bool rev = gb->synchronizers[sp->synchronizer].reverse[sp->side];
        sp->ratio *= t->sense;
        if ((sp->ratio > 0.0) == rev) {
            add(l, SYNC_GB_SYNCHRONIZER, sp->synchronizer, sp->side, SYNC_GB_FIELD_GEAR, SIZE_MAX,
                SYNC_GB_SENSE);
            const sync_gb_speed *o = first[0] != NULL ? first[0] : first[1];
            if (l->count <= l->cap) {
                l->out[l->count - 1].other = o->synchronizer;
                l->out[l->count - 1].other_side = o->side;
            }
        }
    }
}

size_t sync_gearbox_analyze(const sync_gearbox *gb, sync_gb_train *train, sync_gb_issue *out,
                            size_t cap) {
    issue_list l = {.out = out, .cap = out == NULL ? 0 : cap};
    if (gb == NULL || train == NULL) {
        return 1;
    }
    check_ranges(gb, &l);
    if (l.count > 0) {
        return l.count;
    }
    solve_topology(gb, train, &l);
    if (l.count > 0) {
        return l.count;
    }
    solve_speeds(gb, train, &l);
    if (l.count == 0) {
        solve_sense(gb, train, &l);
    }
    return l.count;
}

size_t sync_gearbox_path(const sync_gearbox *gb, size_t a, size_t b, size_t before, size_t *path,
                         size_t cap) {
    size_t n = gb->n_shafts;
    for (size_t j = 0; j < gb->n_gears; j++) {
        n += gb->gears[j].free;
    }
    if (a >= n || b >= n || n > SYNC_GEARBOX_MAX_BODIES || before > gb->n_meshes ||
        before > SYNC_GEARBOX_MAX_MESHES) {
        return 0;
    }
    size_t via[SYNC_GEARBOX_MAX_BODIES], from[SYNC_GEARBOX_MAX_BODIES];
    size_t queue[SYNC_GEARBOX_MAX_BODIES], head = 0, tail = 0, ends[SYNC_GEARBOX_MAX_MESHES][2];
    bool seen[SYNC_GEARBOX_MAX_BODIES] = {false};
    for (size_t m = 0; m < before; m++) {
        if (gb->meshes[m].gear[0] >= gb->n_gears || gb->meshes[m].gear[1] >= gb->n_gears) {
            return 0; /* not a train sync_gearbox_analyze checked */
        }
        ends[m][0] = sync_gearbox_body_of_gear(gb, gb->meshes[m].gear[0]);
        ends[m][1] = sync_gearbox_body_of_gear(gb, gb->meshes[m].gear[1]);
    }
    seen[a] = true;
    queue[tail++] = a;
    while (head < tail && !seen[b]) { /* each body enters the queue once, when first seen */
        SYNC_ASSERT(tail <= SYNC_GEARBOX_MAX_BODIES);
        size_t x = queue[head++];
        for (size_t m = 0; m < before; m++) {
            size_t p = ends[m][0], q = ends[m][1];
            size_t y = p == x ? q : q == x ? p : SIZE_MAX;
            if (y != SIZE_MAX && !seen[y]) {
                seen[y] = true;
                via[y] = m;
                from[y] = x;
                queue[tail++] = y;
            }
        }
    }
    if (!seen[b] || a == b) {
        return 0;
    }
    size_t len = 0;
    for (size_t x = b; x != a; x = from[x]) {
        len++;
    }
    if (len > cap) {
        return 0;
    }
    size_t k = len;
    for (size_t x = b; x != a; x = from[x]) {
        path[--k] = via[x];
    }
    return len;
}

void sync_gearbox_shift(const sync_gb_train *train, size_t from, size_t to, double omega_out,
                        sync_gb_shift *out) {
    const sync_gb_speed *sp = &train->speeds[to];
    out->omega_input = train->sense * train->speeds[from].ratio * omega_out;
    out->speed_free = sp->rho_free * out->omega_input;
    out->speed_held = sp->rho_held * omega_out;
    out->speed_gear = sp->gear_is_free ? out->speed_free : out->speed_held;
    out->speed_sleeve = sp->gear_is_free ? out->speed_held : out->speed_free;
}

size_t sync_gearbox_forward_order(const sync_gb_train *train, size_t *order) {
    size_t n = 0;
    for (size_t s = 0; s < train->n_speeds; s++) {
        if (!(train->speeds[s].ratio > 0.0)) {
            continue;
        }
        size_t k = n++; /* insertion: stable, largest ratio first */
        while (k > 0 && train->speeds[order[k - 1]].ratio < train->speeds[s].ratio) {
            order[k] = order[k - 1];
            k--;
        }
        order[k] = s;
    }
    return n;
}

size_t sync_gearbox_skipped(const sync_gb_train *train, size_t a, size_t b) {
    double lo = fmin(fabs(train->speeds[a].ratio), fabs(train->speeds[b].ratio));
    double hi = fmax(fabs(train->speeds[a].ratio), fabs(train->speeds[b].ratio));
    size_t n = 0;
    for (size_t s = 0; s < train->n_speeds; s++) {
        double r = train->speeds[s].ratio;
        n += r > 0.0 && r > lo && r < hi;
    }
    return n;
}
