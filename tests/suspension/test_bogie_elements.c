/* Issue 11: the K6-type bogie's elements that hold it square, each against its closed form written out
 * here: the constant-contact side bearing (preload, column stiffness, unloading, solid stop, clearance type,
 * friction bound mu F_z), the cross bracing (zero force at the nominal pose, warp stiffness
 * 32 k a^2 b^2 / L^2, analytic Jacobian of all 12 wrench rows against central differences in translation and
 * rotation), the pedestal (pad shear inside the jaw clearance, the jaw beyond it, Jacobian); bad input. */
#include "check.h"
#include "mock.h"

/* Marker with rotation R = Rz(yaw) Ry(pitch) Rx(roll). */
static void marker_rpy(rf_marker_state *m, const double p[3], const double v[3], const double w[3],
                       double roll, double pitch, double yaw) {
    memset(m, 0, sizeof *m);
    const double cr = cos(roll), sr = sin(roll), cp = cos(pitch), sp = sin(pitch), cy = cos(yaw),
                 sy = sin(yaw);
    const double R[9] = {cy * cp,
                         cy * sp * sr - sy * cr,
                         cy * sp * cr + sy * sr,
                         sy * cp,
                         sy * sp * sr + cy * cr,
                         sy * sp * cr - cy * sr,
                         -sp,
                         cp * sr,
                         cp * cr};
    memcpy(m->rotation, R, sizeof R);
    for (int a = 0; a < 3; ++a)
        m->position_m[a] = p[a], m->velocity_m_per_s[a] = v[a], m->angular_velocity_rad_per_s[a] = w[a];
}

/* Full wrench (12: F_i, T_i, F_j, T_j). */
static void wrench(mock_element *e, const rf_marker_state ms[2], double W[12]) {
    rf_eval_in in;
    memset(&in, 0, sizeof in);
    in.markers = ms, in.n_markers = 2, in.states = e->states, in.want_channels = 1;
    double F[2][3] = {{0}}, T[2][3] = {{0}};
    rf_eval_out out;
    out.force_N = F, out.torque_Nm = T, out.state_derivatives = e->state_derivs,
    out.channel_values = e->channels;
    rf_error err;
    e->kind->evaluate(e->self, &in, &out, &err);
    for (int a = 0; a < 3; ++a)
        W[a] = F[0][a], W[3 + a] = T[0][a], W[6 + a] = F[1][a], W[9 + a] = T[1][a];
}

/* Rotates marker m by the small rotation angle h about frame axis b (the marker point stays). */
static void turn(rf_marker_state *m, int b, double h) {
    double ax[3] = {0, 0, 0};
    ax[b] = 1;
    const double c = cos(h), s = sin(h);
    double Q[9];
    for (int r = 0; r < 3; ++r)
        for (int k = 0; k < 3; ++k)
            Q[3 * r + k] = c * (r == k) + (1 - c) * ax[r] * ax[k];
    Q[1] -= s * ax[2], Q[2] += s * ax[1], Q[3] += s * ax[2], Q[5] -= s * ax[0], Q[6] -= s * ax[1],
        Q[7] += s * ax[0];
    double R[9];
    for (int r = 0; r < 3; ++r)
        for (int k = 0; k < 3; ++k)
            R[3 * r + k] = Q[3 * r] * m->rotation[k] + Q[3 * r + 1] * m->rotation[3 + k] +
                           Q[3 * r + 2] * m->rotation[6 + k];
    memcpy(m->rotation, R, sizeof R);
}

/* Largest difference between the analytic Jacobian and central differences, relative to the largest entry,
 * for stiffness (positions and rotations) and damping (velocities and angular velocities). */
static void jacobian_check(const char *name, mock_element *e, const rf_marker_state ms0[2], double hx,
                           double hr, double tol_k, double tol_c, int translations_only) {
    rf_eval_in in;
    memset(&in, 0, sizeof in);
    in.markers = ms0, in.n_markers = 2, in.states = e->states;
    double K[144], C[144];
    rf_error err;
    e->kind->jacobian(e->self, &in, K, C, &err);
    double worst_k = 0, max_k = 0, worst_c = 0, max_c = 0;
    for (int col = 0; col < 12; ++col) {
        const int m = col / 6, q = col % 6;
        if (translations_only && q >= 3) continue;
        double Wp[12], Wm[12];
        for (int damping = 0; damping < 2; ++damping) {
            rf_marker_state p[2] = {ms0[0], ms0[1]}, n[2] = {ms0[0], ms0[1]};
            const double h = q < 3 ? hx : hr;
            if (damping) {
                double *vp = q < 3 ? p[m].velocity_m_per_s : p[m].angular_velocity_rad_per_s;
                double *vn = q < 3 ? n[m].velocity_m_per_s : n[m].angular_velocity_rad_per_s;
                vp[q % 3] += h, vn[q % 3] -= h;
            } else if (q < 3) {
                p[m].position_m[q] += h, n[m].position_m[q] -= h;
            } else {
                turn(&p[m], q - 3, h), turn(&n[m], q - 3, -h);
            }
            wrench(e, p, Wp);
            wrench(e, n, Wm);
            for (int r = 0; r < 12; ++r) {
                const double fd = (Wp[r] - Wm[r]) / (2 * h), an = (damping ? C : K)[r * 12 + col];
                if (damping)
                    worst_c = fmax(worst_c, fabs(fd - an)), max_c = fmax(max_c, fabs(fd));
                else
                    worst_k = fmax(worst_k, fabs(fd - an)), max_k = fmax(max_k, fabs(fd));
            }
        }
    }
    char what[128];
    snprintf(what, sizeof what, "%s: stiffness Jacobian (12 x 12) vs central differences", name);
    check_close(what, worst_k / max_k, 0, 0, tol_k);
    snprintf(what, sizeof what, "%s: damping Jacobian (12 x 12) vs central differences", name);
    check_close(what, worst_c / (max_c > 0 ? max_c : 1), 0, 0, tol_c);
}

static const double z3[3] = {0, 0, 0};

/* ---- side bearing ---- */
/* The column's force on j at extension d with j moving at v (its x component's friction in *fx). */
static double sb_eval(mock_element *e, double d, const double v[3], double *fx) {
    rf_marker_state ms[2];
    const double pj[3] = {0, 0, d};
    mock_marker(&ms[0], z3, z3, 0);
    mock_marker(&ms[1], pj, v, 0);
    double Fj[3];
    mock_eval(e, ms, NULL, Fj, NULL);
    if (fx) *fx = Fj[0];
    return Fj[2];
}

static double sb_fz(mock_element *e, double d, double vx, double *fx) {
    const double v[3] = {vx, 0, 0};
    return sb_eval(e, d, v, fx);
}

/* The column's force on j at extension d and vertical rate vz (j moving up at vz > 0). */
static double sb_fz_rate(mock_element *e, double d, double vz) {
    const double v[3] = {0, 0, vz};
    return sb_eval(e, d, v, NULL);
}

static void side_bearing_tests(void) {
    /* Constant contact: preload P 25 kN, column k 4 MN/m (unloads at P/k = 6.25 mm of extension), travel 12
     * mm to the solid stop (1e9 N/m), smoothing 0.2 mm. Outside the rounding bands the law is exact (1e-9).
     */
    const double P = 25e3, k = 4e6, travel = 0.012, ks = 1e9, mu = 0.3;
    mock_element e;
    mock_init(&e, "side_bearing");
    mock_number(&e, "k_z_N_per_m", k);
    mock_number(&e, "preload_N", P);
    mock_number(&e, "travel_m", travel);
    mock_number(&e, "stop_k_N_per_m", ks);
    mock_number(&e, "mu", mu);
    mock_string(&e, "friction_law", "switching");
    rf_error err;
    check_true("constant-contact side bearing created", mock_create(&e, &err) == 0);
    check_close("side bearing: preload at the installed height", sb_fz(&e, 0, 0, NULL), P, 1e-9, 1e-6);
    const double ds[] = {-0.005, -0.0115, 0.003, 0.006};
    for (size_t i = 0; i < 4; ++i)
        check_close("side bearing: column force P - k d", sb_fz(&e, ds[i], 0, NULL), P - k * ds[i], 1e-9,
                    1e-6);
    check_close("side bearing: unloaded beyond P/k (separated)", sb_fz(&e, 0.0070, 0, NULL), 0, 0, 1e-6);
    check_close("side bearing: unloaded far above", sb_fz(&e, 0.05, 0, NULL), 0, 0, 1e-6);
    const double dstop = -0.0135;
    check_close("side bearing: on the solid stop P + k c + k_stop (c - travel)", sb_fz(&e, dstop, 0, NULL),
                P - k * dstop + ks * (-dstop - travel), 1e-9, 1e-6);
    /* Friction: the switching law at 100 v_s slides at mu F_z against the motion (1e-9). */
    double fx;
    const double fz = sb_fz(&e, -0.002, 0.1, &fx);
    check_close("side bearing: sliding friction mu F_z against the motion", fx, -mu * fz, 1e-9, 1e-6);
    check_close("side bearing: friction_bound channel", e.channels[mock_channel(&e, "friction_bound")],
                mu * fz, 1e-9, 1e-6);

    /* Damping, and the unilateral contact: with c_z 20 kN s/m the column at d = 2 mm carries
     * P - k d - c d' while that is positive (compressing at 0.5 m/s and lifting at 0.3 m/s: 1e-9), and a
     * lift at 1 m/s, whose damping (20 kN) exceeds the column's 17 kN, separates the plate from the cap:
     * f_z = 0, never a pull on the car body (issue 11, found by the empty car's side bearings at -49 kN). */
    mock_element dmp;
    mock_init(&dmp, "side_bearing");
    mock_number(&dmp, "k_z_N_per_m", k);
    mock_number(&dmp, "c_z_N_s_per_m", 2e4);
    mock_number(&dmp, "preload_N", P);
    mock_number(&dmp, "travel_m", travel);
    mock_number(&dmp, "mu", mu);
    check_true("damped side bearing created", mock_create(&dmp, &err) == 0);
    check_close("side bearing: damped while compressing, P - k d - c d'", sb_fz_rate(&dmp, 0.002, -0.5),
                P - k * 0.002 + 2e4 * 0.5, 1e-9, 1e-6);
    check_close("side bearing: damped while lifting slowly", sb_fz_rate(&dmp, 0.002, 0.3),
                P - k * 0.002 - 2e4 * 0.3, 1e-9, 1e-6);
    check_close("side bearing: a fast lift separates (f_z = 0, no pull)", sb_fz_rate(&dmp, 0.002, 1.0), 0, 0,
                1e-9);
    int never_pulls = 1;
    for (int i = 0; i <= 40; ++i)
        for (int j = 0; j <= 40; ++j)
            if (sb_fz_rate(&dmp, -0.012 + 0.0005 * i, -2.0 + 0.1 * j) < 0) never_pulls = 0;
    check_true("side bearing: f_z >= 0 over d in [-12, 8] mm, d' in [-2, 2] m/s", never_pulls);

    /* The bristle law while the bearing lifts and slides (the empty car's rolling body, issue 13): the cap's
     * bristle deflected 2 mm by sliding at a high bound, then the column unloads towards separation (d up
     * to P/k) while the plate still slides outward at 0.01 m/s. The friction force stays within its bound
     * mu f_z plus the bristle damping's share c v z_ss/|z| (z_ss = mu f_z / k_b), vanishes with f_z, and
     * has no jump: at 1 um steps of d the force changes by at most mu k dd plus the same damping share.
     * (The law before grew as c |z| v / z_ss^2: 1e8 N at 10 N of bound, and stopped the empty car.) */
    mock_element br;
    mock_init(&br, "side_bearing");
    mock_number(&br, "k_z_N_per_m", k);
    mock_number(&br, "preload_N", P);
    mock_number(&br, "travel_m", travel);
    mock_number(&br, "mu", mu);
    check_true("bristle-law side bearing created", mock_create(&br, &err) == 0);
    const double kb = 5e6, cb = 1e4, vs = 0.01; /* the element's defaults; sliding speed */
    int bounded = 1, continuous = 1;
    double worst_excess = 0, prev_fx = 0;
    const double d_unload = P / k, dd = 1e-6;
    for (int i = 0; i <= 2000; ++i) {
        const double d = d_unload - 1e-3 + i * dd;
        br.states[0] = 2e-3, br.states[1] = 0;
        const double v[3] = {vs, 0, 0};
        double fxi;
        const double fzi = sb_eval(&br, d, v, &fxi);
        const double zss = mu * fzi / kb, bound = mu * fzi + cb * vs * zss / 2e-3;
        if (fabs(fxi) > bound * (1 + 1e-9) + 1e-9) bounded = 0;
        if (fabs(fxi) - bound > worst_excess) worst_excess = fabs(fxi) - bound;
        if (i > 0 && fabs(fxi - prev_fx) > mu * k * dd * (1 + cb * vs / (kb * 2e-3)) * 1.01 + 1e-9)
            continuous = 0;
        prev_fx = fxi;
    }
    check_close("side bearing, bristle: |F| within mu f_z + c v z_ss/|z| while lifting (worst excess, N)",
                worst_excess, 0, 0, 1e-6);
    check_true("side bearing, bristle: friction within its bound over 1 mm of lift to separation", bounded);
    check_true("side bearing, bristle: no jump in friction over 1 um steps of lift", continuous);
    {
        double fx0;
        const double v[3] = {vs, 0, 0};
        br.states[0] = 2e-3, br.states[1] = 0;
        sb_eval(&br, d_unload + 1e-4, v, &fx0);
        check_close("side bearing, bristle: no friction once separated (f_z = 0)", fx0, 0, 0, 1e-12);
    }

    /* Clearance type: gap 2 mm, then k, stop after travel. */
    mock_element c;
    mock_init(&c, "side_bearing");
    mock_number(&c, "k_z_N_per_m", k);
    mock_number(&c, "clearance_m", 0.002);
    mock_number(&c, "travel_m", travel);
    mock_number(&c, "mu", mu);
    check_true("clearance side bearing created", mock_create(&c, &err) == 0);
    check_close("clearance side bearing: no force in the gap", sb_fz(&c, -0.0015, 0, NULL), 0, 0, 1e-6);
    check_close("clearance side bearing: k (c - gap) after contact", sb_fz(&c, -0.005, 0, NULL), k * 0.003,
                1e-9, 1e-6);

    /* Bad input, each refused naming its key. */
    struct {
        const char *what, *key;
        double P, gap, travel, mu;
    } bad[] = {{"a clearance the preload already closes", "clearance_m", 1e3, 0.002, 0.012, 0.3},
               {"negative friction coefficient", "mu", 1e3, 0, 0.012, -0.1},
               {"travel shorter than the clearance", "travel_m", 0, 0.005, 0.004, 0.3}};
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; ++i) {
        mock_element b;
        mock_init(&b, "side_bearing");
        mock_number(&b, "k_z_N_per_m", k);
        mock_number(&b, "preload_N", bad[i].P);
        mock_number(&b, "clearance_m", bad[i].gap);
        mock_number(&b, "travel_m", bad[i].travel);
        mock_number(&b, "mu", bad[i].mu);
        const int rc = mock_create(&b, &err);
        char what[700];
        snprintf(what, sizeof what, "side bearing refused: %s (\"%s\")", bad[i].what, err.text);
        check_true(what, rc < 0 && strstr(err.text, bad[i].key) != NULL);
    }
}

/* ---- cross bracing ---- */
static void cross_bracing_tests(void) {
    /* Side frames 2b = 1.956 m apart (i left, j right), bar ends a = 0.35 m fore and aft, k 20 MN/m a bar. */
    const double a = 0.35, b = 0.978, k = 20e6, c = 2e4;
    mock_element e;
    mock_init(&e, "cross_bracing");
    mock_number(&e, "arm_m", a);
    mock_vec3(&e, "offset_m", 0, -2 * b, 0);
    mock_number(&e, "bar_k_N_per_m", k);
    mock_number(&e, "bar_c_N_s_per_m", c);
    rf_error err;
    check_true("cross bracing created", mock_create(&e, &err) == 0);
    rf_marker_state ms[2];
    const double pi[3] = {0, b, 0}, pj[3] = {0, -b, 0};
    double W[12];
    mock_marker(&ms[0], pi, z3, 0);
    mock_marker(&ms[1], pj, z3, 0);
    wrench(&e, ms, W);
    double wmax = 0;
    for (int r = 0; r < 12; ++r)
        wmax = fmax(wmax, fabs(W[r]));
    check_close("cross bracing: no force at the nominal pose", wmax, 0, 0, 1e-6);
    /* Warp: the left frame 0.1 mm forward, the right 0.1 mm back (shift dx = 0.2 mm, angle dx / 2b). The
     * couple of the longitudinal forces times 2b over the angle is the warp stiffness 32 k a^2 b^2 / L^2
     * (docs/suspension.md); second order in dx: 1e-4 relative. */
    const double dx = 2e-4, L2 = 4 * a * a + 4 * b * b;
    const double pif[3] = {dx / 2, b, 0}, pjb[3] = {-dx / 2, -b, 0};
    mock_marker(&ms[0], pif, z3, 0);
    mock_marker(&ms[1], pjb, z3, 0);
    wrench(&e, ms, W);
    const double Mw = 0.5 * (W[6] - W[0]) * 2 * b, psi = dx / (2 * b);
    check_close("cross bracing: warp stiffness vs 32 k a^2 b^2 / L^2", Mw / psi, 32 * k * a * a * b * b / L2,
                1e-4, 0);
    check_close("cross bracing: forces balance", W[0] + W[6], 0, 0, 1e-6);
    check_close("cross bracing: shift.x channel", e.channels[mock_channel(&e, "shift.x")], -dx, 1e-9, 1e-12);
    /* Jacobian at a general pose with tension in both bars (geometric terms) and motion. Steps 1e-6 m and
     * 1e-6 rad: central differences are exact to O(h^2) ~ 1e-9 of the entries; tolerance 1e-6. */
    const double pg[3] = {0.003, b + 0.002, 0.01}, pk[3] = {-0.004, -b + 0.001, -0.005};
    const double vi[3] = {0.1, -0.05, 0.02}, vj[3] = {-0.03, 0.04, 0.01}, wi[3] = {0.2, -0.1, 0.3},
                 wj[3] = {-0.1, 0.2, 0.1};
    marker_rpy(&ms[0], pg, vi, wi, 0.01, -0.02, 0.015);
    marker_rpy(&ms[1], pk, vj, wj, -0.015, 0.01, -0.02);
    /* Without damping the stiffness is exact at any velocity; the damping matrix is checked with it. */
    mock_element s;
    mock_init(&s, "cross_bracing");
    mock_number(&s, "arm_m", a);
    mock_vec3(&s, "offset_m", 0, -2 * b, 0);
    mock_number(&s, "bar_k_N_per_m", k);
    mock_create(&s, &err);
    jacobian_check("cross bracing (k only, moving)", &s, ms, 1e-6, 1e-6, 1e-6, 1e-6, 0);
    rf_marker_state still[2] = {ms[0], ms[1]};
    for (int m = 0; m < 2; ++m)
        for (int q = 0; q < 3; ++q)
            still[m].velocity_m_per_s[q] = 0, still[m].angular_velocity_rad_per_s[q] = 0;
    jacobian_check("cross bracing (k and c, at rest)", &e, still, 1e-6, 1e-6, 1e-6, 1e-6, 0);
    mock_element bad;
    mock_init(&bad, "cross_bracing");
    mock_number(&bad, "arm_m", a);
    mock_vec3(&bad, "offset_m", 0.1, 0.2, 0);
    mock_number(&bad, "bar_k_N_per_m", k);
    const int rc = mock_create(&bad, &err);
    char what[700];
    snprintf(what, sizeof what, "cross bracing refused: side frames closer than the arm (\"%s\")", err.text);
    check_true(what, rc < 0 && strstr(err.text, "offset_m") != NULL);
}

/* ---- pedestal ---- */
static void pedestal_tests(void) {
    /* Pad shear 4 MN/m (x), 3 MN/m (y), compression 150 MN/m (z) with the static 114 kN; clearances 3 mm (x)
     * and 5 mm (y), jaws 100 MN/m, smoothing 0.2 mm. */
    const double kx = 4e6, ky = 3e6, kz = 150e6, gx = 0.003, gy = 0.005, ks = 1e8, f0 = 114e3;
    mock_element e;
    mock_init(&e, "pedestal");
    mock_vec3(&e, "pad_k_N_per_m", kx, ky, kz);
    mock_number(&e, "clearance_x_m", gx);
    mock_number(&e, "clearance_y_m", gy);
    mock_number(&e, "stop_k_N_per_m", ks);
    mock_vec3(&e, "preload_N", 0, 0, f0);
    mock_vec3(&e, "c_N_s_per_m", 1e3, 1e3, 1e4);
    rf_error err;
    check_true("pedestal created", mock_create(&e, &err) == 0);
    rf_marker_state ms[2];
    double Fj[3];
    const double p1[3] = {0.002, -0.004, -0.001};
    mock_marker(&ms[0], z3, z3, 0);
    mock_marker(&ms[1], p1, z3, 0);
    mock_eval(&e, ms, NULL, Fj, NULL);
    check_close("pedestal: pad shear inside the clearance (x)", Fj[0], -kx * p1[0], 1e-9, 1e-6);
    check_close("pedestal: pad shear inside the clearance (y)", Fj[1], -ky * p1[1], 1e-9, 1e-6);
    check_close("pedestal: pad compression with the static load", Fj[2], f0 - kz * p1[2], 1e-9, 1e-6);
    const double p2[3] = {-0.004, 0.0065, 0};
    mock_marker(&ms[1], p2, z3, 0);
    mock_eval(&e, ms, NULL, Fj, NULL);
    check_close("pedestal: on the jaw (x)", Fj[0], -kx * p2[0] + ks * (0.004 - gx), 1e-9, 1e-6);
    check_close("pedestal: on the jaw (y)", Fj[1], -ky * p2[1] - ks * (0.0065 - gy), 1e-9, 1e-6);
    /* Jacobian against central differences on the translation and velocity columns (the pair Jacobian of
     * suspension.h leaves out the turn of i's axes, a Newton-matrix approximation), j displaced on the pad
     * and moving; 1e-6 relative (the law is exact there, steps 1e-7 m). */
    const double pg[3] = {0.0025, 0.0012, -0.0008}, v[3] = {0.01, -0.02, 0.005}, w[3] = {0.1, 0.2, -0.1};
    marker_rpy(&ms[0], z3, z3, z3, 0, 0, 0);
    marker_rpy(&ms[1], pg, v, w, 0, 0, 0);
    jacobian_check("pedestal", &e, ms, 1e-7, 1e-7, 1e-6, 1e-6, 1);
    mock_element b;
    mock_init(&b, "pedestal");
    mock_vec3(&b, "pad_k_N_per_m", kx, ky, kz);
    mock_number(&b, "clearance_x_m", 0.00005);
    mock_number(&b, "clearance_y_m", gy);
    const int rc = mock_create(&b, &err);
    char what[700];
    snprintf(what, sizeof what, "pedestal refused: clearance inside the smoothing (\"%s\")", err.text);
    check_true(what, rc < 0 && strstr(err.text, "clearance_x_m") != NULL);
}

int main(void) {
    side_bearing_tests();
    cross_bracing_tests();
    pedestal_tests();
    return check_finish();
}
