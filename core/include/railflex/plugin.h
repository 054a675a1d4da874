/* railflex plugin ABI, version 1.4 (major 1, minor 4).
 * The contract between the railflex host (the solver) and a plugin shared library that provides
 * force elements (contact, suspension, flexible-body loads, track). Plain C, stable across compilers.
 * Each operation below is documented with its parameters, its MUST rules, when the host calls it and
 * from which thread, and what the host guarantees (in the manner of SQLite's sqlite3ext.h and LV2's lv2.h).
 *
 * Versions, as rules:
 *  - RF_ABI_MAJOR changes only when an existing member changes meaning or place; the host refuses any
 *    other major. RF_ABI_MINOR grows when members are appended: each appended member is tagged below
 *    with "[minor N]", the minor that added it; untagged members are ABI 1.0.
 *  - Minor 0 (1.0): the original tables. Minor 1 (1.1): rf_host_api.case_seed; rf_element_kind.states_v2
 *    and channels_v2 (the same operations able to fail with a message). Minor 2 (1.2): bodies provided by
 *    plugins (rf_body_kind, rf_body_state; rf_plugin_desc.body_kinds, n_body_kinds).
 *    Minor 3 (1.3): rf_element_kind.macro_step and commit (co-simulated elements).
 *    Minor 4 (1.4): rf_eval_in.accel_m_per_s2 (the frame's speed profile: speed_m_per_s varies in time).
 *  - A plugin built against an older minor loads and runs: the host never reads a member the plugin's
 *    struct_size does not cover, nor one added after the plugin's abi_minor, and gives host services added
 *    later in the host table the plugin then does not know of.
 *  - A plugin declaring a newer minor than the host's loads too: the host uses only the members it knows
 *    (its own minor), ignores the rest, and its rf_host_api.abi_minor tells the plugin which host services
 *    exist. A plugin MUST NOT call a host service added after rf_host_api.abi_minor, and MUST check
 *    rf_host_api.struct_size covers it.
 *  - How to grow the ABI (for the next authors, e.g. plugin-provided bodies, co-simulated elements):
 *    bump RF_ABI_MINOR; append members at the end of the struct they belong to, each tagged "[minor N]",
 *    optional (NULL allowed) unless the tag says the host falls back to an older member; never reorder;
 *    new structs get their own leading struct_size; give the host's rule for a plugin that leaves the
 *    member out; add a test plugin built as the previous minor (tests/engine/bad_plugin.c) that must keep
 *    loading.
 *
 * Lifecycle, as rules:
 *  - A plugin exports exactly one symbol, RF_PLUGIN_ENTRY_SYMBOL, of type rf_plugin_entry_fn.
 *    The host calls it once after dlopen with its service table; the plugin returns a pointer to a
 *    descriptor that MUST stay valid until dlclose. The entry MUST NOT allocate per-case state.
 *  - The host refuses a descriptor whose abi_major differs from RF_ABI_MAJOR, or whose struct_size is
 *    smaller than the v1.0 descriptor, or an element kind lacking a required operation.
 *  - Operations are appended at the end of a struct only, each tagged with the minor version that
 *    added it. The host uses a later operation only where struct_size shows it is there and it is
 *    not NULL; optional operations left NULL get a host default.
 *  - Return codes: 0 ok, > 0 recoverable (the integrator retries with a smaller step), < 0 fatal.
 *    On a non-zero code the plugin writes a message into the rf_error it was given.
 *  - A plugin MUST NOT print, exit, abort or let a C++ exception cross this boundary.
 *  - evaluate MUST be a pure function of its inputs (time, kinematics, internal states): it keeps no
 *    hidden history, because the integrator evaluates trial states and retries steps. History lives in
 *    declared internal states, which the host integrates.
 *  - Structs passed by pointer in both directions (rf_track_point, rf_marker_state, rf_eval_in/out) grow
 *    only with a new ABI minor; a side writes or reads a field added in minor N only when the other side's
 *    abi_minor (rf_host_api.abi_minor, rf_plugin_desc.abi_minor) is at least N.
 *  - All quantities are SI. Vectors are expressed in the reference (track-following) frame: x forward
 *    along the track, y to the left, z up. Rotation matrices are row-major 3x3.
 */
#ifndef RAILFLEX_PLUGIN_H
#define RAILFLEX_PLUGIN_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define RF_ABI_MAJOR 1
#define RF_ABI_MINOR 4
#define RF_PLUGIN_ENTRY_SYMBOL "railflex_plugin_entry_v1"

#if defined(__GNUC__)
#define RF_PLUGIN_EXPORT __attribute__((visibility("default")))
#else
#define RF_PLUGIN_EXPORT
#endif

/* Return codes. */
#define RF_OK 0
#define RF_RECOVERABLE 1
#define RF_FATAL (-1)

#define RF_ERROR_TEXT_LEN 512
/* Where a plugin writes what went wrong. Always NUL-terminated by the writer. */
typedef struct rf_error {
    char text[RF_ERROR_TEXT_LEN];
} rf_error;

/* ---- Parameters: each element kind declares its case-file keys; the host parses and checks them. ---- */
typedef enum rf_param_type {
    RF_PARAM_NUMBER = 1, /* a real number; min/max are checked by the host */
    RF_PARAM_INTEGER = 2,
    RF_PARAM_BOOL = 3,
    RF_PARAM_STRING = 4,
    RF_PARAM_VEC3 = 5,   /* array of exactly 3 numbers */
    RF_PARAM_ARRAY = 6,  /* array of numbers of any length (array_len reports it) */
    RF_PARAM_MARKER = 7, /* name of a marker of the model; the host resolves it to an index */
    RF_PARAM_FILE = 8    /* a path relative to the case file; the host resolves it and checks it exists */
} rf_param_type;

typedef struct rf_param_desc {
    const char *name; /* case-file key, with its unit in the name: "k_N_per_m" */
    rf_param_type type;
    const char *unit;           /* "N/m", "kg", "N*s/m", "1", "" for strings and markers: products with '*',
                                 * quotients with '/', no spaces (the loader refuses others) */
    int required;               /* 1: the key must be given; 0: default_number/default_string apply */
    double default_number;      /* NUMBER, INTEGER, BOOL (0/1), and each VEC3 component */
    const char *default_string; /* STRING, FILE; NULL for none */
    double min, max;            /* inclusive range for NUMBER and INTEGER (use -HUGE_VAL/HUGE_VAL for none) */
    const char *help;           /* one line for `railflex plugins` */
} rf_param_desc;

/* The value of one declared parameter, parallel to the declaration array. */
typedef struct rf_value {
    int present;         /* 1 if given in the case file, 0 if the default is used */
    double number;       /* NUMBER, INTEGER, BOOL */
    const char *string;  /* STRING, FILE (resolved absolute path), MARKER (the name) */
    const double *array; /* ARRAY, VEC3 */
    size_t array_len;
    int32_t marker; /* MARKER: index into rf_eval_in.markers order, see rf_element_init */
} rf_value;

/* ---- Output channels an element reports (names are relative to the element's instance name). ---- */
typedef enum rf_channel_kind {
    RF_KIND_FORCE = 1,
    RF_KIND_MOMENT = 2,
    RF_KIND_ACCELERATION = 3,
    RF_KIND_VELOCITY = 4,
    RF_KIND_DISPLACEMENT = 5,
    RF_KIND_ANGLE = 6,
    RF_KIND_OTHER = 7
} rf_channel_kind;

typedef struct rf_channel_desc {
    const char *name; /* "force.z": the host publishes "<instance>.force.z" */
    const char *unit; /* "N", "N*m": the spelling of rf_param_desc.unit */
    rf_channel_kind kind;
} rf_channel_desc;

/* ---- Track: the host's track-following frame and rail geometry at a distance s along the route. ---- */
typedef struct rf_track_point {
    double s_m;               /* distance along the route */
    double curvature_1_per_m; /* horizontal curvature, positive for a curve to the left */
    double dcurvature_ds_1_per_m2;
    double cant_rad; /* roll of the track plane, positive raising the right rail */
    double dcant_ds_rad_per_m;
    double heading_rad; /* of the track centre line in the ground plane */
    double gauge_m;     /* nominal gauge between rail reference points */
    /* Irregularities of each rail (left index 0, right index 1), in the track plane:
     * lateral positive to the left, vertical positive up; and their derivatives along s. */
    double rail_lateral_m[2], rail_vertical_m[2];
    double rail_lateral_ds[2], rail_vertical_ds[2];
} rf_track_point;

/* ---- Host services, passed to the entry point. ----
 * The table is the host's, valid from the entry call until dlclose; its functions may be called from any
 * operation below (never from the entry itself with a host_ctx: there is none yet). host_ctx is the one in
 * rf_element_init. They are called on the solver thread, like the operations. */
typedef struct rf_host_api {
    uint32_t abi_major, abi_minor; /* the host's: RF_ABI_MAJOR, RF_ABI_MINOR as the host was built */
    size_t struct_size;            /* sizeof(rf_host_api) as the host was built */
    /* Track geometry at s (any element may ask; the host answers from the case's track element, or a
     * straight ideal track when the case has none). Returns 0, or < 0 with a message in err.
     * Host guarantees: every field of out set; pure in s (the same s gives the same answer in a run). */
    int (*track_at)(const void *host_ctx, double s_m, rf_track_point *out, rf_error *err);
    /* Gravitational acceleration of the case, m/s^2, positive number (acts along -z). Never fails. */
    double (*gravity_m_per_s2)(const void *host_ctx);
    /* [minor 1] The case's [case] seed: every random draw of an element takes its seed from here unless
     * the element's own table sets one (which the case file, and so its hash in summary.json, then records).
     * A plugin MUST check abi_minor >= 1 and struct_size before calling it. Never fails. */
    uint64_t (*case_seed)(const void *host_ctx);
} rf_host_api;

/* ---- What create() gets. ---- */
typedef struct rf_element_init {
    const rf_host_api *host;
    const void *host_ctx;      /* pass back to host services; valid for the element's lifetime */
    const char *instance_name; /* the element's name in the case */
    const rf_value *values;    /* parallel to the kind's params */
    size_t n_values;
    const char *case_dir; /* folder of the case file */
} rf_element_init;

/* Kinematics of one marker the element is attached to, in the reference frame. */
typedef struct rf_marker_state {
    double position_m[3];
    double rotation[9];         /* row-major, columns are the marker's axes in the reference frame */
    double velocity_m_per_s[3]; /* relative to the reference frame */
    double angular_velocity_rad_per_s[3];
    int32_t body; /* index of the body the marker is on; -1 for ground (the track frame) */
} rf_marker_state;

typedef struct rf_eval_in {
    double time_s;
    double s_m;                     /* distance of the reference frame along the route */
    double speed_m_per_s;           /* speed of the reference frame along the route at time_s: it varies
                                     * with the case's [frame] profile, so it MUST be read here every time */
    const rf_marker_state *markers; /* in the order of the kind's MARKER params */
    size_t n_markers;
    const double *states; /* the element's internal states */
    int want_channels;    /* 1: fill channel_values */
    /* [minor 4] d(speed_m_per_s)/dt, m/s^2: the frame's acceleration along the route (0 at constant speed).
     * The host allocates rf_eval_in, so it always sets this; a plugin MUST read it only when
     * rf_host_api.abi_minor >= 4 (an older host's struct ends before it: take 0 then). */
    double accel_m_per_s2;
} rf_eval_in;

typedef struct rf_eval_out {
    double (*force_N)[3];      /* per marker: force applied to the marker's body at the marker point */
    double (*torque_Nm)[3];    /* per marker: torque applied to the marker's body */
    double *state_derivatives; /* d(states)/dt */
    double *channel_values;    /* when want_channels */
} rf_eval_out;

/* ---- An element kind: its parameters and operations. ----
 * Call order for one element of a case, all on the solver thread (one case per thread; the host never
 * calls two operations of one element at the same time, but elements of different cases MAY run in
 * different threads, so operations MUST NOT share mutable static state):
 *   create -> states(_v2) -> channels(_v2) -> { evaluate | jacobian | track_eval }* -> destroy.
 * destroy is called exactly once for every create that succeeded, also when a later step failed. */
typedef struct rf_element_kind {
    size_t struct_size;  /* sizeof(rf_element_kind) as the plugin was compiled */
    const char *name;    /* "spring_damper": unique within the plugin */
    const char *summary; /* one line */
    const rf_param_desc *params;
    size_t n_params;

    /* Required. Makes one element from its case-file table.
     * init: valid during the call; init->values are already checked against params (types, ranges,
     *   required keys, unknown keys). *self: set to the element's state (non-NULL) on success.
     * MUST validate what the host could not (relations between keys) and return RF_FATAL with a message
     *   naming the key, what was expected and what was found. MUST NOT keep pointers into init->values
     *   after it returns, except string values, which live as long as the element.
     * Returns 0, or RF_FATAL with err. */
    int (*create)(const rf_element_init *init, void **self, rf_error *err);
    /* Required. Frees self. MUST NOT fail. Called once per successful create. */
    void (*destroy)(void *self);
    /* Required unless states_v2 is given (then the host uses states_v2). Internal states: their count in *n,
     * names in *names (valid while self lives; NULL gives "state<i>"), initial values into
     * initial[0..capacity). MUST set *n even when it exceeds capacity (the host then refuses the element).
     * Returns 0, non-zero on failure (without a message: use states_v2 for one). */
    int (*states)(void *self, size_t *n, const char *const **names, double *initial, size_t capacity);
    /* Required unless channels_v2 is given. Output channels: count in *n and descriptions in *out (valid
     * while self lives); the host publishes "<instance>.<name>". Returns 0, non-zero on failure. */
    int (*channels)(void *self, size_t *n, const rf_channel_desc **out);
    /* Required. Forces from the kinematics, many times per step, at trial states the integrator may reject.
     * in: valid during the call; in->markers in the order of the kind's MARKER params.
     * out: force_N/torque_N m per marker, zeroed by the host; state_derivatives[n states]; channel_values
     *   [n channels] to fill when in->want_channels.
     * MUST be a pure function of in (no hidden history, see above). MUST NOT return NaN or infinity (the
     * host checks and stops the run naming the element). Returns 0; > 0 recoverable (the integrator cuts
     * the step and retries; write why into err); < 0 fatal with err. */
    int (*evaluate)(void *self, const rf_eval_in *in, rf_eval_out *out, rf_error *err);

    /* Optional. Jacobian of the marker wrenches with respect to small marker displacements and
     * rotations (stiffness, dW/dX) and velocities (damping, dW/dV), for elements without internal states.
     * Matrices are (6*n_markers) x (6*n_markers), row-major; row 6*i+0..2 is marker i's force, +3..5 its
     * torque; column 6*j+0..2 is marker j's translation, +3..5 its rotation. NULL: finite differences.
     * Called at the same inputs as evaluate, any number of times. Returns as evaluate. */
    int (*jacobian)(void *self, const rf_eval_in *in, double *dW_dX, double *dW_dV, rf_error *err);
    /* Optional. A track element answers the host's track_at through this: pure in s. Returns 0 or < 0. */
    int (*track_eval)(void *self, double s_m, rf_track_point *out, rf_error *err);

    /* [minor 1] Optional. states, able to fail with a message in err (returns 0, or RF_FATAL with err);
     * when given, the host calls it instead of states. */
    int (*states_v2)(void *self, size_t *n, const char *const **names, double *initial, size_t capacity,
                     rf_error *err);
    /* [minor 1] Optional. channels, able to fail with a message; when given, used instead of channels. */
    int (*channels_v2)(void *self, size_t *n, const rf_channel_desc **out, rf_error *err);

    /* [minor 3] Optional, both or neither. Co-simulated elements, which step a model of their own on their
     * own clock (the granular cargo in ODE; docs/plugin-guide.md, "Co-simulated elements"). Rules:
     *  - An element is co-simulated when both are present and not NULL (a host of minor < 3, or a plugin
     *    leaving them out: an ordinary element, its evaluate alone used). macro_step gives its fixed macro
     *    step H > 0 in s, asked once after create. All co-simulated elements of a case MUST give the same H;
     *    the host refuses the case otherwise, and co-simulation needs the CVODE integrator (IDA: refused).
     *  - The host stops its integrator exactly at t0 + k H (k = 0, 1, ...) and calls commit there, once per
     *    boundary, in time order, from the thread that runs the case, with the kinematics of the ACCEPTED
     *    state at that time (in->want_channels 0): at t0 before the first step, then after each macro step
     *    the integrator has accepted. Trial and rejected states never reach commit, so a rejected step
     *    needs nothing from the element.
     *  - evaluate MUST stay a pure function of its inputs and of what the last commit stored: between two
     *    boundaries the element's forces depend on committed data only (typically held constant: the mean
     *    of its own model's forces over the previous macro interval). The host restarts its integrator
     *    after each commit, since those forces may jump there.
     *  - commit returns 0, or < 0 (fatal: the run stops with err). It MUST NOT return > 0. */
    int (*macro_step)(void *self, double *macro_step_s, rf_error *err);
    int (*commit)(void *self, const rf_eval_in *in, rf_error *err);
} rf_element_kind;

/* ---- Bodies provided by a plugin [minor 2] (ABI 1.2). ----
 * A plugin body moves as a reference frame (the host's six coordinates: position and Cardan angles relative
 * to the track-following frame, any of them may be held fixed) plus n_elastic coordinates q of its own, which
 * the host integrates like the rigid ones. Rules:
 *  - The body's generalised velocities, as the plugin sees them, are u = [a, w, q'] with a the ABSOLUTE
 *    velocity of the frame origin (track-frame axes), w the ABSOLUTE angular velocity (body axes), q' the
 *    elastic rates. dynamics() returns the mass matrix M (6+n x 6+n, row-major, symmetric positive definite)
 * of these velocities and f = Q_elastic + Q_gravity - h, every generalised force except the loads at the
 * nodes, minus the velocity-dependent inertia terms h; then M u' = f + Q_nodes. The host maps u' to its own
 *    coordinates (the track frame's motion and the Cardan rates) and solves.
 *  - Elements attach to a plugin body through markers placed at its nodes ([[marker]] node = "NAME");
 *    node() resolves the name once, at model build. node_state() gives the node's kinematics RELATIVE to the
 *    track frame (the same meaning as rf_marker_state for rigid bodies), elastic deformation included;
 *    node_load() adds the generalised force (6+n) of a force and torque (track-frame axes) at the node.
 *  - Every operation is a pure function of its inputs, like an element's evaluate, called on the solver
 *    thread in the order create -> coordinates -> channels -> node (once per marker) ->
 *    { dynamics | node_state | node_load | outputs }* -> destroy; every operation here is required.
 *  - A case's [[body]] table with `type = "plugin.kind"` is such a body; the host checks its keys against
 *    the kind's params like an element's (the host's own keys: name, type, free, position_m,
 *    orientation_rad, velocity_m_per_s, angular_velocity_rad_per_s).
 *  - All vectors in track-frame axes unless said otherwise; rotation is body-to-track, row-major. */
typedef struct rf_body_state {
    double position_m[3];                     /* frame origin, relative to the track frame */
    double rotation[9];                       /* body axes in the track frame (columns), row-major */
    double velocity_m_per_s[3];               /* origin velocity relative to the track frame */
    double angular_velocity_rad_per_s[3];     /* relative to the track frame, BODY axes */
    double abs_angular_velocity_rad_per_s[3]; /* absolute, BODY axes */
    double gravity_m_per_s2[3];               /* gravitational acceleration in track-frame axes */
    const double *q, *qd;                     /* elastic coordinates and rates, n_elastic each */
} rf_body_state;

typedef struct rf_body_kind {
    size_t struct_size;          /* sizeof(rf_body_kind) as the plugin was compiled */
    const char *name;            /* "modal_body": unique among the plugin's body kinds */
    const char *summary;         /* one line */
    const rf_param_desc *params; /* keys of the [[body]] table besides the host's own (name, type, position_m,
                                    orientation_rad, velocity_m_per_s, angular_velocity_rad_per_s, dofs) */
    size_t n_params;

    /* Required. create gets the values of params like an element's create (MARKER params are refused
     * for bodies). */
    int (*create)(const rf_element_init *init, void **self, rf_error *err);
    void (*destroy)(void *self);
    /* Number of elastic coordinates, their names (valid while self lives), their initial values and rates
     * into q0[n], qd0[n] when n <= capacity. */
    int (*coordinates)(void *self, size_t *n_elastic, const char *const **names, double *q0, double *qd0,
                       size_t capacity);
    /* Index of the node called name (>= 0), or < 0 with a message naming the nodes there are. */
    int (*node)(void *self, const char *name, int32_t *index, rf_error *err);
    int (*dynamics)(void *self, const rf_body_state *s, double *M, double *f, rf_error *err);
    int (*node_state)(void *self, const rf_body_state *s, int32_t node, rf_marker_state *out, rf_error *err);
    int (*node_load)(void *self, const rf_body_state *s, int32_t node, const double force_N[3],
                     const double torque_Nm[3], double *Q, rf_error *err);
    /* Required: the body's own output channels (modal coordinates, sensor accelerations), published as
     * "<body>.<channel>"; outputs() fills them from the state and the solved u' (6+n, the plugin's
     * velocities). */
    int (*channels)(void *self, size_t *n, const rf_channel_desc **out);
    int (*outputs)(void *self, const rf_body_state *s, const double *udot, double *values, rf_error *err);
} rf_body_kind;

typedef struct rf_plugin_desc {
    uint32_t abi_major, abi_minor;
    size_t struct_size;  /* sizeof(rf_plugin_desc) as the plugin was compiled */
    const char *name;    /* "suspension" */
    const char *version; /* "1.0.0" */
    const char *summary;
    const rf_element_kind *const *kinds;
    size_t n_kinds;
    /* [minor 2] Bodies provided by the plugin. The host reads these only when abi_minor >= 2 and struct_size
     * covers them; an older plugin (or one leaving them zero) provides none. */
    const rf_body_kind *const *body_kinds;
    size_t n_body_kinds;
} rf_plugin_desc;

/* The entry point. Called once, right after dlopen, on the thread that loads plugins.
 * host: the host's service table (see its rules); valid until dlclose.
 * Returns the plugin's descriptor, which MUST stay valid and unchanged until dlclose; or NULL with a
 * reason in err (a missing licence, an unusable host minor), which the host reports with the file name.
 * MUST NOT allocate per-case state, print or exit. A plugin defines it with this prototype (C linkage also
 * from C++, because this header declares it inside extern "C"):
 *   RF_PLUGIN_EXPORT const rf_plugin_desc *railflex_plugin_entry_v1(const rf_host_api *host, rf_error *err)
 */
typedef const rf_plugin_desc *(*rf_plugin_entry_fn)(const rf_host_api *host, rf_error *err);
RF_PLUGIN_EXPORT const rf_plugin_desc *railflex_plugin_entry_v1(const rf_host_api *host, rf_error *err);

#ifdef __cplusplus
}
#endif
#endif /* RAILFLEX_PLUGIN_H */
