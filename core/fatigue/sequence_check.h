/* The checks that let records of a sequence share one set of counters (fatigue_sink.c, docs/fatigue.md "A
 * sequence of records"): the same counting options, the same result points (matched by node and surface, at
 * the same coordinates, with the same element set and shell normal) and the same S-N curve at every point. */
#ifndef RAILFLEX_FATIGUE_SEQUENCE_CHECK_H
#define RAILFLEX_FATIGUE_SEQUENCE_CHECK_H

#include <stddef.h>

#include "railflex/loadmap.h"
#include "railflex/sn_curve.h"
#include "railflex/stress_field.h"

/* Coordinates of a point in two records agree to this (m): the same mesh written twice, by the same tools. */
#define RF_SEQUENCE_COORD_TOL_M 1e-6
/* Unit shell normals agree to this (the length of their difference). */
#define RF_SEQUENCE_NORMAL_TOL 1e-6

typedef struct rf_sequence_record_view {
    const rf_stress_field *field;
    const rf_loadmap *map;
    const char *stress_path;
    const rf_sn_curve *curves; /* the first record's: built curves and the curve of each point */
    const size_t *point_curve;
} rf_sequence_record_view;

/* Checks record number `number` (1-based, for the messages) against the first record and fills
 * field_point[p] = the index in later->field of the first record's point p. 0 ok, -1 with a message naming
 * the file, the key or the node, what was expected and what was found. */
int rf_sequence_match_record(const rf_sequence_record_view *first, const rf_sequence_record_view *later,
                             size_t number, size_t *field_point, rf_error *err);

#endif
