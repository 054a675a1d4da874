/* Friction wedge of a three-piece bogie as a force element between the side frame (marker_i: column and
 * spring seat, its axes: x along the track, y lateral, z up) and the bolster (marker_j). The wedge sits
 * between the bolster's slope face (angle theta from the vertical, friction mu_s) and the side frame's
 * vertical column face (friction mu_c); the column-face friction acts on the bolster's relative motion in the
 * column plane (lateral y and vertical z). docs/suspension.md, "Friction wedges".
 *  - variable friction (control spring under the wedge): spring force F_s = max(0, F_s0 - k_s u_z) acts
 *    up on the bolster; equilibrium of the massless wedge sliding on both faces gives the column normal force
 *      loading (bolster moving down):  N_c = F_s (cos th - mu_s sin th) / (sin th + mu_s cos th - mu_c (cos
 * th - mu_s sin th)) unloading (moving up):          N_c = F_s (cos th + mu_s sin th) / (sin th - mu_s cos th
 * + mu_c (cos th + mu_s sin th)) and the friction bound F_c = mu_c N_c (the wedge equilibrium written out in
 * docs/suspension.md);
 *  - constant friction (wedge pressed by a constant column force N_0): F_c = mu_c N_0.
 * The friction force follows friction_law.h (bristle state (y, z) or the switching-speed law), with the
 * bound blended between loading and unloading by the direction of the column friction (bound(), below).
 * Force on the bolster in i axes: (0, -F_y, F_s - F_z); F_i = -F_j and the lever torque on i. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "friction_law.h"
#include "suspension.h"

enum {
    P_MARKER_I,
    P_MARKER_J,
    P_TYPE,
    P_ANGLE,
    P_MU_C,
    P_MU_S,
    P_KS,
    P_FS0,
    P_N0,
    P_LAW,
    P_KB,
    P_CB,
    P_BETA,
    P_VS,
    P_VD,
    P_L0,
    P_COUNT
};

static const rf_param_desc params[P_COUNT] = {
    {"marker_i", RF_PARAM_MARKER, "", 1, 0, NULL, 0, 0, "side frame: column face and spring seat (its axes)"},
    {"marker_j", RF_PARAM_MARKER, "", 1, 0, NULL, 0, 0, "bolster: wedge pocket"},
    {"friction_type", RF_PARAM_STRING, "", 0, 0, "variable", 0, 0,
     "variable (control spring) or constant (column force)"},
    {"wedge_angle_deg", RF_PARAM_NUMBER, "deg", 1, 0, NULL, -HUGE_VAL, HUGE_VAL,
     "angle of the bolster slope face from the vertical, in (0, 90)"},
    {"mu_column", RF_PARAM_NUMBER, "1", 1, 0, NULL, -HUGE_VAL, HUGE_VAL,
     "friction coefficient on the column face"},
    {"mu_slope", RF_PARAM_NUMBER, "1", 0, 0, NULL, -HUGE_VAL, HUGE_VAL,
     "friction coefficient on the slope face"},
    {"control_spring_k_N_per_m", RF_PARAM_NUMBER, "N/m", 0, 0, NULL, 0, HUGE_VAL,
     "variable type: stiffness of the control spring under the wedge"},
    {"control_spring_preload_N", RF_PARAM_NUMBER, "N", 0, 0, NULL, 0, HUGE_VAL,
     "variable type: control-spring force at zero deflection (the static load on the wedge)"},
    {"column_force_N", RF_PARAM_NUMBER, "N", 0, 0, NULL, 0, HUGE_VAL, "constant type: column normal force"},
    {"friction_law", RF_PARAM_STRING, "", 0, 0, "bristle", 0, 0,
     "bristle (elasto-plastic, sticks) or switching"},
    {"bristle_stiffness_N_per_m", RF_PARAM_NUMBER, "N/m", 0, 2e7, NULL, 1.0, HUGE_VAL,
     "stick stiffness of the bristle law"},
    {"bristle_damping_N_s_per_m", RF_PARAM_NUMBER, "N*s/m", 0, 2e4, NULL, 0, HUGE_VAL, "bristle damping"},
    {"breakaway_ratio", RF_PARAM_NUMBER, "1", 0, 0.7, NULL, 0.0, 0.99,
     "pure stick up to this share of the bound"},
    {"switching_speed_m_per_s", RF_PARAM_NUMBER, "m/s", 0, 1e-3, NULL, 1e-9, 10.0,
     "switching law: linear below"},
    {"direction_speed_m_per_s", RF_PARAM_NUMBER, "m/s", 0, 1e-3, NULL, 1e-9, 10.0,
     "switching law: loading/unloading bound blended over this vertical rate"},
    {"free_length_m", RF_PARAM_VEC3, "m", 0, 0, NULL, -HUGE_VAL, HUGE_VAL,
     "offset of j from i (i axes) at zero deflection"},
};

static const char *const state_names[] = {"bristle.y", "bristle.z"};

static const rf_channel_desc channels[] = {
    {"force.y", "N", RF_KIND_FORCE},
    {"force.z", "N", RF_KIND_FORCE},
    {"friction.y", "N", RF_KIND_FORCE},
    {"friction.z", "N", RF_KIND_FORCE},
    {"friction_bound", "N", RF_KIND_FORCE},
    {"spring_force", "N", RF_KIND_FORCE},
    {"column_normal_force", "N", RF_KIND_FORCE},
    {"deflection.y", "m", RF_KIND_DISPLACEMENT},
    {"deflection.z", "m", RF_KIND_DISPLACEMENT},
};

typedef struct wedge {
    int variable;
    double theta, mu_c, mu_s, ks, fs0, n0, vd, l0[3];
    double nc_load, nc_unload; /* column normal force per newton of spring force */
    friction_params fp;
} wedge;

static int fail(rf_error *err, wedge *w, const char *text) {
    snprintf(err->text, sizeof err->text, "%s", text);
    free(w);
    return RF_FATAL;
}

static int fw_create(const rf_element_init *init, void **self, rf_error *err) {
    wedge *w = calloc(1, sizeof *w);
    if (!w) return snprintf(err->text, sizeof err->text, "out of memory"), RF_FATAL;
    const rf_value *v = init->values;
    char msg[RF_ERROR_TEXT_LEN];
    const char *type = v[P_TYPE].string ? v[P_TYPE].string : "variable";
    if (strcmp(type, "variable") && strcmp(type, "constant")) {
        snprintf(msg, sizeof msg, "key 'friction_type': expected \"variable\" or \"constant\", found \"%s\"",
                 type);
        return fail(err, w, msg);
    }
    w->variable = !strcmp(type, "variable");
    const double deg = v[P_ANGLE].number;
    if (!(deg > 0 && deg < 90)) {
        snprintf(msg, sizeof msg, "key 'wedge_angle_deg': expected an angle in (0, 90) deg, found %g", deg);
        return fail(err, w, msg);
    }
    w->theta = deg * M_PI / 180;
    w->mu_c = v[P_MU_C].number;
    w->mu_s = v[P_MU_S].number;
    if (!(w->mu_c >= 0)) {
        snprintf(msg, sizeof msg, "key 'mu_column': expected a friction coefficient >= 0, found %g", w->mu_c);
        return fail(err, w, msg);
    }
    if (!(w->mu_s >= 0)) {
        snprintf(msg, sizeof msg, "key 'mu_slope': expected a friction coefficient >= 0, found %g", w->mu_s);
        return fail(err, w, msg);
    }
    const double c = cos(w->theta), s = sin(w->theta), mc = w->mu_c, ms = w->mu_s;
    const double dl = s + ms * c - mc * (c - ms * s), du = s - ms * c + mc * (c + ms * s);
    if (!(c - ms * s > 0) || !(dl > 0) || !(du > 0)) {
        snprintf(
            msg, sizeof msg,
            "keys 'wedge_angle_deg' %g, 'mu_column' %g, 'mu_slope' %g: the wedge locks (a wedge equilibrium "
            "denominator is not positive); expected a steeper slope face or lower friction",
            deg, mc, ms);
        return fail(err, w, msg);
    }
    w->nc_load = (c - ms * s) / dl;
    w->nc_unload = (c + ms * s) / du;
    w->ks = v[P_KS].number;
    w->fs0 = v[P_FS0].number;
    w->n0 = v[P_N0].number;
    if (w->variable && !v[P_FS0].present)
        return fail(err, w, "key 'control_spring_preload_N': required for friction_type = \"variable\"");
    if (!w->variable && !v[P_N0].present)
        return fail(err, w, "key 'column_force_N': required for friction_type = \"constant\"");
    if (friction_params_from(&w->fp, v[P_LAW].string, v[P_KB].number, v[P_CB].number, v[P_BETA].number,
                             v[P_VS].number, msg, sizeof msg) != 0)
        return fail(err, w, msg);
    w->vd = v[P_VD].number;
    for (int a = 0; a < 3; ++a)
        w->l0[a] = v[P_L0].array[a];
    *self = w;
    return RF_OK;
}

static void fw_destroy(void *self) {
    free(self);
}

static int fw_states(void *self, size_t *n, const char *const **names, double *initial, size_t capacity) {
    (void)self;
    *n = 2, *names = state_names;
    for (size_t k = 0; k < 2 && k < capacity; ++k)
        initial[k] = 0;
    return RF_OK;
}

static int fw_channels(void *self, size_t *n, const rf_channel_desc **out) {
    (void)self;
    *n = sizeof channels / sizeof channels[0];
    *out = channels;
    return RF_OK;
}

/* Column normal force and friction bound for spring force fs. Loading (the bolster sliding down, the
 * column friction on the wedge up) or unloading is the direction of the column friction itself: with the
 * bristle law the sign of its vertical deflection z_z (tanh over a tenth of the mean sliding deflection,
 * so the choice is made in the middle of a stick phase, where the force is far below either bound), with
 * the switching law, which has no state, the sign of the vertical rate vz (tanh over
 * direction_speed_m_per_s). At sliding both are the wedge equilibrium of the direction of motion; with the
 * bristle law the bound no longer falls from its loading to its unloading value at every reversal of the
 * rate, before the bristle has unloaded (round 7, docs/suspension.md). */
static void bound(const wedge *w, double fs, double vz, double z_z, double *nc, double *fc) {
    if (!w->variable) {
        *nc = w->n0;
    } else {
        double load; /* 1 loading, 0 unloading */
        if (w->fp.kind == FRICTION_BRISTLE) {
            const double z_slide = w->mu_c * fs * 0.5 * (w->nc_load + w->nc_unload) / w->fp.k_N_per_m;
            load = 0.5 * (1 - tanh(z_z / fmax(0.1 * z_slide, 1e-12)));
        } else {
            load = 0.5 * (1 - tanh(vz / w->vd));
        }
        *nc = fs * (load * w->nc_load + (1 - load) * w->nc_unload);
    }
    *fc = w->mu_c * *nc;
}

static int fw_evaluate(void *self, const rf_eval_in *in, rf_eval_out *out, rf_error *err) {
    (void)err;
    const wedge *w = self;
    const rf_marker_state *mi = &in->markers[0], *mj = &in->markers[1];
    double dp[3], u[3], ud[3];
    sus_relative(mi, mj, dp, u, ud);
    for (int a = 0; a < 3; ++a)
        u[a] -= w->l0[a];
    const double fs = w->variable ? fmax(0.0, w->fs0 - w->ks * u[2]) : 0.0;
    double nc, fc;
    bound(w, fs, ud[2], in->states[1], &nc, &fc);
    const double v2[2] = {ud[1], ud[2]}, z[2] = {in->states[0], in->states[1]};
    double F2[2], zd[2];
    friction_eval(&w->fp, v2, z, fc, F2, zd);
    out->state_derivatives[0] = zd[0];
    out->state_derivatives[1] = zd[1];
    const double fl[3] = {0.0, -F2[0], fs - F2[1]};
    double F[3], lever[3];
    sus_mul(mi->rotation, fl, F);
    sus_cross(dp, F, lever);
    for (int a = 0; a < 3; ++a) {
        out->force_N[1][a] = F[a], out->torque_Nm[1][a] = 0;
        out->force_N[0][a] = -F[a], out->torque_Nm[0][a] = -lever[a];
    }
    if (in->want_channels) {
        double *cv = out->channel_values;
        cv[0] = fl[1], cv[1] = fl[2], cv[2] = -F2[0], cv[3] = -F2[1], cv[4] = fc, cv[5] = fs, cv[6] = nc;
        cv[7] = u[1], cv[8] = u[2];
    }
    return RF_OK;
}

const rf_element_kind suspension_friction_wedge = {
    sizeof(rf_element_kind),
    "friction_wedge",
    "friction wedge (variable or constant friction) between side frame and bolster; bristle or switching law",
    params,
    P_COUNT,
    fw_create,
    fw_destroy,
    fw_states,
    fw_channels,
    fw_evaluate,
    NULL,
    NULL,
    NULL, /* states_v2 [minor 1] */
    NULL, /* channels_v2 [minor 1] */
};
