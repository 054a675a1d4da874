// The model's Jacobian structure and values, and the joints: the sparsity pattern of the right-hand side
// (which coordinates each body and element state depends on), the analytic Jacobian assembled from the
// elements' marker-wrench Jacobians through the markers' kinematic maps, and the joint constraints g(q) = 0
// with their Jacobian G = dg/dq for IDA.
#include "railflex/model.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <set>
#include "util.hpp"

namespace rf {

std::vector<std::vector<int>> Model::dependency_pattern() const {
    // Bodies coupled through an element (or a joint) depend on each other's coordinates and rates;
    // element states couple with the bodies of the element's markers.
    size_t n = n_y();
    std::vector<std::set<int>> rows(n);
    auto body_coords = [&](int b) {
        std::vector<int> out;
        for (int c = 0; c < 6; ++c)
            if (bodies_[b].coord[c] >= 0) out.push_back(bodies_[b].coord[c]);
        if (bodies_[b].plugin)
            for (size_t j = 0; j < bodies_[b].plugin->n_elastic; ++j)
                out.push_back(bodies_[b].elastic_coord + (int)j);
        return out;
    };
    auto body_cols = [&](int b, std::set<int> &out) {
        for (int q : body_coords(b)) {
            out.insert(q);
            out.insert((int)n_q_ + q);
        }
    };
    std::vector<std::set<int>> body_deps(bodies_.size());
    for (size_t b = 0; b < bodies_.size(); ++b)
        body_cols((int)b, body_deps[b]);
    for (const auto &ep : elements_) {
        const Element &e = *ep;
        std::set<int> cols, bset;
        for (int m : e.markers)
            if (markers_[m].body >= 0) bset.insert(markers_[m].body);
        for (int b : bset)
            body_cols(b, cols);
        for (size_t i = 0; i < e.n_states; ++i)
            cols.insert((int)(2 * n_q_ + e.state_offset + i));
        for (int b : bset)
            body_deps[b].insert(cols.begin(), cols.end());
        for (size_t i = 0; i < e.n_states; ++i)
            rows[2 * n_q_ + e.state_offset + i] = cols;
    }
    for (size_t b = 0; b < bodies_.size(); ++b)
        for (int q : body_coords((int)b)) {
            rows[q].insert((int)n_q_ + q);
            rows[n_q_ + q] = body_deps[b];
        }
    std::vector<std::vector<int>> out(n);
    for (size_t i = 0; i < n; ++i)
        out[i].assign(rows[i].begin(), rows[i].end());
    return out;
}

std::vector<std::vector<int>> Model::column_elements() const {
    std::vector<std::vector<int>> out(n_y());
    for (size_t ei = 0; ei < elements_.size(); ++ei) {
        const Element &e = *elements_[ei];
        std::set<int> bset;
        for (int m : e.markers)
            if (markers_[m].body >= 0) bset.insert(markers_[m].body);
        for (int b : bset) {
            for (int c = 0; c < 6; ++c)
                if (bodies_[b].coord[c] >= 0) {
                    out[bodies_[b].coord[c]].push_back((int)ei);
                    out[n_q_ + bodies_[b].coord[c]].push_back((int)ei);
                }
            if (bodies_[b].plugin)
                for (size_t j = 0; j < bodies_[b].plugin->n_elastic; ++j) {
                    out[bodies_[b].elastic_coord + j].push_back((int)ei);
                    out[n_q_ + bodies_[b].elastic_coord + j].push_back((int)ei);
                }
        }
        for (size_t i = 0; i < e.n_states; ++i)
            out[2 * n_q_ + e.state_offset + i].push_back((int)ei);
    }
    return out;
}

bool Model::analytic_jacobian_available(std::string &why_not) const {
    for (const auto &b : bodies_)
        if (b.plugin) return why_not = "body '" + b.spec.name + "' is provided by a plugin", false;
    for (const auto &ep : elements_) {
        const Element &e = *ep;
        if (!e.has_jacobian())
            return why_not = "element '" + e.name + "' (" + e.type + ") gives no Jacobian", false;
        if (e.n_states) return why_not = "element '" + e.name + "' has internal states", false;
    }
    return true;
}

// B maps a body's 6 coordinate increments to a marker's translation and rotation increments (frame axes):
//   dp = dr - [R p]x G da,  dtheta = G da,  G = R E;  and the generalized force of a marker wrench is B^T W.
static void marker_map(const M3 &R, const M3 &E, const double *p_local, double B[6][6]) {
    double rp[3];
    mul(R, p_local, rp);
    M3 G = mul(R, E);
    double X[9] = {0, -rp[2], rp[1], rp[2], 0, -rp[0], -rp[1], rp[0], 0};
    memset(B, 0, sizeof(double) * 36);
    for (int i = 0; i < 3; ++i) {
        B[i][i] = 1;
        for (int j = 0; j < 3; ++j) {
            double s = 0;
            for (int l = 0; l < 3; ++l)
                s += X[3 * i + l] * G(l, j);
            B[i][3 + j] = -s;
            B[3 + i][3 + j] = G(i, j);
        }
    }
}

int Model::analytic_jacobian(double t, const double *y, std::vector<int> &rows, std::vector<int> &cols,
                             std::vector<double> &vals) {
    // Newton-iteration Jacobian: element stiffness and damping mapped to the coordinates, divided by the
    // generalized mass; the derivatives of the mappings and of the frame terms are left out (they are
    // small for the slowly rotating bodies of a rail vehicle and only slow Newton's convergence).
    body_kinematics(y, kin_);
    for (size_t i = 0; i < n_q_; ++i)
        rows.push_back((int)i), cols.push_back((int)(n_q_ + i)), vals.push_back(1.0);
    std::vector<double> Minv_scale(n_q_, 0.0);
    for (size_t bi = 0; bi < bodies_.size(); ++bi) {
        const Body &b = bodies_[bi];
        for (int c = 0; c < 3; ++c)
            if (b.coord[c] >= 0) Minv_scale[b.coord[c]] = 1.0 / b.spec.mass_kg;
        for (int c = 0; c < 3; ++c)
            if (b.coord[3 + c] >= 0) {
                // Diagonal of E^T J E: the inverse rotational mass (exact for the usual small angles).
                double s = 0;
                for (int l = 0; l < 3; ++l)
                    s += kin_[bi].E(l, c) * b.spec.inertia_kg_m2[l] * kin_[bi].E(l, c);
                Minv_scale[b.coord[3 + c]] = 1.0 / s;
            }
    }
    for (const auto &ep : elements_) {
        const Element &e = *ep;
        size_t nm = e.markers.size(), nw = 6 * nm;
        if (!nm) continue;
        mstate_.resize(nm);
        for (size_t i = 0; i < nm; ++i)
            marker_state(markers_[e.markers[i]], kin_, mstate_[i]);
        std::vector<double> K(nw * nw, 0.0), C(nw * nw, 0.0);
        rf_eval_in in = eval_in(t, mstate_.data(), nm, nullptr, 0);
        rf_error err;
        err.text[0] = '\0';
        int rc = e.kind->jacobian(e.self, &in, K.data(), C.data(), &err);
        if (rc != 0) {
            last_error_ = format("t = %.6f s: element '%s' Jacobian failed: %s", t, e.name.c_str(), err.text);
            return rc;
        }
        std::vector<std::array<std::array<double, 6>, 6>> B(nm);
        for (size_t i = 0; i < nm; ++i) {
            const Marker &m = markers_[e.markers[i]];
            if (m.body >= 0) marker_map(kin_[m.body].R, kin_[m.body].E, m.p_local, (double(*)[6])B[i].data());
        }
        for (size_t i = 0; i < nm; ++i) {
            int bi = markers_[e.markers[i]].body;
            if (bi < 0) continue;
            for (size_t j = 0; j < nm; ++j) {
                int bj = markers_[e.markers[j]].body;
                if (bj < 0) continue;
                // Bi^T Kij Bj and Bi^T Cij Bj, 6x6 over the full coordinates of bodies bi and bj.
                for (int a = 0; a < 6; ++a) {
                    int ra = bodies_[bi].coord[a];
                    if (ra < 0) continue;
                    for (int c = 0; c < 6; ++c) {
                        int cc = bodies_[bj].coord[c];
                        if (cc < 0) continue;
                        double sk = 0, sc = 0;
                        for (int p = 0; p < 6; ++p) {
                            double bt = B[i][p][a];
                            if (bt == 0) continue;
                            for (int q = 0; q < 6; ++q) {
                                double bq = B[j][q][c];
                                if (bq == 0) continue;
                                sk += bt * K[(6 * i + p) * nw + 6 * j + q] * bq;
                                sc += bt * C[(6 * i + p) * nw + 6 * j + q] * bq;
                            }
                        }
                        double s = Minv_scale[ra];
                        if (sk != 0)
                            rows.push_back((int)n_q_ + ra), cols.push_back(cc), vals.push_back(s * sk);
                        if (sc != 0)
                            rows.push_back((int)n_q_ + ra), cols.push_back((int)n_q_ + cc),
                                vals.push_back(s * sc);
                    }
                }
            }
        }
    }
    return 0;
}

void Model::constraints(const double *q, double *g) {
    // Spherical joint: the two marker points coincide, g = p_i - p_j (frame axes).
    std::vector<double> y(n_y(), 0.0);
    std::copy(q, q + n_q_, y.begin());
    body_kinematics(y.data(), kin_);
    for (size_t j = 0; j < joints_.size(); ++j) {
        rf_marker_state a, b;
        marker_state(markers_[joints_[j].marker_i], kin_, a);
        marker_state(markers_[joints_[j].marker_j], kin_, b);
        for (int c = 0; c < 3; ++c)
            g[3 * j + c] = a.position_m[c] - b.position_m[c];
    }
}

void Model::constraint_jacobian(const double *q, double *G) {
    std::vector<double> y(n_y(), 0.0);
    std::copy(q, q + n_q_, y.begin());
    body_kinematics(y.data(), kin_);
    std::fill(G, G + n_constraints() * n_q_, 0.0);
    for (size_t j = 0; j < joints_.size(); ++j) {
        for (int side = 0; side < 2; ++side) {
            const Marker &mk = markers_[side == 0 ? joints_[j].marker_i : joints_[j].marker_j];
            if (mk.body < 0) continue;
            double sign = side == 0 ? 1.0 : -1.0, B[6][6];
            const Kin &k = kin_[mk.body];
            marker_map(k.R, k.E, mk.p_local, B);
            for (int r = 0; r < 3; ++r)
                for (int c = 0; c < 6; ++c) {
                    int col = bodies_[mk.body].coord[c];
                    if (col >= 0) G[(3 * j + r) * n_q_ + col] += sign * B[r][c];
                }
        }
    }
}

} // namespace rf
