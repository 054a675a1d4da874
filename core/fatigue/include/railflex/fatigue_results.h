/* Result files of a fatigue computation: life per node (the renderer's input), the hot-spot table and
 * the provenance summary, or, for a stream that did not complete, only the damage so far marked partial.
 */
#ifndef RAILFLEX_FATIGUE_RESULTS_H
#define RAILFLEX_FATIGUE_RESULTS_H

#include "railflex/fatigue_engine.h"
#include "railflex/fatigue_sink.h"

typedef struct rf_fatigue_node_result {
    int64_t node;
    size_t point;        /* the node's worst result point (surface) */
    double damage;       /* per route sample */
    double life_repeats; /* allowed damage / damage */
    double life_km;
    size_t dominant; /* load index in the load map */
} rf_fatigue_node_result;

/* Where one record of a sequence came from (the summary's "records"). */
typedef struct rf_fatigue_record_provenance {
    const rf_loadmap *map;
    const char *stress_path, *source, *case_id, *case_file;
    uint64_t seed;
    double rate_hz, t_first_s;
    size_t n_samples;
} rf_fatigue_record_provenance;

typedef struct rf_fatigue_results_input {
    const rf_stress_field *field;
    const rf_loadmap *map;
    const rf_fatigue_engine *engine;
    const rf_sn_curve *curves;
    const size_t *point_curve;
    const char *output_dir, *stress_path, *source, *case_id, *case_file;
    uint64_t seed;
    double rate_hz, t_first_s;
    size_t n_samples;
    int complete;
    const char *message;
    /* a sequence of records (n_records > 1; 0 or 1: a single record, the fields below unused): the life is
     * in repeats of the sequence and km of sequence_m; channel_names[i] names the engine's channel i of the
     * sequence; the summary lists the records (field, map, the provenance above: the first record's) */
    size_t n_records;
    const rf_fatigue_record_provenance *records;
    const char *const *channel_names;
    double sequence_m;
} rf_fatigue_results_input;

/* Writes the files (atomically) and fills the summary and the worst node. 0 ok, -1 with a message. */
int rf_fatigue_results_write(const rf_fatigue_results_input *in, rf_fatigue_summary *summary,
                             rf_fatigue_node_result *worst, rf_error *err);

#endif
