/* The fatigue consumer as an rf_sink: begin() maps the stream's channels to the load map's load cases,
 * samples() superposes and counts, end(completed) closes the residues and writes life per node, the
 * hot-spot table and provenance; a stream that did not complete never becomes a life. The same sink
 * runs in-process in `railflex run`, behind the LCM consumer framework, or fed from a channels CSV.
 */
#ifndef RAILFLEX_FATIGUE_SINK_H
#define RAILFLEX_FATIGUE_SINK_H

#include <stdint.h>

#include "railflex/loadmap.h"
#include "railflex/sink.h"
#include "railflex/stress_field.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct rf_fatigue_options {
    const char *output_dir;  /* results folder; NULL: the run's output_dir from begin() */
    const char *stress_path; /* for provenance */
    const char *source;      /* where the channels came from, for provenance ("in-process", a path, a URL) */
    int n_threads;           /* 0: 2 */
} rf_fatigue_options;

typedef struct rf_fatigue_summary {
    int began;           /* 1: begin() accepted the stream (channels and units matched) */
    int completed;       /* 1: the stream completed and a life was computed */
    const char *message; /* why not, when completed = 0 */
    size_t n_points, n_nodes, n_samples;
    double worst_damage; /* per route sample */
    double worst_life_repeats, worst_life_km;
    int64_t worst_node;
    const char *worst_surface, *worst_element_set, *worst_channel;
    size_t n_records;    /* the records of the sequence (1: a single record) */
    size_t records_done; /* the records counted to their end so far */
    double sequence_m;   /* the sequence's distance: the sum of the records' route_sample_m */
} rf_fatigue_summary;

/* One record of a sequence (docs/fatigue.md, "A sequence of records"): its unit-load stresses and load map
 * (the record's own load cases and channels; the result points, the S-N curve of each point, the criterion,
 * the residue and Miner rule must be the first record's), and for the provenance where they came from. */
typedef struct rf_fatigue_record {
    const rf_stress_field *field;
    const rf_loadmap *map;
    const char *stress_path; /* provenance */
    const char *source;      /* provenance: where the record's channels come from */
} rf_fatigue_record;

/* Checks stresses against the load map (every load case has stresses, every element set an S-N curve)
 * and fills *sink. field and map must outlive the sink. 0 ok, -1 with a message. */
int rf_fatigue_sink_create(const rf_stress_field *field, const rf_loadmap *map,
                           const rf_fatigue_options *options, rf_sink *sink, rf_error *err);

/* A sequence of records counted as one stress history per result point, repeated as a whole: the sink takes
 * the records' streams one after another, each begin .. end; the end of a record that is not the last counts
 * nothing out (the counters go on into the next record, rf_fatigue_engine_next_record), the last record's end
 * closes the residues and writes the life in repeats of the sequence and in km of its total distance. A
 * record that does not complete ends the sequence as incomplete (no life; the damage so far in the partial
 * file). The records' points are matched by (node, surface): every record must have the first record's
 * points, at the same coordinates (1e-6 m), with the same element set, shell normal and S-N curve; else -1
 * with a message naming the file, the key or node, what was expected and what was found. One record gives the
 * same files as rf_fatigue_sink_create. records and what they point to must outlive the sink. */
int rf_fatigue_sequence_sink_create(const rf_fatigue_record *records, size_t n_records,
                                    const rf_fatigue_options *options, rf_sink *sink, rf_error *err);

/* After end(): what was computed. */
void rf_fatigue_sink_summary(const rf_sink *sink, rf_fatigue_summary *summary);

/* Damage of the closed cycles so far at the worst point, and that point's node (live status). */
double rf_fatigue_sink_worst_so_far(const rf_sink *sink, int64_t *node);

/* The file names written into the results folder. */
#define RF_FATIGUE_NODES_FILE "fatigue_nodes.csv"
#define RF_FATIGUE_HOTSPOTS_FILE "fatigue_hotspots.csv"
#define RF_FATIGUE_SUMMARY_FILE "fatigue_summary.json"
#define RF_FATIGUE_PARTIAL_FILE "fatigue_partial.csv"

#ifdef __cplusplus
}
#endif
#endif
