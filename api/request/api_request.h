/* api_request.h - a request decoded into core structures, every problem at its pointer. */
#ifndef API_REQUEST_H
#define API_REQUEST_H

#include "../../core/sync.h"
#include "../base/api_base.h"
#include "../json/api_json.h"
#include "../problems/api_problems.h"

/* ---- Decoded requests ------------------------------------------------------------------------ */

typedef enum { API_KIND_PLAN, API_KIND_PARETO } api_kind;

/* An inertia given as components reflected to the synchronizer's axis (sum J_k ratio_k^2). */
typedef struct {
    double *inertia, *ratio;    /* arena, n each; ratio 1 where not given */
    unsigned char *ratio_given; /* per component */
    size_t n;                   /* 0: the inertia was one number */
} api_components;

/* The actuation member: what produces loads.control, and the design checks it asks for. */
typedef struct {
    bool present;
    sync_actuation a;
    sync_profile force; /* shift_force, N: terms in the arena */
    bool ratio_given, efficiency_given;
    double k;              /* N*m of control per N of shift force, set by api_revalidate */
    sync_term *control;    /* the control terms derived from force (arena, force.count) */
    double **table_values; /* per control term: its scaled table values (arena), or NULL */
} api_actuation;

/* The shift member of /v1/shift (and of sweeps and studies of shifts): api_decode_shift.c. */
typedef struct {
    sync_shift_spec spec;   /* force, force_scale and dog_pitch derived by api_shift_derive */
    sync_profile target;    /* the position actuator's target, m (terms in the arena) */
    bool target_was_number; /* the target was one number */
    unsigned char *target_term_was_number;
    bool teeth_given;            /* dog.teeth (else dog.pitch) */
    double teeth;                /* its value: pitch = 2 pi / teeth */
    bool distribution;           /* dog.position is {"distribution": "uniform"} */
    size_t distribution_samples; /* positions, evenly over one pitch */
    size_t samples;              /* trajectory rows per phase */
} api_shift;
/* The coupled model's members (api_decode_coupled.c): "dynamics", the friction law of
 * actuation.cones.friction, actuation.thermal and "repeat". */
typedef struct {
    bool coupled;         /* "dynamics": "coupled" */
    bool friction_object; /* cones.friction was an object (its members have their own pointers) */
    sync_friction friction;
    size_t value_dims[3]; /* the table's axes given, in the nesting of "value" (speed first) */
    bool static_given;    /* constant law: "static" given */
    bool has_thermal;
    sync_thermal thermal;
    bool initial_given, cooling_given;
    bool repeat_given;
    size_t repeat; /* shifts (1 without "repeat") */
    double interval;
    /* not decoded: the request's time budget, set by the endpoint that runs the model (NULL:
     * none) and handed to every coupled model api_coupled_model builds (sync_coupled.budget) */
    const sync_budget *budget;
} api_coupled;

typedef struct {
    sync_system sys;
    sync_options opt;
    api_components components[3]; /* sleeve, ring, gear */
    api_actuation act;
    api_coupled cp;
    size_t samples;
    bool gradient;
    bool profile_was_number[3];        /* by sync_load: the profile was one number */
    unsigned char *term_was_number[3]; /* by sync_load, per term: a number in the terms array */
    double control_max;                /* pareto */
    double time_weight;
    size_t points;
    api_shift *shift;            /* with a shift member (arena), else NULL */
    bool shift_by_position;      /* its actuator is a position: no shift force */
    const char *control_pointer; /* the control profile's pointer when not a load or the force */
} api_request;

/* Where a sweep writes: the cJSON node it names and the double it decodes into. */
typedef struct {
    const cJSON *node;
    double *slot;
} api_watch;

#define API_MAX_EXTRA 6 /* endpoint-specific top-level members of a plan request */

typedef struct {
    api_arena *arena;
    api_problems *problems;
    const api_limits *limits;
    api_buf path; /* the JSON Pointer of the node being decoded */
    api_watch *watch;
    size_t n_watch;
    const char *const *extra; /* top-level members the endpoint handles itself ("sweep", ...) */
    size_t n_extra;           /* at most API_MAX_EXTRA */
} api_decoder;

/*
 * Decodes a plan or pareto request object at the decoder's current path into *req (terms and
 * tables in the arena), adds a problem for everything wrong with it, types and ranges alike,
 * and prepares its tables when it is valid. Returns true when no problem was found.
 */
bool api_decode_request(api_decoder *d, const cJSON *node, api_kind kind, api_request *req);

/* ---- Decoding's steps (api_decode_members.c), shared by every decoder ----------------------- */

/* API_MAX_COMPONENTS (components of one reflected inertia): sync_limits.h */

/* Problems that state a limit, its value from sync_limits.h. */
#define API_TEXT_COEFFICIENTS                                                                      \
    "must have 1 to " SYNC_LIMIT_TEXT(SYNC_POLY_MAX_COEFFICIENTS) " coefficients (degree at "      \
                                                                  "most " SYNC_LIMIT_TEXT(         \
                                                                      SYNC_POLY_MAX_DEGREE) ")"
#define API_TEXT_TERMS "must have at most " SYNC_LIMIT_TEXT(SYNC_MAX_TERMS) " terms"

/* A problem at the current path plus key (NULL: the path itself). */
void api_decode_problem_at(api_decoder *d, const char *key, const char *detail);
/* "must be <expected>, not <what n is>" at the current path plus key. */
void api_decode_type_problem(api_decoder *d, const char *key, const cJSON *n, const char *expected);
/* Checks node is an object whose members are among names[0..n); found[i] gets each (or NULL);
 * unknown and duplicate members are problems. False when node is not an object. */
bool api_decode_members(api_decoder *d, const cJSON *node, const char *key,
                        const char *const *names, size_t n, const cJSON **found);
/* A finite number at member key (bound to a sweep's watch); NaN and a problem otherwise. */
void api_decode_number(api_decoder *d, const cJSON *node, const char *key, double *dst,
                       bool required, double fallback);
/* An array of at most max finite numbers at member key (NULL: the current path itself) into
 * arena memory, *n its length; NULL (with a problem) when it is not one. */
double *api_decode_number_array(api_decoder *d, const cJSON *node, const char *key, size_t *n,
                                size_t max);
/* A non-negative integer from min to max at member key (fallback when absent); a problem naming
 * limit_name when it is above max. */
void api_decode_count(api_decoder *d, const cJSON *node, const char *key, size_t *dst,
                      size_t fallback, size_t min, size_t max, const char *limit_name);
/* A profile (a number or an array of terms) at member key into *p. */
void api_decode_profile(api_decoder *d, const cJSON *node, const char *key, sync_profile *p,
                        bool *was_number, unsigned char **term_was_number, bool required);
/* Adds the core's issues as problems at the current path (skipping members the first `decoded`
 * problems already name). */
void api_decode_issues(api_decoder *d, const api_request *req, const sync_issue *issues, size_t n,
                       size_t decoded);

/* An inertia at member key: a number, or an array of {inertia, ratio} components. */
void api_decode_inertia(api_decoder *d, const cJSON *node, const char *key, double *dst,
                        api_components *comp);
/* The actuation member: shift force, linkage, cones, blocker, limits, thermal. */
void api_decode_actuation(api_decoder *d, const cJSON *node, api_request *req, api_kind kind);

/* ---- The coupled model's members (api_decode_coupled.c) ------------------------------------- */

/* An array of finite numbers at member key into arena memory (each bound to a sweep's watch);
 * *n its length; NULL with a problem when it is not one or longer than max. */
double *api_decode_number_array(api_decoder *d, const cJSON *node, const char *key, size_t *n,
                                size_t max);
/* actuation.cones.friction: a number (a constant law) or a law object, into req->cp.friction
 * and the nominal coefficient into req->act.a.friction. */
void api_decode_friction(api_decoder *d, const cJSON *node, api_request *req);
/* actuation.thermal into req->cp. */
void api_decode_thermal(api_decoder *d, const cJSON *node, api_request *req);
/* "dynamics" and "repeat" of a plan request, and what the paper's model cannot take (a friction
 * that changes, a thermal model, control_max with the coupled one), each a problem. */
void api_decode_dynamics(api_decoder *d, const cJSON *dynamics, const cJSON *repeat,
                         api_request *req);
/* The request's coupled model (pointers into req). */
sync_coupled api_coupled_model(const api_request *req);
/* What is derived before validation: inertias from their components, the control profile from
 * the shift force (scaled by n mu R_m ratio efficiency / sin alpha). False with problems added
 * when a component or the actuation is invalid. */
bool api_derive(api_decoder *d, api_request *req);

/* ---- The shift member (api_decode_shift.c, api_shift_check.c) ------------------------------ */

/* Whether a shift member asks for a position actuator (looked at before the actuation, whose
 * shift force it then replaces). */
bool api_shift_by_position(const cJSON *shift);
/* The shift member at the decoder's path into req->shift (arena); problems for everything wrong
 * with its types and shapes. */
void api_decode_shift(api_decoder *d, const cJSON *node, api_request *req);
/* Derives the spec from the request (the force from the actuation, the pitch from the teeth),
 * validates it with the core (problems at their pointers) and prepares the target's tables.
 * True when valid. api_revalidate calls it for a request with a shift. */
bool api_shift_check(api_decoder *d, api_request *req, size_t decoded);

/* Validates a decoded request again (after a sweep changed it); adds problems to d; prepares the
 * tables again when `prepare` and it is valid. */
bool api_revalidate(api_decoder *d, api_request *req, api_kind kind, bool prepare);

/* Pointer tokens. */
void api_path_push_key(api_buf *path, const char *key);
void api_path_push_index(api_buf *path, size_t index);
void api_path_pop(api_buf *path, size_t len);

/* Resolves a JSON Pointer in a document; NULL with *why set when it does not resolve. */
const cJSON *api_pointer_resolve(const cJSON *root, const char *pointer, const char **why);

/* The pointer of a profile: "/loads/vehicle", or "/actuation/shift_force" for a control that an
 * actuation produces. */
void api_profile_pointer(api_buf *out, const api_request *req, sync_load load);

/* The same under a prefix ("/plans/3"), into the caller's out (cap bytes; truncated past it). */
const char *api_profile_pointer_at(char *out, size_t cap, const char *prefix,
                                   const api_request *req, sync_load load);

/* The pointer of a term parameter for gradients: "/loads/vehicle/1/phase" and the like. */
void api_term_param_pointer(api_buf *out, const api_request *req, sync_load load, size_t term,
                            size_t param);

const char *api_load_name(sync_load load);

/* ---- A gear train and its designs: POST /v1/gearbox (api_decode_gearbox.c) ------------------ */

/* The gearbox member of a request: the core's train (arrays in the arena), every name, and each
 * synchronizer side's design, kept as its JSON node for the plans built from it. */
typedef struct {
    sync_gearbox gb;
    const char **shaft_name, **gear_name, **sync_name; /* arena, one per member */
    bool *ratio_given;                                 /* per mesh: ratio given (else teeth) */
    size_t n_speeds;                                   /* one per synchronizer side, in order */
    const char *speed_name[SYNC_GEARBOX_MAX_SPEEDS];
    const cJSON *actuation[SYNC_GEARBOX_MAX_SPEEDS];   /* the side's (or its synchronizer's) */
    const char *actuation_at[SYNC_GEARBOX_MAX_SPEEDS]; /* the pointer above that actuation */
    const cJSON *sync_actuation[SYNC_GEARBOX_MAX_SYNCHRONIZERS]; /* given on a synchronizer */
    const char *sync_actuation_at[SYNC_GEARBOX_MAX_SYNCHRONIZERS];
    double ring_inertia[SYNC_GEARBOX_MAX_SPEEDS]; /* kg*m^2 */
    double omega_out;                             /* the output speed, rad/s */
    bool has_oil;
    double nu40, nu100; /* mm^2/s */
    size_t n_temperatures;
    double temperature[SYNC_GEARBOX_MAX_TEMPERATURES]; /* degC */
    bool all_shifts;                                   /* "shifts": "all" (the default) */
    size_t n_shifts;
    size_t *shift_from, *shift_to; /* arena: speed indices of a listed shift */
    bool has_t_s_limit, has_horizon, requests;
    double t_s_limit, horizon; /* s */
} api_gearbox;

/*
 * Decodes a /v1/gearbox request (every member but the designs, which api_gearbox_validate_designs
 * checks as plans do) into *g, adding a problem at its pointer for everything wrong: types,
 * ranges, unknown or duplicate names, names that name nothing. True when there was none.
 */
bool api_decode_gearbox(api_decoder *d, const cJSON *root, api_gearbox *g);
/* The core's issues of the train (sync_gearbox_analyze) as problems at their members. */
void api_gearbox_issues(api_decoder *d, const api_gearbox *g, const sync_gb_issue *issues,
                        size_t n);
/* Each side's design decoded as the actuation of a plan at its own pointer: its problems added
 * (a shift force, cones and blocker out of range, an unknown member). True when there was none. */
bool api_gearbox_validate_designs(api_decoder *d, const api_gearbox *g);

/* ---- One request's working state (api_ctx.c) ------------------------------------------------- */

typedef struct {
    const api_limits *lim;
    api_arena arena;
    api_problems probs;
    api_decoder dec;
} api_request_ctx;

/* Sets up a context whose JSON Pointers start with prefix ("" or "/plans/3"); free with
 * api_ctx_free. */
void api_ctx_init(api_request_ctx *c, const api_limits *lim, const char *prefix);
/* The same, with the arena's first chunk the caller's (api_arena_init_buffer). */
void api_ctx_init_buffer(api_request_ctx *c, const api_limits *lim, const char *prefix, void *buf,
                         size_t size);
void api_ctx_free(api_request_ctx *c);
/* The end of a request whose decoding found problems: the 422 invalid-request document listing
 * them, or 503 (nothing written) when memory ran out. Frees the context; returns the status. */
int api_ctx_refuse(api_request_ctx *c, api_buf *out);

/* Seconds on the monotonic clock. */
double api_monotonic_s(void);

/* Whether p points into one of the request's table arrays (then tables must be prepared again
 * after writing through it). */
bool api_slot_in_table(const api_request *req, const double *p);
/* Multiplies the control profile's terms by k in place (tables: their values; prepared again
 * by the caller); with actuation the shift force's scale follows. */
void api_scale_control(api_request *req, double k);
/* Multiplies the shift force's terms by k in place (the coupled model's inverse problem; tables
 * prepared again). */
void api_scale_force(api_request *req, double k);

#endif
