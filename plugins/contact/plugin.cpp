// The contact plugin (railflex plugin ABI v1): element kind "wheelset" gives one wheelset its wheel-rail
// contact wrench (both wheels, tread and flange contacts) from real profiles, at its centre marker.
// C boundary: every entry catches exceptions; nothing here prints.
#include <array>
#include <cmath>
#include <cstring>
#include <memory>
#include <new>
#include <string>
#include <vector>

#include "contact_error.hpp"
#include "railflex/plugin.h"
#include "wheelset.hpp"

namespace {

using namespace rfc;

enum Param {
    P_WHEELSET,
    P_WHEEL_PROFILE,
    P_RAIL_PROFILE,
    P_WHEEL_RADIUS,
    P_GAUGE,
    P_GAUGE_HEIGHT,
    P_FLANGE_BACK,
    P_FLANGE_BACK_Y,
    P_RAIL_INCLINATION,
    P_RAIL_PROFILE_INCLINED,
    P_E,
    P_NU,
    P_G,
    P_MU,
    P_MU_FLANGE,
    P_LAW,
    P_FASTSIM_BOUND,
    P_FASTSIM_CELLS,
    P_POLACH_KA,
    P_POLACH_KS,
    P_POLACH_A,
    P_POLACH_B,
    P_DAMPING,
    P_DAMPING_RAMP,
    P_MIN_SPEED,
    P_USE_TABLES,
    P_TABLE_MIN,
    P_TABLE_MAX,
    P_TABLE_STEP,
    P_SMOOTHING,
    P_SPIN_INERTIA,
    P_COUNT
};

const rf_param_desc kParams[P_COUNT] = {
    {"wheelset", RF_PARAM_MARKER, "", 1, 0, nullptr, 0, 0,
     "marker at the wheelset centre, axes of the wheelset (y along the axle)"},
    {"wheel_profile", RF_PARAM_FILE, "", 1, 0, nullptr, 0, 0,
     "wheel profile: SIMPACK .prw or two-column table (y z, mm)"},
    {"rail_profile", RF_PARAM_FILE, "", 1, 0, nullptr, 0, 0,
     "rail profile: SIMPACK .prr or two-column table (y z, mm)"},
    {"wheel_radius_m", RF_PARAM_NUMBER, "m", 0, 0.46, nullptr, 0.1, 2.0,
     "nominal rolling radius at the wheel profile's origin"},
    {"gauge_m", RF_PARAM_NUMBER, "m", 0, 1.435, nullptr, 0.5, 2.0, "track gauge"},
    {"gauge_height_m", RF_PARAM_NUMBER, "m", 0, 0.014, nullptr, 0.0, 0.05,
     "gauge measured this far below the rail top"},
    {"flange_back_m", RF_PARAM_NUMBER, "m", 0, 1.360, nullptr, 0.5, 2.0, "distance between the flange backs"},
    {"flange_back_y_m", RF_PARAM_NUMBER, "m", 0, 0.0, nullptr, -0.2, 0.2,
     "wheel profile y of the flange back (default: the profile's minimum y)"},
    {"rail_inclination_1_in", RF_PARAM_NUMBER, "1", 0, 40.0, nullptr, 0.0, 1000.0,
     "rail inclination 1:N (0: upright rails)"},
    {"rail_profile_inclined", RF_PARAM_STRING, "", 0, 0, "auto", 0, 0,
     "yes: the rail profile already contains the inclination; no; auto: from the file's comment"},
    {"youngs_modulus_Pa", RF_PARAM_NUMBER, "Pa", 0, 210e9, nullptr, 1e9, 1e12,
     "Young's modulus of wheel and rail"},
    {"poisson_ratio", RF_PARAM_NUMBER, "1", 0, 0.28, nullptr, 0.0, 0.5, "Poisson ratio of wheel and rail"},
    {"shear_modulus_Pa", RF_PARAM_NUMBER, "Pa", 0, 82e9, nullptr, 1e9, 1e12,
     "shear modulus for the creep laws"},
    {"friction_coefficient", RF_PARAM_NUMBER, "1", 0, 0.3, nullptr, 0.0, 2.0,
     "friction coefficient of the tread contacts"},
    {"flange_friction_coefficient", RF_PARAM_NUMBER, "1", 0, 0.3, nullptr, 0.0, 2.0,
     "friction coefficient of the flange contacts (default: friction_coefficient)"},
    {"creep_law", RF_PARAM_STRING, "", 0, 0, "shen_hedrick_elkins", 0, 0,
     "kalker_linear, shen_hedrick_elkins, fastsim or polach"},
    {"fastsim_bound", RF_PARAM_STRING, "", 0, 0, "parabolic", 0, 0,
     "FASTSIM traction bound: parabolic or elliptic"},
    {"fastsim_cells", RF_PARAM_INTEGER, "1", 0, 20, nullptr, 2, 400, "FASTSIM strips and cells per strip"},
    {"polach_kA", RF_PARAM_NUMBER, "1", 0, 1.0, nullptr, 0.0, 1.0,
     "Polach reduction factor in the area of adhesion"},
    {"polach_kS", RF_PARAM_NUMBER, "1", 0, 1.0, nullptr, 0.0, 1.0,
     "Polach reduction factor in the area of slip"},
    {"polach_A", RF_PARAM_NUMBER, "1", 0, 1.0, nullptr, 0.0, 1.0,
     "Polach: friction at infinite slip velocity over mu0"},
    {"polach_B_s_per_m", RF_PARAM_NUMBER, "s/m", 0, 0.0, nullptr, 0.0, 100.0,
     "Polach: exponential friction decrease with slip velocity"},
    {"normal_damping_N_s_per_m", RF_PARAM_NUMBER, "N*s/m", 0, 0.0, nullptr, 0.0, 1e9,
     "damping on the penetration rate"},
    {"normal_damping_ramp_m", RF_PARAM_NUMBER, "m", 0, 1e-5, nullptr, 0.0, 1e-3,
     "penetration over which the normal damping grows from 0 (smoothstep): no force jump at first touch"},
    {"min_speed_m_per_s", RF_PARAM_NUMBER, "m/s", 0, 0.5, nullptr, 1e-3, 100.0,
     "floor of the speed that normalises creepages"},
    {"use_tables", RF_PARAM_BOOL, "", 0, 1, nullptr, 0, 1,
     "precomputed contact tables (true) or direct search at every evaluation"},
    {"table_min_m", RF_PARAM_NUMBER, "m", 0, -0.020, nullptr, -0.1, -1e-4,
     "table: smallest lateral shift of a wheel on its rail (inward)"},
    {"table_max_m", RF_PARAM_NUMBER, "m", 0, 0.015, nullptr, 1e-4, 0.1,
     "table: largest lateral shift of a wheel on its rail (outward)"},
    {"table_step_m", RF_PARAM_NUMBER, "m", 0, 1e-4, nullptr, 1e-6, 1e-3, "table step"},
    {"profile_smoothing_m", RF_PARAM_NUMBER, "m", 0, 1e-3, nullptr, 1e-5, 1e-2,
     "half-width of the profile smoothing for slope and curvature"},
    {"spin_inertia_kg_m2", RF_PARAM_NUMBER, "kg*m^2", 0, 0.0, nullptr, 0.0, 1e5,
     "wheelset inertia about its axle: > 0 frees the spin (internal state spin_rate); 0 holds it at V/r"},
};

const char *const kSideName[2] = {"left", "right"};
enum Channel {
    C_N,
    C_N_FLANGE,
    C_FX,
    C_FY,
    C_FZ,
    C_XI,
    C_ETA,
    C_SPIN,
    C_ANGLE,
    C_RADIUS,
    C_Y,
    C_PEN,
    C_YQ,
    C_PER_SIDE
};
struct ChannelText {
    const char *name, *unit;
    rf_channel_kind kind;
};
const ChannelText kChannelText[C_PER_SIDE] = {{"normal_force", "N", RF_KIND_FORCE},
                                              {"flange_normal_force", "N", RF_KIND_FORCE},
                                              {"longitudinal_force", "N", RF_KIND_FORCE},
                                              {"lateral_force", "N", RF_KIND_FORCE},
                                              {"vertical_force", "N", RF_KIND_FORCE},
                                              {"creep_long", "1", RF_KIND_OTHER},
                                              {"creep_lat", "1", RF_KIND_OTHER},
                                              {"spin", "1/m", RF_KIND_OTHER},
                                              {"contact_angle", "rad", RF_KIND_ANGLE},
                                              {"rolling_radius", "m", RF_KIND_DISPLACEMENT},
                                              {"contact_y", "m", RF_KIND_DISPLACEMENT},
                                              {"penetration", "m", RF_KIND_DISPLACEMENT},
                                              {"y_over_q", "1", RF_KIND_OTHER}};

struct Element {
    const rf_host_api *host = nullptr;
    const void *host_ctx = nullptr;
    std::unique_ptr<WheelsetContact> contact;
    std::vector<std::string> channel_names;
    std::vector<rf_channel_desc> channels;
    double spin_inertia_kg_m2 = 0; // > 0: the spin perturbation about V/r_c is an internal state
    bool on_rails = false;         // wheelset_on_rails: the rails are a body (marker 1), the track gives
    // wheelset_on_quasi_static_track: the rails under the wheelset are massless, held by a Kelvin element
    // (spring and damper in parallel) to ground in lateral, vertical and roll: c u' + k u = F
    // (docs/contact.md 2.14). Their displacement u = (y, z, roll) is an internal state; the rate u' solves
    // the force balance.
    bool quasi_static = false;
    double track_k[3] = {0, 0, 0}, track_c[3] = {0, 0, 0}, track_u0[3] = {0, 0, 0};
    std::vector<std::string> state_names;
    std::vector<const char *> state_name_ptrs;
    // The track seen by the wheelset depends on the frame's s and the wheelset's x in the frame only (x is
    // held for a wheelset in the C80B case): the last answer is kept and reused while both are bit-for-bit
    // the same, as in the finite-difference Jacobian's evaluations and the Newton iterations of one step
    // (each track_at samples the irregularities; the local frame needs up to 15 more for its heading). A
    // memo of a pure function of (s, x): results are identical with or without it (docs/contact.md 2.7a).
    struct TrackMemo {
        bool valid = false;
        double s_m = 0, x_m = 0;
        rf_track_point frame_tp, tp;
        bool has_local_track = false;
        LocalTrack local_track;
    } track_memo;
};

void set_error(rf_error *err, const std::string &text) {
    if (!err) return;
    std::snprintf(err->text, RF_ERROR_TEXT_LEN, "%s", text.c_str());
}

enum class Rails { rigid, body, quasi_static };
enum QsParam { Q_KY, Q_CY, Q_KZ, Q_CZ, Q_KR, Q_CR, Q_Z0, Q_COUNT };

int wheelset_create_common(const rf_element_init *init, void **self, rf_error *err, Rails rails) {
    try {
        const rf_value *v = init->values;
        const std::string prefix = std::string("element '") + init->instance_name + "': ";
        ProfileOptions po;
        po.smoothing_m = v[P_SMOOTHING].number;
        Profile wheel = read_profile(v[P_WHEEL_PROFILE].string, ProfileKind::wheel, po);
        Profile rail = read_profile(v[P_RAIL_PROFILE].string, ProfileKind::rail, po);
        TrackSetup ts;
        ts.gauge_m = v[P_GAUGE].number;
        ts.gauge_height_m = v[P_GAUGE_HEIGHT].number;
        ts.flange_back_m = v[P_FLANGE_BACK].number;
        ts.wheel_radius_m = v[P_WHEEL_RADIUS].number;
        if (v[P_FLANGE_BACK_Y].present) ts.flange_back_y_m = v[P_FLANGE_BACK_Y].number;
        ts.rail_inclination_rad =
            v[P_RAIL_INCLINATION].number > 0 ? std::atan(1.0 / v[P_RAIL_INCLINATION].number) : 0.0;
        const std::string inclined =
            v[P_RAIL_PROFILE_INCLINED].string ? v[P_RAIL_PROFILE_INCLINED].string : "auto";
        if (inclined == "yes")
            ts.rail_profile_inclined = 1;
        else if (inclined == "no")
            ts.rail_profile_inclined = 0;
        else if (inclined == "auto")
            ts.rail_profile_inclined = -1;
        else
            throw ContactError("key 'rail_profile_inclined': expected yes, no or auto, found '" + inclined +
                               "'");
        WheelsetParams wp;
        wp.material.E1_Pa = wp.material.E2_Pa = v[P_E].number;
        wp.material.nu1 = wp.material.nu2 = v[P_NU].number;
        wp.shear_modulus_Pa = v[P_G].number;
        wp.mu_tread = v[P_MU].number;
        wp.mu_flange = v[P_MU_FLANGE].present ? v[P_MU_FLANGE].number : wp.mu_tread;
        wp.law = creep_law_from_name(v[P_LAW].string ? v[P_LAW].string : "shen_hedrick_elkins");
        const std::string bound = v[P_FASTSIM_BOUND].string ? v[P_FASTSIM_BOUND].string : "parabolic";
        if (bound == "parabolic")
            wp.fastsim.bound = TractionBound::parabolic;
        else if (bound == "elliptic")
            wp.fastsim.bound = TractionBound::elliptic;
        else
            throw ContactError("key 'fastsim_bound': expected parabolic or elliptic, found '" + bound + "'");
        wp.fastsim.n_strips = wp.fastsim.n_cells = (int)v[P_FASTSIM_CELLS].number;
        wp.polach.kA = v[P_POLACH_KA].number;
        wp.polach.kS = v[P_POLACH_KS].number;
        wp.polach.A = v[P_POLACH_A].number;
        wp.polach.B_s_per_m = v[P_POLACH_B].number;
        wp.normal_damping_N_s_per_m = v[P_DAMPING].number;
        wp.normal_damping_ramp_m = v[P_DAMPING_RAMP].number;
        wp.min_speed_m_per_s = v[P_MIN_SPEED].number;
        wp.use_tables = v[P_USE_TABLES].number != 0;
        wp.table_du_min_m = v[P_TABLE_MIN].number;
        wp.table_du_max_m = v[P_TABLE_MAX].number;
        wp.table_step_m = v[P_TABLE_STEP].number;
        auto e = std::make_unique<Element>();
        e->host = init->host;
        e->host_ctx = init->host_ctx;
        e->spin_inertia_kg_m2 = v[P_SPIN_INERTIA].number;
        e->on_rails = rails == Rails::body;
        e->quasi_static = rails == Rails::quasi_static;
        if (e->quasi_static) {
            const rf_value *q = v + P_COUNT;
            e->track_k[0] = q[Q_KY].number, e->track_c[0] = q[Q_CY].number;
            e->track_k[1] = q[Q_KZ].number, e->track_c[1] = q[Q_CZ].number;
            e->track_k[2] = q[Q_KR].number, e->track_c[2] = q[Q_CR].number;
            e->track_u0[1] = q[Q_Z0].number;
        }
        if (e->spin_inertia_kg_m2 > 0) e->state_names.push_back("spin_rate");
        if (e->quasi_static)
            for (const char *n : {"rails_y", "rails_z", "rails_roll"})
                e->state_names.push_back(n);
        for (const std::string &n : e->state_names)
            e->state_name_ptrs.push_back(n.c_str());
        try {
            auto geometry = std::make_shared<WheelsetGeometry>(std::move(wheel), std::move(rail), ts, po);
            e->contact = std::make_unique<WheelsetContact>(geometry, wp);
        } catch (const ContactError &ce) {
            throw ContactError(prefix + ce.what());
        }
        for (int s = 0; s < 2; ++s)
            for (int c = 0; c < C_PER_SIDE; ++c)
                e->channel_names.push_back(std::string(kSideName[s]) + "." + kChannelText[c].name);
        if (e->quasi_static) {
            e->channel_names.push_back("rails.pos.y");
            e->channel_names.push_back("rails.pos.z");
            e->channel_names.push_back("rails.angle.roll");
        }
        for (int s = 0; s < 2; ++s)
            for (int c = 0; c < C_PER_SIDE; ++c)
                e->channels.push_back({e->channel_names[s * C_PER_SIDE + c].c_str(), kChannelText[c].unit,
                                       kChannelText[c].kind});
        if (e->quasi_static) {
            e->channels.push_back({e->channel_names[2 * C_PER_SIDE].c_str(), "m", RF_KIND_DISPLACEMENT});
            e->channels.push_back({e->channel_names[2 * C_PER_SIDE + 1].c_str(), "m", RF_KIND_DISPLACEMENT});
            e->channels.push_back({e->channel_names[2 * C_PER_SIDE + 2].c_str(), "rad", RF_KIND_ANGLE});
        }
        *self = e.release();
        return RF_OK;
    } catch (const std::exception &ex) {
        set_error(err, ex.what());
        return RF_FATAL;
    } catch (...) {
        set_error(err, "contact.wheelset: unknown error in create");
        return RF_FATAL;
    }
}

int wheelset_create(const rf_element_init *init, void **self, rf_error *err) {
    return wheelset_create_common(init, self, err, Rails::rigid);
}
int wheelset_on_rails_create(const rf_element_init *init, void **self, rf_error *err) {
    return wheelset_create_common(init, self, err, Rails::body);
}
int wheelset_on_quasi_static_track_create(const rf_element_init *init, void **self, rf_error *err) {
    return wheelset_create_common(init, self, err, Rails::quasi_static);
}

void wheelset_destroy(void *self) {
    delete static_cast<Element *>(self);
}

// With spin_inertia_kg_m2 > 0 the element integrates the wheelset's spin about its axle (the host's bodies
// carry no spin): state spin_rate = pitch rate relative to V/r_c, J d(spin_rate)/dt = (contact torque).axle
// - J a / r_c (a: the frame's acceleration, ABI 1.4). With 0 the spin is held at V(t)/r_c: the rails then
// give no torque for its changes (the prescribed motion supplies J a / r_c).
// wheelset_on_quasi_static_track adds the rails' displacement rails_y, rails_z (m) and rails_roll (rad).
int wheelset_states(void *self, size_t *n, const char *const **names, double *initial, size_t capacity) {
    Element *e = static_cast<Element *>(self);
    *n = e->state_names.size();
    *names = *n ? e->state_name_ptrs.data() : nullptr;
    if (initial && capacity >= *n) {
        size_t i = 0;
        if (e->spin_inertia_kg_m2 > 0) initial[i++] = 0.0;
        if (e->quasi_static)
            for (int k = 0; k < 3; ++k)
                initial[i++] = e->track_u0[k];
    }
    return RF_OK;
}

int wheelset_channels(void *self, size_t *n, const rf_channel_desc **out) {
    Element *e = static_cast<Element *>(self);
    *n = e->channels.size();
    *out = e->channels.data();
    return RF_OK;
}

int wheelset_evaluate(void *self, const rf_eval_in *in, rf_eval_out *out, rf_error *err) {
    try {
        Element *e = static_cast<Element *>(self);
        const rf_marker_state &m_abs = in->markers[0];
        // wheelset_on_rails: the wheelset seen from the rails' body (marker 1: at the track centre line and
        // rail-top level when undeflected, co-moving with the wheelset), so that the rails' displacement,
        // rotation and velocity enter every gap and creepage; the reaction goes to the rails (below).
        rf_marker_state m = m_abs;
        Eigen::Matrix3d Rr = Eigen::Matrix3d::Identity();
        Eigen::Vector3d pr = Eigen::Vector3d::Zero(), arm = Eigen::Vector3d::Zero();
        // Both: the rails' pose (pr, Rr) and velocity (vr, wr_) in the frame; the wheelset relative to them.
        Eigen::Vector3d vr = Eigen::Vector3d::Zero(), wr_ = Eigen::Vector3d::Zero();
        const bool rails_move = e->on_rails || e->quasi_static;
        const size_t rails_state = e->spin_inertia_kg_m2 > 0 ? 1 : 0; // quasi_static: first rails state
        if (e->on_rails) {
            const rf_marker_state &r = in->markers[1];
            for (int a = 0; a < 3; ++a)
                for (int b = 0; b < 3; ++b)
                    Rr(a, b) = r.rotation[3 * a + b];
            pr = Eigen::Vector3d(r.position_m[0], r.position_m[1], r.position_m[2]);
            vr = Eigen::Vector3d(r.velocity_m_per_s[0], r.velocity_m_per_s[1], r.velocity_m_per_s[2]);
            wr_ = Eigen::Vector3d(r.angular_velocity_rad_per_s[0], r.angular_velocity_rad_per_s[1],
                                  r.angular_velocity_rad_per_s[2]);
        } else if (e->quasi_static) {
            // The massless rails' marker: under the wheelset centre (the same x), at the track centre line
            // and rail-top level plus the displacement u; rotated by the roll u[2] about x (Rx).
            const double *u = in->states + rails_state;
            pr = Eigen::Vector3d(m_abs.position_m[0], u[0], u[1]);
            const double cr = std::cos(u[2]), sr = std::sin(u[2]);
            Rr << 1, 0, 0, 0, cr, -sr, 0, sr, cr;
        }
        // The wheelset's velocity and rates relative to the rails, in their axes (a function of the rails'
        // velocity: the quasi-static track solves for it below).
        const Eigen::Vector3d vw(m_abs.velocity_m_per_s[0], m_abs.velocity_m_per_s[1],
                                 m_abs.velocity_m_per_s[2]),
            ww(m_abs.angular_velocity_rad_per_s[0], m_abs.angular_velocity_rad_per_s[1],
               m_abs.angular_velocity_rad_per_s[2]);
        auto relative_rates = [&](const Eigen::Vector3d &v_rails, const Eigen::Vector3d &w_rails,
                                  Eigen::Vector3d &vl, Eigen::Vector3d &wl) {
            vl = Rr.transpose() * (vw - v_rails - w_rails.cross(arm));
            wl = Rr.transpose() * (ww - w_rails);
        };
        if (rails_move) {
            const Eigen::Vector3d c(m_abs.position_m[0], m_abs.position_m[1], m_abs.position_m[2]);
            arm = c - pr;
            const Eigen::Vector3d cl = Rr.transpose() * arm + Eigen::Vector3d(pr.x(), 0, 0);
            Eigen::Vector3d vl, wl;
            relative_rates(vr, wr_, vl, wl);
            Eigen::Matrix3d Rw;
            for (int a = 0; a < 3; ++a)
                for (int b = 0; b < 3; ++b)
                    Rw(a, b) = m_abs.rotation[3 * a + b];
            const Eigen::Matrix3d Rl = Rr.transpose() * Rw;
            for (int a = 0; a < 3; ++a) {
                m.position_m[a] = cl[a];
                m.velocity_m_per_s[a] = vl[a];
                m.angular_velocity_rad_per_s[a] = wl[a];
                for (int b = 0; b < 3; ++b)
                    m.rotation[3 * a + b] = Rl(a, b);
            }
        }
        // The frame's own track (its rotation) at s, and the track under the wheelset at s + x.
        const double x = m.position_m[0];
        Element::TrackMemo &tm = e->track_memo;
        if (!(tm.valid && tm.s_m == in->s_m && tm.x_m == x)) {
            tm.valid = false;
            std::memset(&tm.frame_tp, 0, sizeof tm.frame_tp);
            std::memset(&tm.tp, 0, sizeof tm.tp);
            if (int rc = e->host->track_at(e->host_ctx, in->s_m, &tm.frame_tp, err); rc != 0) return rc;
            if (int rc = e->host->track_at(e->host_ctx, in->s_m + x, &tm.tp, err); rc != 0) return rc;
            tm.has_local_track = x != 0.0 || tm.tp.cant_rad != tm.frame_tp.cant_rad;
            if (tm.has_local_track) {
                int heading_rc = 0;
                auto heading_at = [&](double u) {
                    if (u == 0.0) return tm.frame_tp.heading_rad;
                    if (u == x) return tm.tp.heading_rad;
                    rf_track_point q;
                    std::memset(&q, 0, sizeof q);
                    if (heading_rc == 0) heading_rc = e->host->track_at(e->host_ctx, in->s_m + u, &q, err);
                    return q.heading_rad;
                };
                tm.local_track = local_track(x, tm.frame_tp.cant_rad, heading_at, tm.tp.curvature_1_per_m,
                                             tm.tp.cant_rad, tm.tp.dcant_ds_rad_per_m);
                if (heading_rc != 0) return heading_rc;
            }
            tm.s_m = in->s_m, tm.x_m = x, tm.valid = true;
        }
        const rf_track_point &frame_tp = tm.frame_tp, &tp = tm.tp;
        WheelsetInput wi;
        wi.pose.centre = Eigen::Vector3d(m.position_m[0], m.position_m[1], m.position_m[2]);
        for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 3; ++c)
                wi.pose.rotation(r, c) = m.rotation[3 * r + c];
        wi.velocity = Eigen::Vector3d(m.velocity_m_per_s[0], m.velocity_m_per_s[1], m.velocity_m_per_s[2]);
        wi.angular_velocity =
            Eigen::Vector3d(m.angular_velocity_rad_per_s[0], m.angular_velocity_rad_per_s[1],
                            m.angular_velocity_rad_per_s[2]);
        const bool free_spin = e->spin_inertia_kg_m2 > 0;
        if (free_spin) wi.angular_velocity += in->states[0] * wi.pose.rotation.col(1);
        wi.speed_m_per_s = in->speed_m_per_s;
        wi.curvature_1_per_m = frame_tp.curvature_1_per_m;
        wi.cant_rad = frame_tp.cant_rad;
        wi.dcant_ds_rad_per_m = frame_tp.dcant_ds_rad_per_m;
        if (tm.has_local_track) {
            wi.local_track = tm.local_track;
            wi.has_local_track = true;
        }
        for (int s = 0; s < 2; ++s) {
            wi.rails.lateral_m[s] = tp.rail_lateral_m[s];
            wi.rails.vertical_m[s] = tp.rail_vertical_m[s];
            wi.rail_lateral_ds[s] = tp.rail_lateral_ds[s];
            wi.rail_vertical_ds[s] = tp.rail_vertical_ds[s];
        }
        WheelsetResult wr;
        Eigen::Vector3d F, T, Tr;
        // The wrench from one result: the axle torque split off for the spin state (the host's body has no
        // spin to receive it), back to the frame's axes, and the rails' reaction moved from the wheelset
        // centre to their marker: -F and -T - (c - p_r) x F.
        auto wrench = [&](const WheelsetResult &r, double *t_axle_out) {
            F = r.force, T = r.torque;
            if (free_spin) {
                const Eigen::Vector3d axle = wi.pose.rotation.col(1);
                const double t_axle = T.dot(axle);
                *t_axle_out = t_axle;
                T -= t_axle * axle;
            }
            if (rails_move) {
                F = Rr * F;
                T = Rr * T;
                Tr = -T - arm.cross(F);
            }
        };
        double t_axle = 0;
        Eigen::Vector3d qs_u = Eigen::Vector3d::Zero();
        if (!e->quasi_static) {
            e->contact->evaluate(wi, wr);
            wrench(wr, &t_axle);
        } else {
            // Massless rails: the force balance c u' + k u = (reaction on the rails) in y, z and roll is
            // solved for the rate u' (Newton, a chord iteration on a finite-difference Jacobian). The
            // geometry depends on the positions only and is located once; each iterate costs the contacts'
            // forces. Started from u' = 0 every time, so the result is a function of the inputs alone.
            const double *u = in->states + rails_state;
            WheelsetLocation loc;
            e->contact->locate(wi, loc);
            const Eigen::Vector3d spin = free_spin ? Eigen::Vector3d(in->states[0] * wi.pose.rotation.col(1))
                                                   : Eigen::Vector3d::Zero();
            auto residual = [&](const Eigen::Vector3d &w) {
                Eigen::Vector3d vl, wl;
                relative_rates(Eigen::Vector3d(0, w[0], w[1]), Eigen::Vector3d(w[2], 0, 0), vl, wl);
                e->contact->forces(loc, vl, wl + spin, wr);
                wrench(wr, &t_axle);
                // The support's force on the rails plus the contact's reaction (-F, Tr).
                return Eigen::Vector3d(-F.y() - e->track_k[0] * u[0] - e->track_c[0] * w[0],
                                       -F.z() - e->track_k[1] * u[1] - e->track_c[1] * w[1],
                                       Tr.x() - e->track_k[2] * u[2] - e->track_c[2] * w[2]);
            };
            Eigen::Vector3d w = Eigen::Vector3d::Zero(), r = residual(w);
            Eigen::Matrix3d J;
            Eigen::PartialPivLU<Eigen::Matrix3d> lu;
            bool converged = false;
            for (int it = 0; it < 40 && !converged; ++it) {
                if (it % 10 == 0) { // the Jacobian at the current iterate (again after 10 chord steps)
                    for (int j = 0; j < 3; ++j) {
                        Eigen::Vector3d wj = w;
                        const double h = 1e-7 * (1.0 + std::fabs(w[j]) * 1e3);
                        wj[j] += h;
                        J.col(j) = (residual(wj) - r) / h;
                    }
                    lu.compute(J);
                }
                const Eigen::Vector3d dw = -lu.solve(r);
                w += dw;
                r = residual(w);
                // Converged when the last update is below 1e-12 m/s (rad/s) plus 1e-10 of the rate: far
                // below the changes of u' the integrator's finite differences make (1e-8 relative).
                converged = true;
                for (int j = 0; j < 3; ++j)
                    converged = converged && std::fabs(dw[j]) <= 1e-12 + 1e-10 * std::fabs(w[j]);
            }
            if (!converged || !r.allFinite())
                throw ContactError(
                    "quasi-static track: the rails' force balance did not converge (residual " +
                    std::to_string(r.norm()) + " N)");
            for (int j = 0; j < 3; ++j)
                out->state_derivatives[rails_state + j] = w[j];
            qs_u = Eigen::Vector3d(u[0], u[1], u[2]);
        }
        if (free_spin) {
            // J (d(V/r_c)/dt + d(spin_rate)/dt) = t_axle: the nominal spin V/r_c follows the frame's speed
            // profile, so the perturbation's rate loses a/r_c while the frame accelerates
            // (docs/contact.md 2.15).
            double rate = t_axle / e->spin_inertia_kg_m2;
            const double a = e->host->abi_minor >= 4 ? in->accel_m_per_s2 : 0.0;
            if (a != 0) rate -= a / e->contact->spin_radius_m();
            out->state_derivatives[0] = rate;
        }
        if (e->on_rails)
            for (int k = 0; k < 3; ++k) {
                out->force_N[1][k] = -F[k];
                out->torque_Nm[1][k] = Tr[k];
            }
        for (int k = 0; k < 3; ++k) {
            out->force_N[0][k] = F[k];
            out->torque_Nm[0][k] = T[k];
        }
        if (in->want_channels && out->channel_values) {
            for (int s = 0; s < 2; ++s) {
                double *cv = out->channel_values + s * C_PER_SIDE;
                // Sums over the wheel's contacts; creepages and geometry of the most loaded one.
                Eigen::Vector3d F = Eigen::Vector3d::Zero();
                double n_all = 0, n_flange = 0, pen = 0;
                const ContactResult *main = &wr.contact[s][0];
                for (const ContactResult &r : wr.contact[s]) {
                    F += r.force;
                    n_all += r.normal_force_N;
                    if (r.flange) n_flange += r.normal_force_N;
                    pen = std::fmax(pen, r.penetration_m);
                    if (r.normal_force_N > main->normal_force_N) main = &r;
                }
                cv[C_N] = n_all;
                cv[C_N_FLANGE] = n_flange;
                cv[C_FX] = F.x();
                cv[C_FY] = F.y();
                cv[C_FZ] = F.z();
                cv[C_XI] = main->xi;
                cv[C_ETA] = main->eta;
                cv[C_SPIN] = main->spin_1_per_m;
                cv[C_ANGLE] = main->contact_angle_rad;
                cv[C_RADIUS] = main->rolling_radius_m;
                cv[C_Y] = main->point.y();
                cv[C_PEN] = pen;
                // Derailment quotient Y/Q with Y the lateral force on the rail (outward positive); forces,
                // creepages and contact positions are in the local track axes under the wheelset.
                const double sigma = s == 0 ? 1.0 : -1.0;
                cv[C_YQ] = F.z() > 0 ? -sigma * F.y() / F.z() : 0.0;
            }
            if (e->quasi_static)
                for (int k = 0; k < 3; ++k)
                    out->channel_values[2 * C_PER_SIDE + k] = qs_u[k];
        }
        return RF_OK;
    } catch (const ContactError &ce) {
        set_error(err, std::string("contact.wheelset: ") + ce.what());
        return RF_RECOVERABLE;
    } catch (const std::exception &ex) {
        set_error(err, std::string("contact.wheelset: ") + ex.what());
        return RF_FATAL;
    } catch (...) {
        set_error(err, "contact.wheelset: unknown error in evaluate");
        return RF_FATAL;
    }
}

const rf_element_kind kWheelset = {sizeof(rf_element_kind),
                                   "wheelset",
                                   "wheel-rail contact of one wheelset: profiles, Hertz normal force, creep "
                                   "forces (SHE, Kalker, FASTSIM, Polach)",
                                   kParams,
                                   P_COUNT,
                                   wheelset_create,
                                   wheelset_destroy,
                                   wheelset_states,
                                   wheelset_channels,
                                   wheelset_evaluate,
                                   nullptr,
                                   nullptr,
                                   nullptr,  // states_v2 [minor 1]
                                   nullptr}; // channels_v2 [minor 1]
// wheelset_on_rails: the same parameters and one more marker, the rails' body.
const std::array<rf_param_desc, P_COUNT + 1> kParamsRails = [] {
    std::array<rf_param_desc, P_COUNT + 1> a{};
    for (int i = 0; i < P_COUNT; ++i)
        a[i] = kParams[i];
    a[P_COUNT] = {"rails",
                  RF_PARAM_MARKER,
                  "",
                  1,
                  0,
                  nullptr,
                  0,
                  0,
                  "marker on the rails' body (track centre line, rail-top level when undeflected)"};
    return a;
}();
const rf_element_kind kWheelsetOnRails = {
    sizeof(rf_element_kind),
    "wheelset_on_rails",
    "wheelset contact on rails that give: the rails are a co-moving body "
    "(track mass on its support), which takes the contact's reaction",
    kParamsRails.data(),
    P_COUNT + 1,
    wheelset_on_rails_create,
    wheelset_destroy,
    wheelset_states,
    wheelset_channels,
    wheelset_evaluate,
    nullptr,
    nullptr,
    nullptr,  // states_v2 [minor 1]
    nullptr}; // channels_v2 [minor 1]
// wheelset_on_quasi_static_track: the same parameters and the Kelvin elements of the massless rails.
const std::array<rf_param_desc, P_COUNT + Q_COUNT> kParamsQs = [] {
    std::array<rf_param_desc, P_COUNT + Q_COUNT> a{};
    for (int i = 0; i < P_COUNT; ++i)
        a[i] = kParams[i];
    a[P_COUNT + Q_KY] = {"track_lateral_k_N_per_m",
                         RF_PARAM_NUMBER,
                         "N/m",
                         1,
                         0,
                         nullptr,
                         0.0,
                         1e12,
                         "lateral stiffness of the track under the wheelset (both rails)"};
    a[P_COUNT + Q_CY] = {"track_lateral_c_N_s_per_m",
                         RF_PARAM_NUMBER,
                         "N*s/m",
                         1,
                         0,
                         nullptr,
                         1.0,
                         1e12,
                         "lateral damping of the track (> 0: the massless rails' rate follows from it)"};
    a[P_COUNT + Q_KZ] = {"track_vertical_k_N_per_m",
                         RF_PARAM_NUMBER,
                         "N/m",
                         1,
                         0,
                         nullptr,
                         0.0,
                         1e12,
                         "vertical stiffness of the track under the wheelset (both rails)"};
    a[P_COUNT + Q_CZ] = {
        "track_vertical_c_N_s_per_m",         RF_PARAM_NUMBER, "N*s/m", 1, 0, nullptr, 1.0, 1e12,
        "vertical damping of the track (> 0)"};
    a[P_COUNT + Q_KR] = {"track_roll_k_Nm_per_rad",
                         RF_PARAM_NUMBER,
                         "N*m/rad",
                         1,
                         0,
                         nullptr,
                         0.0,
                         1e12,
                         "roll stiffness of the rail pair about the track centre line"};
    a[P_COUNT + Q_CR] = {
        "track_roll_c_Nm_s_per_rad",          RF_PARAM_NUMBER, "N*m*s/rad", 1, 0, nullptr, 1.0, 1e12,
        "roll damping of the rail pair (> 0)"};
    a[P_COUNT + Q_Z0] = {"track_initial_z_m",
                         RF_PARAM_NUMBER,
                         "m",
                         0,
                         0.0,
                         nullptr,
                         -0.1,
                         0.1,
                         "the rails' initial vertical displacement (the static deflection -W/k for a start "
                         "at rest)"};
    return a;
}();
const rf_element_kind kWheelsetOnQsTrack = {sizeof(rf_element_kind),
                                            "wheelset_on_quasi_static_track",
                                            "wheelset contact on massless rails held by Kelvin elements (c "
                                            "u' + k u = F) in lateral, vertical and roll: "
                                            "the track's stiffness and damping without its mass",
                                            kParamsQs.data(),
                                            P_COUNT + Q_COUNT,
                                            wheelset_on_quasi_static_track_create,
                                            wheelset_destroy,
                                            wheelset_states,
                                            wheelset_channels,
                                            wheelset_evaluate,
                                            nullptr,
                                            nullptr,
                                            nullptr,  // states_v2 [minor 1]
                                            nullptr}; // channels_v2 [minor 1]
const rf_element_kind *const kKinds[] = {&kWheelset, &kWheelsetOnRails, &kWheelsetOnQsTrack};
const rf_plugin_desc kPlugin = {RF_ABI_MAJOR,
                                RF_ABI_MINOR,
                                sizeof(rf_plugin_desc),
                                "contact",
                                "1.0.0",
                                "wheel-rail contact: profiles, contact geometry, Hertz, creep laws",
                                kKinds,
                                3};

} // namespace

RF_PLUGIN_EXPORT const rf_plugin_desc *railflex_plugin_entry_v1(const rf_host_api *host, rf_error *err) {
    if (!host || host->abi_major != RF_ABI_MAJOR) {
        set_error(err, "contact: host ABI major differs from the plugin's");
        return nullptr;
    }
    return &kPlugin;
}
