// The assembled model: rigid bodies in generalized coordinates relative to the track-following frame,
// markers on them, force elements from plugins, joints kept as constraints (IDA). It evaluates the
// equations of motion of the paper's eq. (1) for the integrators, without constraints (ODE form) or with
// them (the DAE form of eqs. (1)-(2), see solver_ida.cpp).
#pragma once
#include <cmath>
#include <memory>
#include <string>
#include <vector>
#include "railflex/case.hpp"
#include "railflex/plugins.hpp"
#include "railflex/rotation.hpp"

namespace rf {

// A body provided by a plugin (ABI 1.2): the kind, its instance, its parameter values and its elastic
// coordinates (see plugin.h, "Bodies provided by a plugin").
struct PluginBody {
    const rf_body_kind *kind = nullptr;
    void *self = nullptr;
    std::vector<rf_value> values;
    std::vector<std::string> strings;
    std::vector<std::vector<double>> arrays;
    size_t n_elastic = 0;
    std::vector<std::string> coord_names;
    std::vector<double> q0, qd0;
    std::vector<rf_channel_desc> channels;
    size_t chan_offset = 0;            // of its channels in the model's channel list
    std::vector<double> M, f, Q, udot; // scratch: (6+n)^2, 6+n, 6+n, 6+n
    bool static_start = false;         // elastic_start = "static": q0 solved at model build (plugin_body.cpp)
    int static_iterations = 0;         // its Newton iterations, and the elastic accelerations' norm
    double static_residual0 = 0, static_residual = 0; // before and after
    ~PluginBody();
};

struct Body {
    BodySpec spec;
    int coord[6]; // index of each Cardan/position coordinate in q, or -1 when it is held fixed
    double q_fixed[6];
    PluginBody *plugin = nullptr; // owned by the Model; null for a rigid body
    int elastic_coord = -1;       // index of the first elastic coordinate in q (plugin bodies)
};

struct Marker {
    std::string name;
    int body; // -1 ground
    double p_local[3];
    M3 R_local;
    int32_t node = -1; // on a plugin body: the node's index in the body kind
};

struct Element {
    std::string name, type;
    const rf_element_kind *kind = nullptr;
    void *self = nullptr;
    std::vector<rf_value> values;
    std::vector<std::string> strings;        // storage for string values
    std::vector<std::vector<double>> arrays; // storage for array values
    std::vector<int> markers;                // model marker indices, in MARKER-parameter order
    size_t n_states = 0, state_offset = 0;   // offset into y
    std::vector<std::string> state_names;
    std::vector<rf_channel_desc> channels;
    bool has_jacobian() const;
};

struct Joint {
    std::string name;
    int marker_i, marker_j;
};

struct ChannelInfo {
    std::string name, unit;
    rf_channel_kind kind;
};

// Frame quantities at one instant (see model.cpp for their derivation).
struct FrameState {
    rf_track_point track;
    double omega[3], domega[3], accel_origin[3], gravity[3]; // in frame axes
};

class Model {
  public:
    Model(const Case &c, PluginRegistry &plugins);
    ~Model();
    Model(const Model &) = delete;
    Model &operator=(const Model &) = delete;

    const Case &spec() const { return case_; }
    size_t n_q() const { return n_q_; }
    size_t n_y() const { return 2 * n_q_ + n_states_; }
    size_t n_constraints() const { return 3 * joints_.size(); }
    const std::vector<Body> &bodies() const { return bodies_; }
    const std::vector<std::unique_ptr<Element>> &elements() const { return elements_; }
    std::string state_name(size_t i) const;
    void initial_state(double *y) const;
    // The frame along the route ([frame]'s profile): s(t), v(t), dv/dt.
    double distance_at(double t) const { return case_.frame.distance_at(t); }
    double speed_at(double t) const { return case_.frame.speed_at(t); }
    double accel_at(double t) const { return case_.frame.accel_at(t); }
    // The integrator runs from t_from up to the next corner of the ramp (solver.cpp stops and restarts
    // there): from now on the frame's dv/dt is that of the phase after t_from, also at the interval's end (a
    // corner belongs to the phase being integrated, so no step sees the jump). Without a call: accel_at(t).
    void set_frame_interval(double t_from);

    // dy/dt = f(t, y). 0 ok, > 0 recoverable, < 0 fatal; last_error() says why.
    int rhs(double t, const double *y, double *ydot);
    // The same, also filling channel values (for output at one instant).
    int outputs(double t, const double *y, double *channel_values);
    const std::vector<ChannelInfo> &channels() const { return channels_; }

    // Which entries of y each equation of dy/dt may depend on (for the sparse Jacobian).
    std::vector<std::vector<int>> dependency_pattern() const;
    // For each entry of y, the elements (indices into elements()) that read it: those with a marker on the
    // entry's body, or whose own state it is. An element reads nothing else but time (plugin.h: evaluate is
    // a pure function of time, its markers' kinematics and its states).
    std::vector<std::vector<int>> column_elements() const;
    // The right-hand side for finite differences: only the elements with evaluate_element[i] != 0 are
    // called; every other element's wrench and state derivatives are those of the last full rhs() (or
    // outputs()) at (t, y_base), which must be where the caller perturbs from (base_is() says whether it
    // is). The bodies' equations are all evaluated. With the mask all ones it is rhs().
    int rhs_partial(double t, const double *y, double *ydot, const std::vector<char> &evaluate_element);
    bool base_is(double t, const double *y) const;
    bool analytic_jacobian_available(std::string &why_not) const;
    // d(dy/dt)/dy from the elements' Jacobians, as (row, col, value) added to `entries`.
    int analytic_jacobian(double t, const double *y, std::vector<int> &rows, std::vector<int> &cols,
                          std::vector<double> &vals);

    // Constraints (joints): g(q) = 0, and the generalized mass blocks for the DAE form.
    void constraints(const double *q, double *g);
    // dg/dq, n_constraints x n_q row-major, exact: d(R p)/dq_k = (R E_k) x (R p).
    void constraint_jacobian(const double *q, double *G);
    // Generalized mass matrix of the free coordinates, as dense blocks per body: m I and E^T J E.
    void mass_matrix(const double *q, std::vector<int> &rows, std::vector<int> &cols,
                     std::vector<double> &vals);

    // Co-simulated elements (plugin.h minor 3): their common macro step (0 when there are none; the model
    // refuses differing steps at construction), and the commit at an accepted boundary.
    double macro_step_s() const { return macro_step_s_; }
    int commit(double t, const double *y);

    const std::string &last_error() const { return last_error_; }
    size_t n_plugin_bodies() const { return plugin_bodies_.size(); }
    int track_at(double s, rf_track_point *out, rf_error *err);
    double gravity() const { return case_.gravity_m_per_s2; }

  private:
    struct Kin { // kinematics of one body at one instant
        double q[6], u[6];
        M3 R, E;
        bool rotation_valid = false;                // R and E belong to q[3..5]
        double w_rel_body[3];                       // angular velocity relative to the frame, body axes
        const double *qe = nullptr, *qed = nullptr; // elastic coordinates and rates (plugin bodies)
        rf_body_state bs;                           // plugin bodies: the state handed to the kind
    };
    int evaluate(double t, const double *y, double *ydot, double *channel_values,
                 const std::vector<char> *evaluate_element = nullptr);
    void body_kinematics(const double *y, std::vector<Kin> &kin) const;
    struct ElementOutputs;
    int accumulate_element(double t, const Element &e, size_t nm, ElementOutputs *keep = nullptr);
    int replay_element(double t, const Element &e, size_t nm, const ElementOutputs &b);
    void plugin_body_states(const FrameState &fs, std::vector<Kin> &kin) const;
    int marker_state(const Marker &m, const std::vector<Kin> &kin, rf_marker_state &out) const;
    int frame_state(double t, FrameState &fs);
    // What an element's operations get at time t: the frame's s, v, dv/dt and the element's inputs.
    rf_eval_in eval_in(double t, const rf_marker_state *markers, size_t n_markers, const double *states,
                       int want_channels) const;
    void build_element(const ElementSpec &es, PluginRegistry &plugins);
    void build_plugin_body(Body &b, PluginRegistry &plugins);
    void
    start_plugin_bodies_static(); // elastic_start = "static" (plugin_body.cpp), the constructor's last step
    // Reads the declared parameters of a kind from its table (markers resolved when `markers` is given).
    void read_params(TableReader &t, const rf_param_desc *params, size_t n, std::vector<rf_value> &values,
                     std::vector<std::string> &strings, std::vector<std::vector<double>> &arrays,
                     std::vector<int> *markers, const std::string &owner);
    int plugin_body_equations(double t, size_t bi, const FrameState &fs, double *ydot, double *chan);

    Case case_;
    std::vector<Body> bodies_;
    std::vector<std::unique_ptr<PluginBody>> plugin_bodies_;
    std::vector<Marker> markers_;
    std::vector<std::unique_ptr<Element>> elements_; // stable addresses: plugins keep string values
    std::vector<Joint> joints_;
    std::vector<ChannelInfo> channels_;
    size_t n_q_ = 0, n_states_ = 0;
    int track_element_ = -1;
    double frame_accel_phase_ = NAN; // set_frame_interval's dv/dt; NaN: accel_at(t)
    double frame_accel(double t) const {
        return std::isnan(frame_accel_phase_) ? accel_at(t) : frame_accel_phase_;
    }
    size_t frame_chan_offset_ = 0; // frame.s, frame.speed, frame.accel: the last three channels
    double macro_step_s_ = 0;
    std::string last_error_;
    // scratch
    std::vector<Kin> kin_;
    std::vector<double> force_, torque_;
    std::vector<rf_marker_state> mstate_;
    std::vector<double> eforce_, etorque_;
    // The last full evaluation's element outputs (for rhs_partial): per element its wrenches and state
    // derivatives, and where it was taken.
    struct ElementOutputs {
        std::vector<double> force, torque, dstates;
        std::vector<double> body_force, body_torque; // per marker, as added to its body (accumulate_element)
    };
    std::vector<ElementOutputs> base_outputs_;
    double base_t_ = 0;
    std::vector<double> base_y_;
    bool base_valid_ = false;
    // The last frame_state and its time (frame_state is a pure function of t).
    FrameState frame_memo_{};
    double frame_memo_t_ = 0;
    bool frame_memo_valid_ = false;
};

} // namespace rf
