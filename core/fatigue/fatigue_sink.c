/* The fatigue consumer sink (see fatigue_sink.h): channel mapping, unit checks, buffering of load
 * samples into channel-major blocks for the engine, gap and NaN detection, and finalisation; for a
 * sequence of records (rf_fatigue_sequence_sink_create) the records' streams one after another into the
 * same counters (sequence_check.c matches their points and curves). */
#include "railflex/fatigue_sink.h"
#include "railflex/suggest.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "railflex/fatigue_engine.h"
#include "railflex/fatigue_results.h"
#include "sequence_check.h"

#define BUFFER_SAMPLES 1024

/* What the sink keeps of each record: its inputs, its channel-to-case map, and where its stream came from. */
typedef struct record_state {
    rf_fatigue_record in;
    size_t *channel_case;
    double *channel_p_fea;
    size_t *field_point; /* engine point -> point of this record's field (NULL for the first record) */
    char *stress_path, *source;
    char case_id[128], case_file[1024];
    uint64_t seed;
    double rate_hz, t_first_s;
    size_t n_samples;
} record_state;

typedef struct fatigue_sink {
    const rf_stress_field *field; /* the first record's: the engine's points and the result rows */
    const rf_loadmap *map;        /* the first record's: counting options, S-N curves, hot spots */
    rf_fatigue_options opt;
    char *output_dir;
    rf_sn_curve *curves; /* one per [[sn]] entry of the first record's map */
    size_t *point_curve;
    size_t n_records, current; /* the record whose stream comes next or is under way */
    record_state *records;
    char **channel_names; /* a sequence: every record's channels as "name@record", in the engine's order */
    double sequence_m;
    int over; /* the sequence ended (incomplete): no further record is taken */
    /* per record stream */
    rf_fatigue_engine *engine;
    size_t n_stream_channels;
    size_t *stream_index; /* per load: column in the stream */
    double *stream_to_si; /* per load: SI factor of the stream's unit */
    double *buffer;       /* [load][BUFFER_SAMPLES] */
    size_t fill;
    double rate_hz, t_next_s, t_first_s;
    size_t n_samples, n_samples_total;
    int began, failed, gap, stream_ready;
    char message[512];
    char case_id[128], case_file[1024];
    uint64_t seed;
    /* results */
    rf_fatigue_summary summary;
    rf_fatigue_node_result worst;
} fatigue_sink;

static void free_stream(fatigue_sink *s) {
    s->stream_ready = 0;
    free(s->stream_index), free(s->stream_to_si), free(s->buffer);
    s->stream_index = NULL, s->stream_to_si = NULL, s->buffer = NULL;
}

static void free_run(fatigue_sink *s) {
    rf_fatigue_engine_destroy(s->engine);
    s->engine = NULL;
    free_stream(s);
}

static void sink_destroy(void *self) {
    fatigue_sink *s = self;
    if (!s) return;
    free_run(s);
    for (size_t r = 0; s->records && r < s->n_records; r++) {
        record_state *rs = &s->records[r];
        free(rs->channel_case), free(rs->channel_p_fea), free(rs->field_point);
        free(rs->stress_path), free(rs->source);
    }
    if (s->channel_names) {
        size_t n = 0;
        for (size_t r = 0; r < s->n_records; r++)
            n += s->records[r].in.map->n_loads;
        for (size_t i = 0; i < n; i++)
            free(s->channel_names[i]);
    }
    free(s->channel_names), free(s->records);
    free(s->curves), free(s->point_curve);
    free(s->output_dir);
    free(s);
}

static int is_sequence(const fatigue_sink *s) {
    return s->n_records > 1;
}

/* A message about the current record: of a sequence it says which record it is. */
static void record_message(const fatigue_sink *s, char *out, size_t len, const char *text) {
    if (is_sequence(s))
        snprintf(out, len, "record %zu of %zu (%s): %s", s->current + 1, s->n_records,
                 s->records[s->current].source, text);
    else
        snprintf(out, len, "%s", text);
}

static int sink_begin(void *self, const rf_run_meta *meta, rf_error *err) {
    fatigue_sink *s = self;
    if (s->over || s->current >= s->n_records) {
        snprintf(err->text, sizeof err->text,
                 s->over ? "fatigue: the sequence already ended incomplete at record %zu of %zu"
                         : "fatigue: every record of the sequence (%zu of %zu) was counted already",
                 s->current + 1, s->n_records);
        return -1;
    }
    record_state *rs = &s->records[s->current];
    /* until this record's end: not begun (a refusal here leaves no earlier record's summary standing) */
    memset(&s->summary, 0, sizeof s->summary);
    s->summary.n_records = s->n_records, s->summary.records_done = s->current;
    s->summary.sequence_m = s->sequence_m, s->summary.n_points = s->field->n_points;
    if (s->current == 0) {
        free_run(s);
        s->n_samples_total = 0;
    } else
        free_stream(s);
    const rf_loadmap *m = rs->in.map;
    s->began = 1, s->failed = 0, s->gap = 0, s->fill = 0, s->n_samples = 0, s->message[0] = '\0';
    snprintf(s->case_id, sizeof s->case_id, "%s", meta->case_id ? meta->case_id : "");
    snprintf(s->case_file, sizeof s->case_file, "%s", meta->case_file ? meta->case_file : "");
    s->seed = meta->seed;
    if (!s->opt.output_dir && s->current == 0) {
        free(s->output_dir);
        s->output_dir = strdup(meta->output_dir ? meta->output_dir : ".");
    }
    s->rate_hz = meta->output_rate_hz;
    if (!(s->rate_hz > 0)) {
        snprintf(err->text, sizeof err->text, "fatigue: the stream has no output rate (got %g Hz)",
                 s->rate_hz);
        return -1;
    }
    s->stream_index = malloc(m->n_loads * sizeof *s->stream_index);
    s->stream_to_si = malloc(m->n_loads * sizeof *s->stream_to_si);
    s->buffer = malloc(m->n_loads * BUFFER_SAMPLES * sizeof *s->buffer);
    if (!s->stream_index || !s->stream_to_si || !s->buffer) {
        snprintf(err->text, sizeof err->text, "fatigue: out of memory");
        return -1;
    }
    s->n_stream_channels = meta->n_channels;
    for (size_t i = 0; i < m->n_loads; i++) {
        const rf_loadmap_load *l = &m->loads[i];
        size_t found = meta->n_channels, best = 0, best_d = (size_t)-1;
        for (size_t c = 0; c < meta->n_channels; c++) {
            if (strcmp(meta->channels[c].name, l->channel) == 0) {
                found = c;
                break;
            }
            size_t d = rf_edit_distance(meta->channels[c].name, l->channel);
            if (d < best_d) best_d = d, best = c;
        }
        if (found == meta->n_channels) {
            snprintf(err->text, sizeof err->text,
                     "%s:%d: load channel '%s' is not in the stream (%zu channels%s%s%s)", m->path, l->line,
                     l->channel, meta->n_channels, meta->n_channels ? "; nearest: '" : "",
                     meta->n_channels ? meta->channels[best].name : "", meta->n_channels ? "'" : "");
            return -1;
        }
        const char *dim_map, *dim_stream;
        double si_map, si_stream;
        const char *unit = meta->channels[found].unit ? meta->channels[found].unit : "";
        rf_unit_parse(l->unit, &dim_map, &si_map);
        if (rf_unit_parse(unit, &dim_stream, &si_stream) || strcmp(dim_map, dim_stream) != 0) {
            snprintf(err->text, sizeof err->text,
                     "%s:%d: load channel '%s': units do not match: the load map gives P_FEA in '%s' (%s), "
                     "the stream's "
                     "channel is in '%s'",
                     m->path, l->line, l->channel, l->unit, dim_map, unit);
            return -1;
        }
        s->stream_index[i] = found;
        s->stream_to_si[i] = si_stream;
    }
    rf_fatigue_engine_setup su = {rs->in.field,      m->n_loads, rs->channel_case,
                                  rs->channel_p_fea, s->curves,  s->point_curve,
                                  m->criterion,      m->residue, s->opt.n_threads > 0 ? s->opt.n_threads : 2};
    if (s->current == 0 ? rf_fatigue_engine_create(&su, &s->engine, err)
                        : rf_fatigue_engine_next_record(s->engine, &su, rs->field_point, err))
        return -1;
    s->stream_ready = 1;
    return 0;
}

static int flush_buffer(fatigue_sink *s, rf_error *err) {
    if (!s->fill) return 0;
    int rc = rf_fatigue_engine_push(s->engine, s->buffer, BUFFER_SAMPLES, s->fill, err);
    s->fill = 0;
    return rc;
}

static int sink_samples(void *self, double t_first_s, size_t n, const double *values, rf_error *err) {
    fatigue_sink *s = self;
    if (!s->engine || !s->stream_ready) {
        snprintf(err->text, sizeof err->text, "fatigue: samples before a successful begin");
        return -1;
    }
    double dt = 1.0 / s->rate_hz;
    if (s->n_samples == 0)
        s->t_first_s = t_first_s;
    else if (fabs(t_first_s - s->t_next_s) > 0.5 * dt) {
        /* a hole or an overlap in the stream: the history is not the simulated one any more */
        s->gap = 1;
        char text[400];
        snprintf(text, sizeof text, "stream gap: expected a sample at t = %.9g s, got t = %.9g s",
                 s->t_next_s, t_first_s);
        record_message(s, s->message, sizeof s->message, text);
    }
    const rf_loadmap *m = s->records[s->current].in.map;
    const size_t K = m->n_loads, C = s->n_stream_channels;
    for (size_t t = 0; t < n; t++) {
        const double *row = values + t * C;
        for (size_t k = 0; k < K; k++) {
            double v = row[s->stream_index[k]];
            if (!isfinite(v)) {
                s->failed = 1;
                char text[400];
                snprintf(text, sizeof text, "load channel '%s' is %g at t = %.9g s", m->loads[k].channel, v,
                         t_first_s + (double)t * dt);
                record_message(s, s->message, sizeof s->message, text);
                snprintf(err->text, sizeof err->text, "fatigue: %s", s->message);
                return -1;
            }
            s->buffer[k * BUFFER_SAMPLES + s->fill] = v * s->stream_to_si[k];
        }
        if (++s->fill == BUFFER_SAMPLES && flush_buffer(s, err)) {
            s->failed = 1;
            return -1;
        }
    }
    s->n_samples += n;
    s->n_samples_total += n;
    s->t_next_s = t_first_s + (double)n * dt;
    return 0;
}

static int sink_status(void *self, const rf_run_status *status, rf_error *err) {
    (void)self, (void)status, (void)err;
    return 0;
}

/* The current record's stream ended well: its provenance is kept for the summary. */
static void keep_provenance(fatigue_sink *s) {
    record_state *rs = &s->records[s->current];
    snprintf(rs->case_id, sizeof rs->case_id, "%s", s->case_id);
    snprintf(rs->case_file, sizeof rs->case_file, "%s", s->case_file);
    rs->seed = s->seed, rs->rate_hz = s->rate_hz, rs->t_first_s = s->t_first_s, rs->n_samples = s->n_samples;
}

static int sink_end(void *self, int completed, rf_error *err) {
    fatigue_sink *s = self;
    memset(&s->summary, 0, sizeof s->summary);
    s->summary.n_points = s->field->n_points;
    s->summary.n_samples = s->n_samples_total;
    s->summary.n_records = s->n_records;
    s->summary.records_done = s->current;
    s->summary.sequence_m = s->sequence_m;
    if (!s->engine || !s->stream_ready) {
        /* (of a later record too: its refusal at begin, a channel or unit mismatch, is an input error) */
        s->summary.message = "the stream never began";
        return 0;
    }
    s->summary.began = 1;
    if (!s->failed && flush_buffer(s, err)) s->failed = 1;
    if (!completed && !s->message[0])
        record_message(s, s->message, sizeof s->message, "its input stream is incomplete");
    if (s->n_samples < 2 && !s->message[0])
        record_message(s, s->message, sizeof s->message, "fewer than 2 samples");
    int complete = completed && !s->failed && !s->gap && s->n_samples >= 2;
    free_stream(s); /* the next record's begin maps its own channels */
    if (complete) keep_provenance(s);
    if (complete && s->current + 1 < s->n_records) {
        /* a record of the sequence, not the last: the counters go on into the next record */
        s->current++;
        s->summary.records_done = s->current;
        return 0;
    }
    if (complete) s->summary.records_done = s->current + 1;
    s->over = !complete;
    rf_fatigue_record_provenance *prov = malloc(s->n_records * sizeof *prov);
    if (!prov) {
        snprintf(err->text, sizeof err->text, "fatigue: out of memory");
        return -1;
    }
    for (size_t r = 0; r < s->n_records; r++) {
        const record_state *rs = &s->records[r];
        prov[r] = (rf_fatigue_record_provenance){rs->in.map,  rs->stress_path, rs->source,
                                                 rs->case_id, rs->case_file,   rs->seed,
                                                 rs->rate_hz, rs->t_first_s,   rs->n_samples};
    }
    const record_state *first = &s->records[0];
    /* the first record's provenance heads the summary (a single record: the stream just ended) */
    const char *case_id = s->current == 0 ? s->case_id : first->case_id;
    const char *case_file = s->current == 0 ? s->case_file : first->case_file;
    uint64_t seed = s->current == 0 ? s->seed : first->seed;
    double rate_hz = s->current == 0 ? s->rate_hz : first->rate_hz;
    double t_first_s = s->current == 0 ? s->t_first_s : first->t_first_s;
    rf_fatigue_results_input in = {s->field,
                                   s->map,
                                   s->engine,
                                   s->curves,
                                   s->point_curve,
                                   s->output_dir,
                                   first->stress_path,
                                   first->source,
                                   case_id,
                                   case_file,
                                   seed,
                                   rate_hz,
                                   t_first_s,
                                   s->n_samples_total,
                                   complete,
                                   s->message,
                                   s->n_records,
                                   prov,
                                   (const char *const *)s->channel_names,
                                   s->sequence_m};
    int rc = (complete && rf_fatigue_engine_finish(s->engine, err)) ||
             rf_fatigue_results_write(&in, &s->summary, &s->worst, err);
    free(prov);
    if (rc) return -1;
    s->summary.completed = complete;
    s->summary.message = complete ? NULL : s->message;
    s->summary.n_records = s->n_records;
    s->summary.records_done = complete ? s->n_records : s->current;
    s->summary.sequence_m = s->sequence_m;
    return 0;
}

void rf_fatigue_sink_summary(const rf_sink *sink, rf_fatigue_summary *out) {
    const fatigue_sink *s = sink->self;
    *out = s->summary;
}

double rf_fatigue_sink_worst_so_far(const rf_sink *sink, int64_t *node) {
    const fatigue_sink *s = sink->self;
    *node = -1;
    if (!s->engine) return 0;
    double *d = malloc(s->field->n_points * sizeof *d);
    if (!d) return 0;
    rf_fatigue_engine_damage(s->engine, d);
    double worst = 0;
    for (size_t p = 0; p < s->field->n_points; p++)
        if (d[p] > worst) worst = d[p], *node = s->field->node_id[p];
    free(d);
    return worst;
}

/* Record r's load cases in its stress field. */
static int map_load_cases(record_state *rs, rf_error *err) {
    const rf_loadmap *map = rs->in.map;
    const rf_stress_field *field = rs->in.field;
    for (size_t i = 0; i < map->n_loads; i++) {
        long c = rf_stress_field_case(field, map->loads[i].load_case);
        if (c < 0) {
            char cases[256] = "";
            size_t used = 0;
            for (size_t k = 0; k < field->n_cases && used + 2 < sizeof cases; k++)
                used += (size_t)snprintf(cases + used, sizeof cases - used, "%s%s", k ? ", " : "",
                                         field->case_names[k]);
            snprintf(err->text, sizeof err->text,
                     "%s:%d: load case '%s' (channel '%s') has no stresses in %s (it has: %s)", map->path,
                     map->loads[i].line, map->loads[i].load_case, map->loads[i].channel,
                     rs->in.stress_path ? rs->in.stress_path : "the stress file", cases);
            return -1;
        }
        rs->channel_case[i] = (size_t)c;
        rs->channel_p_fea[i] = map->loads[i].p_fea_si;
    }
    return 0;
}

int rf_fatigue_sequence_sink_create(const rf_fatigue_record *records, size_t n_records,
                                    const rf_fatigue_options *opt, rf_sink *sink, rf_error *err) {
    memset(sink, 0, sizeof *sink);
    if (n_records == 0) {
        snprintf(err->text, sizeof err->text, "fatigue: a sequence needs at least one record");
        return -1;
    }
    const rf_stress_field *field = records[0].field;
    const rf_loadmap *map = records[0].map;
    fatigue_sink *s = calloc(1, sizeof *s);
    if (!s) goto oom;
    s->field = field, s->map = map, s->opt = *opt;
    s->n_records = n_records;
    s->output_dir = opt->output_dir ? strdup(opt->output_dir) : NULL;
    s->records = calloc(n_records, sizeof *s->records);
    s->curves = calloc(map->n_sn ? map->n_sn : 1, sizeof *s->curves);
    s->point_curve = calloc(field->n_points ? field->n_points : 1, sizeof *s->point_curve);
    if ((opt->output_dir && !s->output_dir) || !s->records || !s->curves || !s->point_curve) goto oom;
    for (size_t r = 0; r < n_records; r++) {
        record_state *rs = &s->records[r];
        rs->in = records[r];
        const rf_loadmap *m = records[r].map;
        rs->stress_path = strdup(records[r].stress_path ? records[r].stress_path : "");
        rs->source = strdup(records[r].source ? records[r].source : "in-process");
        rs->channel_case = calloc(m->n_loads ? m->n_loads : 1, sizeof *rs->channel_case);
        rs->channel_p_fea = calloc(m->n_loads ? m->n_loads : 1, sizeof *rs->channel_p_fea);
        if (!rs->stress_path || !rs->source || !rs->channel_case || !rs->channel_p_fea) goto oom;
        s->sequence_m += m->route_sample_m;
    }
    if (map_load_cases(&s->records[0], err)) goto fail;
    char msg[512];
    for (size_t j = 0; j < map->n_sn; j++) {
        const rf_loadmap_sn *e = &map->sn[j];
        if (rf_sn_curve_build(&e->spec, map->miner, e->curve_text, &s->curves[j], msg, sizeof msg)) {
            snprintf(err->text, sizeof err->text, "%s:%d: %s", map->path, e->line, msg);
            goto fail;
        }
        s->curves[j].mean_correction = e->mean_correction;
        s->curves[j].ultimate_Pa = e->ultimate_Pa;
        s->curves[j].allowed_damage = e->allowed_damage;
    }
    for (size_t p = 0; p < field->n_points; p++) {
        const char *set = field->set_names[field->set_index[p]];
        const rf_loadmap_sn *e = rf_loadmap_sn_for(map, set);
        if (!e) {
            snprintf(err->text, sizeof err->text,
                     "node %lld (element set '%s') has no S-N curve: add [[sn]] element_set = \"%s\" (or "
                     "\"*\") to %s",
                     (long long)field->node_id[p], set, set, map->path);
            goto fail;
        }
        s->point_curve[p] = (size_t)(e - map->sn);
    }
    /* the later records: their load cases, their points matched to the first record's, the same curves */
    for (size_t r = 1; r < n_records; r++) {
        record_state *rs = &s->records[r];
        if (map_load_cases(rs, err)) goto fail;
        rs->field_point = malloc((field->n_points ? field->n_points : 1) * sizeof *rs->field_point);
        if (!rs->field_point) goto oom;
        rf_sequence_record_view first = {records[0].field, records[0].map, s->records[0].stress_path,
                                         s->curves, s->point_curve};
        rf_sequence_record_view later = {rs->in.field, rs->in.map, rs->stress_path, NULL, NULL};
        if (rf_sequence_match_record(&first, &later, r + 1, rs->field_point, err)) goto fail;
    }
    if (n_records > 1) {
        size_t n = 0, i = 0;
        for (size_t r = 0; r < n_records; r++)
            n += records[r].map->n_loads;
        s->channel_names = calloc(n ? n : 1, sizeof *s->channel_names);
        if (!s->channel_names) goto oom;
        for (size_t r = 0; r < n_records; r++)
            for (size_t k = 0; k < records[r].map->n_loads; k++, i++) {
                const char *name = records[r].map->loads[k].channel;
                size_t len = strlen(name) + 24;
                s->channel_names[i] = malloc(len);
                if (!s->channel_names[i]) goto oom;
                snprintf(s->channel_names[i], len, "%s@%zu", name, r + 1);
            }
    }
    sink->self = s;
    sink->begin = sink_begin;
    sink->samples = sink_samples;
    sink->status = sink_status;
    sink->end = sink_end;
    sink->destroy = sink_destroy;
    return 0;
oom:
    snprintf(err->text, sizeof err->text, "fatigue: out of memory");
fail:
    sink_destroy(s);
    return -1;
}

int rf_fatigue_sink_create(const rf_stress_field *field, const rf_loadmap *map, const rf_fatigue_options *opt,
                           rf_sink *sink, rf_error *err) {
    rf_fatigue_record one = {field, map, opt->stress_path, opt->source};
    return rf_fatigue_sequence_sink_create(&one, 1, opt, sink, err);
}
