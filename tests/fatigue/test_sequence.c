/* A sequence of records counted as one history (rf_fatigue_engine_next_record; docs/fatigue.md "A sequence
 * of records"), against closed-form hand counts and properties of rainflow counting:
 *  1. two constant-amplitude blocks of different means (a loaded and an empty record, each through its own
 *     unit-load stresses and load case): n1 + n2 - 2 small cycles and one from the overall maximum to the
 *     minimum (the ground-air-ground cycle), damage in closed form; the Miner sum of the two alone is
 *     (n1 + n2) small cycles; the rainflow command's counter on the joined signal gives the same cycles;
 *  2. random records: the sequence equals the joined signal counted whole (the single-signal counter); it is
 *     never below either record alone, nor below the Miner sum less each record's own largest cycle plus the
 *     sequence's largest; the Miner sum itself is NOT a lower bound (a hand-counted counterexample);
 *  3. a record repeated, [A, A], is twice A (the residue closed by repetition);
 *  4. the dominant channel runs over the sequence; a record with another criterion is refused. */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "railflex/fatigue_engine.h"

static uint64_t rng = 0x9E3779B97F4A7C15ull;
static double uniform(void) {
    rng ^= rng << 13, rng ^= rng >> 7, rng ^= rng << 17;
    return (double)(rng >> 11) / 9007199254740992.0;
}
static double gauss(void) { /* Box-Muller */
    double u = uniform(), v = uniform();
    return sqrt(-2 * log(u > 1e-300 ? u : 1e-300)) * cos(2 * 3.14159265358979323846 * v);
}

/* A field of n_points solid points (nodes 1.., in order or reversed) with one load case: sigma_xx of point
 * p = scale[p] Pa per N under P_FEA = 1 N. */
static void make_field(rf_stress_field *f, size_t n_points, const char *case_name, const double *scale,
                       int reversed) {
    rf_stress_field_alloc(f, n_points, 1, 1);
    f->set_names[0] = strdup("body");
    f->case_names[0] = strdup(case_name);
    for (size_t i = 0; i < n_points; i++) {
        size_t p = reversed ? n_points - 1 - i : i; /* the engine's point p sits at row i */
        f->node_id[i] = (int64_t)(p + 1);
        f->surface[i] = RF_SURFACE_SOLID;
        f->xyz_m[3 * i] = (double)p;
        f->stress_Pa[i * 6] = scale[p];
    }
}

typedef struct sum {
    const rf_sn_curve *c;
    double d, n;
} sum;
static void add(void *u, double r, double m, double n) {
    sum *s = u;
    s->d += rf_sn_cycle_damage(s->c, r, m, n);
    s->n += n;
}

/* Cycles of one range class, for the hand count. */
typedef struct classes {
    double small, big, n_small, n_big, n_other;
} classes;
static void classify(void *u, double r, double m, double n) {
    (void)m;
    classes *c = u;
    if (fabs(r - c->small) <= 1e-9 * c->small)
        c->n_small += n;
    else if (fabs(r - c->big) <= 1e-9 * c->big)
        c->n_big += n;
    else
        c->n_other += n;
}

/* Damage at each point of a sequence of records, the loads of record r in loads[r] (one channel each, SI). */
static int run_sequence(rf_stress_field *fields, size_t n_rec, const size_t *const *field_point,
                        double *const *loads, const size_t *n, const rf_sn_curve *c, rf_criterion crit,
                        double *damage) {
    size_t point_curve[4] = {0}, cases[1] = {0};
    double p_fea[1] = {1.0};
    rf_error err;
    rf_fatigue_engine *e;
    rf_fatigue_engine_setup su = {&fields[0], 1, cases, p_fea, c, point_curve, crit, RF_RESIDUE_REPEATED, 1};
    if (rf_fatigue_engine_create(&su, &e, &err)) return printf("engine: %s\n", err.text), -1;
    for (size_t r = 0; r < n_rec; r++) {
        su.field = &fields[r];
        if (r > 0 && rf_fatigue_engine_next_record(e, &su, field_point ? field_point[r] : NULL, &err))
            return printf("next record: %s\n", err.text), rf_fatigue_engine_destroy(e), -1;
        for (size_t t = 0; t < n[r];) { /* blocks of random size: the junction falls anywhere in a block */
            size_t b = 1 + (size_t)(uniform() * 300);
            if (b > n[r] - t) b = n[r] - t;
            if (rf_fatigue_engine_push(e, loads[r] + t, n[r], b, &err)) return -1;
            t += b;
        }
    }
    rf_fatigue_engine_finish(e, &err);
    rf_fatigue_engine_damage(e, damage);
    rf_fatigue_engine_destroy(e);
    return 0;
}

static double signal_damage(const double *x, size_t n, const rf_sn_curve *c) {
    sum s = {c, 0, 0};
    rf_rainflow *rf = rf_rainflow_create();
    rf_rainflow_push(rf, x, n, add, &s);
    rf_rainflow_finish(rf, RF_RESIDUE_REPEATED, add, &s);
    rf_rainflow_destroy(rf);
    return s.d;
}

static double range_of(const double *x, size_t n) {
    double lo = x[0], hi = x[0];
    for (size_t i = 1; i < n; i++)
        lo = x[i] < lo ? x[i] : lo, hi = x[i] > hi ? x[i] : hi;
    return hi - lo;
}

static void build(const char *text, rf_miner_rule rule, rf_sn_curve *c) {
    rf_sn_spec spec;
    char msg[256];
    rf_sn_spec_parse(text, &spec, msg, sizeof msg);
    rf_sn_curve_build(&spec, rule, text, c, msg, sizeof msg);
}

int main(void) {
    rf_sn_curve elem, en;
    build("EN1993:71", RF_MINER_ELEMENTARY,
          &elem);                            /* m = 3 throughout: closed form D = (r / 71 MPa)^3 / 2e6 */
    build("EN1993:71", RF_MINER_CURVE, &en); /* with its knee and cut-off */
    char what[200];

    /* ---- 1. two constant-amplitude blocks: loaded (mean 100 MPa) then empty (mean 20 MPa), amplitude 10
     * MPa. The loaded record's point 1 has 1000 Pa/N, the empty record's its own load case of 4000 Pa/N (its
     * loads a quarter); point 2 has half point 1's stress in both. The empty field lists its points reversed.
     */
    enum { N1 = 50, N2 = 30 };
    const double m1 = 100e6, m2 = 20e6, a = 10e6;
    double *l1 = malloc(2 * N1 * sizeof *l1), *l2 = malloc(2 * N2 * sizeof *l2);
    double *joined = malloc(2 * (N1 + N2) * sizeof *joined);
    for (int i = 0; i < 2 * N1; i++) /* valley, peak, valley, peak, ... */
        joined[i] = m1 + (i % 2 ? a : -a), l1[i] = joined[i] / 1000.0;
    for (int i = 0; i < 2 * N2; i++)
        joined[2 * N1 + i] = m2 + (i % 2 ? a : -a), l2[i] = joined[2 * N1 + i] / 4000.0;
    rf_stress_field fields[2];
    const double s_loaded[2] = {1000.0, 500.0}, s_empty[2] = {4000.0, 2000.0};
    make_field(&fields[0], 2, "loaded_vertical", s_loaded, 0);
    make_field(&fields[1], 2, "empty_vertical", s_empty, 1);
    const size_t reversed[2] = {1, 0}, *fp[2] = {NULL, reversed};
    double *loads[2] = {l1, l2};
    const size_t n[2] = {2 * N1, 2 * N2};
    double d[2];
    run_sequence(fields, 2, fp, loads, n, &elem, RF_CRIT_ABS_MAX_PRINCIPAL, d);
    /* hand count: the empty block's last peak (30) rises into the loaded block's first valley (90) when the
     * history repeats, so neither is a turning point: (N1 + N2 - 2) cycles of 2a and one of (m1 + a) - (m2 -
     * a) */
    double small = 2 * a, big = (m1 + a) - (m2 - a);
    double d_small = pow(small / 71e6, 3) / 2e6, d_big = pow(big / 71e6, 3) / 2e6;
    double d_hand = (N1 + N2 - 2) * d_small + d_big, d_miner = (N1 + N2) * d_small;
    check_close("1. two blocks: damage of the sequence vs the hand count (closed form)", d[0], d_hand, 1e-12,
                0);
    check_close("1. point 2 (half the stress): damage / 8 (m = 3)", d[1], d_hand / 8, 1e-12, 0);
    classes cl = {small, big, 0, 0, 0};
    rf_rainflow *rf = rf_rainflow_create();
    rf_rainflow_push(rf, joined, 2 * (N1 + N2), classify, &cl);
    rf_rainflow_finish(rf, RF_RESIDUE_REPEATED, classify, &cl);
    rf_rainflow_destroy(rf);
    check_close("1. joined signal, cycles of 2a (hand count N1 + N2 - 2)", cl.n_small, N1 + N2 - 2, 0, 0);
    check_close("1. joined signal, cycles from the overall max to the min (1)", cl.n_big, 1, 0, 0);
    check_close("1. joined signal, other cycles (0)", cl.n_other, 0, 0, 0);
    double d_alone[2];
    run_sequence(&fields[0], 1, NULL, &loads[0], &n[0], &elem, RF_CRIT_ABS_MAX_PRINCIPAL, d_alone);
    double d_a = d_alone[0];
    run_sequence(&fields[1], 1, NULL, &loads[1], &n[1], &elem, RF_CRIT_ABS_MAX_PRINCIPAL, d_alone);
    double d_b = d_alone[1]; /* the empty field's row 1 is point 1 */
    check_close("1. Miner sum of the two records alone vs (N1 + N2) small cycles", d_a + d_b, d_miner, 1e-12,
                0);
    snprintf(what, sizeof what,
             "1. the ground-air-ground cycle adds D(big) - 2 D(2a) = %.4g %% of the Miner sum",
             100 * (d_big - 2 * d_small) / d_miner);
    check_close(what, d[0] - (d_a + d_b), d_big - 2 * d_small, 1e-9, 0);

    /* ---- 2. random records: 300 pairs, each record 50-2000 samples about its own mean, two curves */
    int below_miner = 0, pairs = 0, gag_dominates = 0, gag_below = 0;
    double worst_direct = 0, worst_max = -HUGE_VAL, worst_bound = -HUGE_VAL;
    for (int trial = 0; trial < 300; trial++) {
        size_t na = 50 + (size_t)(uniform() * 1950), nb = 50 + (size_t)(uniform() * 1950);
        double mean_b = (trial % 3) * 40e6 * (uniform() - 0.5), sd_b = 20e6 * (0.2 + uniform());
        double *xa = malloc(na * sizeof *xa), *xb = malloc(nb * sizeof *xb),
               *xab = malloc((na + nb) * sizeof *xab);
        for (size_t i = 0; i < na; i++)
            xa[i] = 60e6 + 20e6 * gauss();
        for (size_t i = 0; i < nb; i++)
            xb[i] = 60e6 + mean_b + sd_b * gauss();
        memcpy(xab, xa, na * sizeof *xa), memcpy(xab + na, xb, nb * sizeof *xb);
        double *la = malloc(na * sizeof *la), *lb = malloc(nb * sizeof *lb);
        for (size_t i = 0; i < na; i++)
            la[i] = xa[i] / 1000.0;
        for (size_t i = 0; i < nb; i++)
            lb[i] = xb[i] / 4000.0;
        for (int k = 0; k < 2; k++) {
            const rf_sn_curve *c = k ? &en : &elem;
            double *lr[2] = {la, lb};
            const size_t nr[2] = {na, nb};
            double ds[2], dA = signal_damage(xa, na, c), dB = signal_damage(xb, nb, c);
            run_sequence(fields, 2, fp, lr, nr, c, RF_CRIT_ABS_MAX_PRINCIPAL, ds);
            double whole = signal_damage(xab, na + nb, c);
            worst_direct = fmax(worst_direct, fabs(ds[0] - whole) / whole);
            double tol = 1e-12 * (dA + dB);
            worst_max = fmax(worst_max, (fmax(dA, dB) - ds[0]) / fmax(dA, dB));
            double bound = dA + dB - rf_sn_cycle_damage(c, range_of(xa, na), 0, 1) -
                           rf_sn_cycle_damage(c, range_of(xb, nb), 0, 1) +
                           rf_sn_cycle_damage(c, range_of(xab, na + nb), 0, 1);
            worst_bound = fmax(worst_bound, (bound - ds[0]) / (dA + dB));
            below_miner += ds[0] < dA + dB - tol;
            pairs++;
            /* the corollary: where the sequence's largest cycle does more damage than the records' own
             * largest together (a large ground-air-ground cycle), the Miner sum is a lower bound */
            if (rf_sn_cycle_damage(c, range_of(xab, na + nb), 0, 1) >=
                rf_sn_cycle_damage(c, range_of(xa, na), 0, 1) +
                    rf_sn_cycle_damage(c, range_of(xb, nb), 0, 1)) {
                gag_dominates++;
                gag_below += ds[0] < dA + dB - tol;
            }
        }
        free(xa), free(xb), free(xab), free(la), free(lb);
    }
    check_close("2. random: sequence vs the joined signal counted whole, worst relative difference",
                worst_direct, 0, 0, 1e-9);
    check_true("2. random: the sequence is never below either record alone (1e-12)", worst_max <= 1e-12);
    snprintf(what, sizeof what,
             "2. random: never below Miner's sum - D(range A) - D(range B) + D(range AB) (worst excess %.3g)",
             worst_bound);
    check_true(what, worst_bound <= 1e-12);
    printf("     (below the plain Miner sum in %d of %d random pairs: the sum is no lower bound)\n",
           below_miner, pairs);
    snprintf(what, sizeof what,
             "2. random: where D(range AB) >= D(range A) + D(range B) (%d pairs), never below the Miner sum",
             gag_dominates);
    check_true(what, gag_dominates > 0 && gag_below == 0);
    /* the counterexample, by hand: A = (-0.425, 0.898), B = (0.922, -0.642) x 100 MPa. Alone, each is one
     * cycle (1.323 and 1.564); joined, the history rises from -0.425 through 0.898 to 0.922: one cycle of
     * 1.564 only. One history gives D(1.564), the Miner sum D(1.323) + D(1.564). */
    double xa2[2] = {-0.425e8, 0.898e8}, xb2[2] = {0.922e8, -0.642e8}, la2[2], lb2[2];
    for (int i = 0; i < 2; i++)
        la2[i] = xa2[i] / 1000.0, lb2[i] = xb2[i] / 4000.0;
    double *lr2[2] = {la2, lb2}, ds2[2];
    const size_t nr2[2] = {2, 2};
    run_sequence(fields, 2, fp, lr2, nr2, &elem, RF_CRIT_ABS_MAX_PRINCIPAL, ds2);
    check_close("2. counterexample: the sequence = D(1.564e8 Pa), by hand", ds2[0],
                pow(1.564e8 / 71e6, 3) / 2e6, 1e-12, 0);
    check_true("2. counterexample: the sequence is below the Miner sum D(1.323e8) + D(1.564e8)",
               ds2[0] < pow(1.323e8 / 71e6, 3) / 2e6 + pow(1.564e8 / 71e6, 3) / 2e6);

    /* ---- 3. [A, A] = 2 x A: two repeats of a periodic load are twice one (the residue closed by repetition)
     */
    {
        size_t na = 3001;
        double *la = malloc(na * sizeof *la);
        for (size_t i = 0; i < na; i++)
            la[i] = (60e6 + 20e6 * gauss() + 30e6 * sin(0.01 * (double)i)) / 1000.0;
        rf_stress_field same[2] = {fields[0], fields[0]};
        double *lr[2] = {la, la}, dd[2], d1[2];
        const size_t nr[2] = {na, na};
        run_sequence(same, 2, NULL, lr, nr, &en, RF_CRIT_ABS_MAX_PRINCIPAL, dd);
        run_sequence(same, 1, NULL, lr, nr, &en, RF_CRIT_ABS_MAX_PRINCIPAL, d1);
        check_close("3. [A, A] vs 2 x A (rounding of the sums only)", dd[0], 2 * d1[0], 1e-12, 0);
        free(la);
    }

    /* ---- 4. the dominant channel over the sequence; a record with another criterion refused */
    {
        size_t point_curve[2] = {0}, cases[1] = {0};
        double p_fea[1] = {1.0}, big_l[2] = {0, 1e5}, small_l[2] = {0, 1e3};
        rf_error err;
        rf_fatigue_engine *e;
        rf_fatigue_engine_setup su = {
            &fields[0], 1, cases, p_fea, &en, point_curve, RF_CRIT_ABS_MAX_PRINCIPAL, RF_RESIDUE_REPEATED, 1};
        rf_fatigue_engine_create(&su, &e, &err);
        rf_fatigue_engine_push(e, small_l, 2, 2, &err);
        su.field = &fields[1];
        rf_fatigue_engine_next_record(e, &su, reversed, &err);
        rf_fatigue_engine_push(e, big_l, 2, 2, &err);
        check_close("4. dominant channel: the second record's channel (sequence index 1)",
                    (double)rf_fatigue_engine_dominant_channel(e, 0), 1, 0, 0);
        su.criterion = RF_CRIT_VON_MISES;
        int rc = rf_fatigue_engine_next_record(e, &su, reversed, &err);
        check_true("4. a record with another criterion is refused", rc == -1);
        printf("     (message: %s)\n", err.text);
        rf_fatigue_engine_destroy(e);
    }
    rf_stress_field_free(&fields[0]), rf_stress_field_free(&fields[1]);
    free(l1), free(l2), free(joined);
    return check_finish();
}
