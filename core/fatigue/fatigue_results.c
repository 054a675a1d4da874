/* Result files of a fatigue computation (see fatigue_results.h and docs/fatigue.md "Outputs"). */
#include "railflex/fatigue_results.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>

#include "railflex/atomic_file.h"
#include "railflex/json_out.h"

#include "railflex_revision.h" /* generated: RAILFLEX_GIT_REV */
#ifndef RAILFLEX_BUILD_FLAGS
#define RAILFLEX_BUILD_FLAGS "unknown"
#endif

typedef struct node_point {
    int64_t node;
    size_t point;
} node_point;

static int by_node(const void *pa, const void *pb) {
    const node_point *a = pa, *b = pb;
    if (a->node != b->node) return a->node < b->node ? -1 : 1;
    return a->point < b->point ? -1 : a->point > b->point;
}

static int by_life(const void *pa, const void *pb) {
    const rf_fatigue_node_result *a = pa, *b = pb;
    if (a->life_repeats != b->life_repeats) return a->life_repeats < b->life_repeats ? -1 : 1;
    return a->node < b->node ? -1 : a->node > b->node;
}

static int make_dirs(const char *dir) {
    char buf[4096];
    snprintf(buf, sizeof buf, "%s", dir);
    for (char *p = buf + 1; *p; p++)
        if (*p == '/') {
            *p = '\0';
            if (mkdir(buf, 0777) && errno != EEXIST) return -1;
            *p = '/';
        }
    return mkdir(buf, 0777) && errno != EEXIST ? -1 : 0;
}

static int open_out(rf_atomic_file *f, const char *dir, const char *name, rf_error *err) {
    char path[4096];
    snprintf(path, sizeof path, "%s/%s", dir, name);
    if (rf_atomic_open(f, path, 0)) {
        snprintf(err->text, sizeof err->text, "%s: cannot write: %s", path, strerror(errno));
        return -1;
    }
    return 0;
}

static int commit_out(rf_atomic_file *f, rf_error *err) {
    if (rf_atomic_commit(f)) {
        snprintf(err->text, sizeof err->text, "%s: write failed: %s", f->final_path, strerror(errno));
        return -1;
    }
    return 0;
}

static const char *miner_name(rf_miner_rule r) {
    static const char *n[] = {"curve", "elementary", "original", "haibach"};
    return (unsigned)r < 4 ? n[r] : "?";
}

static int is_sequence(const rf_fatigue_results_input *in) {
    return in->n_records > 1;
}

/* The name of the engine's channel i: the load map's, or of a sequence the name with its record ("@2"). */
static const char *channel_name(const rf_fatigue_results_input *in, size_t i) {
    return is_sequence(in) ? in->channel_names[i] : in->map->loads[i].channel;
}

/* The distance one repeat covers: the route sample, or the sequence's total. */
static double repeat_m(const rf_fatigue_results_input *in) {
    return is_sequence(in) ? in->sequence_m : in->map->route_sample_m;
}

static void write_loads(FILE *fp, const rf_loadmap *m, const char *indent) {
    for (size_t k = 0; k < m->n_loads; k++) {
        fprintf(fp, "%s\n%s{\"channel\": ", k ? "," : "", indent);
        rf_json_string(fp, m->loads[k].channel);
        rf_json_key_string(fp, ", \"load_case\": ", m->loads[k].load_case);
        rf_json_key_number(fp, ", \"p_fea_si\": ", m->loads[k].p_fea_si, 10);
        fprintf(fp, "}");
    }
}

/* A sequence's records, each with its provenance and load map. */
static void write_records(FILE *fp, const rf_fatigue_results_input *in) {
    fprintf(fp, ",\n  \"sequence_m\": ");
    rf_json_number(fp, in->sequence_m, 10);
    fprintf(fp, ",\n  \"records\": [");
    for (size_t r = 0; r < in->n_records; r++) {
        const rf_fatigue_record_provenance *p = &in->records[r];
        fprintf(fp, "%s\n    {\"record\": %zu, \"case_id\": ", r ? "," : "", r + 1);
        rf_json_string(fp, p->case_id);
        rf_json_key_string(fp, ", \"case_file\": ", p->case_file);
        fprintf(fp, ", \"seed\": %llu, \"channels_source\": ", (unsigned long long)p->seed);
        rf_json_string(fp, p->source);
        rf_json_key_string(fp, ", \"stress_file\": ", p->stress_path);
        rf_json_key_string(fp, ", \"load_map\": ", p->map->path);
        rf_json_key_number(fp, ", \"route_sample_m\": ", p->map->route_sample_m, 10);
        rf_json_key_number(fp, ", \"output_rate_hz\": ", p->rate_hz, 10);
        rf_json_key_number(fp, ", \"t_first_s\": ", p->t_first_s, 10);
        fprintf(fp, ", \"samples\": %zu, \"loads\": [", p->n_samples);
        write_loads(fp, p->map, "      ");
        fprintf(fp, "]}");
    }
    fprintf(fp, "\n  ]");
}

static int write_summary(const rf_fatigue_results_input *in, const rf_fatigue_node_result *worst,
                         size_t n_nodes, rf_error *err) {
    const rf_stress_field *f = in->field;
    const rf_loadmap *m = in->map;
    rf_atomic_file out;
    if (open_out(&out, in->output_dir, RF_FATIGUE_SUMMARY_FILE, err)) return -1;
    FILE *fp = out.fp;
    char when[64];
    time_t now = time(NULL);
    strftime(when, sizeof when, "%Y-%m-%dT%H:%M:%SZ", gmtime(&now));
    rf_json_key_string(fp, "{\n  \"tool\": \"railflex-fatigue\",\n  \"git_revision\": ", RAILFLEX_GIT_REV);
    rf_json_key_string(fp, ",\n  \"compiler\": ", __VERSION__);
    rf_json_key_string(fp, ",\n  \"build\": ", RAILFLEX_BUILD_FLAGS);
    fprintf(fp, ",\n  \"written_utc\": \"%s\",\n  \"complete\": %s,\n  \"message\": ", when,
            in->complete ? "true" : "false");
    rf_json_string(fp, in->complete ? "" : in->message);
    rf_json_key_string(fp, ",\n  \"case_id\": ", in->case_id);
    rf_json_key_string(fp, ",\n  \"case_file\": ", in->case_file);
    fprintf(fp, ",\n  \"seed\": %llu,\n  \"channels_source\": ", (unsigned long long)in->seed);
    rf_json_string(fp, in->source);
    rf_json_key_string(fp, ",\n  \"stress_file\": ", in->stress_path);
    rf_json_key_string(fp, ",\n  \"load_map\": ", m->path);
    fprintf(
        fp,
        ",\n  \"criterion\": \"%s\",\n  \"residue\": \"%s\",\n  \"miner\": \"%s\",\n  \"route_sample_m\": ",
        rf_criterion_name(m->criterion), m->residue == RF_RESIDUE_HALF ? "half" : "repeated",
        miner_name(m->miner));
    rf_json_number(fp, repeat_m(in), 10); /* a sequence: its total distance */
    rf_json_key_number(fp, ",\n  \"output_rate_hz\": ", in->rate_hz, 10);
    rf_json_key_number(fp, ",\n  \"t_first_s\": ", in->t_first_s, 10);
    fprintf(fp, ",\n  \"samples\": %zu,\n  \"result_points\": %zu,\n  \"nodes\": %zu,\n  \"loads\": [",
            in->n_samples, f->n_points, n_nodes);
    write_loads(fp, m, "    ");
    fprintf(fp, "\n  ]");
    if (is_sequence(in)) write_records(fp, in);
    fprintf(fp, ",\n  \"sn_curves\": [");
    for (size_t j = 0; j < m->n_sn; j++) {
        const rf_sn_curve *c = &in->curves[j];
        fprintf(fp, "%s\n    {\"element_set\": ", j ? "," : "");
        rf_json_string(fp, m->sn[j].element_set);
        rf_json_key_string(fp, ", \"curve\": ", m->sn[j].curve_text);
        rf_json_key_number(fp, ", \"allowed_damage\": ", c->allowed_damage, 10);
        fprintf(fp, ", \"segments\": [");
        for (int s = 0; s < c->n_segments; s++) {
            fprintf(fp, "%s{\"slope\": ", s ? ", " : "");
            rf_json_number(fp, c->slope[s], 10);
            rf_json_key_number(fp, ", \"through_range_MPa\": ", c->seg_range_Pa[s] / 1e6, 10);
            rf_json_key_number(fp, ", \"through_cycles\": ", c->seg_cycles[s], 10);
            rf_json_key_number(fp, ", \"down_to_range_MPa\": ", c->low_range_Pa[s] / 1e6, 10);
            fprintf(fp, "}");
        }
        fprintf(fp, "]}");
    }
    fprintf(fp, "\n  ]");
    if (in->complete && worst) {
        size_t p = worst->point;
        fprintf(fp, ",\n  \"worst\": {\"node_id\": %lld, \"surface\": \"%s\", \"element_set\": ",
                (long long)worst->node, rf_surface_name((rf_surface)f->surface[p]));
        rf_json_string(fp, f->set_names[f->set_index[p]]);
        rf_json_key_number(fp, ", \"x_m\": ", f->xyz_m[3 * p], 10);
        rf_json_key_number(fp, ", \"y_m\": ", f->xyz_m[3 * p + 1], 10);
        rf_json_key_number(fp, ", \"z_m\": ", f->xyz_m[3 * p + 2], 10);
        rf_json_key_number(fp, ", \"damage_per_repeat\": ", worst->damage, 10);
        rf_json_key_number(fp, ", \"life_repeats\": ", worst->life_repeats, 10);
        rf_json_key_number(fp, ", \"life_km\": ", worst->life_km, 10);
        rf_json_key_string(fp, ", \"dominant_channel\": ", channel_name(in, worst->dominant));
        fprintf(fp, "}");
    }
    fprintf(fp, "\n}\n");
    return commit_out(&out, err);
}

int rf_fatigue_results_write(const rf_fatigue_results_input *in, rf_fatigue_summary *sum,
                             rf_fatigue_node_result *worst, rf_error *err) {
    const rf_stress_field *f = in->field;
    const rf_loadmap *m = in->map;
    size_t np = f->n_points;
    memset(worst, 0, sizeof *worst);
    if (make_dirs(in->output_dir)) {
        snprintf(err->text, sizeof err->text, "%s: cannot create the results folder: %s", in->output_dir,
                 strerror(errno));
        return -1;
    }
    double *damage = malloc((np ? np : 1) * sizeof *damage);
    node_point *order = malloc((np ? np : 1) * sizeof *order);
    rf_fatigue_node_result *nodes = malloc((np ? np : 1) * sizeof *nodes);
    if (!damage || !order || !nodes) {
        free(damage), free(order), free(nodes);
        snprintf(err->text, sizeof err->text, "fatigue results: out of memory");
        return -1;
    }
    rf_fatigue_engine_damage(in->engine, damage);
    for (size_t p = 0; p < np; p++)
        order[p] = (node_point){f->node_id[p], p};
    qsort(order, np, sizeof *order, by_node);
    /* one row per node: its result point of shortest life */
    size_t n_nodes = 0;
    for (size_t i = 0; i < np;) {
        size_t j = i;
        rf_fatigue_node_result best = {order[i].node, order[i].point, 0, HUGE_VAL, HUGE_VAL, 0};
        int first = 1;
        for (; j < np && order[j].node == order[i].node; j++) {
            size_t p = order[j].point;
            double allowed = in->curves[in->point_curve[p]].allowed_damage;
            double life = damage[p] > 0 ? allowed / damage[p] : HUGE_VAL;
            if (first || life < best.life_repeats || (life == best.life_repeats && damage[p] > best.damage)) {
                best.point = p, best.damage = damage[p], best.life_repeats = life;
                first = 0;
            }
        }
        best.life_km = best.life_repeats * repeat_m(in) / 1000.0; /* life in km = repeats x sample length */
        best.dominant = rf_fatigue_engine_dominant_channel(in->engine, best.point);
        nodes[n_nodes++] = best;
        i = j;
    }
    int rc = -1;
    rf_atomic_file out;
    if (!in->complete) {
        /* damage of closed cycles only, no residue, no life: never to be mistaken for a result */
        if (open_out(&out, in->output_dir, RF_FATIGUE_PARTIAL_FILE, err)) goto done;
        fprintf(out.fp, "node_id,x_m,y_m,z_m,damage_closed_cycles_so_far,surface,element_set\n");
        for (size_t i = 0; i < n_nodes; i++) {
            size_t p = nodes[i].point;
            fprintf(out.fp, "%lld,%.9g,%.9g,%.9g,%.9g,%s,%s\n", (long long)nodes[i].node, f->xyz_m[3 * p],
                    f->xyz_m[3 * p + 1], f->xyz_m[3 * p + 2], nodes[i].damage,
                    rf_surface_name((rf_surface)f->surface[p]), f->set_names[f->set_index[p]]);
        }
        if (commit_out(&out, err) || write_summary(in, NULL, n_nodes, err)) goto done;
        /* a complete result of an earlier run must not sit beside this one as if it were current */
        char path[4200];
        snprintf(path, sizeof path, "%s/%s", in->output_dir, RF_FATIGUE_NODES_FILE);
        remove(path);
        snprintf(path, sizeof path, "%s/%s", in->output_dir, RF_FATIGUE_HOTSPOTS_FILE);
        remove(path);
        rc = 0;
        goto done;
    }
    if (open_out(&out, in->output_dir, RF_FATIGUE_NODES_FILE, err)) goto done;
    fprintf(out.fp, "node_id,x_m,y_m,z_m,damage,life_repeats,life_km,surface,element_set,dominant_channel\n");
    for (size_t i = 0; i < n_nodes; i++) {
        size_t p = nodes[i].point;
        fprintf(out.fp, "%lld,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%s,%s,%s\n", (long long)nodes[i].node,
                f->xyz_m[3 * p], f->xyz_m[3 * p + 1], f->xyz_m[3 * p + 2], nodes[i].damage,
                nodes[i].life_repeats, nodes[i].life_km, rf_surface_name((rf_surface)f->surface[p]),
                f->set_names[f->set_index[p]], channel_name(in, nodes[i].dominant));
    }
    if (commit_out(&out, err)) goto done;
    qsort(nodes, n_nodes, sizeof *nodes, by_life);
    if (open_out(&out, in->output_dir, RF_FATIGUE_HOTSPOTS_FILE, err)) goto done;
    fprintf(out.fp,
            "rank,node_id,x_m,y_m,z_m,surface,element_set,damage,life_repeats,life_km,dominant_channel\n");
    for (size_t i = 0; i < n_nodes && i < m->hotspots; i++) {
        size_t p = nodes[i].point;
        fprintf(out.fp, "%zu,%lld,%.9g,%.9g,%.9g,%s,%s,%.9g,%.9g,%.9g,%s\n", i + 1, (long long)nodes[i].node,
                f->xyz_m[3 * p], f->xyz_m[3 * p + 1], f->xyz_m[3 * p + 2],
                rf_surface_name((rf_surface)f->surface[p]), f->set_names[f->set_index[p]], nodes[i].damage,
                nodes[i].life_repeats, nodes[i].life_km, channel_name(in, nodes[i].dominant));
    }
    if (commit_out(&out, err)) goto done;
    if (n_nodes) *worst = nodes[0];
    if (write_summary(in, n_nodes ? worst : NULL, n_nodes, err)) goto done;
    /* a partial file of an earlier, failed run would now be stale */
    char path[4200];
    snprintf(path, sizeof path, "%s/%s", in->output_dir, RF_FATIGUE_PARTIAL_FILE);
    remove(path);
    rc = 0;
done:
    sum->n_nodes = n_nodes;
    if (rc == 0 && in->complete && n_nodes) {
        size_t p = worst->point;
        sum->worst_damage = worst->damage;
        sum->worst_life_repeats = worst->life_repeats;
        sum->worst_life_km = worst->life_km;
        sum->worst_node = worst->node;
        sum->worst_surface = rf_surface_name((rf_surface)f->surface[p]);
        sum->worst_element_set = f->set_names[f->set_index[p]];
        sum->worst_channel = channel_name(in, worst->dominant);
    }
    free(damage), free(order), free(nodes);
    return rc;
}
