/* Friction laws (friction_law.h): Dupont et al. 2002 elasto-plastic bristle, and the switching-speed law. */
#include "friction_law.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

int friction_params_from(friction_params *p, const char *law, double k, double c, double breakaway,
                         double v_switch, char *msg, size_t msg_len) {
    if (!law || !strcmp(law, "bristle"))
        p->kind = FRICTION_BRISTLE;
    else if (!strcmp(law, "switching"))
        p->kind = FRICTION_SWITCHING;
    else
        return snprintf(msg, msg_len,
                        "key 'friction_law': expected \"bristle\" or \"switching\", found \"%s\"", law),
               -1;
    p->k_N_per_m = k, p->c_N_s_per_m = c, p->breakaway = breakaway, p->v_switch_m_per_s = v_switch;
    return 0;
}

void friction_eval(const friction_params *p, const double v[2], const double z[2], double Fc, double F[2],
                   double zdot[2]) {
    if (p->kind == FRICTION_SWITCHING) {
        const double sp = hypot(v[0], v[1]);
        const double s = Fc / fmax(sp, p->v_switch_m_per_s);
        F[0] = s * v[0], F[1] = s * v[1];
        zdot[0] = zdot[1] = 0;
        return;
    }
    const double k = p->k_N_per_m, zss = fmax(Fc, 0.0) / k;
    const double zn = hypot(z[0], z[1]), zv = z[0] * v[0] + z[1] * v[1];
    const double zba = p->breakaway * zss;
    double alpha = 0;
    if (zn >= zss)
        alpha = 1;
    else if (zn > zba)
        alpha = 0.5 * sin(M_PI * (zn - 0.5 * (zss + zba)) / (zss - zba)) + 0.5;
    /* Sliding removes the velocity's outward component along z: (z.v)+ z / z_ss^2 on the bristle's
     * circle |z| = z_ss (Dupont et al.), written with max(|z|, z_ss)^2 so that it stays the projection
     * (at most |v|) outside the circle, where a falling bound has left z: with z_ss^2 it grew as
     * |z| |v| / z_ss^2 there, without bound as the normal force went to zero (a side bearing lifting
     * while it slides: 1e8 N at 10 N of bound). Equal on the circle, so the law inside it is unchanged. */
    const double zr = fmax(zn, zss);
    for (int a = 0; a < 2; ++a) {
        zdot[a] = v[a];
        if (zv > 0 && alpha > 0 && zr > 0) zdot[a] -= alpha * zv * z[a] / (zr * zr);
    }
    /* The bristle damping is capped at F_c / (1 mm/s): it never exceeds the bound below 1 mm/s, and it goes
     * to zero with the normal force (a contact without load, or mu = 0, exerts no force at all). The cap
     * acts only below a bound of c x 1 mm/s (10-20 N for the C80B's elements). */
    const double c = fmin(p->c_N_s_per_m, fmax(Fc, 0.0) / 1e-3);
    double F_k[2], F_c[2]; /* the bristle's elastic and damping forces, k z and c z' */
    if (zn > zss) {
        /* Bound fell below the bristle force: relax toward z_ss (rate k/c, or 1000 1/s without damping).
         * With z' = v' - (k/c)(1 - z_ss/|z|) z (v' the velocity less its sliding part) the force
         * k z + c z' is F_c z/|z| + c v': the bound itself plus the damping of v'. The damping part is
         * scaled by z_ss/|z| (1 on the circle), so that the whole force goes to zero with the normal force,
         * continuously: a lifted contact carries none. */
        const double rate = p->c_N_s_per_m > 0 ? k / p->c_N_s_per_m : 1000.0;
        const double share = zss / zn;
        for (int a = 0; a < 2; ++a) {
            const double vp = zdot[a];
            zdot[a] -= rate * (1 - share) * z[a];
            F_k[a] = share * k * z[a];
            F_c[a] = c * share * vp;
        }
        if (zss == 0) /* no bound (mu = 0, or the contact has lifted): z relaxes to 0, smoothly, no force */
            for (int a = 0; a < 2; ++a)
                zdot[a] = -rate * z[a], F_k[a] = F_c[a] = 0;
    } else {
        for (int a = 0; a < 2; ++a)
            F_k[a] = k * z[a], F_c[a] = c * zdot[a];
    }
    for (int a = 0; a < 2; ++a)
        F[a] = F_k[a] + F_c[a];
}
