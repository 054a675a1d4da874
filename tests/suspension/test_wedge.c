/* Test 2 of issue 11: the friction wedge under prescribed motion of the bolster relative to the side frame,
 * its bristle state integrated here by classical RK4 (the element gives the state derivative):
 *  - constant-friction wedge, harmonic vertical motion: energy dissipated per cycle against 4 F_f A (and
 *    against the elasto-plastic (Jenkins) element's 4 F_f (A - F_f/k), the bristle's pre-slip deducted);
 *  - variable-friction wedge: the friction bound against the wedge's force equilibrium solved here as a
 *    2 x 2 linear system (a second method), proportional to the control-spring deflection, loading >
 * unloading;
 *  - the force-velocity law in slip (|F| = F_f in steady sliding; switching law linear below v_s) and at
 *    stick (bristle stiffness at small amplitude; none for the switching law);
 *  - bad input: wedge angle outside (0, 90) deg, negative friction coefficients, a locking wedge. */
#include "check.h"
#include "mock.h"

/* Prescribed relative motion u(t) (bolster marker j relative to side frame marker i) and its rate. */
typedef void (*motion_fn)(double t, double u[3], double ud[3]);
static double A_m = 0.02, omega = 2 * M_PI * 1.0, V_const = 0.0;
static void harmonic_z(double t, double u[3], double ud[3]) {
    u[0] = u[1] = ud[0] = ud[1] = 0;
    u[2] = A_m * sin(omega * t), ud[2] = A_m * omega * cos(omega * t);
}
static void harmonic_y(double t, double u[3], double ud[3]) {
    u[0] = u[2] = ud[0] = ud[2] = 0;
    u[1] = A_m * sin(omega * t), ud[1] = A_m * omega * cos(omega * t);
}
static void constant_z(double t, double u[3], double ud[3]) {
    u[0] = u[1] = ud[0] = ud[1] = 0;
    u[2] = V_const * t, ud[2] = V_const;
}

/* WEDGE_LOOP_CSV=FILE: the second cycles are written there (label, u, force) for docs/images. */
static FILE *loop_out = NULL;
static const char *loop_label = "";

static void eval_at(mock_element *e, motion_fn f, double t, const double *z, double *dz, double Fj[3]) {
    double u[3], ud[3];
    f(t, u, ud);
    rf_marker_state ms[2];
    const double p0[3] = {0, 0, 0}, v0[3] = {0, 0, 0};
    mock_marker(&ms[0], p0, v0, 0);
    mock_marker(&ms[1], u, ud, 0);
    for (size_t k = 0; k < e->n_states; ++k)
        e->states[k] = z[k];
    mock_eval(e, ms, NULL, Fj, NULL);
    for (size_t k = 0; k < e->n_states; ++k)
        dz[k] = e->state_derivs[k];
}

/* Integrates from t0 to t1 with step h; accumulates the work done on the bolster by the element's friction
 * (force on j minus the spring part, dotted with the rate) by the trapezoidal rule on the RK4 grid. */
static double run(mock_element *e, motion_fn f, double t0, double t1, double h, double *z,
                  double axis_spring_free, int axis, double *F_last) {
    double work = 0, Fj[3], dz[2], u[3], ud[3];
    double t = t0;
    eval_at(e, f, t, z, dz, Fj);
    f(t, u, ud);
    double p_prev = (Fj[axis] - axis_spring_free) * ud[axis];
    while (t < t1 - 1e-12) {
        double k1[2], k2[2], k3[2], k4[2], zt[2], F[3];
        const size_t n = e->n_states;
        eval_at(e, f, t, z, k1, F);
        for (size_t k = 0; k < n; ++k)
            zt[k] = z[k] + 0.5 * h * k1[k];
        eval_at(e, f, t + 0.5 * h, zt, k2, F);
        for (size_t k = 0; k < n; ++k)
            zt[k] = z[k] + 0.5 * h * k2[k];
        eval_at(e, f, t + 0.5 * h, zt, k3, F);
        for (size_t k = 0; k < n; ++k)
            zt[k] = z[k] + h * k3[k];
        eval_at(e, f, t + h, zt, k4, F);
        for (size_t k = 0; k < n; ++k)
            z[k] += h / 6 * (k1[k] + 2 * k2[k] + 2 * k3[k] + k4[k]);
        t += h;
        eval_at(e, f, t, z, dz, Fj);
        f(t, u, ud);
        const double p = (Fj[axis] - axis_spring_free) * ud[axis];
        if (loop_out) fprintf(loop_out, "%s,%.9g,%.9g\n", loop_label, u[axis], Fj[axis]);
        work += 0.5 * h * (p + p_prev);
        p_prev = p;
    }
    if (F_last) memcpy(F_last, Fj, sizeof Fj);
    return work;
}

static void constant_wedge(mock_element *e, const char *law, double N0, double mu) {
    mock_init(e, "friction_wedge");
    mock_string(e, "friction_type", "constant");
    mock_number(e, "wedge_angle_deg", 36.3);
    mock_number(e, "mu_column", mu);
    mock_number(e, "column_force_N", N0);
    mock_string(e, "friction_law", law);
    rf_error err;
    if (mock_create(e, &err) != 0) printf("FAIL create: %s\n", err.text), exit(1);
}

/* The column normal force N_c of the massless wedge (x from the column toward the bolster, z up), from its
 * equilibrium solved as a 2 x 2 linear system in N_c, N_s: friction on the wedge from the column s mu_c N_c
 * (z), from the slope face s mu_s N_s along (sin, -cos); loading s = +1, unloading s = -1. */
static double wedge_nc_equilibrium(double th, double mc, double ms, double Fs, double sg) {
    const double a11 = 1, a12 = -cos(th) + sg * ms * sin(th), a21 = sg * mc,
                 a22 = -sin(th) - sg * ms * cos(th);
    const double b1 = 0, b2 = -Fs;
    return (b1 * a22 - a12 * b2) / (a11 * a22 - a12 * a21);
}

int main(void) {
    rf_error err;
    const double N0 = 20e3, mu = 0.3, Ff = mu * N0, kb = 2e7, zss = Ff / kb;
    /* 1. Energy per cycle, constant friction, bristle law: the second cycle (the first starts from rest). */
    mock_element e;
    constant_wedge(&e, "bristle", N0, mu);
    double z[2] = {0, 0};
    run(&e, harmonic_z, 0.0, 1.0, 2e-5, z, 0, 2, NULL);
    if (getenv("WEDGE_LOOP_CSV")) loop_out = fopen(getenv("WEDGE_LOOP_CSV"), "w");
    loop_label = "constant";
    const double E_b = -run(&e, harmonic_z, 1.0, 2.0, 2e-5, z, 0, 2, NULL);
    if (loop_out) {
        /* the variable-friction wedge of part 4 through the same motion, for the picture only */
        mock_element vp;
        mock_init(&vp, "friction_wedge");
        mock_number(&vp, "wedge_angle_deg", 36.3);
        mock_number(&vp, "mu_column", 0.3);
        mock_number(&vp, "control_spring_k_N_per_m", 0.769e6);
        mock_number(&vp, "control_spring_preload_N", 29.2e3);
        mock_create(&vp, &err);
        double zv[2] = {0, 0};
        loop_label = "none";
        FILE *keep = loop_out;
        loop_out = NULL;
        run(&vp, harmonic_z, 0.0, 1.0, 2e-5, zv, 0, 2, NULL);
        loop_out = keep;
        loop_label = "variable";
        run(&vp, harmonic_z, 1.0, 2.0, 2e-5, zv, 0, 2, NULL);
        fclose(loop_out);
        loop_out = NULL;
    }
    printf(
        "     dissipated per cycle (A %.0f mm, F_f %.0f N): bristle %.2f J, 4 F_f A %.2f J, Jenkins %.2f J\n",
        A_m * 1e3, Ff, E_b, 4 * Ff * A_m, 4 * Ff * (A_m - zss));
    /* 2 z_ss / A: the loop's corners are rounded over the bristle's pre-slip travel (z_ss = F_f/k per side).
     */
    check_close("bristle: energy per cycle vs 4 F_f A", E_b, 4 * Ff * A_m, 2 * zss / A_m, 0);
    /* 0.5 %: the Dupont law's smooth approach between breakaway (0.7 z_ss) and z_ss departs from the ideal
     * elasto-plastic corner by a fraction of z_ss / A (1.5 %), and bristle damping adds c w^2 A^2 pi (0.1 %).
     */
    check_close("bristle: energy per cycle vs Jenkins 4 F_f (A - F_f/k)", E_b, 4 * Ff * (A_m - zss), 0.005,
                0);
    mock_element s;
    constant_wedge(&s, "switching", N0, mu);
    double zs[2] = {0, 0};
    const double E_s = -run(&s, harmonic_z, 1.0, 2.0, 2e-5, zs, 0, 2, NULL);
    /* v_s = 1 mm/s against a peak rate of 126 mm/s: the linear zone near reversals costs about v_s/(A w) (0.8
     * %). */
    check_close("switching law: energy per cycle vs 4 F_f A", E_s, 4 * Ff * A_m, 0.01, 0);
    /* Lateral motion in the column plane: the same loop. */
    double zl[2] = {0, 0};
    run(&e, harmonic_y, 0.0, 1.0, 2e-5, zl, 0, 1, NULL);
    const double E_l = -run(&e, harmonic_y, 1.0, 2.0, 2e-5, zl, 0, 1, NULL);
    check_close("bristle, lateral motion: energy per cycle vs Jenkins", E_l, 4 * Ff * (A_m - zss), 0.005, 0);

    /* 2. Steady sliding: |F| = F_f (1e-6: the bristle settles at z_ss exactly). */
    V_const = -0.05;
    double zc[2] = {0, 0}, F[3];
    run(&e, constant_z, 0.0, 0.2, 2e-5, zc, 0, 2, F);
    check_close("bristle: steady sliding down, friction force on the bolster = +F_f", F[2], Ff, 1e-6, 0);
    V_const = 0.5e-3;
    run(&s, constant_z, 0.0, 0.01, 1e-4, zs, 0, 2, F);
    check_close("switching law: at v_s/2 the force is F_f/2", F[2], -0.5 * Ff, 1e-9, 0);
    V_const = 10e-3;
    run(&s, constant_z, 0.0, 0.01, 1e-4, zs, 0, 2, F);
    check_close("switching law: at 10 v_s the force is F_f", F[2], -Ff, 1e-9, 0);

    /* 3. Stick: amplitude 0.1 z_ss (inside breakaway): in-phase part of the force over displacement = k
     * (least squares on the second cycle: F = K u + C u'); 1 %. The switching law has none (|K| < 1e-3 k). */
    const double A_save = A_m;
    A_m = 0.1 * zss;
    double zk[2] = {0, 0}, zk2[2] = {0, 0};
    double Suu = 0, Svv = 0, Suv = 0, SFu = 0, SFv = 0, Tuu = 0, Tvv = 0, Tuv = 0, TFu = 0, TFv = 0;
    run(&e, harmonic_z, 0.0, 1.0, 1e-4, zk, 0, 2, NULL);
    run(&s, harmonic_z, 0.0, 1.0, 1e-4, zk2, 0, 2, NULL);
    for (int i = 0; i < 1000; ++i) {
        const double t = 1.0 + 1e-3 * i;
        double u[3], ud[3], Fb[3], Fs[3];
        run(&e, harmonic_z, t, t + 1e-3, 1e-4, zk, 0, 2, Fb);
        run(&s, harmonic_z, t, t + 1e-3, 1e-4, zk2, 0, 2, Fs);
        harmonic_z(t + 1e-3, u, ud);
        const double x = u[2], v = ud[2];
        Suu += x * x, Svv += v * v, Suv += x * v, SFu += -Fb[2] * x, SFv += -Fb[2] * v;
        Tuu += x * x, Tvv += v * v, Tuv += x * v, TFu += -Fs[2] * x, TFv += -Fs[2] * v;
    }
    const double Kb = (SFu * Svv - SFv * Suv) / (Suu * Svv - Suv * Suv);
    const double Ks = (TFu * Tvv - TFv * Tuv) / (Tuu * Tvv - Tuv * Tuv);
    printf("     stick at amplitude %.2e m: bristle stiffness %.4g N/m (k %.4g), switching law %.4g N/m\n",
           A_m, Kb, kb, Ks);
    check_close("bristle: stick stiffness at small amplitude = k", Kb, kb, 0.01, 0);
    check_close("switching law: no stiffness at small amplitude", Ks / kb, 0, 0, 1e-3);
    A_m = A_save;

    /* 4. Variable friction: the bound against the wedge's equilibrium solved as a linear system. */
    const double th = 36.3 * M_PI / 180, mc = 0.3, ms = 0.15, ksp = 0.769e6, fs0 = 30e3;
    mock_element vw;
    mock_init(&vw, "friction_wedge");
    mock_number(&vw, "wedge_angle_deg", 36.3);
    mock_number(&vw, "mu_column", mc);
    mock_number(&vw, "mu_slope", ms);
    mock_number(&vw, "control_spring_k_N_per_m", ksp);
    mock_number(&vw, "control_spring_preload_N", fs0);
    check_true("variable wedge created", mock_create(&vw, &err) == 0);
    const int ch_b = mock_channel(&vw, "friction_bound"), ch_s = mock_channel(&vw, "spring_force");
    for (int dir = 0; dir < 2; ++dir) { /* 0 loading (bolster moving down), 1 unloading */
        for (int i = 0; i < 3; ++i) {
            const double uz = -0.01 * i; /* bolster 0, 10, 20 mm down: spring compressed */
            rf_marker_state m2[2];
            const double p0[3] = {0, 0, 0}, v0[3] = {0, 0, 0}, pj[3] = {0, 0, uz},
                         vj[3] = {0, 0, dir ? 0.1 : -0.1};
            mock_marker(&m2[0], p0, v0, 0);
            mock_marker(&m2[1], pj, vj, 0);
            /* sliding: the bristle deflected in the direction of the motion (the bound follows the column
             * friction's direction, 1 mm against a blend width of 0.05 mm: 1e-16 of the other share) */
            vw.states[0] = 0, vw.states[1] = dir ? 1e-3 : -1e-3;
            mock_eval(&vw, m2, NULL, NULL, NULL);
            const double Fs = fs0 - ksp * uz;
            const double Nc = wedge_nc_equilibrium(th, mc, ms, Fs, dir ? -1.0 : 1.0);
            char what[120];
            snprintf(what, sizeof what, "variable wedge, %s at %.0f mm: bound = mu_c N_c (equilibrium)",
                     dir ? "unloading" : "loading", -uz * 1e3);
            /* tanh blend at 100 v_d: 1e-12 of the other direction's share; 1e-9 relative */
            check_close(what, vw.channels[ch_b], mc * Nc, 1e-9, 0);
            snprintf(what, sizeof what, "variable wedge, spring force at %.0f mm", -uz * 1e3);
            check_close(what, vw.channels[ch_s], Fs, 1e-12, 0);
        }
    }

    /* 4b. The switching law has no state: its bound follows the vertical rate (tanh at 100 v_d). */
    mock_element vs;
    mock_init(&vs, "friction_wedge");
    mock_number(&vs, "wedge_angle_deg", 36.3);
    mock_number(&vs, "mu_column", mc);
    mock_number(&vs, "mu_slope", ms);
    mock_number(&vs, "control_spring_k_N_per_m", ksp);
    mock_number(&vs, "control_spring_preload_N", fs0);
    mock_string(&vs, "friction_law", "switching");
    check_true("variable wedge, switching law, created", mock_create(&vs, &err) == 0);
    for (int dir = 0; dir < 2; ++dir) {
        rf_marker_state m2[2];
        const double p0[3] = {0, 0, 0}, vj[3] = {0, 0, dir ? 0.1 : -0.1};
        mock_marker(&m2[0], p0, p0, 0);
        mock_marker(&m2[1], p0, vj, 0);
        mock_eval(&vs, m2, NULL, NULL, NULL);
        check_close(dir ? "variable wedge, switching law, unloading: bound = mu_c N_c (equilibrium)"
                        : "variable wedge, switching law, loading: bound = mu_c N_c (equilibrium)",
                    vs.channels[mock_channel(&vs, "friction_bound")],
                    mc * wedge_nc_equilibrium(th, mc, ms, fs0, dir ? -1.0 : 1.0), 1e-9, 0);
    }

    /* 5. Bad input. */
    struct {
        const char *what, *key;
        double angle, mu_c, mu_s;
    } bad[] = {{"wedge angle 0 deg", "wedge_angle_deg", 0, 0.3, 0},
               {"wedge angle 90 deg", "wedge_angle_deg", 90, 0.3, 0},
               {"wedge angle 120 deg", "wedge_angle_deg", 120, 0.3, 0},
               {"negative column friction", "mu_column", 36.3, -0.1, 0},
               {"negative slope friction", "mu_slope", 36.3, 0.3, -0.2},
               {"a wedge that locks (steep friction, shallow angle)", "wedge_angle_deg", 5, 0.5, 0.3}};
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; ++i) {
        mock_element b;
        mock_init(&b, "friction_wedge");
        mock_number(&b, "wedge_angle_deg", bad[i].angle);
        mock_number(&b, "mu_column", bad[i].mu_c);
        mock_number(&b, "mu_slope", bad[i].mu_s);
        mock_number(&b, "control_spring_preload_N", 1e4);
        const int rc = mock_create(&b, &err);
        char what[700];
        snprintf(what, sizeof what, "refused: %s (\"%s\")", bad[i].what, err.text);
        check_true(what, rc < 0 && strstr(err.text, bad[i].key) != NULL);
    }
    return check_finish();
}
