// The equations of motion (assembly: model_build.cpp; Jacobian and joints: model_jacobian.cpp).
// Bodies move relative to the track-following frame F, whose origin runs along the route at the frame
// speed v, turning with the route's curvature and rolling with its cant. For a body's centre of mass at
// r (frame axes), Newton's law in the moving frame reads
//   m (r'' + a_O + 2 w x r' + w' x r + w x (w x r)) = F + m g            (Shabana 2005, eq. 2.180)
// and its rotation, with absolute angular velocity w_abs = R^T w + E q_rot' (body axes), follows Euler's
// equations J w_abs' + w_abs x J w_abs = T projected on the partial angular velocities E_k of the free
// Cardan angles (Kane's method; Kane & Levinson 1985, ch. 6), which also holds when some angles are fixed.
#include "railflex/model.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <set>
#include "util.hpp"

namespace rf {

void Model::initial_state(double *y) const {
    for (const auto &b : bodies_) {
        const BodySpec &s = b.spec;
        // Angle rates from the given angular velocity (relative to the frame, body axes): E rates = w.
        M3 E = cardan_rate_matrix(s.orientation_rad[0], s.orientation_rad[1]);
        double w[3] = {s.angular_velocity_rad_per_s[0], s.angular_velocity_rad_per_s[1],
                       s.angular_velocity_rad_per_s[2]};
        double ct = cos(s.orientation_rad[1]);
        double cf = cos(s.orientation_rad[0]), sf = sin(s.orientation_rad[0]);
        double rates[3];
        rates[2] = (sf * w[1] + cf * w[2]) / ct;
        rates[1] = cf * w[1] - sf * w[2];
        rates[0] = w[0] + sin(s.orientation_rad[1]) * rates[2];
        (void)E;
        double q0[6] = {s.position_m[0],      s.position_m[1],      s.position_m[2],
                        s.orientation_rad[0], s.orientation_rad[1], s.orientation_rad[2]};
        double u0[6] = {s.velocity_m_per_s[0],
                        s.velocity_m_per_s[1],
                        s.velocity_m_per_s[2],
                        rates[0],
                        rates[1],
                        rates[2]};
        for (int k = 0; k < 6; ++k)
            if (b.coord[k] >= 0) {
                y[b.coord[k]] = q0[k];
                y[n_q_ + b.coord[k]] = u0[k];
            }
        if (b.plugin)
            for (size_t j = 0; j < b.plugin->n_elastic; ++j) {
                y[b.elastic_coord + j] = b.plugin->q0[j];
                y[n_q_ + b.elastic_coord + j] = b.plugin->qd0[j];
            }
    }
    for (const auto &e : elements_)
        for (size_t i = 0; i < e->n_states; ++i)
            y[2 * n_q_ + e->state_offset + i] = e->arrays.back()[i];
}

void Model::body_kinematics(const double *y, std::vector<Kin> &kin) const {
    for (size_t i = 0; i < bodies_.size(); ++i) {
        const Body &b = bodies_[i];
        Kin &k = kin[i];
        const double angles_before[3] = {k.q[3], k.q[4], k.q[5]};
        for (int c = 0; c < 6; ++c) {
            k.q[c] = b.coord[c] >= 0 ? y[b.coord[c]] : b.q_fixed[c];
            k.u[c] = b.coord[c] >= 0 ? y[n_q_ + b.coord[c]] : 0.0;
        }
        // R and E are functions of the angles alone: kept while they are bit for bit the same (the other
        // bodies' columns of the finite-difference Jacobian, the Newton iterations' unchanged bodies).
        if (!k.rotation_valid || angles_before[0] != k.q[3] || angles_before[1] != k.q[4] ||
            angles_before[2] != k.q[5]) {
            k.R = cardan_rotation(k.q[3], k.q[4], k.q[5]);
            k.E = cardan_rate_matrix(k.q[3], k.q[4]);
            k.rotation_valid = true;
        }
        mul(k.E, k.u + 3, k.w_rel_body);
        if (b.plugin) {
            k.qe = y + b.elastic_coord;
            k.qed = y + n_q_ + b.elastic_coord;
        }
    }
}

int Model::marker_state(const Marker &m, const std::vector<Kin> &kin, rf_marker_state &out) const {
    out.body = m.body;
    if (m.body < 0) {
        memcpy(out.position_m, m.p_local, sizeof out.position_m);
        memcpy(out.rotation, m.R_local.a, sizeof out.rotation);
        memset(out.velocity_m_per_s, 0, sizeof out.velocity_m_per_s);
        memset(out.angular_velocity_rad_per_s, 0, sizeof out.angular_velocity_rad_per_s);
        return 0;
    }
    if (m.node >= 0) { // at a node of a plugin body: the kind knows where its nodes are
        const PluginBody &pb = *bodies_[m.body].plugin;
        rf_error err;
        err.text[0] = '\0';
        int rc = pb.kind->node_state(pb.self, &kin[m.body].bs, m.node, &out, &err);
        out.body = m.body;
        return rc;
    }
    const Kin &k = kin[m.body];
    double rp[3], w[3], wxrp[3];
    mul(k.R, m.p_local, rp);
    mul(k.R, k.w_rel_body, w);
    cross(w, rp, wxrp);
    for (int c = 0; c < 3; ++c) {
        out.position_m[c] = k.q[c] + rp[c];
        out.velocity_m_per_s[c] = k.u[c] + wxrp[c];
        out.angular_velocity_rad_per_s[c] = w[c];
    }
    M3 Rm = mul(k.R, m.R_local);
    memcpy(out.rotation, Rm.a, sizeof out.rotation);
    return 0;
}

int Model::track_at(double s, rf_track_point *out, rf_error *err) {
    if (track_element_ < 0) { // straight, level, ideal track
        memset(out, 0, sizeof *out);
        out->s_m = s;
        out->gauge_m = 1.435;
        return 0;
    }
    const Element &e = *elements_[track_element_];
    return e.kind->track_eval(e.self, s, out, err);
}

// Frame kinematics. The frame's rotation is R_F = Rz(heading) Rx(-cant) (cant positive raising the right
// rail, i.e. a negative roll about x). With psi' = v*kappa and rho = -cant, rho' = -v*dcant/ds:
//   w_F = [rho', sin(rho) psi', cos(rho) psi']   (frame axes; derivative of Rz Rx, Shabana eq. 2.117)
//   a_O = a along the track plus v^2 kappa towards the curve centre: in frame axes
//         [a, cos(rho) v^2 kappa, -sin(rho) v^2 kappa]   (a = dv/dt of the [frame] profile)
//   g_F = R_F^T [0, 0, -g] = [0, -g sin(rho), -g cos(rho)]
// and, with v varying, psi'' = a kappa + v^2 dkappa/ds and rho'' = -a dcant/ds - v^2 d2cant/ds2 (the last
// zero almost everywhere: cant is at most piecewise linear along s). The terms in a are added only where
// a != 0, so that a constant-speed run computes exactly what it did before profiles existed.
int Model::frame_state(double t, FrameState &fs) {
    // A pure function of t: kept for the finite-difference Jacobian's evaluations and the Newton iterations
    // at one time (each track_at samples the irregularities).
    if (frame_memo_valid_ && t == frame_memo_t_) {
        fs = frame_memo_;
        return 0;
    }
    rf_error err;
    err.text[0] = '\0';
    double s = distance_at(t), v = speed_at(t), a = frame_accel(t);
    int rc = track_at(s, &fs.track, &err);
    if (rc != 0) {
        last_error_ = format("track at s = %.3f m: %s", s, err.text[0] ? err.text : "track_eval failed");
        return rc;
    }
    const rf_track_point &tp = fs.track;
    double rho = -tp.cant_rad, drho = -v * tp.dcant_ds_rad_per_m;
    double dpsi = v * tp.curvature_1_per_m, ddpsi = v * v * tp.dcurvature_ds_1_per_m2;
    if (a != 0) ddpsi += a * tp.curvature_1_per_m;
    double cr = cos(rho), sr = sin(rho), g = case_.gravity_m_per_s2;
    fs.omega[0] = drho;
    fs.omega[1] = sr * dpsi;
    fs.omega[2] = cr * dpsi;
    fs.domega[0] = 0; // at constant speed: cant is at most piecewise linear along s (d2cant/ds2 = 0)
    if (a != 0) fs.domega[0] = -a * tp.dcant_ds_rad_per_m;
    fs.domega[1] = cr * drho * dpsi + sr * ddpsi;
    fs.domega[2] = -sr * drho * dpsi + cr * ddpsi;
    double an = v * v * tp.curvature_1_per_m;
    fs.accel_origin[0] = a;
    fs.accel_origin[1] = cr * an;
    fs.accel_origin[2] = -sr * an;
    fs.gravity[0] = 0;
    fs.gravity[1] = -g * sr;
    fs.gravity[2] = -g * cr;
    frame_memo_ = fs, frame_memo_t_ = t, frame_memo_valid_ = true;
    return 0;
}

void Model::set_frame_interval(double t_from) {
    const FrameProfile &f = case_.frame;
    frame_accel_phase_ =
        f.ramps() && t_from >= f.ramp_start_s && t_from < f.ramp_end_s ? f.accel_m_per_s2 : 0.0;
    frame_memo_valid_ = false; // the frame's state at a corner time differs between the phases
    base_valid_ = false;
}

rf_eval_in Model::eval_in(double t, const rf_marker_state *markers, size_t n_markers, const double *states,
                          int want_channels) const {
    rf_eval_in in{t, distance_at(t), speed_at(t), markers, n_markers, states, want_channels, frame_accel(t)};
    return in;
}

int Model::rhs(double t, const double *y, double *ydot) {
    return evaluate(t, y, ydot, nullptr);
}

int Model::rhs_partial(double t, const double *y, double *ydot, const std::vector<char> &evaluate_element) {
    if (!base_valid_ || t != base_t_) {
        last_error_ = "rhs_partial without a full evaluation at the same time";
        return -1;
    }
    return evaluate(t, y, ydot, nullptr, &evaluate_element);
}

bool Model::base_is(double t, const double *y) const {
    return base_valid_ && t == base_t_ && base_y_.size() == n_y() &&
           std::memcmp(base_y_.data(), y, n_y() * sizeof(double)) == 0;
}

int Model::outputs(double t, const double *y, double *channel_values) {
    std::vector<double> ydot(n_y());
    return evaluate(t, y, ydot.data(), channel_values);
}

static bool all_finite(const double *x, size_t n) {
    for (size_t i = 0; i < n; ++i)
        if (!std::isfinite(x[i])) return false;
    return true;
}

int Model::commit(double t, const double *y) {
    body_kinematics(y, kin_);
    const double *states = y + 2 * n_q_;
    for (const auto &ep : elements_) {
        const Element &e = *ep;
        if (!kind_is_cosimulated(*e.kind)) continue;
        size_t nm = e.markers.size();
        mstate_.resize(std::max<size_t>(nm, 1));
        for (size_t i = 0; i < nm; ++i)
            marker_state(markers_[e.markers[i]], kin_, mstate_[i]);
        rf_eval_in in = eval_in(t, mstate_.data(), nm, states + e.state_offset, 0);
        rf_error err;
        err.text[0] = '\0';
        int rc = e.kind->commit(e.self, &in, &err);
        err.text[RF_ERROR_TEXT_LEN - 1] = '\0';
        if (rc != 0) {
            last_error_ = format("t = %.6f s: element '%s' (%s) failed at its macro-step commit: %s", t,
                                 e.name.c_str(), e.type.c_str(), err.text[0] ? err.text : "no message");
            return rc < 0 ? rc : -1;
        }
    }
    return 0;
}

// The load of an element at a node marker, mapped by the plugin body's node_load to its coordinates (Q).
static int load_at_node(PluginBody &pb, const rf_body_state *bs, const Marker &m, const double *force,
                        const double *torque, double t, std::string &last_error) {
    rf_error nerr;
    nerr.text[0] = '\0';
    int nrc = pb.kind->node_load(pb.self, bs, m.node, force, torque, pb.Q.data(), &nerr);
    if (nrc != 0)
        last_error = format("t = %.6f s: marker '%s': node_load failed: %s", t, m.name.c_str(), nerr.text);
    return nrc;
}

// Adds one element's wrenches (eforce_, etorque_ per marker) to its markers' bodies: the force and its
// moment about the body's centre, or through the plugin body's node_load at a node marker.
// With `keep`, each marker's contribution to its body (force, and torque with the moment) is kept there, so
// that replay_element can add it again without the lever arm.
int Model::accumulate_element(double t, const Element &e, size_t nm, ElementOutputs *keep) {
    if (keep) keep->body_force.assign(3 * nm, 0.0), keep->body_torque.assign(3 * nm, 0.0);
    for (size_t i = 0; i < nm; ++i) {
        const Marker &m = markers_[e.markers[i]];
        if (m.body < 0) continue; // the ground takes the reaction
        if (m.node >= 0) {        // a plugin body maps the load at its node to its coordinates
            if (int rc = load_at_node(*bodies_[m.body].plugin, &kin_[m.body].bs, m, &eforce_[3 * i],
                                      &etorque_[3 * i], t, last_error_))
                return rc;
            continue;
        }
        const Kin &k = kin_[m.body];
        double rp[3], mom[3];
        mul(k.R, m.p_local, rp);
        cross(rp, &eforce_[3 * i], mom);
        for (int c = 0; c < 3; ++c) {
            const double torque = mom[c] + etorque_[3 * i + c];
            force_[3 * m.body + c] += eforce_[3 * i + c];
            torque_[3 * m.body + c] += torque;
            if (keep) keep->body_force[3 * i + c] = eforce_[3 * i + c], keep->body_torque[3 * i + c] = torque;
        }
    }
    return 0;
}

// An element that rhs_partial does not evaluate: its bodies are the base's, so are its contributions (added
// in the same order: the sums are the full evaluation's bit for bit). Node markers go through node_load.
int Model::replay_element(double t, const Element &e, size_t nm, const ElementOutputs &b) {
    bool has_node = false;
    for (size_t i = 0; i < nm; ++i) {
        const Marker &m = markers_[e.markers[i]];
        if (m.body < 0) continue;
        if (m.node >= 0) {
            has_node = true;
            continue;
        }
        for (int c = 0; c < 3; ++c) {
            force_[3 * m.body + c] += b.body_force[3 * i + c];
            torque_[3 * m.body + c] += b.body_torque[3 * i + c];
        }
    }
    if (!has_node) return 0;
    eforce_.assign(b.force.begin(), b.force.end());
    etorque_.assign(b.torque.begin(), b.torque.end());
    for (size_t i = 0; i < nm; ++i) {
        const Marker &m = markers_[e.markers[i]];
        if (m.body < 0 || m.node < 0) continue;
        if (int rc = load_at_node(*bodies_[m.body].plugin, &kin_[m.body].bs, m, &eforce_[3 * i],
                                  &etorque_[3 * i], t, last_error_))
            return rc;
    }
    return 0;
}

int Model::evaluate(double t, const double *y, double *ydot, double *chan, const std::vector<char> *only) {
    // A full evaluation keeps each element's outputs (rhs_partial reuses them); it is the base from here on
    // only once it has succeeded.
    if (!only) base_valid_ = false;
    if (base_outputs_.size() != elements_.size()) base_outputs_.resize(elements_.size());
    body_kinematics(y, kin_);
    FrameState fs;
    if (int rc = frame_state(t, fs)) return rc;
    plugin_body_states(fs, kin_);
    std::fill(force_.begin(), force_.end(), 0.0);
    std::fill(torque_.begin(), torque_.end(), 0.0);
    for (auto &pb : plugin_bodies_)
        std::fill(pb->Q.begin(), pb->Q.end(), 0.0);
    size_t chan_at = bodies_.size() * 15;
    const double *states = y + 2 * n_q_;
    double *dstates = ydot + 2 * n_q_;
    for (size_t ei = 0; ei < elements_.size(); ++ei) {
        const Element &e = *elements_[ei];
        size_t nm = e.markers.size();
        if (only && !(*only)[ei]) { // its inputs are the base's: its outputs too (a pure function)
            const ElementOutputs &b = base_outputs_[ei];
            std::copy(b.dstates.begin(), b.dstates.end(), dstates + e.state_offset);
            if (int rc = replay_element(t, e, nm, b)) return rc;
            chan_at += e.channels.size();
            continue;
        }
        mstate_.resize(std::max<size_t>(nm, 1));
        eforce_.assign(3 * std::max<size_t>(nm, 1), 0.0);
        etorque_.assign(3 * std::max<size_t>(nm, 1), 0.0);
        for (size_t i = 0; i < nm; ++i)
            if (int rc = marker_state(markers_[e.markers[i]], kin_, mstate_[i])) {
                last_error_ = format("t = %.6f s: marker '%s': its body's node_state failed", t,
                                     markers_[e.markers[i]].name.c_str());
                return rc;
            }
        rf_eval_in in = eval_in(t, mstate_.data(), nm, states + e.state_offset, chan != nullptr);
        rf_eval_out out{(double(*)[3])eforce_.data(), (double(*)[3])etorque_.data(), dstates + e.state_offset,
                        chan ? chan + chan_at : nullptr};
        rf_error err;
        err.text[0] = '\0';
        int rc = e.kind->evaluate(e.self, &in, &out, &err);
        err.text[RF_ERROR_TEXT_LEN - 1] = '\0';
        if (rc != 0) {
            last_error_ =
                format("t = %.6f s: element '%s' (%s) %s: %s", t, e.name.c_str(), e.type.c_str(),
                       rc > 0 ? "asked for a smaller step" : "failed", err.text[0] ? err.text : "no message");
            return rc;
        }
        if (!all_finite(eforce_.data(), 3 * nm) || !all_finite(etorque_.data(), 3 * nm)) {
            last_error_ =
                format("t = %.6f s: element '%s' (%s) returned a force or torque that is not a number", t,
                       e.name.c_str(), e.type.c_str());
            return -1;
        }
        for (size_t i = 0; i < e.n_states; ++i)
            if (!std::isfinite(dstates[e.state_offset + i])) {
                last_error_ = format("t = %.6f s: element '%s' (%s) returned a derivative of its state '%s' "
                                     "that is not a number",
                                     t, e.name.c_str(), e.type.c_str(), e.state_names[i].c_str());
                return -1;
            }
        if (!only) {
            ElementOutputs &b = base_outputs_[ei];
            b.force.assign(eforce_.begin(), eforce_.end());
            b.torque.assign(etorque_.begin(), etorque_.end());
            b.dstates.assign(dstates + e.state_offset, dstates + e.state_offset + e.n_states);
        }
        if (int rc = accumulate_element(t, e, nm, only ? nullptr : &base_outputs_[ei])) return rc;
        chan_at += e.channels.size();
    }
    for (size_t bi = 0; bi < bodies_.size(); ++bi) {
        const Body &b = bodies_[bi];
        if (b.plugin) {
            if (int rc = plugin_body_equations(t, bi, fs, ydot, chan)) return rc;
            continue;
        }
        const Kin &k = kin_[bi];
        double m = b.spec.mass_kg;
        // Translation in the moving frame (see the head of this file).
        double wxv[3], dwxr[3], wxr[3], wxwxr[3], acc[3];
        cross(fs.omega, k.u, wxv);
        cross(fs.domega, k.q, dwxr);
        cross(fs.omega, k.q, wxr);
        cross(fs.omega, wxr, wxwxr);
        for (int c = 0; c < 3; ++c)
            acc[c] =
                force_[3 * bi + c] / m + fs.gravity[c] - fs.accel_origin[c] - 2 * wxv[c] - dwxr[c] - wxwxr[c];
        double qdd[6] = {acc[0], acc[1], acc[2], 0, 0, 0};
        // Rotation: J (E q'' + h) + w x J w = T, projected on the free columns of E.
        int free_rot[3], nf = 0;
        for (int c = 0; c < 3; ++c)
            if (b.coord[3 + c] >= 0) free_rot[nf++] = c;
        if (nf > 0) {
            const double *J = b.spec.inertia_kg_m2.data();
            double wF_b[3], dwF_b[3], w_abs[3], Jw[3], gyro[3], Edq[3], wxwF[3], h[3], T_b[3], rhs3[3];
            mul_t(k.R, fs.omega, wF_b);
            mul_t(k.R, fs.domega, dwF_b);
            for (int c = 0; c < 3; ++c)
                w_abs[c] = wF_b[c] + k.w_rel_body[c];
            for (int c = 0; c < 3; ++c)
                Jw[c] = J[c] * w_abs[c];
            cross(w_abs, Jw, gyro);
            cardan_rate_derivative_times(k.q[3], k.q[4], k.u + 3, Edq);
            cross(k.w_rel_body, wF_b, wxwF);
            for (int c = 0; c < 3; ++c)
                h[c] = dwF_b[c] - wxwF[c] + Edq[c];
            mul_t(k.R, &torque_[3 * bi], T_b);
            for (int c = 0; c < 3; ++c)
                rhs3[c] = T_b[c] - gyro[c] - J[c] * h[c];
            // Reduced system A x = r with A = E_f^T J E_f, r = E_f^T rhs3.
            double A[9] = {}, r[3] = {};
            for (int i = 0; i < nf; ++i) {
                for (int j = 0; j < nf; ++j) {
                    double s = 0;
                    for (int c = 0; c < 3; ++c)
                        s += k.E(c, free_rot[i]) * J[c] * k.E(c, free_rot[j]);
                    A[3 * i + j] = s;
                }
                for (int c = 0; c < 3; ++c)
                    r[i] += k.E(c, free_rot[i]) * rhs3[c];
            }
            // Gaussian elimination (at most 3x3, symmetric positive definite away from pitch = +-pi/2).
            for (int p = 0; p < nf; ++p) {
                for (int i = p + 1; i < nf; ++i) {
                    double f = A[3 * i + p] / A[3 * p + p];
                    for (int j = p; j < nf; ++j)
                        A[3 * i + j] -= f * A[3 * p + j];
                    r[i] -= f * r[p];
                }
            }
            double x[3];
            for (int i = nf - 1; i >= 0; --i) {
                double s = r[i];
                for (int j = i + 1; j < nf; ++j)
                    s -= A[3 * i + j] * x[j];
                x[i] = s / A[3 * i + i];
            }
            for (int i = 0; i < nf; ++i)
                qdd[3 + free_rot[i]] = x[i];
        }
        for (int c = 0; c < 6; ++c)
            if (b.coord[c] >= 0) {
                ydot[b.coord[c]] = k.u[c];
                ydot[n_q_ + b.coord[c]] = qdd[c];
            }
        if (chan) {
            double *o = chan + 15 * bi;
            for (int c = 0; c < 6; ++c)
                o[c] = k.q[c], o[6 + c] = k.u[c];
            for (int c = 0; c < 3; ++c)
                o[12 + c] = b.coord[c] >= 0 ? qdd[c] : 0.0;
        }
    }
    if (chan) {
        chan[frame_chan_offset_] = distance_at(t);
        chan[frame_chan_offset_ + 1] = speed_at(t);
        chan[frame_chan_offset_ + 2] = frame_accel(t);
    }
    for (size_t i = 0; i < 2 * n_q_; ++i)
        if (!std::isfinite(ydot[i])) {
            last_error_ =
                format("t = %.6f s: the derivative of state '%s' is not a number", t, state_name(i).c_str());
            return -1;
        }
    if (!only) {
        base_t_ = t;
        base_y_.assign(y, y + n_y());
        base_valid_ = true;
    }
    return 0;
}

void Model::mass_matrix(const double *q, std::vector<int> &rows, std::vector<int> &cols,
                        std::vector<double> &vals) {
    std::vector<double> y(n_y(), 0.0);
    std::copy(q, q + n_q_, y.begin());
    body_kinematics(y.data(), kin_);
    for (size_t bi = 0; bi < bodies_.size(); ++bi) {
        const Body &b = bodies_[bi];
        for (int c = 0; c < 3; ++c)
            if (b.coord[c] >= 0)
                rows.push_back(b.coord[c]), cols.push_back(b.coord[c]), vals.push_back(b.spec.mass_kg);
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) {
                if (b.coord[3 + i] < 0 || b.coord[3 + j] < 0) continue;
                double s = 0;
                for (int l = 0; l < 3; ++l)
                    s += kin_[bi].E(l, i) * b.spec.inertia_kg_m2[l] * kin_[bi].E(l, j);
                rows.push_back(b.coord[3 + i]), cols.push_back(b.coord[3 + j]), vals.push_back(s);
            }
    }
}

} // namespace rf
