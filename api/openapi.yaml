openapi: 3.1.0
info:
  title: syncplan
  version: 0.1.0
  summary: Synchronization plans for gearbox synchronizers (contacting triple-body systems).
  description: |
    The machine-readable form of the syncplan API contract (api/README.md). A synchronizer is a
    sleeve (B1, J_v), a blocker ring (B2, J_r) and a gearwheel (B3, J_d); the vehicle resistance
    M_v and the control torque M_F act on the sleeve, the drag M_d on the gear. syncplan solves
    eq. (17) of the paper for the synchronization time t_s and returns the internal torques at
    the sleeve_ring and ring_gear interfaces, trajectories, sensitivities, Pareto-optimal
    controls and sweeps. SI units throughout: kg·m², rad/s, rad, N·m, s, J, W.

    Every request's work is bounded: samples, batch size, sweep points and table points have
    server limits (defaults below), and the t_s search gives up after 20000 steps with a 422
    work-limit problem. Numbers in responses read back as exactly the doubles computed.
  license:
    name: MIT
    identifier: MIT
# Authentication is optional: a server started with --token-file requires a bearer token on
# /v1/*; the probes, /metrics and /openapi.yaml stay open.
security:
  - {}
  - bearer: []
servers:
  - url: http://127.0.0.1:8080
    description: A local `syncplan serve` (`make run`)
tags:
  - name: plans
    description: Synchronization plans and what is derived from them
  - name: operations
    description: Health, readiness, metrics and this document
paths:
  /v1/plan:
    post:
      tags: [plans]
      operationId: plan
      parameters: [{$ref: '#/components/parameters/Format'}]
      summary: Solve one synchronization plan
      description: |
        t_s is the smallest root of eq. (17) in (0, horizon], never a later one. The internal
        torques follow the chosen split; `check.speed_residual` comes from an independent
        integration of eqs. (1)-(3): Gauss-Kronrod quadrature of the loads' values.
      requestBody:
        required: true
        content:
          application/json:
            schema: {$ref: '#/components/schemas/PlanRequest'}
            examples:
              constant:
                summary: Constant loads (eq. 20)
                value:
                  inertia: {sleeve: 0.05, ring: 0.001, gear: 0.01}
                  speed: {omega: 100.0, ring_ratio: 1.2, gear_step: 1.5}
                  loads: {vehicle: 5.0, drag: 1.0, control: 60.0}
                  samples: 5
                  gradient: true
              vibration:
                summary: Driveline vibration (section 4.1, eq. 25)
                value:
                  inertia: {sleeve: 0.05, ring: 0.001, gear: 0.01}
                  speed: {omega: 100.0, ring_ratio: 1.2, gear_step: 1.5}
                  loads:
                    vehicle:
                      - {type: constant, value: 5.0}
                      - {type: harmonic, amplitude: 20.0, angular_frequency: 150.0, phase: 0.0}
                    drag: 1.0
                    control: 60.0
      responses:
        '200':
          description: The plan
          content:
            application/json:
              schema: {$ref: '#/components/schemas/Plan'}
            text/csv:
              schema: {type: string, description: 'RFC 4180 CSV with a header row, units in the column names, numbers exactly as in the JSON'}
            image/svg+xml:
              schema: {type: string, description: 'an 800 x 500 SVG figure of the answer'}
              example:
                t_s: 0.04685185185185186
                t_s_static: 0.04685185185185186
                impulse: 2.5300000000000002
                speed_final: 150
                split: constant
                torques:
                  sleeve_ring: {mean: -1.6403162055335967, min: -1.6403162055335967, max: -1.6403162055335967, rms: 1.6403162055335967}
                  ring_gear: {mean: -1, min: -1, max: -1, rms: 1}
                comfort: {mean: 53.99999999999999, max: 54}
                friction_work: {sleeve_ring: -0.7685185185185183, ring_gear: -0.702777777777778}
                peak_friction_power: {sleeve_ring: 32.80632411067194, ring_gear: 30}
                check: {speed_residual: 0}
                warnings: []
        '400': {$ref: '#/components/responses/MalformedJson'}
        '401': {$ref: '#/components/responses/Unauthorized'}
        '406': {$ref: '#/components/responses/NotAcceptable'}
        '413': {$ref: '#/components/responses/PayloadTooLarge'}
        '415': {$ref: '#/components/responses/UnsupportedMediaType'}
        '422': {$ref: '#/components/responses/Unprocessable'}
        '408': {$ref: '#/components/responses/RequestTimeout'}
        '501': {$ref: '#/components/responses/NotImplemented'}
        '503': {$ref: '#/components/responses/Unavailable'}
  /v1/pareto:
    post:
      tags: [plans]
      operationId: pareto
      parameters: [{$ref: '#/components/parameters/Format'}]
      summary: Time-comfort Pareto-optimal control torque (section 4.2)
      description: |
        Needs constant vehicle and drag torques. `paper_optimum` is eq. (36) as printed, which
        lies above control_max whenever M_v0 + M_d0 > 0: it is reported with
        `admissible: false`, never hidden. `optimum` minimises
        w t_s/t_s_min + (1-w) Q_c/M_F^max over U_F = (M_v0 + M_d0, control_max].
      requestBody:
        required: true
        content:
          application/json:
            schema: {$ref: '#/components/schemas/ParetoRequest'}
            example:
              inertia: {sleeve: 0.05, ring: 0.001, gear: 0.01}
              speed: {omega: 100.0, ring_ratio: 1.2, gear_step: 1.5}
              loads: {vehicle: 5.0, drag: 1.0}
              control_max: 100.0
              points: 11
      responses:
        '200':
          description: The Pareto analysis
          content:
            application/json:
              schema: {$ref: '#/components/schemas/Pareto'}
            text/csv:
              schema: {type: string, description: 'RFC 4180 CSV with a header row, units in the column names, numbers exactly as in the JSON'}
            image/svg+xml:
              schema: {type: string, description: 'an 800 x 500 SVG figure of the answer'}
        '400': {$ref: '#/components/responses/MalformedJson'}
        '401': {$ref: '#/components/responses/Unauthorized'}
        '406': {$ref: '#/components/responses/NotAcceptable'}
        '413': {$ref: '#/components/responses/PayloadTooLarge'}
        '415': {$ref: '#/components/responses/UnsupportedMediaType'}
        '422': {$ref: '#/components/responses/Unprocessable'}
        '408': {$ref: '#/components/responses/RequestTimeout'}
        '501': {$ref: '#/components/responses/NotImplemented'}
        '503': {$ref: '#/components/responses/Unavailable'}
  /v1/sweep:
    post:
      tags: [plans]
      operationId: sweep
      parameters: [{$ref: '#/components/parameters/Format'}]
      summary: t_s over one or two swept parameters
      description: |
        Sets the number the axis's JSON Pointer names and solves t_s again for each value. Every
        point is kept: its t_s, or null with a reason code (`reasons`), counted by reason
        (`counts`); an invalid or refused point is explained in `point_problems`, naming the axis
        value that made it so. Only a request that is itself invalid is a 422.
      requestBody:
        required: true
        content:
          application/json:
            schema: {$ref: '#/components/schemas/SweepRequest'}
            example:
              inertia: {sleeve: 0.05, ring: 0.001, gear: 0.01}
              speed: {omega: 100.0, ring_ratio: 1.2, gear_step: 1.5}
              loads:
                vehicle:
                  - 5.0
                  - {type: harmonic, amplitude: 20.0, angular_frequency: 150.0, phase: 0.0}
                drag: 1.0
                control: 60.0
              sweep: {parameter: /loads/vehicle/1/phase, from: 0, to: 6.283185307179586, count: 9}
      responses:
        '200':
          description: t_s at each point
          content:
            application/json:
              schema: {$ref: '#/components/schemas/Sweep'}
            text/csv:
              schema: {type: string, description: 'RFC 4180 CSV with a header row, units in the column names, numbers exactly as in the JSON'}
            image/svg+xml:
              schema: {type: string, description: 'an 800 x 500 SVG figure of the answer'}
        '400': {$ref: '#/components/responses/MalformedJson'}
        '401': {$ref: '#/components/responses/Unauthorized'}
        '406': {$ref: '#/components/responses/NotAcceptable'}
        '413': {$ref: '#/components/responses/PayloadTooLarge'}
        '415': {$ref: '#/components/responses/UnsupportedMediaType'}
        '422': {$ref: '#/components/responses/Unprocessable'}
        '408': {$ref: '#/components/responses/RequestTimeout'}
        '501': {$ref: '#/components/responses/NotImplemented'}
        '503': {$ref: '#/components/responses/Unavailable'}
  /v1/inverse:
    post:
      tags: [plans]
      operationId: inverse
      parameters: [{$ref: '#/components/parameters/Format'}]
      summary: The least control (or shift force) that synchronizes by a target time
      description: |
        Scales the control profile (or, with actuation, the shift force) by k > 0 and returns the
        least k for which t_s(k) <= target: k* = min over t in (0, target] of
        (L_1(t) + impulse) / C_1(t), found by bisection on t_s(k) <= target (monotone in k when
        the loads alone do not reach the target), each step the t_s search with its first-root
        guarantee, so the minimum is global. Needs M_F >= 0 on [0, target]. With control_max (or
        actuation.limits.pressure, which caps the force) a scale is admissible when its plan keeps
        the control within the cap on its own [0, t_s]: the answer is the least admissible scale
        that meets the target, with a window [scale, max] of scales that all do; the admissible
        scales need not be one interval (api/README.md says what is guaranteed). When none meets
        the target: a 422 target-unreachable with the shortest admissible t_s.
      requestBody:
        required: true
        content:
          application/json:
            schema: {$ref: '#/components/schemas/InverseRequest'}
      responses:
        '200':
          description: The least scale, the control or force it gives, and the plan at it
          content:
            application/json:
              schema: {$ref: '#/components/schemas/Inverse'}
            text/csv:
              schema: {type: string, description: 'RFC 4180 CSV with a header row, units in the column names, numbers exactly as in the JSON'}
            image/svg+xml:
              schema: {type: string, description: 'an 800 x 500 SVG figure of the answer'}
        '400': {$ref: '#/components/responses/MalformedJson'}
        '401': {$ref: '#/components/responses/Unauthorized'}
        '406': {$ref: '#/components/responses/NotAcceptable'}
        '413': {$ref: '#/components/responses/PayloadTooLarge'}
        '415': {$ref: '#/components/responses/UnsupportedMediaType'}
        '422': {$ref: '#/components/responses/Unprocessable'}
        '408': {$ref: '#/components/responses/RequestTimeout'}
        '501': {$ref: '#/components/responses/NotImplemented'}
        '503': {$ref: '#/components/responses/Unavailable'}
  /v1/tolerance:
    post:
      tags: [plans]
      operationId: tolerance
      parameters: [{$ref: '#/components/parameters/Format'}]
      summary: t_s and the design checks under parameter scatter
      description: |
        Samples the toleranced members (JSON Pointers, at most 16) by a Latin hypercube
        (SplitMix64 from the seed: the same request gives the same bytes on every replica) or
        all 2^m corners (m <= 12), solves each sample, and summarizes t_s (and with actuation the
        energy per area and the blocking safety); the linear estimate from the exact gradient;
        failures counted by reason, never fatal.
      requestBody:
        required: true
        content:
          application/json:
            schema: {$ref: '#/components/schemas/ToleranceRequest'}
      responses:
        '200':
          description: Statistics, the linear estimate and the failures
          content:
            application/json:
              schema: {$ref: '#/components/schemas/Tolerance'}
            text/csv:
              schema: {type: string, description: 'RFC 4180 CSV with a header row, units in the column names, numbers exactly as in the JSON'}
            image/svg+xml:
              schema: {type: string, description: 'an 800 x 500 SVG figure of the answer'}
        '400': {$ref: '#/components/responses/MalformedJson'}
        '401': {$ref: '#/components/responses/Unauthorized'}
        '406': {$ref: '#/components/responses/NotAcceptable'}
        '413': {$ref: '#/components/responses/PayloadTooLarge'}
        '415': {$ref: '#/components/responses/UnsupportedMediaType'}
        '422': {$ref: '#/components/responses/Unprocessable'}
        '408': {$ref: '#/components/responses/RequestTimeout'}
        '501': {$ref: '#/components/responses/NotImplemented'}
        '503': {$ref: '#/components/responses/Unavailable'}
  /v1/shift:
    post:
      tags: [plans]
      operationId: shift
      parameters: [{$ref: '#/components/parameters/Format'}]
      summary: The whole shift from neutral to engaged, with the blocker
      description: |
        Simulates the sleeve's travel in seven phases (free travel and detent,
        presynchronization, blocking and main synchronization (the plan's model), unblocking,
        free fly, second bump, engagement): the phase table, the shift time, the sync force and
        second-bump peaks, the impacts, phase 3 as /v1/plan answers it, the trajectory (the
        force-travel curve) and warnings (clash, second_bump_high, tooth_on_tooth_stall,
        not_engaged). With dog.position {"distribution": "uniform"}, the second bump over one
        pitch of the dog teeth's relative position. api/README.md has every equation.
      requestBody:
        required: true
        content:
          application/json:
            schema: {$ref: '#/components/schemas/ShiftRequest'}
      responses:
        '200':
          description: The shift, phase by phase
          content:
            application/json:
              schema: {$ref: '#/components/schemas/Shift'}
            text/csv:
              schema: {type: string, description: 'RFC 4180 CSV: one row per trajectory instant (phase, t, x, v, the three forces, the three speeds, the ring angle)'}
            image/svg+xml:
              schema: {type: string, description: 'an 800 x 500 SVG: the force against the sleeve travel with the phases on it, and the speeds (or the second bump over the position)'}
        '400': {$ref: '#/components/responses/MalformedJson'}
        '401': {$ref: '#/components/responses/Unauthorized'}
        '406': {$ref: '#/components/responses/NotAcceptable'}
        '413': {$ref: '#/components/responses/PayloadTooLarge'}
        '415': {$ref: '#/components/responses/UnsupportedMediaType'}
        '422': {$ref: '#/components/responses/Unprocessable'}
        '408': {$ref: '#/components/responses/RequestTimeout'}
        '501': {$ref: '#/components/responses/NotImplemented'}
        '503': {$ref: '#/components/responses/Unavailable'}
  /v1/optimize:
    post:
      tags: [plans]
      operationId: optimize
      parameters: [{$ref: '#/components/parameters/Format'}]
      summary: The best design within bounds and limits
      description: |
        Minimises a figure of the design (the least shift force for a target t_s through the
        inverse, the least t_s at the request's force, the least energy per area, the least peak
        surface temperature of the coupled model, or any figure by name) over numbers of the
        request named by JSON Pointers with bounds (integer members such as the cone count by
        enumeration), subject to constraints on figures by name and the request's own
        actuation.limits. NLopt's SLSQP (default), MMA or COBYLA from seeded starts (the request's
        own values and a Latin hypercube), gradients by central finite differences of the
        figures; the runs are shared over the server's threads and bounded by the request's time
        budget. The request may be a plan, a whole shift (/v1/shift's request: its figures
        shift_time, sync_force_peak, second_bump_peak, second_bump_share, bump_probability) or a
        gearbox (/v1/gearbox's request: every figure its worst row's, so a constraint holds on
        every shift). The answer: the optimum request (ready for its endpoint), the objective, every
        constraint with its value, bound, multiplier and activity, the gradients there, every
        run's result and which found the optimum. With two objectives (minimize: [a, b]) the
        Pareto front by the epsilon-constraint method: each end by multi-start, then a chain of
        local runs (the first objective least with the second at most each level, each run
        warm-started from its neighbour), dominated points removed and counted.
      requestBody:
        required: true
        content:
          application/json:
            schema: {$ref: '#/components/schemas/OptimizeAnyRequest'}
      responses:
        '200':
          description: The optimum, its figures, constraints and first-order conditions
          content:
            application/json:
              schema: {$ref: '#/components/schemas/Optimize'}
            text/csv:
              schema: {type: string, description: 'RFC 4180 CSV: a row for the objective, each variable and each constraint; for two objectives a row per front point'}
            image/svg+xml:
              schema: {type: string, description: 'an 800 x 500 SVG figure: each variable''s place in its bounds and each constraint''s use of its bound, before and after; for two objectives the front over both, its ends and the request''s design marked'}
        '400': {$ref: '#/components/responses/MalformedJson'}
        '401': {$ref: '#/components/responses/Unauthorized'}
        '406': {$ref: '#/components/responses/NotAcceptable'}
        '413': {$ref: '#/components/responses/PayloadTooLarge'}
        '415': {$ref: '#/components/responses/UnsupportedMediaType'}
        '422': {$ref: '#/components/responses/Unprocessable'}
        '408': {$ref: '#/components/responses/RequestTimeout'}
        '501': {$ref: '#/components/responses/NotImplemented'}
        '503': {$ref: '#/components/responses/Unavailable'}
  /v1/batch:
    post:
      tags: [plans]
      operationId: batch
      parameters: [{$ref: '#/components/parameters/Format'}]
      summary: Many plans in one request, in order, past any bad one
      requestBody:
        required: true
        content:
          application/json:
            schema: {$ref: '#/components/schemas/BatchRequest'}
      responses:
        '200':
          description: One result per plan, in request order
          content:
            application/json:
              schema: {$ref: '#/components/schemas/Batch'}
            text/csv:
              schema: {type: string, description: 'RFC 4180 CSV with a header row, units in the column names, numbers exactly as in the JSON'}
            image/svg+xml:
              schema: {type: string, description: 'an 800 x 500 SVG figure of the answer'}
        '400': {$ref: '#/components/responses/MalformedJson'}
        '401': {$ref: '#/components/responses/Unauthorized'}
        '406': {$ref: '#/components/responses/NotAcceptable'}
        '413': {$ref: '#/components/responses/PayloadTooLarge'}
        '415': {$ref: '#/components/responses/UnsupportedMediaType'}
        '422': {$ref: '#/components/responses/Unprocessable'}
        '408': {$ref: '#/components/responses/RequestTimeout'}
        '501': {$ref: '#/components/responses/NotImplemented'}
        '503': {$ref: '#/components/responses/Unavailable'}
  /v1/gearbox:
    post:
      tags: [plans]
      operationId: gearbox
      parameters: [{$ref: '#/components/parameters/Format'}]
      summary: Every synchronizer of a gearbox for every shift at every oil temperature
      description: |
        A gear train (shafts, gears fixed or free, meshes by teeth or ratio, the clutch side and
        the output side, synchronizers with each side's design) is checked as a tree of shafts
        (a mesh that closes a loop is refused by its pointer) and solved for its speeds. Each
        shift (all up, down and skip shifts, or a list) at each oil temperature is a row: the
        synchronizer that engages the target speed, its sleeve and gear speeds, the inertia
        reflected to the member it brings to speed, the drag (oil viscosity by Ubbelohde-Walther,
        DIN 51563) and the figures of /v1/plan's answer to the plan request built for it (shown
        with "requests": true). The worst row per synchronizer and figure, and warnings.
      requestBody:
        required: true
        content:
          application/json:
            schema: {$ref: '#/components/schemas/GearboxRequest'}
      responses:
        '200':
          description: The matrix of rows, the worst rows, warnings
          content:
            application/json:
              schema: {$ref: '#/components/schemas/Gearbox'}
            text/csv:
              schema: {type: string, description: 'RFC 4180 CSV, one row per matrix row, units in the column names, numbers exactly as in the JSON'}
            image/svg+xml:
              schema: {type: string, description: 'an SVG 800 wide: shifts by figures and oil temperatures, each cell coloured by the share of its limit used'}
        '400': {$ref: '#/components/responses/MalformedJson'}
        '401': {$ref: '#/components/responses/Unauthorized'}
        '406': {$ref: '#/components/responses/NotAcceptable'}
        '413': {$ref: '#/components/responses/PayloadTooLarge'}
        '415': {$ref: '#/components/responses/UnsupportedMediaType'}
        '422': {$ref: '#/components/responses/Unprocessable'}
        '408': {$ref: '#/components/responses/RequestTimeout'}
        '501': {$ref: '#/components/responses/NotImplemented'}
        '503': {$ref: '#/components/responses/Unavailable'}
  /healthz:
    get:
      security: []
      tags: [operations]
      operationId: health
      summary: Liveness
      responses:
        '200':
          description: The process is alive
          content:
            application/json:
              schema:
                type: object
                additionalProperties: false
                required: [status, version]
                properties:
                  status: {const: ok}
                  version: {type: string}
  /readyz:
    get:
      security: []
      tags: [operations]
      operationId: ready
      summary: Readiness (503 while draining)
      responses:
        '200':
          description: Serving
          content:
            application/json:
              schema: {$ref: '#/components/schemas/Status'}
        '503':
          description: Draining after SIGTERM or SIGINT
          content:
            application/json:
              schema: {$ref: '#/components/schemas/Status'}
  /metrics:
    get:
      security: []
      tags: [operations]
      operationId: metrics
      summary: Prometheus text format
      responses:
        '200':
          description: Requests by route and status, latency histograms, requests in flight
          content:
            text/plain:
              schema: {type: string}
  /:
    get:
      security: []
      tags: [operations]
      operationId: playground
      summary: The playground, a page to try syncplan in a browser
      description: |
        One page served from the binary (nothing loaded from elsewhere): an example picker, a JSON
        editor, Solve; the headline figures, the SVG figure, the CSV, the raw JSON; a problem
        document as its pointers, each highlighting its member; a slider sweeping one member live.
      responses:
        '200':
          description: The page
          content:
            text/html:
              schema: {type: string}
  /examples.json:
    get:
      security: []
      tags: [operations]
      operationId: examples
      summary: Every example request of api/examples, by file name
      responses:
        '200':
          description: An object whose members are the examples
          content:
            application/json:
              schema: {type: object, additionalProperties: {type: object}}
  /problems/{type}:
    get:
      security: []
      tags: [operations]
      operationId: problemType
      summary: What a problem type means and how to fix the request
      description: |
        Every problem document's `type` is a URI relative to the server; this page explains it.
      parameters:
        - name: type
          in: path
          required: true
          schema:
            type: string
            enum: [invalid-request, malformed-json, no-synchronization, work-limit,
                   control-above-max, out-of-range, target-unreachable, out-of-memory, not-found,
                   method-not-allowed, not-acceptable, payload-too-large, unsupported-media-type,
                   unauthorized]
      responses:
        '200':
          description: A short HTML page
          content:
            text/html:
              schema: {type: string}
        '404':
          description: Not a problem type of syncplan
          content:
            application/problem+json:
              schema: {$ref: '#/components/schemas/Problem'}
  /openapi.yaml:
    get:
      security: []
      tags: [operations]
      operationId: openapi
      summary: This document
      responses:
        '200':
          description: The OpenAPI document built into the server
          content:
            application/yaml:
              schema: {type: string}
  /docs:
    get:
      security: []
      tags: [operations]
      operationId: docs
      summary: This document rendered for a reader (the API reference)
      description: |
        `api/docs.html`: this document rendered by Redoc (`@redocly/cli build-docs`, pinned in
        `tests/openapi/package.json`) into one page with its scripts and styles inline, built into
        the server; nothing is loaded from elsewhere. `make docs` writes it, `make docs-check`
        checks it current against this document.
      responses:
        '200':
          description: The page
          content:
            text/html:
              schema: {type: string}
components:
  parameters:
    Format:
      name: format
      in: query
      required: false
      description: |
        The form of a 200 answer, instead of the Accept header (problems stay JSON). `bundle`
        (what the playground asks for) is application/json {"answer": the JSON answer, "svg": the
        SVG as a string, "csv": the CSV as a string}, all three from one computation.
      schema: {type: string, enum: [json, csv, svg, bundle]}
  securitySchemes:
    bearer:
      type: http
      scheme: bearer
      description: The token of the server's --token-file, when it was started with one.
  responses:
    Unauthorized:
      description: The server requires a bearer token and the request had none or a wrong one.
      headers:
        WWW-Authenticate:
          description: Bearer realm="syncplan", with error="invalid_token" for a wrong token
          schema: {type: string}
      content:
        application/problem+json:
          schema: {$ref: '#/components/schemas/Problem'}
    MalformedJson:
      description: |
        The body is not one JSON object (trailing bytes, invalid UTF-8 and the like), or the
        message's framing is unsound (bad-request, answered at once with Connection: close):
        Content-Length with Transfer-Encoding, two different Content-Lengths, a folded header
        line, or %00 in the path or query.
      content:
        application/problem+json:
          schema: {$ref: '#/components/schemas/Problem'}
          example:
            type: /problems/malformed-json
            title: Malformed JSON
            status: 400
            detail: trailing bytes after the JSON value at byte 212
    NotAcceptable:
      description: The Accept header (or ?format=) allows none of application/json, text/csv and image/svg+xml
      content:
        application/problem+json:
          schema: {$ref: '#/components/schemas/Problem'}
    PayloadTooLarge:
      description: The body is over the limit (1 MiB by default), counted on the bytes received
      content:
        application/problem+json:
          schema: {$ref: '#/components/schemas/Problem'}
    UnsupportedMediaType:
      description: The body is not application/json
      content:
        application/problem+json:
          schema: {$ref: '#/components/schemas/Problem'}
    RequestTimeout:
      description: |
        The request's headers did not arrive within --header-timeout, or its body came slower
        than --min-body-rate (written on plain HTTP, then the connection is closed).
      content:
        application/problem+json:
          schema: {$ref: '#/components/schemas/Problem'}
    NotImplemented:
      description: 'The body uses a transfer coding other than chunked (answered with Connection: close).'
      content:
        application/problem+json:
          schema: {$ref: '#/components/schemas/Problem'}
    Unavailable:
      description: |
        overloaded: the queue (--max-queue) or the bytes of bodies and answers in flight
        (--max-inflight-bytes) are full; shutting-down: the drain ran out before the request
        was answered (Connection: close); out-of-memory. Nothing is wrong with the request:
        send it again after Retry-After seconds.
      headers:
        Retry-After:
          description: seconds to wait before sending it again (overloaded and shutting-down)
          schema: {type: integer}
      content:
        application/problem+json:
          schema: {$ref: '#/components/schemas/Problem'}
    Unprocessable:
      description: |
        Valid JSON that breaks the contract (every problem, each with its JSON Pointer), a plan
        with no synchronization within the horizon, a control torque above control_max, a t_s
        search over its work limit or the request over --max-request-seconds (work-limit), an
        answer larger than --max-answer-bytes (answer-too-large, with answer_bytes, refused
        before any work), or a result out of the range of double precision (out-of-range,
        naming the members that set the scales).
      content:
        application/problem+json:
          schema: {$ref: '#/components/schemas/Problem'}
          examples:
            invalid:
              value:
                type: /problems/invalid-request
                title: Invalid request
                status: 422
                detail: 2 problems in the request
                errors:
                  - {pointer: /inertia/ring, detail: must be greater than 0}
                  - {pointer: /speed/gear_step, detail: must be greater than 1}
            no-synchronization:
              value:
                type: /problems/no-synchronization
                title: No synchronization within the horizon
                status: 422
                detail: 'eq. (17) has no root in (0, 60] s: the mean net torque M_F - M_v - M_d over the horizon is -2 N*m; the control torque must exceed vehicle + drag on average'
                horizon: 60
                mean_net_torque: -2
  schemas:
    Inertia:
      type: object
      additionalProperties: false
      required: [sleeve, ring, gear]
      description: |
        Each inertia is a number (kg*m^2) or an array of components reflected to the
        synchronizer's axis, sum of J_k ratio_k^2 (the answer's reflected_inertia says the value used).
      properties:
        sleeve: {$ref: '#/components/schemas/InertiaValue', description: 'J_v, kg*m^2', x-unit: 'kg·m²'}
        ring: {$ref: '#/components/schemas/InertiaValue', description: 'J_r, kg*m^2', x-unit: 'kg·m²'}
        gear: {$ref: '#/components/schemas/InertiaValue', description: 'J_d, kg*m^2', x-unit: 'kg·m²'}
    InertiaValue:
      oneOf:
        - {type: number, exclusiveMinimum: 0}
        - type: array
          minItems: 1
          maxItems: 64
          items:
            type: object
            additionalProperties: false
            required: [inertia]
            properties:
              inertia: {type: number, exclusiveMinimum: 0, description: 'J_k, kg*m^2, on its own shaft', x-unit: 'kg·m²'}
              ratio: {type: number, exclusiveMinimum: 0, default: 1, description: 'speed ratio of that shaft to the synchronizer axis', x-unit: '-'}
    Actuation:
      type: object
      additionalProperties: false
      required: [cones]
      description: |
        What produces the control torque, instead of loads.control (both together are a 422). The
        axial force on the sleeve is F(t) = shift_force(t) * ratio * efficiency; the control torque
        is the cones' friction torque M_F(t) = n mu F(t) R_m / sin(alpha). shift_force is required
        by /v1/plan, /v1/sweep and /v1/batch; /v1/pareto chooses the control and reports the
        shift force that produces its optima.
      properties:
        shift_force: {$ref: '#/components/schemas/Profile', description: 'N, a profile like every load', x-unit: 'N'}
        linkage:
          type: object
          additionalProperties: false
          properties:
            ratio: {type: number, exclusiveMinimum: 0, default: 1, x-unit: '-'}
            efficiency: {type: number, exclusiveMinimum: 0, maximum: 1, default: 1, x-unit: '-'}
        cones:
          type: object
          additionalProperties: false
          required: [count, mean_radius, half_angle, friction]
          properties:
            count: {type: integer, minimum: 1, maximum: 6, description: 'n identical cones in series', x-unit: '-'}
            mean_radius: {type: number, exclusiveMinimum: 0, description: 'R_m, m', x-unit: 'm'}
            half_angle: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1.5707963267948966, description: 'alpha, rad', x-unit: 'rad'}
            friction:
              x-unit: '-'
              description: 'mu: a number (the paper''s constant, dynamic), or a friction law (the law other than constant, and a temperature factor, need dynamics coupled)'
              oneOf:
                - {type: number, exclusiveMinimum: 0}
                - {$ref: '#/components/schemas/FrictionLaw'}
            width: {type: number, exclusiveMinimum: 0, description: 'b, m, face width along the cone; for the per-area figures, and needed with thermal or a pressure axis', x-unit: 'm'}
        blocker:
          type: object
          additionalProperties: false
          required: [chamfer_angle, pitch_radius, friction]
          properties:
            chamfer_angle: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1.5707963267948966, description: 'beta, rad, from the axial direction', x-unit: 'rad'}
            pitch_radius: {type: number, exclusiveMinimum: 0, description: 'R_b, m', x-unit: 'm'}
            friction: {type: number, minimum: 0, description: 'mu_b', x-unit: '-'}
        limits:
          type: object
          additionalProperties: false
          description: The designer's allowed values (syncplan has no built-in material limits)
          properties:
            energy_per_area: {type: number, exclusiveMinimum: 0, description: 'J/m^2', x-unit: 'J/m²'}
            power_per_area: {type: number, exclusiveMinimum: 0, description: 'W/m^2, peak', x-unit: 'W/m²'}
            pressure: {type: number, exclusiveMinimum: 0, description: 'Pa, peak', x-unit: 'Pa'}
            surface_temperature: {type: number, minimum: -273.15, description: 'degC: the peak surface temperature of the hottest shift (dynamics coupled with thermal)', x-unit: 'degC'}
        thermal: {$ref: '#/components/schemas/Thermal'}
    FrictionLaw:
      description: |
        The cone's friction coefficient. constant: mu (static: at rest, for the hold check after
        t_s, default mu). stribeck: mu(v) = dynamic + (static - dynamic) exp(-(v/stribeck_speed)^exponent),
        v the sliding speed R_m |w_3 - w_1| in m/s. table: multilinear over speed (m/s), optionally
        temperature (degC, the surface's) and pressure (Pa), held at the ends of each axis outside
        its range (warning friction_table_clamped); value nests as the axes given, speed
        outermost (value[i_v], value[i_v][i_T], value[i_v][i_p] or value[i_v][i_T][i_p]). Any law
        may be multiplied by the temperature factor max(0, 1 + coefficient (T_s - reference)).
      oneOf:
        - type: object
          additionalProperties: false
          required: [law, value]
          properties:
            law: {const: constant}
            value: {type: number, exclusiveMinimum: 0, x-unit: '-'}
            static: {type: number, exclusiveMinimum: 0, x-unit: '-'}
            temperature_factor: {$ref: '#/components/schemas/TemperatureFactor'}
        - type: object
          additionalProperties: false
          required: [law, dynamic, static, stribeck_speed]
          properties:
            law: {const: stribeck}
            dynamic: {type: number, exclusiveMinimum: 0, description: 'mu_d', x-unit: '-'}
            static: {type: number, exclusiveMinimum: 0, description: 'mu_s', x-unit: '-'}
            stribeck_speed: {type: number, exclusiveMinimum: 0, description: 'v_s, m/s', x-unit: 'm/s'}
            exponent: {type: number, exclusiveMinimum: 0, default: 2, description: 'delta', x-unit: '-'}
            temperature_factor: {$ref: '#/components/schemas/TemperatureFactor'}
        - type: object
          additionalProperties: false
          required: [law, speed, value]
          properties:
            law: {const: table}
            speed: {type: array, minItems: 1, maxItems: 1000, items: {type: number, minimum: 0}, description: 'm/s, strictly increasing', x-unit: 'm/s'}
            temperature: {type: array, minItems: 1, maxItems: 1000, items: {type: number}, description: 'degC, strictly increasing', x-unit: 'degC'}
            pressure: {type: array, minItems: 1, maxItems: 1000, items: {type: number, minimum: 0}, description: 'Pa, strictly increasing', x-unit: 'Pa'}
            value: {type: array, description: 'mu > 0, nested as the axes (at most 100000 values)', x-unit: '-'}
            temperature_factor: {$ref: '#/components/schemas/TemperatureFactor'}
    TemperatureFactor:
      type: object
      additionalProperties: false
      required: [coefficient, reference]
      properties:
        coefficient: {type: number, description: 'k_T, 1/K', x-unit: '1/K'}
        reference: {type: number, description: 'T_ref, degC', x-unit: 'degC'}
    Thermal:
      type: object
      additionalProperties: false
      required: [oil, ring]
      description: |
        The ring's temperatures (dynamics coupled): bulk m c T_b' = share P - h A_h (T_b - T_oil);
        surface T_s = T_b + Duhamel's flash of the flux share P / (n 2 pi R_m b) into a semi-infinite
        body of effusivity e_r. share is given, or e_r / (e_r + e_g) from gear.effusivity (one of
        the two). Effusivity e = sqrt(k rho c), W s^0.5/(m^2 K): brass about 18 800, steel 13 000,
        sintered bronze 9 000, a carbon lining 1 000-3 000.
      properties:
        oil: {type: number, minimum: -273.15, description: 'T_oil, degC', x-unit: 'degC'}
        initial: {type: number, minimum: -273.15, description: 'T_b at the start of the first shift, degC (default oil)', x-unit: 'degC'}
        ring:
          type: object
          additionalProperties: false
          required: [mass, specific_heat, effusivity]
          properties:
            mass: {type: number, exclusiveMinimum: 0, description: 'm, kg', x-unit: 'kg'}
            specific_heat: {type: number, exclusiveMinimum: 0, description: 'c, J/(kg K)', x-unit: 'J/(kg·K)'}
            effusivity: {type: number, exclusiveMinimum: 0, description: 'e_r of the friction surface', x-unit: 'W·s^0.5/(m²·K)'}
        gear:
          type: object
          additionalProperties: false
          required: [effusivity]
          properties:
            effusivity: {type: number, exclusiveMinimum: 0, description: 'e_g of the gear cone', x-unit: 'W·s^0.5/(m²·K)'}
        share: {type: number, minimum: 0, maximum: 1, description: 'gamma: the part of the heat the ring takes', x-unit: '-'}
        cooling:
          type: object
          additionalProperties: false
          required: [coefficient, area]
          properties:
            coefficient: {type: number, minimum: 0, description: 'h, W/(m^2 K)', x-unit: 'W/(m²·K)'}
            area: {type: number, minimum: 0, description: 'A_h, m^2', x-unit: 'm²'}
    Speed:
      type: object
      additionalProperties: false
      required: [omega, ring_ratio, gear_step]
      description: Initial speeds omega, r1*omega, r*omega (eqs. 4-6), with r > 1 and r > r1.
      properties:
        omega: {type: number, exclusiveMinimum: 0, description: 'initial sleeve speed, rad/s', x-unit: 'rad/s'}
        ring_ratio: {type: number, exclusiveMinimum: 0, description: 'r1', x-unit: '-'}
        gear_step: {type: number, exclusiveMinimum: 1, description: 'r (also > ring_ratio)', x-unit: '-'}
    Angles:
      type: object
      additionalProperties: false
      description: Initial angles in rad (each defaults to 0)
      properties:
        sleeve: {type: number, x-unit: 'rad'}
        ring: {type: number, x-unit: 'rad'}
        gear: {type: number, x-unit: 'rad'}
    ConstantTerm:
      type: object
      additionalProperties: false
      required: [type, value]
      properties:
        type: {const: constant}
        value: {type: number, description: 'N*m', x-unit: '{profile}'}
    HarmonicTerm:
      type: object
      additionalProperties: false
      required: [type, amplitude, angular_frequency]
      description: A sin(w t + phi)
      properties:
        type: {const: harmonic}
        amplitude: {type: number, description: 'A, N*m', x-unit: '{profile}'}
        angular_frequency: {type: number, exclusiveMinimum: 0, description: 'w, rad/s', x-unit: 'rad/s'}
        phase: {type: number, default: 0, description: 'phi, rad', x-unit: 'rad'}
    PolynomialTerm:
      type: object
      additionalProperties: false
      required: [type, coefficients]
      description: sum of c_k t^k, degree at most 8
      properties:
        type: {const: polynomial}
        coefficients:
          x-unit: '{profile}/s^k'
          type: array
          minItems: 1
          maxItems: 9
          items: {type: number}
    TableTerm:
      type: object
      additionalProperties: false
      required: [type, t, value]
      description: |
        Piecewise-linear through the points, held at the first value before t0 and at the last
        after the last time; times strictly increasing, t0 >= 0; at most 100000 points.
      properties:
        type: {const: table}
        t:
          x-unit: 's'
          type: array
          minItems: 1
          maxItems: 100000
          items: {type: number}
        value:
          x-unit: '{profile}'
          type: array
          minItems: 1
          maxItems: 100000
          items: {type: number}
    Term:
      oneOf:
        - {type: number, description: 'a constant', x-unit: '{profile}'}
        - {$ref: '#/components/schemas/ConstantTerm'}
        - {$ref: '#/components/schemas/HarmonicTerm'}
        - {$ref: '#/components/schemas/PolynomialTerm'}
        - {$ref: '#/components/schemas/TableTerm'}
    Profile:
      description: A torque in N*m as a function of t in s, the sum of its terms.
      oneOf:
        - {type: number, x-unit: '{profile}'}
        - type: array
          maxItems: 64
          items: {$ref: '#/components/schemas/Term'}
    Loads:
      type: object
      additionalProperties: false
      required: [vehicle, drag]
      description: control is required unless actuation produces it
      properties:
        vehicle: {$ref: '#/components/schemas/Profile', x-unit: 'N·m'}
        drag: {$ref: '#/components/schemas/Profile', x-unit: 'N·m'}
        control: {$ref: '#/components/schemas/Profile', x-unit: 'N·m'}
    Split:
      type: string
      enum: [constant, uniform, gear_steady]
      default: constant
      description: |
        constant: constant M_s, M_r over [0, t_s] (least RMS and peak); uniform: sleeve and ring
        speeds ramp linearly; gear_steady: the gear speed stays r*omega (M_r = -M_d).
    PlanFields:
      type: object
      properties:
        inertia: {$ref: '#/components/schemas/Inertia'}
        speed: {$ref: '#/components/schemas/Speed'}
        angle0: {$ref: '#/components/schemas/Angles'}
        loads: {$ref: '#/components/schemas/Loads'}
        split: {$ref: '#/components/schemas/Split'}
        samples:
          x-unit: '-'
          type: integer
          minimum: 0
          maximum: 100000
          default: 101
          description: Trajectory instants over [0, t_s], both ends included; 0 for none, else at least 2.
        horizon: {type: number, exclusiveMinimum: 0, maximum: 1000000, default: 60, description: 'latest t_s searched, s; at most 1e6 s, which keeps the search''s derivative bounds finite', x-unit: 's'}
        control_max: {type: number, description: 'M_F^max, N*m: the control must stay at or below it on [0, t_s]', x-unit: 'N·m'}
        gradient: {type: boolean, default: false, description: 'add dt_s/dp'}
        actuation: {$ref: '#/components/schemas/Actuation'}
        dynamics:
          type: string
          enum: [triple_body, coupled]
          default: triple_body
          description: |
            triple_body: the paper's model (given control torque, free internal torques, eq. 17).
            coupled: the cone's friction torque between ring and gear, the ring indexed to the
            sleeve, integrated by CVODE; needs actuation; takes friction laws, thermal and repeat.
        repeat:
          type: object
          additionalProperties: false
          required: [count, interval]
          description: 'dynamics coupled with thermal: shifts in a row, the bulk temperature carried over'
          properties:
            count: {type: integer, minimum: 1, maximum: 1000, x-unit: '-'}
            interval: {type: number, minimum: 0, description: 's from one shift''s t_s to the next shift''s start (cooling)', x-unit: 's'}
    PlanRequest:
      allOf:
        - {$ref: '#/components/schemas/PlanFields'}
      required: [inertia, speed, loads]
      unevaluatedProperties: false
    ParetoRequest:
      type: object
      additionalProperties: false
      required: [inertia, speed, loads, control_max]
      properties:
        inertia: {$ref: '#/components/schemas/Inertia'}
        speed: {$ref: '#/components/schemas/Speed'}
        angle0: {$ref: '#/components/schemas/Angles'}
        loads:
          type: object
          additionalProperties: false
          required: [vehicle, drag]
          description: Constant vehicle and drag torques (numbers or constant terms); control is ignored.
          properties:
            vehicle: {$ref: '#/components/schemas/Profile', x-unit: 'N·m'}
            drag: {$ref: '#/components/schemas/Profile', x-unit: 'N·m'}
            control: {$ref: '#/components/schemas/Profile', x-unit: 'N·m'}
        control_max: {type: number, exclusiveMinimum: 0, description: 'M_F^max > M_v0 + M_d0, N*m', x-unit: 'N·m'}
        points: {type: integer, minimum: 1, maximum: 10000, default: 51, x-unit: '-'}
        time_weight: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1, default: 0.5, x-unit: '-'}
        actuation: {$ref: '#/components/schemas/Actuation'}
    SweepAxis:
      description: One axis, by its values or by from, to and count (evenly spaced, both ends included)
      oneOf:
        - type: object
          additionalProperties: false
          required: [parameter, values]
          properties:
            parameter: {$ref: '#/components/schemas/SweepParameter'}
            values:
              x-unit: '{parameter}'
              type: array
              minItems: 1
              maxItems: 10000
              items: {type: number}
        - type: object
          additionalProperties: false
          required: [parameter, from, to, count]
          properties:
            parameter: {$ref: '#/components/schemas/SweepParameter'}
            from: {type: number, x-unit: '{parameter}'}
            to: {type: number, x-unit: '{parameter}'}
            count: {type: integer, minimum: 1, maximum: 10000, x-unit: '-'}
    SweepParameter:
      type: string
      description: A JSON Pointer to a number of this request that t_s depends on, e.g. /loads/vehicle/1/phase
    SweepRequest:
      allOf:
        - {$ref: '#/components/schemas/PlanFields'}
      required: [inertia, speed, loads, sweep]
      properties:
        sweep:
          description: One axis, or two (at most 10000 points in all)
          oneOf:
            - {$ref: '#/components/schemas/SweepAxis'}
            - type: array
              minItems: 1
              maxItems: 2
              items: {$ref: '#/components/schemas/SweepAxis'}
        shift: {$ref: '#/components/schemas/ShiftMember'}
      unevaluatedProperties: false
      description: 'A plan request and the axes; with shift (and actuation) each point is a whole shift.'
    InverseRequest:
      allOf:
        - {$ref: '#/components/schemas/PlanFields'}
      required: [inertia, speed, loads, target]
      properties:
        target:
          type: object
          additionalProperties: false
          required: [t_s]
          properties:
            t_s: {type: number, exclusiveMinimum: 0, description: 'the target synchronization time, s, at most the horizon', x-unit: 's'}
      unevaluatedProperties: false
    Inverse:
      type: object
      additionalProperties: false
      required: [target, scale, t_s, reached_early, warnings, plan]
      properties:
        target:
          type: object
          additionalProperties: false
          required: [t_s]
          properties:
            t_s: {type: number}
        scale: {type: number, minimum: 0, description: 'k*: the least scale of the control (or shift force) profile; with a cap, the least admissible one'}
        control: {type: number, description: 'k* times the control, when the control was a constant: the required M_F0, N*m'}
        shift_force: {type: number, description: 'k* times the shift force, when it was a constant: the required force, N'}
        t_s: {type: number, description: 't_s at k*, s'}
        reached_early: {type: boolean, description: 't_s < target: the minimum lies inside (0, target), where t_s jumps and the target itself cannot be met exactly by scaling'}
        window:
          type: object
          additionalProperties: false
          required: [min]
          description: With control_max or a pressure limit, scales that all meet the target within the cap on their own [0, t_s]
          properties:
            min: {type: number}
            max: {type: number, description: 'cap / the peak of the control on [0, t_s(min)]; left out when that peak is 0 (no scale is too large)'}
        warnings:
          type: array
          description: 'approximate: a peak search or bisection of the inverse stopped at its work limit'
          items: {$ref: '#/components/schemas/Warning'}
        plan: {$ref: '#/components/schemas/Plan'}
    OptimizeRequest:
      allOf:
        - {$ref: '#/components/schemas/PlanFields'}
      required: [inertia, speed, loads, actuation, optimize]
      properties:
        optimize:
          type: object
          additionalProperties: false
          required: [variables, objective]
          properties:
            variables:
              type: array
              minItems: 1
              maxItems: 8
              items:
                type: object
                additionalProperties: false
                required: [parameter]
                oneOf:
                  - {required: [min, max]}
                  - {required: [linings], not: {anyOf: [{required: [min]}, {required: [max]}, {required: [integer]}]}}
                properties:
                  parameter: {type: string, description: 'a JSON Pointer to a number of this request; for a lining variable, to an actuation with cones (/actuation, /synchronizers/0/actuation)'}
                  min: {type: number, x-unit: '{parameter}'}
                  max: {type: number, x-unit: '{parameter}'}
                  integer: {type: boolean, default: false, description: 'every integer in [min, max] is tried (the cone count)'}
                  linings:
                    type: array
                    minItems: 1
                    maxItems: 8
                    description: 'a choice among named linings (one lining variable a request, with at least one other variable): each optimised in turn with its friction at parameter/cones/friction and its limits over parameter/limits; the best feasible wins'
                    items:
                      type: object
                      additionalProperties: false
                      required: [name, friction]
                      properties:
                        name: {type: string, minLength: 1, maxLength: 64}
                        friction: {$ref: '#/components/schemas/Actuation/properties/cones/properties/friction'}
                        limits: {$ref: '#/components/schemas/Actuation/properties/limits'}
            objective:
              type: object
              additionalProperties: false
              required: [minimize]
              properties:
                minimize:
                  description: 'a figure; or two (a Pareto front of the two by the epsilon-constraint method)'
                  oneOf:
                    - {$ref: '#/components/schemas/FigureName'}
                    - {type: array, minItems: 2, maxItems: 2, items: {$ref: '#/components/schemas/FigureName'}}
                points: {type: integer, minimum: 2, maximum: 64, default: 11, x-unit: '-', description: 'levels of the front (two objectives only)'}
                target:
                  type: object
                  additionalProperties: false
                  required: [t_s]
                  description: 'the design is first scaled by the inverse to reach t_s (required with shift_force, refused with t_s)'
                  properties:
                    t_s: {type: number, exclusiveMinimum: 0, x-unit: 's'}
            constraints:
              type: array
              maxItems: 16
              items:
                type: object
                additionalProperties: false
                required: [figure]
                properties:
                  figure: {$ref: '#/components/schemas/FigureName'}
                  min: {type: number, x-unit: '{figure}'}
                  max: {type: number, x-unit: '{figure}'}
            method: {type: string, enum: [slsqp, mma, cobyla], default: slsqp}
            starts: {type: integer, minimum: 1, maximum: 64, default: 8, x-unit: '-'}
            seed: {type: integer, minimum: 0, maximum: 9007199254740992, default: 1, x-unit: '-'}
        shift: {$ref: '#/components/schemas/ShiftMember'}
      unevaluatedProperties: false
      description: 'A plan request, or with shift a /v1/shift request (its whole shift''s figures), plus optimize.'
    OptimizeGearboxRequest:
      allOf:
        - {$ref: '#/components/schemas/GearboxFields'}
      required: [shafts, gears, meshes, clutch, output, synchronizers, optimize]
      properties:
        optimize: {$ref: '#/components/schemas/OptimizeRequest/properties/optimize'}
      unevaluatedProperties: false
      description: 'A /v1/gearbox request plus optimize: variables point into it (/synchronizers/0/actuation/cones/mean_radius), every figure is the worst row''s, limits.t_s is a constraint; no target.'
    OptimizeAnyRequest:
      oneOf:
        - {$ref: '#/components/schemas/OptimizeRequest'}
        - {$ref: '#/components/schemas/OptimizeGearboxRequest'}
    FigureName:
      type: string
      description: 'a plan''s figures, then a whole shift''s (shift_time on; with the shift member); a gearbox has t_s, friction_work, energy_per_area, power_per_area, pressure and blocking_safety, each its worst row''s'
      enum: [t_s, shift_force, energy_per_area, power_per_area, pressure, surface_temperature, blocking_safety, self_release, chamfer_margin, friction_work, cone_area, torque_per_newton, force_scale, shift_time, sync_force_peak, second_bump_peak, second_bump_share, bump_probability]
    Figures:
      type: [object, 'null']
      description: 'every figure the design has, by name (null: the request''s own design has none: its inverse or plan failed)'
      additionalProperties: {type: number}
    Optimize:
      description: 'the optimum of one objective, or the Pareto front of two'
      oneOf:
        - {$ref: '#/components/schemas/OptimizeOptimum'}
        - {$ref: '#/components/schemas/OptimizeFront'}
    FrontPoint:
      type: object
      additionalProperties: false
      required: [objectives, variables, feasible, violation, active]
      properties:
        objectives: {type: array, minItems: 2, maxItems: 2, items: {type: number}, description: 'the two objectives, in their units, as objective.minimize orders them'}
        variables: {type: array, items: {type: number}, description: 'the design: each variable''s value, as optimize.variables orders them'}
        feasible: {type: boolean, description: 'every constraint met (to 1e-7 of its bound)'}
        violation: {type: number}
        active: {type: array, items: {type: string}, description: 'the given_at pointers of the constraints on their bounds (to 1e-5)'}
        level: {type: number, description: 'the bound on the second objective this point was solved under'}
        level_active: {type: boolean, description: 'the second objective on its level'}
        minimize: {$ref: '#/components/schemas/FigureName'}
        run: {type: integer, description: 'an end: the multi-start run it was polished from'}
    OptimizeFront:
      type: object
      additionalProperties: false
      required: [objective, front, count, removed, ends, before, variables, constraints, feasible, complete, method, seed, starts, combinations, runs, runs_made, evaluations, warnings]
      properties:
        objective:
          type: object
          additionalProperties: false
          required: [minimize, units, points]
          properties:
            minimize: {type: array, minItems: 2, maxItems: 2, items: {$ref: '#/components/schemas/FigureName'}}
            units: {type: array, minItems: 2, maxItems: 2, items: {type: string}}
            target: {type: object, properties: {t_s: {type: number}}}
            points: {type: integer}
        front:
          type: array
          description: 'the non-dominated points, the second objective falling (from the first''s end to the second''s)'
          items: {$ref: '#/components/schemas/FrontPoint'}
        count: {type: integer, description: 'points of the front'}
        removed:
          type: object
          additionalProperties: false
          required: [dominated, infeasible, not_solved]
          description: 'of the candidates (a point per level and the two ends): dominated or repeated, infeasible (when some are feasible), levels without a point'
          properties:
            dominated: {type: integer}
            infeasible: {type: integer}
            not_solved: {type: integer}
        ends:
          type: array
          minItems: 2
          maxItems: 2
          description: 'each objective''s least (multi-start), polished: the other objective least at it'
          items: {$ref: '#/components/schemas/FrontPoint'}
        before:
          type: [object, 'null']
          description: 'the request''s own design (null: it has no figures)'
          properties:
            objectives: {type: array, items: {type: number}}
            variables: {type: array, items: {type: number}}
        variables:
          type: array
          items:
            type: object
            additionalProperties: false
            required: [parameter, min, max, integer]
            properties:
              parameter: {type: string}
              min: {type: number}
              max: {type: number}
              integer: {type: boolean}
        constraints:
          type: array
          items:
            type: object
            additionalProperties: false
            required: [figure, unit, given_at]
            properties:
              figure: {$ref: '#/components/schemas/FigureName'}
              unit: {type: string}
              given_at: {type: string}
              min: {type: number}
              max: {type: number}
        feasible: {type: boolean, description: 'the front''s points meet every constraint (false: no design found does; the least violating are listed)'}
        complete: {type: boolean, description: 'false: the time budget cut the runs short (warning front_incomplete)'}
        method: {type: string, enum: [slsqp, mma, cobyla]}
        seed: {type: integer}
        starts: {type: integer}
        combinations: {type: integer}
        runs: {type: integer, description: '2 x starts x combinations (the ends) + points x combinations (the chains)'}
        runs_made: {type: integer}
        evaluations: {type: integer}
        warnings: {type: array, items: {$ref: '#/components/schemas/Warning'}, description: 'front_incomplete, no_feasible_design, objectives_agree'}
    OptimizeOptimum:
      type: object
      additionalProperties: false
      required: [objective, feasible, violation, optimum, variables, constraints, gradient, stationarity, figures, figures_before, method, seed, starts, combinations, runs, runs_made, complete, evaluations, best, run_results]
      properties:
        objective:
          type: object
          additionalProperties: false
          required: [minimize, unit, value, before]
          properties:
            minimize: {$ref: '#/components/schemas/FigureName'}
            unit: {type: string}
            target: {type: object, properties: {t_s: {type: number}}}
            value: {type: number}
            before: {type: [number, 'null'], description: 'the request''s own design'}
        feasible: {type: boolean, description: 'every constraint met (to 1e-7 of its bound); false: the least violating design found'}
        lining:
          type: object
          additionalProperties: false
          required: [name, index, parameter]
          description: 'with a lining variable: the lining that won (the rest of the answer is its optimisation)'
          properties:
            name: {type: string}
            index: {type: integer}
            parameter: {type: string}
        linings:
          type: array
          description: 'with a lining variable: each lining''s optimisation'
          items:
            type: object
            additionalProperties: false
            required: [name, status, solved, feasible, objective, violation, evaluations]
            properties:
              name: {type: string}
              status: {type: integer, description: '200, or 422: no design of the box solved, or the time budget ended first'}
              solved: {type: boolean}
              feasible: {type: boolean}
              objective: {type: [number, 'null']}
              violation: {type: [number, 'null']}
              evaluations: {type: [number, 'null']}
        violation: {type: number, description: 'the largest violation relative to its bound (0 when feasible)'}
        optimum: {type: object, description: 'the request with the best values written in and without optimize: ready for /v1/plan, /v1/shift or /v1/gearbox, as the request was'}
        variables:
          type: array
          items:
            type: object
            additionalProperties: false
            required: [parameter, value, before, min, max, integer, at_bound, gradient, bound_multiplier]
            properties:
              parameter: {type: string}
              value: {type: number}
              before: {type: number}
              min: {type: number}
              max: {type: number}
              integer: {type: boolean}
              at_bound: {type: ['string', 'null'], enum: [min, max, null]}
              gradient: {type: [number, 'null'], description: 'd objective / d variable (null for an integer)'}
              bound_multiplier: {type: [number, 'null']}
        constraints:
          type: array
          items:
            type: object
            additionalProperties: false
            required: [figure, unit, given_at, value, before, met, active, multiplier, gradient]
            properties:
              figure: {$ref: '#/components/schemas/FigureName'}
              unit: {type: string}
              given_at: {type: string, description: 'its JSON Pointer: /optimize/constraints/i or /actuation/limits/...'}
              min: {type: number}
              max: {type: number}
              value: {type: [number, 'null']}
              before: {type: [number, 'null']}
              met: {type: boolean}
              active: {type: boolean, description: 'on its bound (to 1e-5 of it)'}
              multiplier: {type: [number, 'null'], description: '>= 0, objective units per unit of the figure; 0 when inactive'}
              gradient: {type: array, items: {type: [number, 'null']}}
        gradient: {type: array, items: {type: [number, 'null']}, description: 'of the objective, per variable'}
        stationarity: {type: [number, 'null'], description: '|grad f + sum multiplier grad g| / |grad f| over the active constraints and bounds'}
        figures: {$ref: '#/components/schemas/Figures'}
        figures_before: {$ref: '#/components/schemas/Figures'}
        method: {type: string, enum: [slsqp, mma, cobyla]}
        seed: {type: integer}
        starts: {type: integer}
        combinations: {type: integer, description: 'of the integer variables'}
        runs: {type: integer, description: 'starts x combinations'}
        runs_made: {type: integer, description: 'fewer than runs when the time budget ran out'}
        complete: {type: boolean}
        evaluations: {type: integer, description: 'figure evaluations in all, finite differences included'}
        best:
          type: object
          additionalProperties: false
          required: [run, start, combination]
          properties:
            run: {type: integer}
            start: {type: integer, description: '0: the request''s own values'}
            combination: {type: integer}
        run_results:
          type: array
          items:
            type: object
            additionalProperties: false
            required: [start, combination, made, objective, feasible, evaluations, nlopt_result]
            properties:
              start: {type: integer}
              combination: {type: integer}
              made: {type: boolean}
              objective: {type: [number, 'null']}
              feasible: {type: boolean}
              evaluations: {type: integer}
              nlopt_result: {type: integer, description: 'NLopt''s nlopt_result (1-4 converged, 5 max evaluations, negative: failure or stop)'}
    ToleranceRequest:
      allOf:
        - {$ref: '#/components/schemas/PlanFields'}
      required: [inertia, speed, loads, tolerances]
      properties:
        tolerances:
          type: array
          minItems: 1
          maxItems: 16
          items:
            type: object
            additionalProperties: false
            required: [parameter, minus, plus]
            properties:
              parameter: {type: string, description: 'a JSON Pointer to a number of this request'}
              minus: {type: number, minimum: 0, x-unit: '{parameter}'}
              plus: {type: number, minimum: 0, x-unit: '{parameter}'}
              distribution:
                type: string
                enum: [uniform, normal]
                default: uniform
                description: 'uniform on [nominal - minus, nominal + plus]; normal: centred on that interval, 3 sd = half its width, truncated to it'
        method: {type: string, enum: [latin_hypercube, corners], default: latin_hypercube}
        count: {type: integer, minimum: 1, maximum: 10000, default: 1000, description: 'samples (latin_hypercube); at most the server''s max-tolerance-samples', x-unit: '-'}
        seed: {type: integer, minimum: 0, maximum: 9007199254740992, default: 1, x-unit: '-'}
        shift: {$ref: '#/components/schemas/ShiftMember'}
      unevaluatedProperties: false
    Summary:
      type: [object, 'null']
      additionalProperties: false
      required: [samples, min, max, mean, sd, percentiles, histogram]
      description: Over the samples that have the figure; null when none has
      properties:
        samples: {type: integer, minimum: 1}
        min: {type: number}
        max: {type: number}
        mean: {type: number}
        sd: {type: number, description: 'sample standard deviation (n - 1)'}
        percentiles:
          type: object
          additionalProperties: false
          required: [p1, p5, p50, p95, p99]
          description: linear interpolation between order statistics (NumPy's default)
          properties:
            p1: {type: number}
            p5: {type: number}
            p50: {type: number}
            p95: {type: number}
            p99: {type: number}
        histogram:
          type: object
          additionalProperties: false
          required: [edges, counts]
          description: 20 equal bins from min to max
          properties:
            edges: {type: array, items: {type: number}, minItems: 21, maxItems: 21}
            counts: {type: array, items: {type: integer, minimum: 0}, minItems: 20, maxItems: 20}
    Tolerance:
      type: object
      additionalProperties: false
      required: [nominal, method, count, seed, t_s, linear, failures, samples]
      properties:
        nominal:
          type: object
          additionalProperties: false
          required: [t_s]
          properties:
            t_s: {type: [number, 'null'], description: 'a study of shifts: phase 3''s, null when the nominal shift has none'}
            shift_time: {type: number}
        method: {type: string, enum: [latin_hypercube, corners]}
        count: {type: integer}
        seed: {type: integer}
        t_s: {$ref: '#/components/schemas/Summary'}
        energy_per_area: {$ref: '#/components/schemas/Summary'}
        safety_min: {$ref: '#/components/schemas/Summary'}
        surface_temperature_peak: {$ref: '#/components/schemas/Summary'}
        shift_time: {$ref: '#/components/schemas/Summary'}
        sync_force_peak: {$ref: '#/components/schemas/Summary'}
        second_bump_peak: {$ref: '#/components/schemas/Summary'}
        bump_probability: {type: [number, 'null'], minimum: 0, maximum: 1, description: 'a study of shifts: the share of samples reaching the dogs that touched a chamfer'}
        linear:
          type: [object, 'null']
          additionalProperties: false
          required: [t_s, worst_case, sd, complete, parameters]
          description: First order from the exact gradient at the nominal point
          properties:
            t_s: {type: number}
            worst_case:
              type: object
              additionalProperties: false
              required: [min, max]
              description: 't_s + sum of min/max of (-dt/dp minus, dt/dp plus)'
              properties:
                min: {type: number}
                max: {type: number}
            sd: {type: number, description: 'sqrt(sum (dt_s/dp)^2 sd_p^2)'}
            complete: {type: boolean, description: 'false when a parameter has no closed-form derivative (a table time)'}
            parameters:
              type: array
              items:
                type: object
                additionalProperties: false
                required: [parameter, derivative, sd, share]
                properties:
                  parameter: {type: string}
                  derivative: {type: [number, 'null']}
                  sd: {type: number, description: 'of the parameter''s distribution'}
                  share: {type: [number, 'null'], description: 'its share of the linear variance: what to tighten first'}
        failures:
          type: object
          additionalProperties: false
          required: [samples, no_root, control_above_max, work_limit, invalid, out_of_range,
                     blocker_indexes_early, energy_per_area, power_per_area, pressure, time_budget]
          description: Samples that fail, by reason (a sample may fail several design checks and still have a t_s)
          properties:
            samples: {type: integer, minimum: 0}
            no_root: {type: integer, minimum: 0}
            control_above_max: {type: integer, minimum: 0}
            work_limit: {type: integer, minimum: 0}
            invalid: {type: integer, minimum: 0}
            out_of_range: {type: integer, minimum: 0}
            blocker_indexes_early: {type: integer, minimum: 0}
            energy_per_area: {type: integer, minimum: 0}
            power_per_area: {type: integer, minimum: 0}
            pressure: {type: integer, minimum: 0}
            time_budget: {type: integer, minimum: 0}
            surface_temperature: {type: integer, minimum: 0, description: 'dynamics coupled'}
            cone_slips_after_sync: {type: integer, minimum: 0, description: 'dynamics coupled'}
            clash: {type: integer, minimum: 0}
            not_engaged: {type: integer, minimum: 0}
            tooth_on_tooth_stall: {type: integer, minimum: 0}
            second_bump_high: {type: integer, minimum: 0}
        samples:
          type: object
          additionalProperties: false
          required: [t_s]
          properties:
            t_s: {type: array, items: {type: [number, 'null']}, description: 'each sample''s t_s in order, null without one'}
            shift_time: {type: array, items: {type: [number, 'null']}}
            second_bump_peak: {type: array, items: {type: [number, 'null']}}
    ShiftRequest:
      allOf:
        - {$ref: '#/components/schemas/PlanFields'}
      required: [inertia, speed, loads, actuation, shift]
      properties:
        shift: {$ref: '#/components/schemas/ShiftMember'}
      unevaluatedProperties: false
      description: 'A plan request with actuation (cones and blocker; not loads.control) and the sleeve''s travel. split defaults to uniform here (the indexed ring turns with the sleeve).'
    ShiftMember:
      type: object
      additionalProperties: false
      required: [mass, cone_gap, blocker_gap, blocker_depth, dog, travel]
      properties:
        mass: {type: number, exclusiveMinimum: 0, description: 'kg: sleeve, fork and linkage reflected to the sleeve', x-unit: 'kg'}
        damping: {type: number, minimum: 0, default: 0, description: 'N*s/m', x-unit: 'N·s/m'}
        actuator:
          oneOf:
            - type: object
              additionalProperties: false
              required: [type]
              properties:
                type: {const: force, description: 'actuation.shift_force at the lever, over the time since neutral'}
            - type: object
              additionalProperties: false
              required: [type, target, stiffness]
              properties:
                type: {const: position, description: 'F = stiffness (target(t) - x) - damping dx/dt at the sleeve; actuation.shift_force left out'}
                target: {$ref: '#/components/schemas/Profile', x-unit: 'm'}
                stiffness: {type: number, exclusiveMinimum: 0, description: 'N/m', x-unit: 'N/m'}
                damping: {type: number, minimum: 0, default: 0, description: 'N*s/m', x-unit: 'N·s/m'}
        detent: {$ref: '#/components/schemas/Detent'}
        cone_gap: {type: number, exclusiveMinimum: 0, description: 'm from neutral to the ring on the cone', x-unit: 'm'}
        presync:
          type: object
          additionalProperties: false
          required: [index_angle]
          properties:
            index_angle: {type: number, minimum: 0, description: 'rad: the ring''s play either side; it blocks at +index_angle', x-unit: 'rad'}
            ring_angle: {type: number, default: 0, description: 'rad, within the play: the ring''s angle to the sleeve at neutral', x-unit: 'rad'}
            oil_film:
              oneOf:
                - type: object
                  additionalProperties: false
                  required: [delay]
                  properties:
                    delay: {type: number, minimum: 0, description: 's after cone contact', x-unit: 's'}
                - type: object
                  additionalProperties: false
                  required: [viscosity, thickness, final_thickness]
                  description: 'a squeeze film: the cone grips when the presynchronization force''s impulse reaches sin(alpha) eta 2 pi R_m lands B^3 (1/h1^2 - 1/h0^2) / 2'
                  properties:
                    viscosity: {type: number, exclusiveMinimum: 0, description: 'Pa*s', x-unit: 'Pa·s'}
                    thickness: {type: number, exclusiveMinimum: 0, description: 'm, h0', x-unit: 'm'}
                    final_thickness: {type: number, exclusiveMinimum: 0, description: 'm, h1 < h0', x-unit: 'm'}
                    land_width: {type: number, exclusiveMinimum: 0, description: 'm, B; default the cones'' width', x-unit: 'm'}
                    lands: {type: integer, minimum: 1, maximum: 1000, default: 1, x-unit: '-'}
        blocker_gap: {type: number, exclusiveMinimum: 0, description: 'm from cone contact to the blocker chamfer', x-unit: 'm'}
        blocker_depth: {type: number, exclusiveMinimum: 0, description: 'm of advance over the ring''s chamfer', x-unit: 'm'}
        dog:
          type: object
          additionalProperties: false
          required: [gap, chamfer_angle, radius, friction, depth, position]
          properties:
            gap: {type: number, minimum: 0, description: 'm of free fly', x-unit: 'm'}
            chamfer_angle: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1.5707963267948966, description: 'rad from the axis; 1 - friction tan(angle) > 0', x-unit: 'rad'}
            radius: {type: number, exclusiveMinimum: 0, description: 'm', x-unit: 'm'}
            friction: {type: number, minimum: 0, x-unit: '-'}
            depth: {type: number, exclusiveMinimum: 0, description: 'm: each tooth''s chamfer; 4 depth tan(angle) < radius pitch', x-unit: 'm'}
            teeth: {type: integer, minimum: 1, maximum: 10000, description: 'pitch = 2 pi / teeth (give teeth or pitch)', x-unit: '-'}
            pitch: {type: number, exclusiveMinimum: 0, maximum: 6.283185307179586, description: 'rad', x-unit: 'rad'}
            position:
              x-unit: 'rad'
              oneOf:
                - {type: number, description: 'rad: the sleeve tooth ahead of a dog tooth''s tip as the tips meet (modulo the pitch)'}
                - type: object
                  additionalProperties: false
                  required: [distribution]
                  properties:
                    distribution: {const: uniform}
                    samples: {type: integer, minimum: 1, default: 64, description: 'positions (k + 1/2) pitch / samples; at most max-tolerance-samples', x-unit: '-'}
        travel: {type: number, exclusiveMinimum: 0, description: 'm: the end of travel, beyond the dog chamfers'' end', x-unit: 'm'}
        samples: {type: integer, minimum: 0, default: 21, description: 'trajectory rows per phase; 0 or at least 2', x-unit: '-'}
        bump_share: {type: number, exclusiveMinimum: 0, default: 0.3333333333333333, x-unit: '-'}
    Detent:
      oneOf:
        - type: object
          additionalProperties: false
          required: [type, preload, flank_angle, friction, depth]
          description: '(preload + stiffness u tan(flank_angle)) tan(flank_angle + atan(friction)) on the flank, friction (preload + stiffness depth) on the land'
          properties:
            type: {const: geometry}
            preload: {type: number, minimum: 0, description: 'N', x-unit: 'N'}
            flank_angle: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1.5707963267948966, description: 'rad from the axis; plus atan(friction) below pi/2', x-unit: 'rad'}
            friction: {type: number, minimum: 0, x-unit: '-'}
            depth: {type: number, exclusiveMinimum: 0, description: 'm', x-unit: 'm'}
            stiffness: {type: number, minimum: 0, default: 0, description: 'N/m', x-unit: 'N/m'}
            offset: {type: number, default: 0, description: 'm: where the flank starts', x-unit: 'm'}
        - type: object
          additionalProperties: false
          required: [type, peak_force, notch_width]
          description: 'peak_force sin(2 pi (x - offset) / notch_width) within the notch, as Simscape''s detent by peak force and notch width'
          properties:
            type: {const: peak}
            peak_force: {type: number, exclusiveMinimum: 0, description: 'N', x-unit: 'N'}
            notch_width: {type: number, exclusiveMinimum: 0, description: 'm', x-unit: 'm'}
            offset: {type: number, default: 0, description: 'm: the notch''s centre', x-unit: 'm'}
        - type: object
          additionalProperties: false
          required: [type, x, force]
          properties:
            type: {const: table}
            x: {type: array, items: {type: number}, minItems: 1, description: 'm, strictly increasing', x-unit: 'm'}
            force: {type: array, items: {type: number, minimum: 0}, minItems: 1, description: 'N, linear between, held outside', x-unit: 'N'}
    ShiftPhase:
      type: object
      additionalProperties: false
      required: [phase, name, start, end, x_start, x_end, speed_start, speed_end, peak_force, peak_time, peak_x]
      properties:
        phase: {type: integer, minimum: 1, maximum: 7}
        name: {type: string, enum: [free_travel, presynchronization, blocking, unblocking, free_fly, second_bump, engagement]}
        start: {type: number, description: 's from neutral'}
        end: {type: number}
        x_start: {type: number, description: 'm'}
        x_end: {type: number}
        speed_start: {type: number, description: 'm/s after the impact that may open the phase'}
        speed_end: {type: number}
        peak_force: {type: number, description: 'N: the largest contact force in the phase'}
        peak_time: {type: number}
        peak_x: {type: number}
    Shift:
      type: object
      additionalProperties: false
      required: [outcome, shift_time, sync_force_peak, second_bump, phases, presynchronization, blocking, synchronization, impacts, final_speed, work, warnings]
      properties:
        outcome: {type: string, enum: [engaged, clash, not_engaged]}
        shift_time: {type: number, description: 's: the end of travel, or where the shift stopped'}
        sync_force_peak:
          type: object
          additionalProperties: false
          required: [force, time]
          properties:
            force: {type: [number, 'null'], description: 'N: the largest axial force on the blocker in phase 3'}
            time: {type: [number, 'null']}
        second_bump:
          type: [object, 'null']
          additionalProperties: false
          required: [peak, time, contact, impulse, position, speed_difference, share]
          properties:
            peak: {type: number, description: 'N: the largest contact force in phase 6'}
            time: {type: number}
            contact: {type: boolean, description: 'a dog chamfer was touched'}
            impulse: {type: number, description: 'N*s: the largest impact on a dog chamfer'}
            position: {type: number, description: 'rad in [0, pitch): the dog position used'}
            speed_difference: {type: number, description: 'rad/s: sleeve less gear as the tips meet'}
            share: {type: [number, 'null'], description: 'peak / sync force peak'}
        phases: {type: array, items: {$ref: '#/components/schemas/ShiftPhase'}, minItems: 1, maxItems: 7}
        presynchronization:
          type: object
          additionalProperties: false
          required: [index_time, grip_time]
          properties:
            index_time: {type: [number, 'null'], description: 's: the ring at its index stop'}
            grip_time: {type: [number, 'null'], description: 's: the cone grips (the film squeezed)'}
            film_impulse: {type: number, description: 'N*s the squeeze film needs'}
        blocking:
          type: object
          additionalProperties: false
          required: [safety, clash]
          properties:
            safety: {type: [number, 'null'], description: '(n mu R_m / sin alpha) / (R_b (1 - mu_b tan beta) / (mu_b + tan beta)); null when self-locking'}
            clash:
              type: [object, 'null']
              additionalProperties: false
              required: [cause, time, x]
              properties:
                cause: {type: string, enum: [not_indexed, blocking_safety]}
                time: {type: number}
                x: {type: number}
        synchronization:
          type: [object, 'null']
          additionalProperties: false
          required: [start, speed, plan]
          properties:
            start: {type: number, description: 's: phase 3''s start'}
            speed: {$ref: '#/components/schemas/Speed'}
            plan: {$ref: '#/components/schemas/Plan'}
        impacts:
          type: array
          maxItems: 16
          items:
            type: object
            additionalProperties: false
            required: [kind, phase, time, x, impulse]
            properties:
              kind: {type: string, enum: [ring_stop, blocker, chamfer, dog, engagement]}
              phase: {type: integer, minimum: 1, maximum: 7}
              time: {type: number}
              x: {type: number}
              impulse: {type: number, description: 'N*s (axial), N*m*s for ring_stop and engagement'}
        final_speed: {type: number, description: 'rad/s'}
        trajectory:
          type: object
          additionalProperties: false
          required: [t, phase, x, v, force, speed, ring_angle]
          properties:
            t: {type: array, items: {type: number}}
            phase: {type: array, items: {type: integer, minimum: 1, maximum: 7}}
            x: {type: array, items: {type: number}}
            v: {type: array, items: {type: number}}
            force:
              type: object
              additionalProperties: false
              required: [sleeve, lever, contact]
              properties:
                sleeve: {type: array, items: {type: number}, description: 'N: the actuator''s'}
                lever: {type: array, items: {type: number}, description: 'N: at the lever, over ratio * efficiency'}
                contact: {type: array, items: {type: number}, description: 'N: the mechanism''s'}
            speed: {$ref: '#/components/schemas/BodySeries'}
            ring_angle: {type: array, items: {type: number}, description: 'rad, to the sleeve'}
        second_bump_distribution:
          type: object
          additionalProperties: false
          required: [samples, solved, bump_probability, stall_probability, counts, worst_position, peak, impulse, positions]
          properties:
            samples: {type: integer, minimum: 1}
            solved: {type: integer, minimum: 0}
            bump_probability: {type: [number, 'null'], minimum: 0, maximum: 1}
            stall_probability: {type: [number, 'null'], minimum: 0, maximum: 1}
            counts:
              type: object
              additionalProperties: false
              required: [no_contact, contact, stall, not_reached, failed, time_budget]
              properties:
                no_contact: {type: integer, minimum: 0}
                contact: {type: integer, minimum: 0}
                stall: {type: integer, minimum: 0, description: 'of the contacts'}
                not_reached: {type: integer, minimum: 0}
                failed: {type: integer, minimum: 0}
                time_budget: {type: integer, minimum: 0}
            worst_position: {type: number, description: 'rad: the position whose shift the answer shows'}
            peak: {$ref: '#/components/schemas/Summary'}
            impulse: {$ref: '#/components/schemas/Summary'}
            positions:
              type: object
              additionalProperties: false
              required: [position, peak, state]
              properties:
                position: {type: array, items: {type: number}}
                peak: {type: array, items: {type: [number, 'null']}}
                state: {type: array, items: {type: string, enum: [no_contact, contact, stall, not_reached, failed, time_budget]}}
        work:
          type: object
          additionalProperties: false
          required: [steps, events]
          properties:
            steps: {type: integer, minimum: 0}
            events: {type: integer, minimum: 0}
        warnings: {type: array, items: {$ref: '#/components/schemas/Warning'}}
    BodySeries:
      type: object
      additionalProperties: false
      required: [sleeve, ring, gear]
      properties:
        sleeve: {type: array, items: {type: number}}
        ring: {type: array, items: {type: number}}
        gear: {type: array, items: {type: number}}
    BatchRequest:
      type: object
      additionalProperties: false
      required: [plans]
      properties:
        plans:
          type: array
          maxItems: 1000
          description: At most 1000 plans, asking for at most 1000000 trajectory samples together.
          items: {$ref: '#/components/schemas/PlanRequest'}
    Stats:
      type: object
      additionalProperties: false
      required: [mean, min, max, rms]
      properties:
        mean: {type: number}
        min: {type: number}
        max: {type: number}
        rms: {type: number}
    Interfaces:
      type: object
      additionalProperties: false
      required: [sleeve_ring, ring_gear]
      properties:
        sleeve_ring: {type: number}
        ring_gear: {type: number}
    Bodies:
      type: object
      additionalProperties: false
      required: [sleeve, ring, gear]
      properties:
        sleeve: {type: array, items: {type: number}}
        ring: {type: array, items: {type: number}}
        gear: {type: array, items: {type: number}}
    Warning:
      type: object
      additionalProperties: false
      required: [code, message]
      properties:
        code:
          type: string
          enum: [tangent_root, gradient_out_of_range, no_static_root, approximate, check_incomplete,
                 over_limit, blocker_indexes_early, chamfer_self_locking, slip_reverses,
                 touch_lock_up, cone_slips_after_sync, friction_table_clamped,
                 temperature_factor_clamped, cone_open, flash_span_grown, gradient_too_large,
                 gradient_undefined, gradient_work_limit, gradient_deadline,
                 gradient_not_computed,
                 clash, second_bump_high, tooth_on_tooth_stall, not_engaged, presynchronized,
                 impacts_omitted, front_incomplete, no_feasible_design, objectives_agree]
        message: {type: string}
    Plan:
      description: The paper's model's plan, or (with dynamics coupled) the coupled model's
      oneOf:
        - {$ref: '#/components/schemas/PaperPlan'}
        - {$ref: '#/components/schemas/CoupledPlan'}
    PaperPlan:
      type: object
      additionalProperties: false
      required: [t_s, t_s_static, impulse, speed_final, split, torques, comfort, friction_work,
                 peak_friction_power, check, warnings]
      properties:
        t_s: {type: number, exclusiveMinimum: 0, description: 'smallest root of eq. (17) in (0, horizon], s; never 0, never a later root'}
        t_s_static: {type: [number, 'null'], description: 't_s without harmonic terms (eq. 27); null when that has no root'}
        impulse: {type: number, description: 'omega [J_v (r-1) + J_r (r-r1)], N*m*s'}
        speed_final: {type: number, description: 'r omega, rad/s'}
        split: {$ref: '#/components/schemas/Split'}
        torques:
          type: object
          additionalProperties: false
          required: [sleeve_ring, ring_gear]
          properties:
            sleeve_ring: {$ref: '#/components/schemas/Stats'}
            ring_gear: {$ref: '#/components/schemas/Stats'}
        comfort:
          type: object
          additionalProperties: false
          required: [mean, max]
          description: Q_c = M_F - M_v - M_d (eqs. 33-34); mean = impulse / t_s, max of |Q_c|
          properties:
            mean: {type: number}
            max: {type: number}
        friction_work:
          allOf: [{$ref: '#/components/schemas/Interfaces'}]
          description: |
            J: the work of each internal torque on its interface's slip over [0, t_s],
            integral of M_s (w_r - w_s) and of M_r (w_g - w_r); positive dissipates. In the paper's
            model the gear ends at the speed it started with, so with drag > 0 the ring must on
            average drive the gear and these are negative by construction: reported with their
            sign as the model gives them, not as the cone's heat.
        peak_friction_power: {$ref: '#/components/schemas/Interfaces'}
        trajectory:
          type: object
          additionalProperties: false
          required: [t, angle, speed, torque]
          description: Columnar, one value per instant (absent when samples is 0)
          properties:
            t: {type: array, items: {type: number}}
            angle: {$ref: '#/components/schemas/Bodies'}
            speed: {$ref: '#/components/schemas/Bodies'}
            torque:
              type: object
              additionalProperties: false
              required: [sleeve_ring, ring_gear]
              properties:
                sleeve_ring: {type: array, items: {type: number}}
                ring_gear: {type: array, items: {type: number}}
        gradient:
          type: [object, 'null']
          description: |
            dt_s/dp keyed by JSON Pointer (table times left out); null at a touching root. With
            inertia components, one key per component's inertia and given ratio; with actuation,
            the shift force's terms and /actuation/cones/friction, half_angle, mean_radius and the
            linkage members given.
          additionalProperties: {type: number}
        check:
          type: object
          additionalProperties: false
          required: [speed_residual]
          properties:
            speed_residual: {type: [number, 'null'], description: 'max |omega_i(t_s) - r omega| / (r omega) by quadrature of the loads; null (warning check_incomplete) when the check could not meet its tolerance within its panels'}
        actuation: {$ref: '#/components/schemas/Design'}
        reflected_inertia:
          type: object
          additionalProperties: false
          required: [sleeve, ring, gear]
          description: The inertias used, kg*m^2 (present when any was given as components)
          properties:
            sleeve: {type: number}
            ring: {type: number}
            gear: {type: number}
        warnings:
          type: array
          items: {$ref: '#/components/schemas/Warning'}
    CoupledPlan:
      type: object
      additionalProperties: false
      required: [dynamics, t_s, lock_up, speed_final, torques, cone, check, actuation, warnings]
      description: |
        The coupled model's plan ("dynamics": "coupled"): the cone's friction torque M_c between
        ring and gear, the ring indexed to the sleeve (J_1 = J_v + J_r), integrated by CVODE.
      properties:
        dynamics: {const: coupled}
        t_s: {type: number, exclusiveMinimum: 0, description: 'the first zero of the slip w_3 - w_1 in (0, horizon], s (a crossing, or a touch)'}
        lock_up: {type: string, enum: [crossing, touch], description: 'touch: the slip reached a minimum within the integrator''s tolerance of zero without crossing it'}
        speed_final: {type: number, description: 'w_1(t_s) = w_3(t_s), rad/s: what the dynamics give'}
        torques:
          type: object
          additionalProperties: false
          required: [sleeve_ring, ring_gear]
          properties:
            sleeve_ring:
              type: object
              additionalProperties: false
              required: [mean]
              description: 'M_s = M_c - J_r w_1'', N*m'
              properties:
                mean: {type: number}
            ring_gear:
              type: object
              additionalProperties: false
              required: [mean, max]
              description: 'M_r = M_c, the cone''s torque, N*m'
              properties:
                mean: {type: number}
                max: {type: number}
        cone:
          type: object
          additionalProperties: false
          required: [friction, sliding_speed_max, hold]
          properties:
            friction:
              type: object
              additionalProperties: false
              required: [start, at_sync, min, max]
              description: mu along the way
              properties:
                start: {type: number}
                at_sync: {type: number}
                min: {type: number}
                max: {type: number}
            sliding_speed_max: {type: number, description: 'max of R_m |w_3 - w_1|, m/s'}
            hold:
              type: object
              additionalProperties: false
              required: [torque, capacity, holds]
              description: 'after t_s: the torque (J_3 M_v - J_1 M_d)/(J_1 + J_3) that keeps one speed, against n mu_static F_a R_m / sin(alpha)'
              properties:
                torque: {type: number}
                capacity: {type: number}
                holds: {type: boolean}
        trajectory:
          type: object
          additionalProperties: false
          required: [t, angle, speed, torque, slip, friction, power]
          description: Columnar over [0, t_s] of the first shift (absent when samples is 0)
          properties:
            t: {type: array, items: {type: number}}
            angle: {$ref: '#/components/schemas/Bodies'}
            speed: {$ref: '#/components/schemas/Bodies'}
            torque:
              type: object
              additionalProperties: false
              required: [sleeve_ring, ring_gear]
              properties:
                sleeve_ring: {type: array, items: {type: number}}
                ring_gear: {type: array, items: {type: number}}
            slip: {type: array, items: {type: number}, description: 'w_3 - w_1, rad/s'}
            friction: {type: array, items: {type: number}, description: 'mu'}
            power: {type: array, items: {type: number}, description: 'P = M_c (w_3 - w_1), W'}
            temperature:
              type: object
              additionalProperties: false
              required: [bulk, surface]
              description: 'with thermal, degC'
              properties:
                bulk: {type: array, items: {type: number}}
                surface: {type: array, items: {type: number}}
        repeat:
          type: object
          additionalProperties: false
          required: [count, interval, shifts, surface_peak, surface_peak_shift]
          properties:
            count: {type: integer}
            interval: {type: number}
            shifts:
              type: array
              items:
                type: object
                additionalProperties: false
                required: [t_s, friction_work, bulk_start, bulk_end, surface_peak, surface_peak_time, holds]
                properties:
                  t_s: {type: number}
                  friction_work: {type: number}
                  bulk_start: {type: number}
                  bulk_end: {type: number}
                  surface_peak: {type: number}
                  surface_peak_time: {type: number}
                  holds: {type: boolean}
            surface_peak: {type: number, description: 'the hottest shift''s peak, degC'}
            surface_peak_shift: {type: integer, description: 'which shift (0-based)'}
        gradient:
          type: [object, 'null']
          description: |
            dt_s/dp of the first shift by forward sensitivities (CVODES), keyed by JSON Pointer;
            null at a touch. Table values and times are left out.
          additionalProperties: {type: number}
        check:
          type: object
          additionalProperties: false
          required: [momentum_residual, energy_residual]
          properties:
            momentum_residual: {type: number, description: '|w(t_s) - (J_1 w + J_3 r w - V_1 - D_1)/(J_1 + J_3)| / (r w): the loads'' closed-form impulse'}
            energy_residual: {type: number, description: 'the kinetic energy lost against the loads'' work and the heat, relative'}
            flash_kernel:
              type: object
              additionalProperties: false
              required: [terms, span, error]
              properties:
                terms: {type: integer}
                span: {type: number, description: 's'}
                error: {type: number, description: 'the step response''s relative error bound'}
        actuation: {$ref: '#/components/schemas/Design'}
        reflected_inertia:
          type: object
          additionalProperties: false
          required: [sleeve, ring, gear]
          properties:
            sleeve: {type: number}
            ring: {type: number}
            gear: {type: number}
        warnings:
          type: array
          items: {$ref: '#/components/schemas/Warning'}
    Design:
      type: object
      additionalProperties: false
      required: [control, thermal]
      description: Present when the request had actuation.
      properties:
        control:
          type: object
          additionalProperties: false
          required: [torque_per_newton, mean, max]
          properties:
            torque_per_newton: {type: number, description: 'n mu R_m / sin(alpha), N*m per N of axial force'}
            mean: {type: number, description: 'mean of M_F over [0, t_s], N*m'}
            max: {type: number, description: 'max of M_F over [0, t_s], N*m'}
        thermal:
          type: object
          additionalProperties: false
          required: [friction_work]
          properties:
            friction_work: {type: number, minimum: 0, description: 'W_c = integral of M_F |w_g - w_s| over [0, t_s], J: the heat the cones take (coupled: of M_c (w_3 - w_1))'}
            share: {type: number, description: 'coupled: gamma, the ring''s part of the heat'}
            ring_heat: {type: number, description: 'coupled: gamma W_c, J'}
            bulk_temperature:
              type: object
              additionalProperties: false
              required: [start, end]
              description: 'coupled with thermal: T_b at the start and at t_s, degC'
              properties:
                start: {type: number}
                end: {type: number}
            surface_temperature:
              type: object
              additionalProperties: false
              required: [peak, peak_time]
              description: 'coupled with thermal: the peak of T_s over [0, t_s], degC, and when'
              properties:
                peak: {type: number}
                peak_time: {type: number}
            area: {type: number, description: 'n 2 pi R_m b, m^2 (with a width)'}
            energy_per_area: {type: number, description: 'W_c / area, J/m^2'}
            power_per_area_mean: {type: number, description: 'W_c / (area t_s), W/m^2'}
            power_per_area_peak: {type: number, description: 'max of M_F (w_g - w_s) / area, W/m^2'}
            peak_time: {type: number, description: 'where that peak is, s'}
            pressure:
              type: object
              additionalProperties: false
              required: [mean, max]
              description: 'F / (sin(alpha) 2 pi R_m b), Pa'
              properties:
                mean: {type: number}
                max: {type: number}
            within_limits:
              type: object
              additionalProperties: false
              description: One boolean per limit given
              properties:
                energy_per_area: {type: boolean}
                power_per_area: {type: boolean}
                pressure: {type: boolean}
                surface_temperature: {type: boolean}
        blocking:
          type: object
          additionalProperties: false
          required: [index_torque, safety_min, blocks]
          description: With a blocker
          properties:
            index_torque:
              type: object
              additionalProperties: false
              required: [mean, max]
              description: 'T_i = F R_b (1 - mu_b tan beta) / (mu_b + tan beta) over [0, t_s], N*m'
              properties:
                mean: {type: number}
                max: {type: number}
            safety_min:
              type: [number, 'null']
              description: 'min of S = M_F / T_i over [0, t_s] (the same wherever F != 0); null when the chamfer is self-locking'
            blocks: {type: boolean, description: 'S >= 1 throughout: the ring holds until synchronization'}
    Pareto:
      type: object
      additionalProperties: false
      required: [admissible, t_s_min, paper_optimum, optimum, front]
      properties:
        admissible:
          type: object
          additionalProperties: false
          required: [min_exclusive, max]
          properties:
            min_exclusive: {type: number}
            max: {type: number}
        t_s_min: {type: number, description: 'eq. (24)'}
        paper_optimum:
          type: object
          additionalProperties: false
          required: [control, t_s, comfort, admissible]
          properties:
            control: {type: number}
            t_s: {type: number}
            comfort: {type: number}
            shift_force: {type: number, description: 'with actuation: the shift force that produces control, N'}
            admissible: {type: boolean}
        optimum:
          type: object
          additionalProperties: false
          required: [control, t_s, comfort, on_bound, time_weight]
          properties:
            control: {type: number}
            t_s: {type: number}
            comfort: {type: number}
            shift_force: {type: number, description: 'with actuation: the shift force that produces control, N'}
            on_bound: {type: boolean}
            time_weight: {type: number}
        front:
          type: object
          additionalProperties: false
          required: [control, t_s, comfort]
          properties:
            control: {type: array, items: {type: number}}
            t_s: {type: array, items: {type: number}}
            comfort: {type: array, items: {type: number}}
    Sweep:
      type: object
      additionalProperties: false
      required: [axes, t_s, reasons, counts, no_root, point_problems]
      properties:
        axes:
          type: array
          items:
            type: object
            additionalProperties: false
            required: [parameter, values]
            properties:
              parameter: {type: string}
              values: {type: array, items: {type: number}}
        t_s:
          type: array
          description: One t_s per value, s (null where `reasons` says why not); with two axes, one row per value of the first
          items:
            oneOf:
              - {type: [number, 'null']}
              - type: array
                items: {type: [number, 'null']}
        reasons:
          type: array
          description: The same shape as t_s; null where the point has a t_s, else why it has none
          items:
            oneOf:
              - {$ref: '#/components/schemas/PointReason'}
              - type: array
                items: {$ref: '#/components/schemas/PointReason'}
        counts:
          type: object
          additionalProperties: false
          required: [ok, no_root, control_above_max, work_limit, invalid, out_of_range, time_budget]
          properties:
            ok: {type: integer, minimum: 0, description: 'points with a t_s'}
            no_root: {type: integer, minimum: 0, description: 'eq. (17) has no root in the horizon'}
            control_above_max: {type: integer, minimum: 0, description: 'the control exceeds control_max before t_s'}
            work_limit: {type: integer, minimum: 0, description: 'the t_s search reached its step limit'}
            invalid: {type: integer, minimum: 0, description: 'the swept value makes the request invalid'}
            out_of_range: {type: integer, minimum: 0, description: 't_s under- or overflows double precision'}
            time_budget: {type: integer, minimum: 0, description: 'not solved: the request''s time budget (max-request-seconds) ran out first'}
            clash: {type: integer, minimum: 0, description: 'a sweep of shifts: the shift clashed before synchronizing'}
            not_reached: {type: integer, minimum: 0, description: 'a sweep of shifts: the horizon came before phase 3'}
        no_root: {type: integer, minimum: 0, description: 'the same as counts.no_root (kept for version-1 clients)'}
        point_problems:
          type: array
          description: Why each invalid or control_above_max point is so (at most the server's max-problems)
          items:
            type: object
            additionalProperties: false
            required: [index, reason, pointer, detail]
            properties:
              index:
                description: The point's index (one axis) or [row, column] (two axes)
                oneOf:
                  - {type: integer, minimum: 0}
                  - {type: array, items: {type: integer, minimum: 0}, minItems: 2, maxItems: 2}
              reason: {$ref: '#/components/schemas/PointReason'}
              pointer: {type: string, description: 'the axis value that made the point invalid (/sweep/0/values/3, or the axis for from/to/count), or the member refused'}
              detail: {type: string}
        point_problems_omitted: {type: integer, minimum: 1}
        shift:
          type: object
          additionalProperties: false
          required: [shift_time, sync_force_peak, second_bump_peak, bump_probability, outcome, second_bump_contact]
          description: 'A sweep of shifts: each point''s figures, shaped like t_s (null where the point has none); t_s is phase 3''s'
          properties:
            shift_time: {$ref: '#/components/schemas/SweepGrid'}
            sync_force_peak: {$ref: '#/components/schemas/SweepGrid'}
            second_bump_peak: {$ref: '#/components/schemas/SweepGrid'}
            bump_probability: {$ref: '#/components/schemas/SweepGrid'}
            outcome:
              type: array
              items:
                oneOf:
                  - {type: [string, 'null'], enum: [engaged, clash, not_engaged, null]}
                  - {type: array, items: {type: [string, 'null'], enum: [engaged, clash, not_engaged, null]}}
            second_bump_contact:
              type: array
              items:
                oneOf:
                  - {type: [boolean, 'null']}
                  - {type: array, items: {type: [boolean, 'null']}}
    SweepGrid:
      type: array
      items:
        oneOf:
          - {type: [number, 'null']}
          - type: array
            items: {type: [number, 'null']}
    PointReason:
      type: [string, 'null']
      enum: [null, no_root, control_above_max, work_limit, invalid, out_of_range, time_budget, clash, not_reached]
    Batch:
      type: object
      additionalProperties: false
      required: [results]
      properties:
        results:
          type: array
          items:
            oneOf:
              - type: object
                additionalProperties: false
                required: [status, plan]
                properties:
                  status: {const: 200}
                  plan: {$ref: '#/components/schemas/Plan'}
              - type: object
                additionalProperties: false
                required: [status, error]
                properties:
                  status: {const: 422}
                  error: {$ref: '#/components/schemas/Problem'}
    Status:
      type: object
      properties:
        status: {type: string, enum: [ready, draining]}
    Problem:
      type: object
      description: RFC 9457 problem details; `type` is stable per kind of problem.
      required: [type, title, status]
      properties:
        type:
          type: string
          enum: [/problems/malformed-json, /problems/invalid-request, /problems/no-synchronization,
                 /problems/unauthorized, /problems/out-of-range, /problems/target-unreachable,
                 /problems/control-above-max, /problems/work-limit, /problems/not-found,
                 /problems/method-not-allowed, /problems/payload-too-large,
                 /problems/unsupported-media-type, /problems/out-of-memory, /problems/not-acceptable,
                 /problems/answer-too-large, /problems/bad-request, /problems/not-implemented,
                 /problems/request-timeout, /problems/overloaded, /problems/shutting-down]
        title: {type: string}
        status: {type: integer}
        detail: {type: string}
        errors:
          type: array
          items:
            type: object
            additionalProperties: false
            required: [pointer, detail]
            properties:
              pointer: {type: string, description: 'RFC 6901 JSON Pointer into the request'}
              detail: {type: string}
        errors_omitted: {type: integer, description: 'problems found beyond the first 100 listed'}
        horizon: {type: number}
        mean_net_torque: {type: number, description: 'mean of M_F - M_v - M_d over the horizon, N*m'}
        scale_needed: {type: number, description: 'target-unreachable: k*, the least scale that meets the target (not admissible)'}
        scale_max: {type: number, description: 'target-unreachable: the largest scale whose control stays within the cap on [0, t_s(k*)]'}
        t_s_shortest_admissible: {type: number, description: 'target-unreachable: t_s of the largest admissible scale, s'}
        scale_shortest_admissible: {type: number, description: 'target-unreachable: that scale'}
        approximate: {type: boolean, description: 'target-unreachable: a search stopped at its work limit'}
        answer_bytes: {type: integer, description: 'answer-too-large: the bytes the answer could take'}
        max_answer_bytes: {type: integer, description: 'answer-too-large: the server''s --max-answer-bytes'}
        slip_at_horizon: {type: number, description: 'dynamics coupled: w_3 - w_1 at the horizon, rad/s'}
    Name:
      type: string
      minLength: 1
      maxLength: 64
      description: A member's name, unique among its kind, by which others refer to it
    Drag:
      description: A part's oil drag, opposing its rotation
      oneOf:
        - type: object
          additionalProperties: false
          required: [type, coefficient]
          properties:
            type: {const: viscous}
            coefficient: {type: number, minimum: 0, description: '|M| = coefficient * nu * |omega|: N*m per (mm^2/s * rad/s)', x-unit: 'N·m/(mm²/s·rad/s)'}
        - type: object
          additionalProperties: false
          required: [type, temperature, speed, torque]
          description: Bilinear over (temperature, |omega|), held at its edges (warning drag_table_clamped)
          properties:
            type: {const: table}
            temperature: {type: array, minItems: 1, maxItems: 256, items: {type: number}, description: 'degC, strictly increasing', x-unit: 'degC'}
            speed: {type: array, minItems: 1, maxItems: 256, items: {type: number, minimum: 0}, description: 'rad/s, strictly increasing', x-unit: 'rad/s'}
            torque:
              x-unit: 'N·m'
              type: array
              minItems: 1
              maxItems: 256
              description: N*m >= 0, one row per temperature, one value per speed
              items: {type: array, items: {type: number, minimum: 0}}
    GearboxSide:
      type: object
      additionalProperties: false
      required: [speed, gear]
      properties:
        speed: {$ref: '#/components/schemas/Name', description: 'the speed (gear ratio) this side engages, named for the shifts'}
        gear: {$ref: '#/components/schemas/Name', description: 'the gear it locks to the synchronizer''s shaft'}
        reverse: {type: boolean, default: false, description: 'a reverse speed: it must turn the output against the forward speeds'}
        ring_inertia: {type: number, exclusiveMinimum: 0, description: 'the blocker ring, kg*m^2 (else the synchronizer''s)', x-unit: 'kg·m²'}
        actuation: {$ref: '#/components/schemas/Actuation', description: 'this side''s design (else the synchronizer''s)'}
    GearboxRequest:
      allOf:
        - {$ref: '#/components/schemas/GearboxFields'}
      unevaluatedProperties: false
    GearboxFields:
      type: object
      required: [shafts, gears, meshes, clutch, output, synchronizers]
      properties:
        shafts:
          type: array
          minItems: 2
          maxItems: 16
          items:
            type: object
            additionalProperties: false
            required: [name, inertia]
            properties:
              name: {$ref: '#/components/schemas/Name'}
              inertia: {type: number, minimum: 0, description: 'kg*m^2, the shaft alone', x-unit: 'kg·m²'}
              drag: {$ref: '#/components/schemas/Drag'}
        gears:
          type: array
          minItems: 1
          maxItems: 64
          items:
            type: object
            additionalProperties: false
            required: [name, shaft]
            properties:
              name: {$ref: '#/components/schemas/Name'}
              shaft: {$ref: '#/components/schemas/Name', description: 'the shaft it sits on'}
              mounting: {type: string, enum: [fixed, free], default: fixed, description: 'fixed turns with the shaft; free turns on it until a synchronizer locks it'}
              teeth: {type: integer, minimum: 1, maximum: 10000, x-unit: '-'}
              inertia: {type: number, minimum: 0, default: 0, description: 'kg*m^2', x-unit: 'kg·m²'}
              drag: {$ref: '#/components/schemas/Drag'}
        meshes:
          type: array
          minItems: 1
          maxItems: 64
          items:
            type: object
            additionalProperties: false
            required: [gears]
            properties:
              gears: {type: array, minItems: 2, maxItems: 2, items: {$ref: '#/components/schemas/Name'}}
              ratio: {type: number, exclusiveMinimum: 0, description: '|omega of the first / omega of the second|; else teeth of the second over teeth of the first', x-unit: '-'}
              internal: {type: boolean, default: false, description: 'an internal (ring) gear pair: both turn the same way'}
        clutch:
          type: object
          additionalProperties: false
          required: [shaft]
          description: The clutch side, open during a shift; its disc turns with the input shaft
          properties:
            shaft: {$ref: '#/components/schemas/Name'}
            disc_inertia: {type: number, minimum: 0, default: 0, description: 'kg*m^2', x-unit: 'kg·m²'}
            drag: {$ref: '#/components/schemas/Drag'}
        output:
          type: object
          additionalProperties: false
          required: [shaft]
          description: The output shaft and its speed (given, or the vehicle's speed times the final drive over the tyre radius), held by the vehicle during a shift
          properties:
            shaft: {$ref: '#/components/schemas/Name'}
            speed: {type: number, exclusiveMinimum: 0, description: 'rad/s', x-unit: 'rad/s'}
            vehicle:
              type: object
              additionalProperties: false
              required: [speed, tyre_radius]
              properties:
                speed: {type: number, exclusiveMinimum: 0, description: 'm/s', x-unit: 'm/s'}
                tyre_radius: {type: number, exclusiveMinimum: 0, description: 'm', x-unit: 'm'}
                final_drive: {type: number, exclusiveMinimum: 0, default: 1, x-unit: '-'}
                mass: {type: number, exclusiveMinimum: 0, description: 'kg: adds m R^2 / i_f^2 to the output inertia', x-unit: 'kg'}
            inertia: {type: number, minimum: 0, default: 0, description: 'the vehicle (wheels, driveline) reflected to the output shaft, kg*m^2', x-unit: 'kg·m²'}
        synchronizers:
          type: array
          minItems: 1
          maxItems: 16
          items:
            type: object
            additionalProperties: false
            required: [name, shaft, sides]
            properties:
              name: {$ref: '#/components/schemas/Name'}
              shaft: {$ref: '#/components/schemas/Name', description: 'its hub and sleeve turn with this shaft'}
              ring_inertia: {type: number, exclusiveMinimum: 0, description: 'kg*m^2, for sides that give none', x-unit: 'kg·m²'}
              actuation: {$ref: '#/components/schemas/Actuation', description: 'the design of sides that give none'}
              sides: {type: array, minItems: 1, maxItems: 2, items: {$ref: '#/components/schemas/GearboxSide'}}
        oil:
          type: object
          additionalProperties: false
          required: [viscosity_40, viscosity_100, temperatures]
          description: Required when any part has a drag law
          properties:
            viscosity_40: {type: number, description: 'mm^2/s at 40 degC, above viscosity_100', x-unit: 'mm²/s'}
            viscosity_100: {type: number, exclusiveMinimum: 0.2, description: 'mm^2/s at 100 degC', x-unit: 'mm²/s'}
            temperatures: {type: array, minItems: 1, maxItems: 16, items: {type: number, minimum: -100, maximum: 300}, description: 'degC: each shift is a row at each', x-unit: 'degC'}
        shifts:
          description: all up, down and skip shifts between the forward speeds (the default), or a list
          oneOf:
            - {const: all}
            - type: array
              minItems: 1
              maxItems: 1024
              items:
                type: object
                additionalProperties: false
                required: [from, to]
                properties:
                  from: {$ref: '#/components/schemas/Name'}
                  to: {$ref: '#/components/schemas/Name'}
        limits:
          type: object
          additionalProperties: false
          properties:
            t_s: {type: number, exclusiveMinimum: 0, description: 'the designer''s longest synchronization time, s', x-unit: 's'}
        horizon: {type: number, exclusiveMinimum: 0, maximum: 1000000, description: 'passed to every plan, s', x-unit: 's'}
        requests: {type: boolean, default: false, description: 'each row also gives the /v1/plan request it answers'}
    GearboxFigure:
      type: [object, 'null']
      additionalProperties: false
      required: [row, value]
      properties:
        row: {type: integer, minimum: 0}
        value: {type: number}
    GearboxWorst:
      type: object
      additionalProperties: false
      required: [t_s, friction_work, energy_per_area, power_per_area_peak, pressure_max, safety_min]
      description: The row with each figure's worst value (the least blocking safety, the largest of the others); null when no row has it
      properties:
        synchronizer: {$ref: '#/components/schemas/Name'}
        t_s: {$ref: '#/components/schemas/GearboxFigure'}
        friction_work: {$ref: '#/components/schemas/GearboxFigure'}
        energy_per_area: {$ref: '#/components/schemas/GearboxFigure'}
        power_per_area_peak: {$ref: '#/components/schemas/GearboxFigure'}
        pressure_max: {$ref: '#/components/schemas/GearboxFigure'}
        safety_min: {$ref: '#/components/schemas/GearboxFigure'}
    GearboxRow:
      type: object
      additionalProperties: false
      required: [from, to, kind, skip, synchronizer, gear, oil_temperature, viscosity, speed, synchronized,
                 reflected_inertia, drag_torque, status, t_s, friction_work, energy_per_area,
                 power_per_area_peak, pressure_max, safety_min, limit_share, warnings]
      properties:
        from: {$ref: '#/components/schemas/Name'}
        to: {$ref: '#/components/schemas/Name'}
        kind: {type: string, enum: [up, down]}
        skip: {type: integer, minimum: 0, description: 'forward speeds passed over'}
        synchronizer: {$ref: '#/components/schemas/Name'}
        gear: {$ref: '#/components/schemas/Name'}
        oil_temperature: {type: [number, 'null'], description: 'degC; null without oil'}
        viscosity: {type: [number, 'null'], description: 'mm^2/s (DIN 51563)'}
        speed:
          type: object
          additionalProperties: false
          required: [sleeve, gear, difference]
          description: Before the shift, rad/s (signed)
          properties:
            sleeve: {type: number}
            gear: {type: number}
            difference: {type: number, description: 'gear - sleeve'}
        synchronized: {type: string, enum: [gear, sleeve], description: 'the member that turns with the input, which the synchronizer brings to speed'}
        reflected_inertia: {type: number, exclusiveMinimum: 0, description: 'sum J_k (omega_k / omega_member)^2 over what turns with it, clutch open, kg*m^2'}
        drag_torque: {type: number, description: 'mean drag on that member over the synchronization, N*m, positive against its rotation before the shift'}
        status: {type: integer, enum: [200, 422]}
        t_s: {type: [number, 'null']}
        friction_work: {type: [number, 'null']}
        energy_per_area: {type: [number, 'null']}
        power_per_area_peak: {type: [number, 'null']}
        pressure_max: {type: [number, 'null']}
        safety_min: {type: [number, 'null']}
        limit_share:
          type: object
          additionalProperties: false
          description: Each figure over the designer's limit (the blocking safety 1/S, its limit being 1); above 1 is over
          properties:
            t_s: {type: number}
            energy_per_area: {type: number}
            power_per_area_peak: {type: number}
            pressure_max: {type: number}
            safety_min: {type: number}
        warnings:
          type: array
          description: The plan's warnings, and drag_table_clamped
          items:
            type: object
            additionalProperties: false
            required: [code, message]
            properties:
              code: {type: string}
              message: {type: string}
        error: {$ref: '#/components/schemas/Problem'}
        request: {$ref: '#/components/schemas/PlanRequest'}
    Gearbox:
      type: object
      additionalProperties: false
      required: [output_speed, speeds, counts, worst, warnings, rows]
      properties:
        output_speed: {type: number, description: 'rad/s'}
        speeds:
          type: array
          description: Forward speeds from the lowest gear up, then the reverse ones
          items:
            type: object
            additionalProperties: false
            required: [name, ratio, synchronizer, gear, synchronized, reflected_inertia, held_inertia]
            properties:
              name: {$ref: '#/components/schemas/Name'}
              ratio: {type: number, description: 'omega_in / omega_out; negative for a reverse'}
              synchronizer: {$ref: '#/components/schemas/Name'}
              gear: {$ref: '#/components/schemas/Name'}
              synchronized: {type: string, enum: [gear, sleeve]}
              reflected_inertia: {type: number}
              held_inertia: {type: number, description: 'what turns with the held member, the vehicle included, kg*m^2'}
        oil:
          type: object
          additionalProperties: false
          required: [viscosity_40, viscosity_100, temperatures, viscosity]
          properties:
            viscosity_40: {type: number}
            viscosity_100: {type: number}
            temperatures: {type: array, items: {type: number}}
            viscosity: {type: array, items: {type: number}, description: 'mm^2/s at each temperature'}
        counts:
          type: object
          additionalProperties: false
          required: [rows, ok, not_synchronized, time_budget, over_limit]
          properties:
            rows: {type: integer}
            ok: {type: integer}
            not_synchronized: {type: integer}
            time_budget: {type: integer}
            over_limit: {type: integer}
        worst:
          type: object
          additionalProperties: false
          required: [overall, by_synchronizer]
          properties:
            overall: {$ref: '#/components/schemas/GearboxWorst'}
            by_synchronizer: {type: array, items: {$ref: '#/components/schemas/GearboxWorst'}}
        warnings:
          type: array
          items:
            type: object
            additionalProperties: false
            required: [code, message, rows]
            properties:
              code: {type: string, enum: [over_limit, not_synchronized, time_budget, blocker_indexes_early, drag_table_clamped, viscosity_low]}
              message: {type: string}
              rows: {type: array, items: {type: integer, minimum: 0}}
        rows: {type: array, items: {$ref: '#/components/schemas/GearboxRow'}}
