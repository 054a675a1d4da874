/* The records of `railflex fatigue` on its command line (docs/fatigue.md, "A sequence of records"): each
 * --log or --channels ends a record, which takes the --stresses and --loadmap given before it, else the
 * previous record's. With one record the options may stand in any order (the single-record form). */
#ifndef RAILFLEX_TOOLS_FATIGUE_RECORDS_H
#define RAILFLEX_TOOLS_FATIGUE_RECORDS_H

#include <stddef.h>

#define FATIGUE_MAX_RECORDS 32

typedef struct fatigue_record_args {
    const char *stresses, *loadmap; /* NULL: not given */
    const char *channels, *log;     /* one of them for a record; both NULL: none given (live --lcm) */
} fatigue_record_args;

/* Fills out[] and marks the options it took in used[]. Returns the number of records (1 also when no --log
 * or --channels was given: the live form), or -1 after printing a one-line usage error. */
int fatigue_parse_records(int argc, char **argv, char *used, fatigue_record_args *out, size_t max);

#endif
