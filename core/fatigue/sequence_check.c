/* Checks of a sequence's later record against its first (see sequence_check.h). */
#include "sequence_check.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const char *miner_name(rf_miner_rule r) {
    static const char *n[] = {"curve", "elementary", "original", "haibach"};
    return (unsigned)r < 4 ? n[r] : "?";
}

static const char *residue_name(rf_residue_mode r) {
    return r == RF_RESIDUE_HALF ? "half" : "repeated";
}

/* The counting options of [fatigue]: one history is counted one way. */
static int check_options(const rf_sequence_record_view *a, const rf_sequence_record_view *b, size_t number,
                         rf_error *err) {
    const char *key = NULL, *want = NULL, *got = NULL;
    if (a->map->criterion != b->map->criterion)
        key = "criterion", want = rf_criterion_name(a->map->criterion),
        got = rf_criterion_name(b->map->criterion);
    else if (a->map->residue != b->map->residue)
        key = "residue", want = residue_name(a->map->residue), got = residue_name(b->map->residue);
    else if (a->map->miner != b->map->miner)
        key = "miner", want = miner_name(a->map->miner), got = miner_name(b->map->miner);
    if (!key) return 0;
    snprintf(
        err->text, sizeof err->text,
        "%s (record %zu): [fatigue] %s: expected \"%s\" (record 1's, %s), found \"%s\": the records of a "
        "sequence are counted as one history, one way",
        b->map->path, number, key, want, a->map->path, got);
    return -1;
}

typedef struct point_key {
    int64_t node;
    uint8_t surface;
    size_t index;
} point_key;

static int by_key(const void *pa, const void *pb) {
    const point_key *a = pa, *b = pb;
    if (a->node != b->node) return a->node < b->node ? -1 : 1;
    return (int)a->surface - (int)b->surface;
}

static int curves_equal(const rf_sn_curve *a, const rf_sn_curve *b) {
    if (a->n_segments != b->n_segments || a->mean_correction != b->mean_correction ||
        a->ultimate_Pa != b->ultimate_Pa || a->allowed_damage != b->allowed_damage)
        return 0;
    for (int j = 0; j < a->n_segments; j++)
        if (a->low_range_Pa[j] != b->low_range_Pa[j] || a->slope[j] != b->slope[j] ||
            a->seg_range_Pa[j] != b->seg_range_Pa[j] || a->seg_cycles[j] != b->seg_cycles[j])
            return 0;
    return 1;
}

static void unit(const double *n, double *u) {
    double len = sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    for (int j = 0; j < 3; j++)
        u[j] = len > 0 ? n[j] / len : 0;
}

/* Point q of the later record against point p of the first: coordinates, element set, normal. */
static int check_point(const rf_sequence_record_view *a, size_t p, const rf_sequence_record_view *b, size_t q,
                       size_t number, rf_error *err) {
    const rf_stress_field *fa = a->field, *fb = b->field;
    const double *xa = fa->xyz_m + 3 * p, *xb = fb->xyz_m + 3 * q;
    long long node = (long long)fa->node_id[p];
    const char *surface = rf_surface_name((rf_surface)fa->surface[p]);
    if (fabs(xa[0] - xb[0]) > RF_SEQUENCE_COORD_TOL_M || fabs(xa[1] - xb[1]) > RF_SEQUENCE_COORD_TOL_M ||
        fabs(xa[2] - xb[2]) > RF_SEQUENCE_COORD_TOL_M) {
        snprintf(
            err->text, sizeof err->text,
            "%s (record %zu): node %lld %s: coordinates expected (%.9g, %.9g, %.9g) m as in record 1's %s, "
            "found (%.9g, %.9g, %.9g) m: the records of a sequence must be on one mesh",
            b->stress_path, number, node, surface, xa[0], xa[1], xa[2], a->stress_path, xb[0], xb[1], xb[2]);
        return -1;
    }
    const char *sa = fa->set_names[fa->set_index[p]], *sb = fb->set_names[fb->set_index[q]];
    if (strcmp(sa, sb) != 0) {
        snprintf(err->text, sizeof err->text,
                 "%s (record %zu): node %lld %s: element_set expected '%s' as in record 1's %s, found '%s'",
                 b->stress_path, number, node, surface, sa, a->stress_path, sb);
        return -1;
    }
    if (fa->surface[p] != RF_SURFACE_SOLID) {
        double ua[3], ub[3];
        unit(fa->normal + 3 * p, ua);
        unit(fb->normal + 3 * q, ub);
        double d = sqrt((ua[0] - ub[0]) * (ua[0] - ub[0]) + (ua[1] - ub[1]) * (ua[1] - ub[1]) +
                        (ua[2] - ub[2]) * (ua[2] - ub[2]));
        if (d > RF_SEQUENCE_NORMAL_TOL) {
            snprintf(
                err->text, sizeof err->text,
                "%s (record %zu): node %lld %s: shell normal expected (%.6g, %.6g, %.6g) as in record 1's "
                "%s, found (%.6g, %.6g, %.6g)",
                b->stress_path, number, node, surface, ua[0], ua[1], ua[2], a->stress_path, ub[0], ub[1],
                ub[2]);
            return -1;
        }
    }
    return 0;
}

static int match_points(const rf_sequence_record_view *a, const rf_sequence_record_view *b, size_t number,
                        size_t *field_point, rf_error *err) {
    const rf_stress_field *fa = a->field, *fb = b->field;
    if (fa->n_points != fb->n_points) {
        snprintf(
            err->text, sizeof err->text,
            "%s (record %zu): result points expected %zu as in record 1's %s, found %zu: the records of a "
            "sequence must be on one mesh, with the same nodes",
            b->stress_path, number, fa->n_points, a->stress_path, fb->n_points);
        return -1;
    }
    size_t n = fb->n_points;
    point_key *keys = malloc((n ? n : 1) * sizeof *keys);
    if (!keys) {
        snprintf(err->text, sizeof err->text, "fatigue: out of memory");
        return -1;
    }
    for (size_t q = 0; q < n; q++)
        keys[q] = (point_key){fb->node_id[q], fb->surface[q], q};
    qsort(keys, n, sizeof *keys, by_key);
    int rc = 0;
    for (size_t p = 0; p < fa->n_points && !rc; p++) {
        point_key want = {fa->node_id[p], fa->surface[p], 0};
        const point_key *hit = bsearch(&want, keys, n, sizeof *keys, by_key);
        if (!hit) {
            snprintf(
                err->text, sizeof err->text,
                "%s (record %zu): node %lld %s: expected (it is in record 1's %s), not found: the records "
                "of a sequence must be on one mesh, with the same nodes",
                b->stress_path, number, (long long)fa->node_id[p],
                rf_surface_name((rf_surface)fa->surface[p]), a->stress_path);
            rc = -1;
            break;
        }
        field_point[p] = hit->index;
        rc = check_point(a, p, b, hit->index, number, err);
    }
    free(keys);
    return rc;
}

/* Every point's S-N curve in the later record's map is the one the first record gives it. */
static int match_curves(const rf_sequence_record_view *a, const rf_sequence_record_view *b, size_t number,
                        rf_error *err) {
    const rf_loadmap *mb = b->map;
    rf_sn_curve *built = calloc(mb->n_sn ? mb->n_sn : 1, sizeof *built);
    char *done = calloc(mb->n_sn ? mb->n_sn : 1, 1);
    if (!built || !done) {
        free(built), free(done);
        snprintf(err->text, sizeof err->text, "fatigue: out of memory");
        return -1;
    }
    int rc = 0;
    const rf_stress_field *fa = a->field;
    for (size_t p = 0; p < fa->n_points && !rc; p++) {
        const char *set = fa->set_names[fa->set_index[p]];
        const rf_loadmap_sn *e = rf_loadmap_sn_for(mb, set);
        if (!e) {
            snprintf(err->text, sizeof err->text,
                     "%s (record %zu): node %lld (element set '%s') has no S-N curve: expected the curve of "
                     "record "
                     "1's %s, found none",
                     mb->path, number, (long long)fa->node_id[p], set, a->map->path);
            rc = -1;
            break;
        }
        size_t j = (size_t)(e - mb->sn);
        char msg[400];
        if (!done[j]) {
            if (rf_sn_curve_build(&e->spec, mb->miner, e->curve_text, &built[j], msg, sizeof msg)) {
                snprintf(err->text, sizeof err->text, "%s:%d: %s", mb->path, e->line, msg);
                rc = -1;
                break;
            }
            built[j].mean_correction = e->mean_correction;
            built[j].ultimate_Pa = e->ultimate_Pa;
            built[j].allowed_damage = e->allowed_damage;
            done[j] = 1;
        }
        size_t i = a->point_curve[p];
        if (!curves_equal(&a->curves[i], &built[j])) {
            const rf_loadmap_sn *ea = &a->map->sn[i];
            snprintf(
                err->text, sizeof err->text,
                "%s:%d (record %zu): [[sn]] element_set = \"%s\" (node %lld): curve expected \"%s\" with "
                "allowed_damage %g and the same mean-stress correction, as record 1's %s:%d, found \"%s\" "
                "with allowed_damage %g: one history is counted with one S-N curve per point",
                mb->path, e->line, number, e->element_set, (long long)fa->node_id[p], ea->curve_text,
                ea->allowed_damage, a->map->path, ea->line, e->curve_text, e->allowed_damage);
            rc = -1;
        }
    }
    free(built), free(done);
    return rc;
}

int rf_sequence_match_record(const rf_sequence_record_view *first, const rf_sequence_record_view *later,
                             size_t number, size_t *field_point, rf_error *err) {
    if (check_options(first, later, number, err)) return -1;
    if (match_points(first, later, number, field_point, err)) return -1;
    return match_curves(first, later, number, err);
}
