/* The records of railflex fatigue's command line (see records.h). */
#include "records.h"

#include <stdio.h>
#include <string.h>

static int is_record_end(const char *a) {
    return strcmp(a, "--log") == 0 || strcmp(a, "--channels") == 0;
}

/* The single-record form: the first of each option, anywhere (as railflex fatigue always read them). */
static int parse_one(int argc, char **argv, char *used, fatigue_record_args *out) {
    const char **slot[] = {&out->stresses, &out->loadmap, &out->channels, &out->log};
    static const char *const names[] = {"--stresses", "--loadmap", "--channels", "--log"};
    memset(out, 0, sizeof *out);
    for (int k = 0; k < 4; k++)
        for (int i = 1; i + 1 < argc; i++)
            if (strcmp(argv[i], names[k]) == 0) {
                used[i] = used[i + 1] = 1;
                *slot[k] = argv[i + 1];
                break;
            }
    return 1;
}

int fatigue_parse_records(int argc, char **argv, char *used, fatigue_record_args *out, size_t max) {
    size_t ends = 0;
    for (int i = 1; i + 1 < argc; i++)
        if (is_record_end(argv[i])) ends++, i++;
    if (ends <= 1) return parse_one(argc, argv, used, out);
    if (ends > max) {
        fprintf(stderr, "railflex fatigue: %zu records (--log/--channels), at most %zu\n", ends, max);
        return -1;
    }
    const char *stresses = NULL, *loadmap = NULL;
    const char *pending = NULL; /* a --stresses or --loadmap not yet taken by a record */
    size_t n = 0;
    for (int i = 1; i + 1 < argc; i++) {
        const char *a = argv[i], *v = argv[i + 1];
        if (strcmp(a, "--stresses") == 0)
            stresses = v, pending = a;
        else if (strcmp(a, "--loadmap") == 0)
            loadmap = v, pending = a;
        else if (is_record_end(a)) {
            fatigue_record_args *r = &out[n++];
            memset(r, 0, sizeof *r);
            r->stresses = stresses, r->loadmap = loadmap;
            if (strcmp(a, "--log") == 0)
                r->log = v;
            else
                r->channels = v;
            pending = NULL;
        } else
            continue;
        used[i] = used[i + 1] = 1;
        i++;
    }
    if (pending) {
        fprintf(stderr,
                "railflex fatigue: %s after the last --log/--channels belongs to no record (a record's "
                "--stresses "
                "and --loadmap come before its --log or --channels)\n",
                pending);
        return -1;
    }
    return (int)n;
}
