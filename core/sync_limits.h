/* sync_limits.h - every limit of syncplan: what each protects, what it costs, checked together. */
#ifndef SYNC_LIMITS_H
#define SYNC_LIMITS_H

/*
 * One header for every limit, as SQLite's sqliteLimit.h: the core's work limits (fixed), the
 * api's request limits (defaults the server's flags may change, within a ceiling each) and the
 * service's. Every layer includes it (core is the bottom floor); each name keeps the prefix of
 * the layer that enforces it. Each limit says what it protects, what it costs at its value in
 * memory and time (figures of this 2-core Xeon VM, 2026-12-14/15, the README's benchmarks), and
 * where the documents state it: "Docs:" lines name a file and the first cell of its table row
 * (tests/limits/check.py reads them and fails when a document says another value). The
 * _Static_asserts at the end check that the limits agree with one another.
 */

/* A limit as text, for the messages that state it: SYNC_LIMIT_TEXT(SYNC_MAX_TERMS) is "64". */
#define SYNC_LIMIT_TEXT(x)  SYNC_LIMIT_TEXT_(x)
#define SYNC_LIMIT_TEXT_(x) #x

/* ==== The core: work and memory of one solve (fixed) ======================================== */

/*
 * Highest degree of a polynomial term. Protects: the derivative bounds of the t_s search,
 * which grow like t^degree (see SYNC_HORIZON_MAX). Cost: 9 coefficients a term, O(degree^2)
 * flops for a Taylor shift.
 */
#define SYNC_POLY_MAX_DEGREE       8
#define SYNC_POLY_MAX_COEFFICIENTS 9 /* SYNC_POLY_MAX_DEGREE + 1, for messages */

/*
 * Terms of one profile. Protects: CPU time, since every evaluation of a load sums its terms.
 * Cost: a term is about 130 bytes; 64 fast harmonics in every load, with the t_s search run to
 * SYNC_ROOT_MAX_STEPS, are the costliest single plan, about 0.15 s.
 * Docs: api/README.md | terms per profile
 */
#define SYNC_MAX_TERMS 64

/* Cones of one actuation (an integer member, checked like a range). Protects: nothing costly;
 * it is the range of real synchronizers (single to triple cones, with room). */
#define SYNC_MAX_CONES 6

/*
 * The latest horizon accepted, s (about 11.6 days; a synchronization takes well under a
 * second). Protects: with it t^8 <= 1e48 over the horizon, so the derivative bounds of the t_s
 * search stay finite for polynomial coefficients up to about 1e260 N*m/s^k; beyond that, or
 * wherever a bound is not finite, the search shrinks its step instead of skipping ahead (first
 * root still guaranteed, SYNC_ERR_WORK_LIMIT at worst). Cost: none by itself; the steps are
 * capped below.
 * Docs: api/README.md | `horizon`, at most
 * Docs: api/openapi.yaml ~ horizon: {type: number, exclusiveMinimum: 0, maximum:
 */
#define SYNC_HORIZON_MAX 1e6

/*
 * Steps of one t_s search before SYNC_ERR_WORK_LIMIT (422 work-limit). Protects: CPU time of a
 * load that varies fast against its mean over a long horizon. Cost: a step evaluates every
 * term's value, integral and bounds: about 110 ns for three harmonics, 2.2 ms for 20 000.
 * Docs: api/README.md | t_s search steps per solve
 */
#define SYNC_ROOT_MAX_STEPS 20000

/* Steps of the Illinois polish of one bracketed root: enough for any bracket in
 * (0, SYNC_HORIZON_MAX] to shrink to one ulp (1e6 s to DBL_MIN is about 1100 halvings, and a
 * bisection is forced every third step). Cost: one evaluation of G a step, under 1 ms. */
#define SYNC_POLISH_MAX_STEPS 4000

/*
 * Evaluations of one min/max search (branch and bound) before it stops with the best found
 * (warning `approximate`). Protects: CPU time of a plan's statistics. Cost: 4000 evaluations of
 * the loads, about 0.1 ms for three harmonics; a plan runs about ten searches.
 * Docs: api/README.md | evaluations per min/max search
 */
#define SYNC_EXTREMUM_MAX_EVALS 4000
/* Intervals the search keeps: its heap of 40-byte entries is on the caller's stack, 40 kB. */
#define SYNC_EXTREMUM_HEAP 1024
/* Table knots seeded into a search as interval ends (beyond, every interval is checked for
 * knots instead): 258 doubles of stack. */
#define SYNC_EXTREMUM_SEED_KNOTS 256

/*
 * Subintervals of one adaptive Gauss-Kronrod (7, 15) quadrature (warning `approximate` when
 * reached). Protects: CPU time of the RMS and friction-work figures. Cost: 15 evaluations an
 * interval; its intervals are 40 bytes each on the stack, 16 kB.
 * Docs: README.md | work of one solve #4
 */
#define SYNC_QUADRATURE_MAX_INTERVALS 400
/* Table knots seeded into a quadrature as panel ends (beyond, a uniform start). */
#define SYNC_QUADRATURE_SEED_KNOTS 64

/*
 * Panels of the independent speed check (warning `check_incomplete` and a null residual when
 * reached). Protects: CPU time of the check. Cost: 15 evaluations of the loads' values a panel,
 * about 0.6 ms for 20 000 panels of three harmonics.
 * Docs: api/README.md | speed check panels per plan
 */
#define SYNC_ODE_MAX_STEPS 20000

/* Steps of each bisection of the inverse problem (about 60 reach 4 ulps from any bracket), and
 * rounds of each of its two searches for an admissible scale under a cap (each round an inverse
 * problem of its own: about 60 t_s searches). Past them the answer is marked approximate. */
#define SYNC_INVERSE_BISECTION_STEPS 200
#define SYNC_INVERSE_CAP_ROUNDS      64

/* The largest stack frame of the core, bytes: the min/max search's heap and seeds. A thread
 * that runs solves needs this much stack and some (the core does not recurse). */
#define SYNC_FRAME_MAX (48 * 1024)

/*
 * One design optimisation (core/sync_optimize.h): variables, figures an evaluator returns,
 * constraints, and NLopt evaluations of one local run (each with its finite-difference gradient,
 * up to 2n + 1 solves). Protects: CPU time of a run (at most 300 x 17 solves) and the fixed
 * arrays of a run's state (about 3 kB). Cost: a plan's figures take 5-60 us, its inverse's
 * 0.1-2 ms: a run of the paper's model from under 10 ms to about a second.
 * Docs: api/README.md | variables of one optimisation
 * Docs: api/README.md | constraints of one optimisation (SYNC_OPT_MAX_CONSTRAINTS)
 * Docs: api/README.md | evaluations of one local run (SYNC_OPT_MAX_EVALUATIONS)
 */
#define SYNC_OPT_MAX_VARIABLES   8
#define SYNC_OPT_MAX_CONSTRAINTS 16
#define SYNC_OPT_MAX_EVALUATIONS 300
/* Figures one evaluator returns: the named figures of a plan, and room for the shift's. */
#define SYNC_OPT_MAX_FIGURES 16

/* ==== The api: one request (defaults; `syncplan serve` flags change them, up to a ceiling) =====
 */

/*
 * Nesting of arrays and objects (a 422 beyond it). Protects: the parser's and the checker's
 * recursion, about 100 bytes of stack a level. Cost: 6.4 kB of stack at 64.
 * Docs: README.md | JSON strictly checked before parsing #2
 */
#define API_MAX_DEPTH 64
/* Characters of one number literal (a 400 beyond it). Protects: strtod's time on a 1 MiB
 * digit string, and the parser's 64-byte number buffer. Cost: none.
 * Docs: README.md | JSON strictly checked before parsing #3 */
#define API_MAX_NUMBER_LENGTH 63

/*
 * Trajectory samples of one plan (--max-samples). Protects: the answer's memory and time. Cost:
 * 72 bytes of working memory and about 180 bytes of JSON a sample: at 100 000, 7 MB and 18 MB,
 * about 60 ms (57 ns an instant to compute, 25 ns a number to print).
 * Docs: api/README.md | samples per plan
 * Docs: README.md | --max-samples
 */
#define API_DEFAULT_MAX_SAMPLES 100000
#define API_CEILING_MAX_SAMPLES 10000000 /* the most --max-samples accepts */

/*
 * Plans in one batch (--max-batch). Protects: CPU time of one request. Cost: a 101-sample plan
 * takes about 25 µs and 20 kB of answer: 1000 plans 25 ms and 20 MB.
 * Docs: api/README.md | plans per batch
 * Docs: README.md | --max-batch
 * Docs: api/openapi.yaml ~ description: At most
 */
#define API_DEFAULT_MAX_BATCH 1000
#define API_CEILING_MAX_BATCH 1000000

/*
 * Trajectory samples of all plans of one batch together. Protects: the batch answer's memory,
 * which the per-plan limit alone would let grow to max-batch times max-samples. Cost: at
 * 1 000 000, about 180 MB of JSON at worst.
 * Docs: api/README.md | samples per batch
 * Docs: api/openapi.yaml ~ description: At most #2
 */
#define API_DEFAULT_MAX_BATCH_SAMPLES 1000000

/*
 * Points of one sweep, the product over its axes, and of one Pareto front (--max-sweep-points).
 * Protects: CPU time and the answer's memory. Cost: a point is 9 bytes of state and about 25
 * bytes of JSON, and takes 0.1-1 µs (t_s alone): at 10 000, under 10 ms and 250 kB.
 * Docs: api/README.md | points per sweep, Pareto front points
 * Docs: README.md | --max-sweep-points
 */
#define API_DEFAULT_MAX_SWEEP_POINTS 10000
#define API_CEILING_MAX_SWEEP_POINTS 10000000

/*
 * Points of one table term. Protects: the memory of a request's tables. Cost: 32 bytes a point
 * (times, values and the two prefix sums), 3.2 MB at 100 000, and O(log n) an evaluation.
 * Docs: api/README.md | points per table
 */
#define API_DEFAULT_MAX_TABLE_POINTS 100000

/*
 * Problems listed in one problem document, and point problems in one sweep answer (the rest
 * counted in errors_omitted, point_problems_omitted). Protects: the size of a refusal. Cost: a
 * problem is up to about 600 bytes: 60 kB at 100.
 * Docs: README.md | problems listed per document
 */
#define API_DEFAULT_MAX_PROBLEMS 100

/*
 * Samples of one tolerance study (--max-tolerance-samples). Protects: CPU time and memory of a
 * study. Cost: about 60 bytes of state and 20 bytes of JSON a sample, 0.2-3 µs to solve: at
 * 10 000, under 30 ms and 800 kB.
 * Docs: api/README.md | samples of one tolerance study
 */
#define API_DEFAULT_MAX_TOLERANCE_SAMPLES 10000
#define API_CEILING_MAX_TOLERANCE_SAMPLES 1000000

/*
 * Members one tolerance study varies, and of them for corners (2^m vertices). Protects: the
 * study's size: 2^12 corners fit the default sample limit. Cost: 16 watched members a worker.
 * Docs: api/README.md | toleranced parameters #1
 * Docs: api/README.md | toleranced parameters #2 (API_MAX_CORNER_TOLERANCES)
 */
#define API_MAX_TOLERANCES        16
#define API_MAX_CORNER_TOLERANCES 12

/*
 * Starts of one optimisation, and local runs in all (starts times the combinations of its integer
 * variables). Protects: CPU time: each run is bounded by SYNC_OPT_MAX_EVALUATIONS and the request
 * by --max-request-seconds. Cost: a run's state (about 3 kB) a start.
 * Docs: api/README.md | starts of one optimisation
 * Docs: api/README.md | local runs of one optimisation (API_MAX_OPTIMIZE_RUNS)
 */
#define API_MAX_OPTIMIZE_STARTS 64
#define API_MAX_OPTIMIZE_RUNS   256

/* Components of one reflected inertia. Protects: decoding work (64 products). */
#define API_MAX_COMPONENTS 64

/*
 * Time one request may take from its body's arrival, s (--max-request-seconds), rendering
 * included; checked before each point, plan, sample or t_s search of the inverse but the first
 * (each solve is bounded by the core's limits above). Protects: a worker's time, so that no
 * client can hold one longer. Cost: one read of the monotonic clock an item.
 * Docs: api/README.md | time of one request #2
 * Docs: README.md | --max-request-seconds
 */
#define API_DEFAULT_MAX_REQUEST_SECONDS 10.0
#define API_CEILING_MAX_REQUEST_SECONDS 3600

/*
 * Bytes of one answer (--max-answer-bytes), bounded before the work from what the request asks
 * (samples x plans x columns); a 422 answer-too-large beyond it, which says the size needed.
 * Protects: memory: an answer is held whole until sent, CSV and SVG included. Cost: 64 MiB.
 */
#define API_DEFAULT_MAX_ANSWER_BYTES (64u * 1024u * 1024u)
#define API_CEILING_MAX_ANSWER_BYTES (1ull << 34)

/* ==== The service: one server (defaults of `syncplan serve`) ============================== */

/*
 * Bytes of one request body (--max-body; a 413 beyond it, counted on the bytes received).
 * Protects: memory: a body is held whole, and its JSON tree takes up to about 25 times its size.
 * Cost: 1 MiB of body, at most about 25 MB of tree, parsed at about 1 GB/s.
 * Docs: api/README.md | request body
 * Docs: README.md | --max-body
 */
#define SVC_DEFAULT_MAX_BODY (1024u * 1024u)
#define SVC_CEILING_MAX_BODY (1024u * 1024u * 1024u)
/* Bytes of an over-limit body read and dropped before the connection is closed instead.
 * Protects: bandwidth and time spent on a client that sends too much. */
#define SVC_DISCARD_LIMIT (64u * 1024u * 1024u)
/* Bytes of libmicrohttpd's per-connection pool (headers and the read buffer; its default is
 * 32 kB). Protects: memory per connection; larger headers are a 431. It clears the pool for
 * every request, so a smaller one costs less per request. Cost: 16 kB a connection. */
#define SVC_CONNECTION_MEMORY (16u * 1024u)

/*
 * Seconds a connection may stay idle (--timeout). Protects: connection slots from slow or
 * silent clients. Cost: a slot held that long.
 * Docs: README.md | --timeout
 */
#define SVC_DEFAULT_TIMEOUT 15

/*
 * Open connections in all and from one address (--max-connections, --max-per-ip). Protects:
 * file descriptors and memory (about SVC_CONNECTION_MEMORY each), and one address starving
 * others. Cost: 1024 connections, about 16 MB.
 * Docs: README.md | --max-connections
 * Docs: README.md | --max-per-ip (SVC_DEFAULT_MAX_PER_IP)
 */
#define SVC_DEFAULT_MAX_CONNECTIONS 1024
#define SVC_DEFAULT_MAX_PER_IP      256

/*
 * Seconds that requests in flight get after SIGTERM (--drain-timeout). Protects: a stop that
 * never ends; the Kubernetes grace period (35 s) covers it with the 5 s preStop pause.
 * Docs: README.md | --drain-timeout
 */
#define SVC_DEFAULT_DRAIN_TIMEOUT 20

/*
 * Seconds for a request's headers from its first byte (--header-timeout, 408 and close), and
 * the bytes/s its body must average after that grace (--min-body-rate). Protects: connection
 * slots and memory from slow clients. Cost: a slow client holds its slot that long.
 */
#define SVC_DEFAULT_HEADER_TIMEOUT 10
#define SVC_DEFAULT_MIN_BODY_RATE  16384

/*
 * Requests computing or waiting to (--max-queue; 503 with Retry-After beyond), and bytes of
 * request bodies and unsent answers in all (--max-inflight-bytes; 503 beyond). Protects: memory
 * and the time a queued request waits. Cost: 256 decoded requests; 64 MiB.
 */
#define SVC_DEFAULT_MAX_QUEUE    256
#define SVC_DEFAULT_MAX_INFLIGHT (64u * 1024u * 1024u)

/* ==== The limits against one another ======================================================== */

_Static_assert(SYNC_POLY_MAX_COEFFICIENTS == SYNC_POLY_MAX_DEGREE + 1, "what messages say");
_Static_assert(SYNC_POLY_MAX_DEGREE == 8 && (long)SYNC_HORIZON_MAX <= 1000000,
               "t^8 <= 1e48 over the horizon keeps the search's bounds finite (see above)");
_Static_assert(SYNC_QUADRATURE_SEED_KNOTS + 1 < SYNC_QUADRATURE_MAX_INTERVALS,
               "a quadrature seeded at every knot still has intervals left to split");
_Static_assert(SYNC_EXTREMUM_SEED_KNOTS + 2 < SYNC_EXTREMUM_HEAP,
               "a search seeded at every knot still has heap left to split intervals");
_Static_assert(SYNC_EXTREMUM_HEAP * 40 + (SYNC_EXTREMUM_SEED_KNOTS + 10) * 8 <= SYNC_FRAME_MAX,
               "the search's heap and seeds fit the core's largest frame");
_Static_assert(SYNC_POLISH_MAX_STEPS >= 3 * 1100,
               "the polish halves any bracket of (0, SYNC_HORIZON_MAX] down to one ulp");
_Static_assert(SYNC_INVERSE_BISECTION_STEPS >= 2 * 64, "a bisection reaches 4 ulps");
_Static_assert(API_DEFAULT_MAX_SAMPLES <= API_DEFAULT_MAX_BATCH_SAMPLES,
               "one plan of the largest size fits a batch");
_Static_assert(API_DEFAULT_MAX_BATCH * 101 <= API_DEFAULT_MAX_BATCH_SAMPLES,
               "a batch of the most plans with the default 101 samples each is allowed");
_Static_assert((1L << API_MAX_CORNER_TOLERANCES) <= API_DEFAULT_MAX_TOLERANCE_SAMPLES,
               "corners of the most parameters fit the default sample limit");
_Static_assert(API_MAX_CORNER_TOLERANCES <= API_MAX_TOLERANCES, "corners are a kind of study");
_Static_assert(API_DEFAULT_MAX_SAMPLES <= API_CEILING_MAX_SAMPLES &&
                   API_DEFAULT_MAX_BATCH <= API_CEILING_MAX_BATCH &&
                   API_DEFAULT_MAX_SWEEP_POINTS <= API_CEILING_MAX_SWEEP_POINTS &&
                   API_DEFAULT_MAX_TOLERANCE_SAMPLES <= API_CEILING_MAX_TOLERANCE_SAMPLES &&
                   (long)API_DEFAULT_MAX_REQUEST_SECONDS <= API_CEILING_MAX_REQUEST_SECONDS &&
                   SVC_DEFAULT_MAX_BODY <= SVC_CEILING_MAX_BODY,
               "every default is one its flag accepts");
_Static_assert(API_DEFAULT_MAX_TABLE_POINTS * 4 <= SVC_DEFAULT_MAX_BODY,
               "a table of the most points (\"0,\" per time and value) fits the default body");
_Static_assert(API_MAX_NUMBER_LENGTH < 64, "a number fits the parser's 64-byte buffer");
_Static_assert(SVC_DEFAULT_MAX_BODY <= SVC_DISCARD_LIMIT,
               "a body just over the limit is read and refused, not cut off");
_Static_assert(SVC_DEFAULT_MAX_PER_IP <= SVC_DEFAULT_MAX_CONNECTIONS,
               "one address cannot hold more than all");
_Static_assert(SVC_DEFAULT_DRAIN_TIMEOUT + 5 < 35,
               "the drain and the preStop pause fit the Kubernetes grace period");

/* ---- The coupled model (sync_coupled.h) ------------------------------------------------------ */

#define SYNC_COUPLED_MAX_STEPS                                                                     \
    20000 /* integrator steps of one shift before SYNC_ERR_WORK_LIMIT                              \
           */
#define SYNC_COUPLED_MAX_TOTAL    200000 /* integrator steps of all the shifts of one plan */
#define SYNC_REPEAT_MAX           1000   /* shifts of one repeated sequence */
#define SYNC_COUPLED_MAX_PARAMS   64     /* parameters of one coupled gradient */
#define SYNC_COUPLED_BUDGET_STEPS 64     /* integrator steps between two questions to the budget */
#define SYNC_FRICTION_MAX_AXIS    1000   /* points of one axis of a friction table */
#define SYNC_FRICTION_MAX_VALUES  100000 /* values of one friction table (all its axes) */

/* ==== A gearbox (sync_gearbox.h, POST /v1/gearbox; fixed) =================================== */

/*
 * Members of one gear train. A passenger-car or truck transmission has 2-5 shafts, 10-40 gears,
 * 3-10 synchronizers. Protects: the train's arrays (sync_gb_train is a fixed-size struct, about
 * 6 kB, in the request's arena) and the work of sync_gearbox_analyze, O(bodies * meshes) at
 * worst: microseconds at these values.
 * Docs: README.md | a gearbox: shafts #1
 * Docs: api/README.md | gearbox: shafts, gears, meshes, synchronizers #1
 */
#define SYNC_GEARBOX_MAX_SHAFTS 16
/* Docs: README.md | a gearbox: shafts #2
 * Docs: api/README.md | gearbox: shafts, gears, meshes, synchronizers #2 */
#define SYNC_GEARBOX_MAX_GEARS 64
/* Docs: README.md | a gearbox: shafts #3
 * Docs: api/README.md | gearbox: shafts, gears, meshes, synchronizers #3 */
#define SYNC_GEARBOX_MAX_MESHES 64
/* Docs: README.md | a gearbox: shafts #4
 * Docs: api/README.md | gearbox: shafts, gears, meshes, synchronizers #4 */
#define SYNC_GEARBOX_MAX_SYNCHRONIZERS 16
#define SYNC_GEARBOX_MAX_SPEEDS        (2 * SYNC_GEARBOX_MAX_SYNCHRONIZERS) /* one per side */
#define SYNC_GEARBOX_MAX_BODIES        (SYNC_GEARBOX_MAX_SHAFTS + SYNC_GEARBOX_MAX_GEARS)
/*
 * Points of one drag table per axis. Protects: CPU time, since one drag evaluation is
 * O(speeds) and a row's mean drag integrates every part's table over its ramp. Cost: 256 x 256
 * torques are 512 kB of request and about 10 microseconds a row.
 * Docs: README.md | a gearbox: shafts #8
 * Docs: api/README.md | gearbox: listed shifts #4
 */
#define SYNC_DRAG_TABLE_MAX_POINTS 256
/*
 * The answer's matrix: shifts in a list (all 992 shifts of 32 speeds fit), oil temperatures,
 * and rows (shifts x temperatures). Protects: time and the answer's memory, since each row is a
 * whole plan solved (tens of microseconds) and about 1 kB of JSON: 4096 rows are about 0.1 s of
 * work and 4 MB of answer (api_answer_bound states it before the work).
 * Docs: README.md | a gearbox: shafts #5
 * Docs: api/README.md | gearbox: listed shifts #1
 */
#define SYNC_GEARBOX_MAX_SHIFTS 1024
/* Docs: README.md | a gearbox: shafts #6
 * Docs: api/README.md | gearbox: listed shifts #2 */
#define SYNC_GEARBOX_MAX_TEMPERATURES 16
/* Docs: README.md | a gearbox: shafts #7
 * Docs: api/README.md | gearbox: listed shifts #3 */
#define SYNC_GEARBOX_MAX_ROWS 4096
/* Bytes of one name of a gearbox's members (shafts, gears, synchronizers, speeds), by which the
 * others refer to it. Protects: the answer's size (each row repeats five names). */
#define API_GEARBOX_NAME_MAX 64

_Static_assert((SYNC_GEARBOX_MAX_SPEEDS - 1) * SYNC_GEARBOX_MAX_SPEEDS <= SYNC_GEARBOX_MAX_SHIFTS,
               "a list may hold every shift that \"all\" makes");
_Static_assert(SYNC_GEARBOX_MAX_ROWS <= SYNC_GEARBOX_MAX_SHIFTS * SYNC_GEARBOX_MAX_TEMPERATURES,
               "the rows, not the shifts or temperatures alone, bound the matrix");

/* ---- The whole shift (sync_shift.h, api/request/api_decode_shift.c) ------------------------ */

/*
 * Integrator steps of one shift (table knots of the profiles each restart it); past them the
 * shift is SYNC_ERR_WORK_LIMIT. Protects: the time of one shift. Cost: a shift takes a few
 * hundred, so none that a designer writes comes near it.
 * Docs: api/README.md | integrator steps / events of one shift
 * Docs: README.md | work of one shift
 */
#define SYNC_SHIFT_MAX_STEPS 100000
/*
 * Events of one shift (positions reached, rests, contacts opening and closing, impacts); a
 * shift has 10 to 30. Protects: the time of a force that makes the sleeve stop and start again
 * and again. Cost: such a shift is refused (work-limit).
 * Docs: api/README.md | integrator steps / events of one shift #2
 * Docs: README.md | work of one shift #2
 */
#define SYNC_SHIFT_MAX_EVENTS 256
/*
 * Impacts a shift's result records (the rest only counted: the impacts_omitted warning).
 * Protects: the size of sync_shift_result. Cost: a shift has 3 to 6.
 * Docs: api/README.md ~ and engagement)}, the first
 */
#define SYNC_SHIFT_MAX_IMPACTS 16
/*
 * The defaults of a shift request: trajectory rows per phase (shift.samples), and positions of
 * a uniform distribution of the dogs' position (dog.position.samples). Cost: 7 x 21 rows; 64
 * whole shifts (both bounded by max-samples and max-tolerance-samples and the time budget).
 * Docs: api/README.md | samples #3
 */
#define API_DEFAULT_SHIFT_SAMPLES 21
/*
 * Docs: api/README.md | dog.position
 */
#define API_DEFAULT_BUMP_POSITIONS 64

#endif
