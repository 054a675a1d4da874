/* The per-node fatigue engine (see fatigue_engine.h). Hot path: for each block of up to BLOCK samples
 * and each result point, superpose the tensor components over the channels (vectorisable loops over
 * samples), reduce to the scalar, and run the rainflow kernel with the counter's state in registers.
 * Counter state is struct-of-arrays; each counter's residue starts in a shared slab and moves to its
 * own allocation only if it outgrows it.
 */
#include "railflex/fatigue_engine.h"
#include "turning_points.h"

#include <pthread.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define BLOCK 256           /* samples per inner block: loads and scalars stay in L1 */
#define SLAB_STACK 24       /* residue slots per counter before it needs its own allocation */
#define PARALLEL_WORK 65536 /* node-samples below which one thread does the block */

typedef struct counters {
    size_t n;
    double *candidate;
    int8_t *direction; /* +1, -1, 0 (no move yet) */
    uint8_t *started;  /* a first sample has been seen */
    uint32_t *len, *cap;
    double **stack;
    double *damage;
    double *slab;
} counters;

struct rf_fatigue_engine {
    size_t n_points, n_channels, n_samples;
    rf_criterion criterion;
    rf_residue_mode residue;
    int n_threads;
    uint8_t *is_shell;
    size_t *coef_offset;    /* per point into coef: [component][channel] */
    double *coef;           /* sigma_ij,k / P_FEA,k (Pa per N), shells in their surface frame */
    double *unit_von_mises; /* [point][channel]: von Mises of the coefficient tensor */
    size_t *counter_offset; /* n_points + 1 */
    counters ct;
    rf_sn_curve *curves;
    size_t *point_curve;
    double *load_min, *load_max;
    double cos_t[RF_CRITICAL_PLANES], sin_t[RF_CRITICAL_PLANES];
    /* a sequence of records (rf_fatigue_engine_next_record): the channels above are the current record's */
    size_t record_samples; /* samples of the current record */
    size_t channel_base;   /* sequence index of the current record's first channel */
    double *dom_value;     /* per point: the dominant score of the earlier records (NULL: none) */
    size_t *dom_channel;   /* per point: its channel's sequence index */
};

/* ---------------------------------------------------------------- rainflow kernel */

static int grow_stack(counters *ct, size_t i, uint32_t len) {
    uint32_t cap = ct->cap[i] * 2;
    double *own = malloc(cap * sizeof *own);
    if (!own) return -1;
    memcpy(own, ct->stack[i], len * sizeof *own);
    if (ct->cap[i] != SLAB_STACK) free(ct->stack[i]);
    ct->stack[i] = own;
    ct->cap[i] = cap;
    return 0;
}

typedef struct damage_target {
    const rf_sn_curve *curve;
    double *damage;
} damage_target;

/* Each counted cycle adds its Miner damage n/N at once. */
static inline void add_damage(void *target, double range, double mean, double count) {
    const damage_target *t = target;
    *t->damage += rf_sn_cycle_damage(t->curve, range, mean, count);
}

/* Pushes a turning point and closes cycles by the 4-point rule (turning_points.h). */
static inline int push_point(counters *ct, size_t i, double **s_io, uint32_t *len_io, double v,
                             const rf_sn_curve *c, double *damage) {
    uint32_t k = *len_io;
    double *s = *s_io;
    if (k == ct->cap[i]) {
        if (grow_stack(ct, i, k)) return -1;
        s = *s_io = ct->stack[i];
    }
    s[k++] = v;
    damage_target target = {c, damage};
    *len_io = (uint32_t)rf_four_point_rule(s, k, add_damage, &target);
    return 0;
}

/* Streams n scalar samples through counter i: turning points by the search rainflow.c uses too
 * (turning_points.h: equal samples ignored, the first sample is a turning point, branch-free); only the
 * turning points, a fraction of the samples, meet the 4-point rule's branches. */
static int count_block(counters *ct, size_t i, const double *x, size_t n, const rf_sn_curve *c) {
    double cand = ct->candidate[i], damage = ct->damage[i];
    double dir = ct->direction[i]; /* as a double: the tests below are multiplies, no conversion */
    uint32_t len = ct->len[i];
    double *s = ct->stack[i];
    double tp[RF_TP_CHUNK];
    size_t t = 0;
    if (!ct->started[i] && n > 0) {
        cand = x[0];
        ct->started[i] = 1;
        t = 1;
    }
    int rc = 0;
    while (t < n && !rc) {
        size_t len_c = n - t > RF_TP_CHUNK ? RF_TP_CHUNK : n - t;
        size_t m = rf_turning_points(x + t, len_c, &cand, &dir, tp);
        t += len_c;
        for (size_t j = 0; j < m && !rc; j++)
            rc = push_point(ct, i, &s, &len, tp[j], c, &damage);
    }
    ct->candidate[i] = cand;
    ct->direction[i] = (int8_t)dir;
    ct->len[i] = len;
    ct->damage[i] = damage;
    return rc;
}

/* Ends counter i: the last sample becomes a turning point; the residue is closed by repetition
 * (counted again after itself, Amzallag et al. 1994 §4) or taken as ASTM half cycles. */
static int finish_counter(counters *ct, size_t i, const rf_sn_curve *c, rf_residue_mode mode) {
    double damage = ct->damage[i];
    uint32_t len = ct->len[i];
    double *s = ct->stack[i];
    if (ct->started[i] && ct->direction[i] != 0 && push_point(ct, i, &s, &len, ct->candidate[i], c, &damage))
        return -1;
    if (mode == RF_RESIDUE_HALF) {
        damage_target target = {c, &damage};
        rf_residue_half_cycles(s, len, add_damage, &target);
    } else if (len >= 2) {
        double *residue = malloc(len * sizeof *residue);
        if (!residue) return -1;
        memcpy(residue, s, len * sizeof *residue);
        uint32_t n = len;
        ct->len[i] = 0, ct->direction[i] = 0, ct->started[i] = 0, ct->damage[i] = damage;
        int rc = 0;
        for (int copy = 0; copy < 2 && !rc; copy++)
            rc = count_block(ct, i, residue, n, c);
        free(residue);
        if (rc) return -1;
        damage = ct->damage[i];
        len = ct->len[i];
        s = ct->stack[i];
        if (ct->direction[i] != 0 && push_point(ct, i, &s, &len, ct->candidate[i], c, &damage)) return -1;
    }
    ct->damage[i] = damage;
    ct->len[i] = 0, ct->direction[i] = 0, ct->started[i] = 0;
    return 0;
}

/* ---------------------------------------------------------------- superposition per point */

/* out[t] = sum_k coef[k] * loads[k * stride + t] for t < n. Channels go four at a time, so that out
 * is read and written once per four channels; each inner loop vectorises over samples. */
static inline void superpose(const double *restrict coef, size_t n_channels, const double *restrict loads,
                             size_t stride, size_t n, double *restrict out) {
    size_t k = 0;
    for (size_t t = 0; t < n; t++)
        out[t] = 0.0;
    for (; k + 4 <= n_channels; k += 4) {
        const double a0 = coef[k], a1 = coef[k + 1], a2 = coef[k + 2], a3 = coef[k + 3];
        const double *restrict l0 = loads + k * stride, *restrict l1 = l0 + stride,
                               *restrict l2 = l1 + stride, *restrict l3 = l2 + stride;
        for (size_t t = 0; t < n; t++)
            out[t] += (a0 * l0[t] + a1 * l1[t]) + (a2 * l2[t] + a3 * l3[t]);
    }
    for (; k < n_channels; k++) {
        const double a = coef[k];
        const double *restrict l = loads + k * stride;
        for (size_t t = 0; t < n; t++)
            out[t] += a * l[t];
    }
}

static int process_point(rf_fatigue_engine *e, size_t p, const double *loads, size_t stride, size_t n) {
    double comp[6][BLOCK], x[BLOCK];
    const double *coef = e->coef + e->coef_offset[p];
    const size_t K = e->n_channels;
    const rf_sn_curve *curve = &e->curves[e->point_curve[p]];
    size_t c0 = e->counter_offset[p];
    int shell = e->is_shell[p];
    int n_comp = shell ? 3 : 6;
    for (int c = 0; c < n_comp; c++)
        superpose(coef + (size_t)c * K, K, loads, stride, n, comp[c]);
    if (shell) {
        const double *a = comp[0], *b = comp[1], *s12 = comp[2];
        switch (e->criterion) {
        case RF_CRIT_CRITICAL_PLANE:
            for (int j = 0; j < RF_CRITICAL_PLANES; j++) {
                double ct = e->cos_t[j], st = e->sin_t[j];
                for (size_t t = 0; t < n; t++)
                    x[t] = rf_plane_normal_stress(a[t], b[t], s12[t], ct, st);
                if (count_block(&e->ct, c0 + (size_t)j, x, n, curve)) return -1;
            }
            return 0;
        case RF_CRIT_ABS_MAX_PRINCIPAL:
            for (size_t t = 0; t < n; t++)
                x[t] = rf_equivalent_shell(a[t], b[t], s12[t], RF_CRIT_ABS_MAX_PRINCIPAL);
            break;
        case RF_CRIT_SIGNED_VON_MISES:
            for (size_t t = 0; t < n; t++)
                x[t] = rf_equivalent_shell(a[t], b[t], s12[t], RF_CRIT_SIGNED_VON_MISES);
            break;
        case RF_CRIT_VON_MISES:
            for (size_t t = 0; t < n; t++)
                x[t] = rf_equivalent_shell(a[t], b[t], s12[t], RF_CRIT_VON_MISES);
            break;
        case RF_CRIT_TRESCA:
            for (size_t t = 0; t < n; t++)
                x[t] = rf_equivalent_shell(a[t], b[t], s12[t], RF_CRIT_TRESCA);
            break;
        }
    } else {
        for (size_t t = 0; t < n; t++) {
            double s[6] = {comp[0][t], comp[1][t], comp[2][t], comp[3][t], comp[4][t], comp[5][t]};
            x[t] = rf_equivalent_solid(s, e->criterion);
        }
    }
    return count_block(&e->ct, c0, x, n, curve);
}

typedef struct work {
    rf_fatigue_engine *e;
    size_t p0, p1;
    const double *loads;
    size_t stride, n;
    int rc;
} work;

static void *run_work(void *arg) {
    work *w = arg;
    w->rc = 0;
    for (size_t t0 = 0; t0 < w->n && !w->rc; t0 += BLOCK) {
        size_t nb = w->n - t0 < BLOCK ? w->n - t0 : BLOCK;
        for (size_t p = w->p0; p < w->p1; p++)
            if (process_point(w->e, p, w->loads + t0, w->stride, nb)) {
                w->rc = -1;
                break;
            }
    }
    return NULL;
}

int rf_fatigue_engine_push(rf_fatigue_engine *e, const double *loads, size_t stride, size_t n,
                           rf_error *err) {
    if (n == 0) return 0;
    for (size_t k = 0; k < e->n_channels; k++) {
        const double *l = loads + k * stride;
        double lo = e->load_min[k], hi = e->load_max[k];
        for (size_t t = 0; t < n; t++) {
            lo = l[t] < lo ? l[t] : lo;
            hi = l[t] > hi ? l[t] : hi;
        }
        e->load_min[k] = lo, e->load_max[k] = hi;
    }
    int threads = e->n_threads;
    if ((double)e->n_points * (double)n < PARALLEL_WORK || (size_t)threads > e->n_points) threads = 1;
    work w[16] = {{0}};
    pthread_t tid[16];
    if (threads > 16) threads = 16;
    for (int i = 0; i < threads; i++)
        w[i] = (work){e,
                      e->n_points * (size_t)i / (size_t)threads,
                      e->n_points * (size_t)(i + 1) / (size_t)threads,
                      loads,
                      stride,
                      n,
                      0};
    int started = 1;
    for (int i = 1; i < threads; i++) {
        if (pthread_create(&tid[i], NULL, run_work, &w[i]) != 0) break;
        started++;
    }
    run_work(&w[0]);
    for (int i = started; i < threads; i++)
        run_work(&w[i]); /* threads that could not start */
    int rc = w[0].rc;
    for (int i = 1; i < threads; i++) {
        if (i < started) pthread_join(tid[i], NULL);
        rc |= w[i].rc;
    }
    e->n_samples += n;
    e->record_samples += n;
    if (rc) {
        snprintf(err->text, sizeof err->text, "fatigue engine: out of memory for a rainflow residue");
        return -1;
    }
    return 0;
}

int rf_fatigue_engine_finish(rf_fatigue_engine *e, rf_error *err) {
    for (size_t p = 0; p < e->n_points; p++)
        for (size_t i = e->counter_offset[p]; i < e->counter_offset[p + 1]; i++)
            if (finish_counter(&e->ct, i, &e->curves[e->point_curve[p]], e->residue)) {
                snprintf(err->text, sizeof err->text, "fatigue engine: out of memory closing a residue");
                return -1;
            }
    return 0;
}

void rf_fatigue_engine_damage(const rf_fatigue_engine *e, double *out) {
    for (size_t p = 0; p < e->n_points; p++) {
        double worst = 0;
        for (size_t i = e->counter_offset[p]; i < e->counter_offset[p + 1]; i++)
            worst = e->ct.damage[i] > worst ? e->ct.damage[i] : worst;
        out[p] = worst;
    }
}

size_t rf_fatigue_engine_samples(const rf_fatigue_engine *e) {
    return e->n_samples;
}

size_t rf_fatigue_engine_residue_max(const rf_fatigue_engine *e) {
    size_t m = 0;
    for (size_t i = 0; i < e->ct.n; i++)
        m = e->ct.len[i] > m ? e->ct.len[i] : m;
    return m;
}

/* ---------------------------------------------------------------- setup */

static double von_mises6(const double s[6]) {
    double dxy = s[0] - s[1], dyz = s[1] - s[2], dzx = s[2] - s[0];
    return sqrt(0.5 * (dxy * dxy + dyz * dyz + dzx * dzx) + 3.0 * (s[3] * s[3] + s[4] * s[4] + s[5] * s[5]));
}

void rf_fatigue_engine_destroy(rf_fatigue_engine *e) {
    if (!e) return;
    counters *ct = &e->ct;
    if (ct->stack)
        for (size_t i = 0; i < ct->n; i++)
            if (ct->cap[i] != SLAB_STACK) free(ct->stack[i]);
    free(ct->candidate), free(ct->direction), free(ct->started), free(ct->len), free(ct->cap),
        free(ct->stack);
    free(ct->damage), free(ct->slab);
    free(e->is_shell), free(e->coef_offset), free(e->coef), free(e->unit_von_mises), free(e->counter_offset);
    free(e->curves), free(e->point_curve), free(e->load_min), free(e->load_max);
    free(e->dom_value), free(e->dom_channel);
    free(e);
}

/* What a record's superposition needs (the coefficients, the dominant-channel data, the load ranges), built
 * for the engine's points from setup su; point p of the engine is point field_point[p] of su->field (NULL:
 * the same index). Nothing of the engine is changed. */
typedef struct record_coefficients {
    size_t *coef_offset;
    double *coef, *unit_von_mises, *load_min, *load_max;
} record_coefficients;

static void free_coefficients(record_coefficients *rc) {
    free(rc->coef_offset), free(rc->coef), free(rc->unit_von_mises), free(rc->load_min), free(rc->load_max);
    memset(rc, 0, sizeof *rc);
}

static int build_coefficients(const rf_fatigue_engine *e, const rf_fatigue_engine_setup *su,
                              const size_t *field_point, record_coefficients *out, rf_error *err) {
    const rf_stress_field *f = su->field;
    size_t np = e->n_points, K = su->n_channels;
    memset(out, 0, sizeof *out);
    out->coef_offset = calloc(np ? np : 1, sizeof *out->coef_offset);
    out->unit_von_mises = calloc((np ? np : 1) * K, sizeof *out->unit_von_mises);
    out->load_min = malloc(K * sizeof *out->load_min);
    out->load_max = malloc(K * sizeof *out->load_max);
    if (!out->coef_offset || !out->unit_von_mises || !out->load_min || !out->load_max) goto oom;
    for (size_t k = 0; k < K; k++) {
        out->load_min[k] = HUGE_VAL, out->load_max[k] = -HUGE_VAL;
        if (!(su->channel_p_fea[k] != 0) || !isfinite(su->channel_p_fea[k])) {
            snprintf(err->text, sizeof err->text,
                     "fatigue engine: channel %zu: P_FEA must be finite and non-zero", k + 1);
            goto fail;
        }
        if (su->channel_case[k] >= f->n_cases) {
            snprintf(err->text, sizeof err->text, "fatigue engine: channel %zu: load case index out of range",
                     k + 1);
            goto fail;
        }
    }
    size_t n_coef = 0;
    for (size_t p = 0; p < np; p++) {
        out->coef_offset[p] = n_coef;
        n_coef += (e->is_shell[p] ? 3 : 6) * K;
    }
    out->coef = malloc((n_coef ? n_coef : 1) * sizeof *out->coef);
    if (!out->coef) goto oom;
    for (size_t p = 0; p < np; p++) {
        size_t q = field_point ? field_point[p] : p;
        double e1[3], e2[3];
        if ((f->surface[q] != RF_SURFACE_SOLID) != e->is_shell[p]) {
            snprintf(err->text, sizeof err->text,
                     "node %lld %s: a shell point in one record, solid in another", (long long)f->node_id[q],
                     rf_surface_name((rf_surface)f->surface[q]));
            goto fail;
        }
        if (e->is_shell[p] && rf_shell_frame(f->normal + 3 * q, e1, e2)) {
            snprintf(err->text, sizeof err->text, "node %lld %s: the shell normal is zero",
                     (long long)f->node_id[q], rf_surface_name((rf_surface)f->surface[q]));
            goto fail;
        }
        double *c = out->coef + out->coef_offset[p];
        for (size_t k = 0; k < K; k++) {
            const double *s = f->stress_Pa + (q * f->n_cases + su->channel_case[k]) * 6;
            double unit[6];
            for (int j = 0; j < 6; j++)
                unit[j] = s[j] / su->channel_p_fea[k]; /* sigma_ij,k / P_FEA,k */
            out->unit_von_mises[p * K + k] = von_mises6(unit);
            if (e->is_shell[p]) {
                /* a free surface carries no traction: sigma n must vanish (else the normal is wrong or
                 * the stresses are not surface stresses); 1 % of the tensor's size allows for rounding */
                double n3[3];
                rf_shell_normal(f->normal + 3 * q, n3);
                double tx = s[0] * n3[0] + s[3] * n3[1] + s[5] * n3[2],
                       ty = s[3] * n3[0] + s[1] * n3[1] + s[4] * n3[2],
                       tz = s[5] * n3[0] + s[4] * n3[1] + s[2] * n3[2];
                double size = sqrt(s[0] * s[0] + s[1] * s[1] + s[2] * s[2] +
                                   2 * (s[3] * s[3] + s[4] * s[4] + s[5] * s[5]));
                double traction = sqrt(tx * tx + ty * ty + tz * tz);
                if (traction > 0.01 * size) {
                    snprintf(err->text, sizeof err->text,
                             "node %lld %s, load case '%s': the stress has a traction on the shell surface "
                             "of %.0f %% "
                             "of its size (sigma n should be 0 at a free surface): is the normal (%g, %g, "
                             "%g) right?",
                             (long long)f->node_id[q], rf_surface_name((rf_surface)f->surface[q]),
                             f->case_names[su->channel_case[k]], 100 * traction / size, f->normal[3 * q],
                             f->normal[3 * q + 1], f->normal[3 * q + 2]);
                    goto fail;
                }
                double local[3];
                rf_tensor_to_surface(unit, e1, e2, local);
                for (int j = 0; j < 3; j++)
                    c[(size_t)j * K + k] = local[j];
            } else {
                for (int j = 0; j < 6; j++)
                    c[(size_t)j * K + k] = unit[j];
            }
        }
    }
    return 0;
oom:
    snprintf(err->text, sizeof err->text, "fatigue engine: out of memory");
fail:
    free_coefficients(out);
    return -1;
}

static void take_coefficients(rf_fatigue_engine *e, record_coefficients *rc, size_t n_channels) {
    free(e->coef_offset), free(e->coef), free(e->unit_von_mises), free(e->load_min), free(e->load_max);
    e->coef_offset = rc->coef_offset, e->coef = rc->coef, e->unit_von_mises = rc->unit_von_mises;
    e->load_min = rc->load_min, e->load_max = rc->load_max;
    e->n_channels = n_channels;
    e->record_samples = 0;
    memset(rc, 0, sizeof *rc);
}

int rf_fatigue_engine_create(const rf_fatigue_engine_setup *su, rf_fatigue_engine **out, rf_error *err) {
    const rf_stress_field *f = su->field;
    *out = NULL;
    if (su->n_channels == 0) {
        snprintf(err->text, sizeof err->text, "fatigue engine: no load channels");
        return -1;
    }
    rf_fatigue_engine *e = calloc(1, sizeof *e);
    if (!e) goto oom;
    size_t np = f->n_points;
    e->n_points = np;
    e->criterion = su->criterion, e->residue = su->residue;
    e->n_threads = su->n_threads > 0 ? su->n_threads : 1;
    for (int j = 0; j < RF_CRITICAL_PLANES; j++) {
        double th = (double)j * 10.0 * 3.14159265358979323846 / 180.0;
        e->cos_t[j] = cos(th), e->sin_t[j] = sin(th);
    }
    e->is_shell = calloc(np ? np : 1, 1);
    e->counter_offset = calloc(np + 1, sizeof *e->counter_offset);
    e->point_curve = malloc((np ? np : 1) * sizeof *e->point_curve);
    size_t n_curves = 0;
    for (size_t p = 0; p < np; p++)
        n_curves = su->point_curve[p] + 1 > n_curves ? su->point_curve[p] + 1 : n_curves;
    e->curves = malloc((n_curves ? n_curves : 1) * sizeof *e->curves);
    if (!e->is_shell || !e->counter_offset || !e->point_curve || !e->curves) goto oom;
    memcpy(e->curves, su->curves, n_curves * sizeof *e->curves);
    memcpy(e->point_curve, su->point_curve, np * sizeof *e->point_curve);
    size_t n_counters = 0;
    for (size_t p = 0; p < np; p++) {
        int shell = f->surface[p] != RF_SURFACE_SOLID;
        if (!shell && su->criterion == RF_CRIT_CRITICAL_PLANE) {
            snprintf(err->text, sizeof err->text,
                     "node %lld: the critical-plane criterion is defined for shell surface points "
                     "(top/bottom) only; "
                     "this point is solid",
                     (long long)f->node_id[p]);
            rf_fatigue_engine_destroy(e);
            return -1;
        }
        e->is_shell[p] = (uint8_t)shell;
        e->counter_offset[p] = n_counters;
        n_counters += (shell && su->criterion == RF_CRIT_CRITICAL_PLANE) ? RF_CRITICAL_PLANES : 1;
    }
    e->counter_offset[np] = n_counters;
    record_coefficients rc;
    if (build_coefficients(e, su, NULL, &rc, err)) {
        rf_fatigue_engine_destroy(e);
        return -1;
    }
    take_coefficients(e, &rc, su->n_channels);
    counters *ct = &e->ct;
    ct->n = n_counters;
    size_t nc = n_counters ? n_counters : 1;
    ct->candidate = calloc(nc, sizeof *ct->candidate);
    ct->direction = calloc(nc, 1);
    ct->started = calloc(nc, 1);
    ct->len = calloc(nc, sizeof *ct->len);
    ct->cap = malloc(nc * sizeof *ct->cap);
    ct->stack = malloc(nc * sizeof *ct->stack);
    ct->damage = calloc(nc, sizeof *ct->damage);
    ct->slab = malloc(nc * SLAB_STACK * sizeof *ct->slab);
    if (!ct->candidate || !ct->direction || !ct->started || !ct->len || !ct->cap || !ct->stack ||
        !ct->damage || !ct->slab) {
        free(ct->stack);
        ct->stack = NULL;
        goto oom;
    }
    for (size_t i = 0; i < n_counters; i++)
        ct->cap[i] = SLAB_STACK, ct->stack[i] = ct->slab + i * SLAB_STACK;
    *out = e;
    return 0;
oom:
    if (e && e->ct.stack == NULL) e->ct.n = 0;
    rf_fatigue_engine_destroy(e);
    snprintf(err->text, sizeof err->text, "fatigue engine: out of memory");
    return -1;
}

/* The best dominant score of point p over the current record's channels, and its channel there. */
static double current_dominant(const rf_fatigue_engine *e, size_t p, size_t *channel) {
    size_t best = 0;
    double best_v = -1;
    for (size_t k = 0; k < e->n_channels; k++) {
        double range = e->record_samples ? e->load_max[k] - e->load_min[k] : 0;
        double v = e->unit_von_mises[p * e->n_channels + k] * range;
        if (v > best_v) best_v = v, best = k;
    }
    *channel = best;
    return best_v;
}

size_t rf_fatigue_engine_dominant_channel(const rf_fatigue_engine *e, size_t p) {
    size_t k;
    double v = current_dominant(e, p, &k);
    /* an earlier record keeps the point unless the current one moves it strictly more */
    if (e->dom_value && e->dom_value[p] >= v) return e->dom_channel[p];
    return e->channel_base + k;
}

int rf_fatigue_engine_next_record(rf_fatigue_engine *e, const rf_fatigue_engine_setup *su,
                                  const size_t *field_point, rf_error *err) {
    if (su->n_channels == 0) {
        snprintf(err->text, sizeof err->text, "fatigue engine: no load channels");
        return -1;
    }
    if (su->criterion != e->criterion || su->residue != e->residue) {
        snprintf(err->text, sizeof err->text,
                 "fatigue engine: a sequence is counted with one criterion and one residue mode");
        return -1;
    }
    if (!field_point && su->field->n_points != e->n_points) {
        snprintf(err->text, sizeof err->text,
                 "fatigue engine: the record has %zu result points, expected %zu", su->field->n_points,
                 e->n_points);
        return -1;
    }
    record_coefficients rc;
    if (build_coefficients(e, su, field_point, &rc, err)) return -1;
    if (!e->dom_value) {
        e->dom_value = malloc((e->n_points ? e->n_points : 1) * sizeof *e->dom_value);
        e->dom_channel = malloc((e->n_points ? e->n_points : 1) * sizeof *e->dom_channel);
        if (!e->dom_value || !e->dom_channel) {
            free(e->dom_value), free(e->dom_channel);
            e->dom_value = NULL, e->dom_channel = NULL;
            free_coefficients(&rc);
            snprintf(err->text, sizeof err->text, "fatigue engine: out of memory");
            return -1;
        }
        for (size_t p = 0; p < e->n_points; p++)
            e->dom_value[p] = -HUGE_VAL, e->dom_channel[p] = 0;
    }
    for (size_t p = 0; p < e->n_points; p++) { /* the finished record's dominant channel, per point */
        size_t k;
        double v = current_dominant(e, p, &k);
        if (v > e->dom_value[p]) e->dom_value[p] = v, e->dom_channel[p] = e->channel_base + k;
    }
    e->channel_base += e->n_channels;
    take_coefficients(e, &rc, su->n_channels);
    return 0;
}
