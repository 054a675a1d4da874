/* railflex-fatigue: the fatigue program. Subcommands for single signals (rainflow, damage), the stress
 * file converter, and the consumer computing life per node from a run's channels. Only this file
 * prints and chooses exit codes: 0 done, 1 bad input, 2 usage, 3 stream incomplete (no life). */
#include <lcm/lcm.h>

#include "railflex/cli.h"
#include "railflex/lcm_version.h"
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <lcm/lcm.h>
#include <signal.h>

#include "railflex/atomic_file.h"
#include "railflex/result_set.h"
#include "railflex/channels_csv.h"
#include "live_status.h"
#include "records.h"
#include "railflex/lcm_consumer.h"
#include "railflex/fatigue_sink.h"
#include "railflex/loadmap.h"
#include "railflex/rainflow.h"
#include "railflex/signal_text.h"
#include "railflex/sn_curve.h"
#include "railflex/stress_field.h"
#include "railflex/exit_codes.h"
#include "railflex/suggest.h"

#define EXIT_INPUT RF_EXIT_USAGE
#define EXIT_USAGE RF_EXIT_USAGE
#define EXIT_INCOMPLETE RF_EXIT_INCOMPLETE
#define EXIT_FAILED RF_EXIT_FAILED

static void usage(FILE *fp) {
    fprintf(
        fp,
        "usage:\n"
        "  railflex fatigue --stresses FILE --loadmap MAP.toml (--channels DIR/channels.csv | --log "
        "DIR/run.lcmlog |\n"
        "                   --lcm URL) [--out DIR] [--threads N] [--case ID] [--start-timeout S] "
        "[--idle-timeout S]\n"
        "      live (--lcm): also publishes railflex.fatigue_status_t on RAILFLEX/<case>/FATIGUE once a "
        "second\n"
        "  railflex fatigue --stresses S1 --loadmap M1 --log L1 [--stresses S2] [--loadmap M2] --log L2 ... "
        "--out DIR\n"
        "      a sequence of records (e.g. loaded, then empty) counted as one stress history: each --log or "
        "--channels\n"
        "      takes the --stresses and --loadmap before it (else the previous record's); life in repeats of "
        "the\n"
        "      whole sequence and in km of its total distance\n"
        "  railflex fatigue rainflow --in signal.txt [--residue repeated|half] --out cycles.csv\n"
        "  railflex fatigue damage --in signal.txt --sn EN1993:71 [--miner "
        "curve|elementary|original|haibach]\n"
        "                          [--residue repeated|half] [--unit MPa|Pa]\n"
        "  railflex fatigue convert --in STRESSES --out STRESSES (.csv: CSV form, else the binary form)\n"
        "See docs/fatigue.md for the file formats and keys.\n");
}

/* Value of option `name` in argv, or NULL. Marks it used. */
static const char *option(int argc, char **argv, char *used, const char *name) {
    for (int i = 1; i + 1 < argc; i++)
        if (strcmp(argv[i], name) == 0) {
            used[i] = used[i + 1] = 1;
            return argv[i + 1];
        }
    return NULL;
}

static int unused_arguments(int argc, char **argv, const char *used) {
    static const char *const options[] = {
        "--stresses", "--loadmap", "--channels", "--log",           "--lcm",
        "--out",      "--threads", "--case",     "--start-timeout", "--idle-timeout",
        "--in",       "--residue", "--sn",       "--miner",         "--unit"};
    for (int i = 1; i < argc; i++)
        if (!used[i]) {
            long best = rf_suggest(argv[i], options, sizeof options / sizeof *options);
            /* usage errors: one line, exit 2 (docs/cli.md) */
            int known = 0;
            for (size_t k = 0; k < sizeof options / sizeof *options; k++)
                known = known || strcmp(argv[i], options[k]) == 0;
            if (known)
                fprintf(stderr, "railflex fatigue: %s needs a value\n", argv[i]);
            else if (strncmp(argv[i], "--", 2) == 0 && best >= 0)
                fprintf(stderr, "railflex fatigue: unknown option '%s' (did you mean '%s'?)\n", argv[i],
                        options[best]);
            else
                fprintf(stderr, "railflex fatigue: unexpected argument '%s' (see railflex fatigue --help)\n",
                        argv[i]);
            return EXIT_USAGE;
        }
    return 0;
}

/* rainflow and damage count the signal as it is read (core/fatigue/signal_text.h): each chunk of values goes
 * into the counter while it is still in the cache, and the whole signal is never held. */
typedef struct counted_signal {
    rf_rainflow *rf;
    rf_cycle_fn on_cycle;
    void *user;
} counted_signal;

static int count_values(void *user, const double *x, size_t n) {
    counted_signal *c = user;
    return rf_rainflow_push(c->rf, x, n, c->on_cycle, c->user) ? 2 : 0;
}

/* Reads and counts path; 0 ok with *n the samples, else the message printed here and EXIT_INPUT. */
static int count_signal(const char *path, double max_abs, const char *bound_why, rf_residue_mode mode,
                        rf_cycle_fn on_cycle, void *user, size_t *n) {
    rf_error err = {{0}};
    counted_signal c = {rf_rainflow_create(), on_cycle, user};
    if (!c.rf) {
        fprintf(stderr, "railflex fatigue: out of memory\n");
        return EXIT_INPUT;
    }
    int rc = rf_signal_scan_text(path, max_abs, bound_why, count_values, &c, n, &err);
    if (rc == 0 && rf_rainflow_finish(c.rf, mode, on_cycle, user)) rc = 2;
    rf_rainflow_destroy(c.rf);
    if (rc == 2)
        fprintf(stderr, "railflex fatigue: rainflow counting failed (out of memory)\n");
    else if (rc)
        fprintf(stderr, "railflex fatigue: %s\n", err.text);
    return rc ? EXIT_INPUT : 0;
}

static int parse_residue(const char *s, rf_residue_mode *mode) {
    if (!s || strcmp(s, "repeated") == 0)
        *mode = RF_RESIDUE_REPEATED;
    else if (strcmp(s, "half") == 0)
        *mode = RF_RESIDUE_HALF;
    else {
        fprintf(stderr, "railflex fatigue: --residue: expected repeated or half, found '%s'\n", s);
        return -1;
    }
    return 0;
}

typedef struct cycle_writer {
    FILE *fp;
    size_t n;
} cycle_writer;

static void write_cycle(void *user, double range, double mean, double count) {
    cycle_writer *w = user;
    fprintf(w->fp, "%.17g,%.17g,%g\n", range, mean, count);
    w->n++;
}

static int cmd_rainflow(int argc, char **argv) {
    char used[256] = {0};
    used[0] = used[1] = 1;
    const char *in = option(argc, argv, used, "--in"), *out = option(argc, argv, used, "--out");
    rf_residue_mode mode;
    const char *residue = option(argc, argv, used, "--residue");
    if (unused_arguments(argc, argv, used)) return EXIT_USAGE;
    if (parse_residue(residue, &mode)) return EXIT_INPUT;
    if (!in || !out) {
        fprintf(stderr, "railflex fatigue rainflow: --in and --out are required\n");
        return EXIT_USAGE;
    }
    size_t n;
    rf_atomic_file f;
    if (rf_atomic_open(&f, out, 0)) {
        fprintf(stderr, "railflex fatigue: %s: cannot write: %s\n", out, strerror(errno));
        return EXIT_INPUT;
    }
    fprintf(f.fp, "range,mean,count\n");
    cycle_writer w = {f.fp, 0};
    /* the cycles go to the temporary as they close; a signal found bad later leaves no file */
    if (count_signal(in, 1e300, "a range of two values must stay finite", mode, write_cycle, &w, &n)) {
        rf_atomic_abort(&f);
        return EXIT_INPUT;
    }
    if (rf_atomic_commit(&f)) {
        fprintf(stderr, "railflex fatigue: %s: write failed: %s\n", out, strerror(errno));
        return EXIT_INPUT;
    }
    fprintf(stderr, "%zu samples, %zu cycle entries written to %s\n", n, w.n, out);
    return 0;
}

typedef struct damage_sum {
    const rf_sn_curve *curve;
    double scale_to_Pa, damage, cycles;
} damage_sum;

static void add_damage(void *user, double range, double mean, double count) {
    damage_sum *d = user;
    d->damage += rf_sn_cycle_damage(d->curve, range * d->scale_to_Pa, mean * d->scale_to_Pa, count);
    d->cycles += count;
}

static int cmd_damage(int argc, char **argv) {
    char used[256] = {0};
    used[0] = used[1] = 1;
    const char *in = option(argc, argv, used, "--in"), *sn = option(argc, argv, used, "--sn");
    const char *miner = option(argc, argv, used, "--miner"), *unit = option(argc, argv, used, "--unit");
    rf_residue_mode mode;
    const char *residue = option(argc, argv, used, "--residue");
    if (unused_arguments(argc, argv, used)) return EXIT_USAGE;
    if (parse_residue(residue, &mode)) return EXIT_INPUT;
    if (!in || !sn) {
        fprintf(stderr, "railflex fatigue damage: --in and --sn are required\n");
        return EXIT_USAGE;
    }
    rf_miner_rule rule = RF_MINER_CURVE;
    if (miner && rf_miner_rule_parse(miner, &rule)) {
        fprintf(
            stderr,
            "railflex fatigue damage: --miner: expected curve, elementary, original or haibach, found '%s'\n",
            miner);
        return EXIT_INPUT;
    }
    double scale = 1e6;
    if (unit && strcmp(unit, "Pa") == 0)
        scale = 1;
    else if (unit && strcmp(unit, "MPa") != 0) {
        fprintf(stderr, "railflex fatigue damage: --unit: expected MPa or Pa, found '%s'\n", unit);
        return EXIT_INPUT;
    }
    rf_sn_spec spec;
    rf_sn_curve curve;
    char msg[512];
    if (rf_sn_spec_parse(sn, &spec, msg, sizeof msg) ||
        rf_sn_curve_build(&spec, rule, sn, &curve, msg, sizeof msg)) {
        fprintf(stderr, "railflex fatigue damage: --sn: %s\n", msg);
        return EXIT_INPUT;
    }
    size_t n;
    damage_sum d = {&curve, scale, 0, 0};
    if (count_signal(in, RF_STRESS_MAX_PA / scale,
                     scale == 1 ? "a stress in Pa; the readers' bound"
                                : "a stress in MPa; the readers' bound",
                     mode, add_damage, &d, &n))
        return EXIT_INPUT;
    printf("%.9g\n", d.damage);
    fprintf(stderr,
            "%zu samples, %g cycles, S-N %s, Miner %s, residue %s: damage sum %.9g (life %.6g repeats)\n", n,
            d.cycles, sn, miner ? miner : "curve", mode == RF_RESIDUE_HALF ? "half" : "repeated", d.damage,
            d.damage > 0 ? curve.allowed_damage / d.damage : HUGE_VAL);
    return 0;
}

static int ends_with(const char *s, const char *tail) {
    size_t a = strlen(s), b = strlen(tail);
    return a >= b && strcmp(s + a - b, tail) == 0;
}

static int cmd_convert(int argc, char **argv) {
    char used[256] = {0};
    used[0] = used[1] = 1;
    const char *in = option(argc, argv, used, "--in"), *out = option(argc, argv, used, "--out");
    if (unused_arguments(argc, argv, used)) return EXIT_USAGE;
    if (!in || !out) {
        fprintf(stderr, "railflex fatigue convert: --in and --out are required\n");
        return EXIT_INPUT;
    }
    rf_stress_field f;
    rf_error err = {{0}};
    if (rf_stress_field_read(in, &f, &err)) {
        fprintf(stderr, "railflex fatigue: %s\n", err.text);
        return EXIT_INPUT;
    }
    int rc = ends_with(out, ".csv") ? rf_stress_field_write_csv(out, &f, &err)
                                    : rf_stress_field_write_binary(out, &f, &err);
    if (rc)
        fprintf(stderr, "railflex fatigue: %s\n", err.text);
    else
        fprintf(stderr, "%zu result points x %zu load cases written to %s\n", f.n_points, f.n_cases, out);
    rf_stress_field_free(&f);
    return rc ? EXIT_INPUT : 0;
}

/* railflex fatigue's own result-set marker (result_set.h): not the run's, so that a run folder whose
 * fatigue failed still feeds a rerun */
#define FATIGUE_SET_MARKER "INCOMPLETE.fatigue"

/* The stop signal (SIGINT, SIGTERM, SIGHUP) that arrived, 0 while none did. Live: it ends the wait for the
 * stream. Channels and log: the next block of samples is refused (stop_sink below), so that the sink ends as
 * not completed and writes nothing under a final name; the set keeps its marker, and the program then dies
 * of the same signal, as railflex run does, so that a batch system sees it killed. */
static volatile sig_atomic_t stop_requested = 0;
static void on_signal(int sig) {
    stop_requested = sig;
}
static void catch_stop_signals(void) {
    struct sigaction sa;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_signal;
    sa.sa_flags = SA_RESTART; /* the readers' read() and stdio go on; the flag is checked per block */
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, NULL);
    sigaction(SIGTERM, &sa, NULL);
    sigaction(SIGHUP, &sa, NULL);
}
static void die_of_stop_signal(void) {
    int sig = stop_requested;
    if (!sig) return;
    signal(sig, SIG_DFL);
    raise(sig);
}
static const char *stop_signal_name(void) {
    return stop_requested == SIGTERM ? "SIGTERM" : stop_requested == SIGINT ? "SIGINT" : "SIGHUP";
}

/* A sink in front of the fatigue sink for the channels and log modes: once a stop signal has arrived, it
 * refuses the next block and ends the fatigue sink as not completed, whatever the stream says. */
typedef struct {
    rf_sink inner;
    int stopped;
} stop_sink;
static int stop_begin(void *self, const rf_run_meta *meta, rf_error *err) {
    stop_sink *s = self;
    return s->inner.begin(s->inner.self, meta, err);
}
static int stop_samples(void *self, double t_first_s, size_t n_samples, const double *values, rf_error *err) {
    stop_sink *s = self;
    if (stop_requested) {
        s->stopped = 1;
        snprintf(err->text, sizeof err->text, "interrupted by %s", stop_signal_name());
        return RF_FATAL;
    }
    return s->inner.samples(s->inner.self, t_first_s, n_samples, values, err);
}
static int stop_status(void *self, const rf_run_status *status, rf_error *err) {
    stop_sink *s = self;
    return s->inner.status ? s->inner.status(s->inner.self, status, err) : RF_OK;
}
static int stop_end(void *self, int completed, rf_error *err) {
    stop_sink *s = self;
    return s->inner.end(s->inner.self, completed && !s->stopped && !stop_requested, err);
}
static rf_sink stop_sink_wrap(stop_sink *s, const rf_sink *inner) {
    s->inner = *inner;
    s->stopped = 0;
    rf_sink w = {s, stop_begin, stop_samples, stop_status, stop_end, NULL};
    return w;
}

static int parse_seconds(const char *name, const char *text, double *out) {
    char *end;
    double v = text ? strtod(text, &end) : -1;
    if (!text) return 0;
    if (end == text || *end || !(v >= 0)) {
        fprintf(stderr, "railflex fatigue: %s: expected seconds >= 0, found '%s'\n", name, text);
        return -1;
    }
    *out = v;
    return 0;
}

static void on_listening(void *user, const char *url) {
    signal(SIGINT, on_signal);
    signal(SIGTERM, on_signal);
    const char *case_id = user;
    fprintf(stderr, "railflex fatigue: listening on %s for %s\n", url, case_id ? case_id : "the first run");
}

/* Feeds the sink through core/lcm's consumer flow (rf_lcm_consume): a log file, or a live URL, where the
 * live status publisher shares the consumer's LCM instance. */
static int feed_lcm(const char *url, const char *log, const char *case_id, double start_timeout_s,
                    double idle_timeout_s, rf_sink *sink, const rf_stress_field *field,
                    rf_lcm_stream_report *report, rf_error *err) {
    rf_lcm_source source = {
        url, log, case_id, start_timeout_s, idle_timeout_s, &stop_requested, on_listening, (void *)case_id,
        NULL};
    rf_sink live_sink = {0}, *consumer_sink = sink;
    if (url) {
        source.lcm = lcm_create(url);
        if (!source.lcm) {
            snprintf(err->text, sizeof err->text, "cannot open LCM URL %.400s", url);
            return -1;
        }
        if (rf_fatigue_live_create(sink, field, source.lcm, 1.0, &live_sink, err)) {
            lcm_destroy(source.lcm);
            return -1;
        }
        consumer_sink = &live_sink;
    }
    rf_sink *consumers[] = {consumer_sink};
    int rc = rf_lcm_consume(&source, consumers, 1, report, err);
    if (live_sink.destroy) live_sink.destroy(live_sink.self);
    if (source.lcm) lcm_destroy(source.lcm);
    return rc ? -1 : 0;
}

/* The stress fields and load maps of the records, each file read once (records may share one). */
typedef struct record_inputs {
    size_t n;
    rf_stress_field field[FATIGUE_MAX_RECORDS];
    rf_loadmap map[FATIGUE_MAX_RECORDS];
    size_t field_of[FATIGUE_MAX_RECORDS], map_of[FATIGUE_MAX_RECORDS]; /* record -> the one that read it */
    int field_read[FATIGUE_MAX_RECORDS], map_read[FATIGUE_MAX_RECORDS];
} record_inputs;

static void free_inputs(record_inputs *in) {
    for (size_t r = 0; r < in->n; r++) {
        if (in->field_read[r]) rf_stress_field_free(&in->field[r]);
        if (in->map_read[r]) rf_loadmap_free(&in->map[r]);
    }
}

static int read_inputs(const fatigue_record_args *rec, size_t n, record_inputs *in, rf_error *err) {
    memset(in, 0, sizeof *in);
    in->n = n;
    for (size_t r = 0; r < n; r++) {
        size_t f = r, m = r;
        for (size_t q = 0; q < r; q++) {
            if (f == r && strcmp(rec[q].stresses, rec[r].stresses) == 0) f = in->field_of[q];
            if (m == r && strcmp(rec[q].loadmap, rec[r].loadmap) == 0) m = in->map_of[q];
        }
        in->field_of[r] = f, in->map_of[r] = m;
        if (f == r) {
            if (rf_stress_field_read(rec[r].stresses, &in->field[r], err)) return -1;
            in->field_read[r] = 1;
        }
        if (m == r) {
            if (rf_loadmap_read(rec[r].loadmap, &in->map[r], err)) return -1;
            in->map_read[r] = 1;
        }
    }
    return 0;
}

/* A sequence's records before anything is read: each has stresses and a load map, each input is readable. */
static int check_records(const fatigue_record_args *rec, size_t n) {
    for (size_t r = 0; r < n; r++) {
        const char *what[] = {"--stresses", "--loadmap", rec[r].log ? "--log" : "--channels"};
        const char *path[] = {rec[r].stresses, rec[r].loadmap, rec[r].log ? rec[r].log : rec[r].channels};
        for (int k = 0; k < 3; k++) {
            if (!path[k]) {
                fprintf(
                    stderr,
                    "railflex fatigue: record %zu has no %s (give it before the first --log or --channels)\n",
                    r + 1, what[k]);
                return EXIT_USAGE;
            }
            FILE *fp = fopen(path[k], "rb");
            if (!fp) {
                fprintf(stderr, "railflex fatigue: record %zu: %s %s: cannot read: %s\n", r + 1, what[k],
                        path[k], strerror(errno));
                return EXIT_INPUT;
            }
            fclose(fp);
        }
    }
    return 0;
}

static int cmd_compute(int argc, char **argv) {
    char used[256] = {0};
    used[0] = 1;
    fatigue_record_args rec[FATIGUE_MAX_RECORDS];
    int n_rec = fatigue_parse_records(argc, argv, used, rec, FATIGUE_MAX_RECORDS);
    if (n_rec < 0) return EXIT_USAGE;
    size_t n_records = (size_t)n_rec;
    const char *stresses = rec[0].stresses, *map_path = rec[0].loadmap;
    const char *channels = rec[0].channels, *out = option(argc, argv, used, "--out");
    const char *threads = option(argc, argv, used, "--threads"),
               *case_id = option(argc, argv, used, "--case");
    const char *lcm_url = option(argc, argv, used, "--lcm"), *log = rec[0].log;
    double start_timeout_s = 0, idle_timeout_s = 10;
    const char *start_timeout = option(argc, argv, used, "--start-timeout"),
               *idle_timeout = option(argc, argv, used, "--idle-timeout");
    if (unused_arguments(argc, argv, used)) return EXIT_USAGE;
    if (parse_seconds("--start-timeout", start_timeout, &start_timeout_s) ||
        parse_seconds("--idle-timeout", idle_timeout, &idle_timeout_s))
        return EXIT_INPUT;
    if (n_records > 1) {
        /* a sequence: logs or CSVs, one run each, into a folder of its own */
        const char *bad = lcm_url   ? "--lcm (a live stream is one record)"
                          : case_id ? "--case (each log's first run is its record)"
                                    : NULL;
        if (bad) {
            fprintf(stderr, "railflex fatigue: a sequence of %zu records takes no %s\n", n_records, bad);
            return EXIT_USAGE;
        }
        if (!out) {
            fprintf(stderr,
                    "railflex fatigue: a sequence of %zu records needs --out DIR (its life is none of the "
                    "records' own)\n",
                    n_records);
            return EXIT_USAGE;
        }
        int rc = check_records(rec, n_records);
        if (rc) return rc;
    } else if (!stresses || !map_path || (!!channels + !!lcm_url + !!log) != 1) {
        fprintf(stderr, "railflex fatigue: --stresses, --loadmap and exactly one of --channels, --log, --lcm "
                        "are required (see railflex fatigue --help)\n");
        return EXIT_USAGE;
    }
    int n_threads = threads ? atoi(threads) : 2;
    if (n_threads < 1 || n_threads > 16) {
        fprintf(stderr, "railflex fatigue: --threads: expected 1 to 16, found '%s'\n", threads);
        return EXIT_INPUT;
    }
    /* results go beside the input (the run's folder) unless --out says otherwise; live: ./fatigue */
    char out_dir[4096];
    const char *beside = channels ? channels : log;
    if (out)
        snprintf(out_dir, sizeof out_dir, "%s", out);
    else if (beside) {
        snprintf(out_dir, sizeof out_dir, "%s", beside);
        char *slash = strrchr(out_dir, '/');
        if (slash)
            *slash = '\0';
        else
            snprintf(out_dir, sizeof out_dir, ".");
    } else
        snprintf(out_dir, sizeof out_dir, "fatigue");
    /* channels and log: a stop signal from here on is only noted, so that the set's begin (marker, then the
     * earlier files removed) is never cut half-way; the program stops at the next check */
    if (!lcm_url) catch_stop_signals();
    rf_error err = {{0}};
    static record_inputs inputs;
    rf_fatigue_record records[FATIGUE_MAX_RECORDS];
    char sources[FATIGUE_MAX_RECORDS][4200];
    if (read_inputs(rec, n_records, &inputs, &err)) {
        fprintf(stderr, "railflex fatigue: %s\n", err.text);
        free_inputs(&inputs);
        return EXIT_INPUT;
    }
    for (size_t r = 0; r < n_records; r++) {
        const char *kind = rec[r].channels ? "channels" : rec[r].log ? "log" : "lcm";
        const char *from = rec[r].channels ? rec[r].channels : rec[r].log ? rec[r].log : lcm_url;
        snprintf(sources[r], sizeof sources[r], "%s %s", kind, from);
        records[r] = (rf_fatigue_record){&inputs.field[inputs.field_of[r]], &inputs.map[inputs.map_of[r]],
                                         rec[r].stresses, sources[r]};
    }
    rf_fatigue_options opt = {out_dir, stresses, sources[0], n_threads};
    rf_sink sink;
    int rc = EXIT_INPUT;
    if (rf_fatigue_sequence_sink_create(records, n_records, &opt, &sink, &err)) {
        fprintf(stderr, "railflex fatigue: %s\n", err.text);
        goto done_map;
    }
    /* the fatigue files change together: INCOMPLETE.fatigue from here until they are all in place */
    static const char *const set_files[] = {RF_FATIGUE_NODES_FILE, RF_FATIGUE_HOTSPOTS_FILE,
                                            RF_FATIGUE_SUMMARY_FILE, RF_FATIGUE_PARTIAL_FILE, NULL};
    rf_result_set set;
    char set_msg[4400], failed_dir[4096] = "";
    if (rf_make_dirs(out_dir, failed_dir, sizeof failed_dir) != 0) {
        fprintf(stderr, "railflex fatigue: cannot create folder %s: %s\n", failed_dir, strerror(errno));
        sink.destroy(sink.self);
        rc = EXIT_FAILED;
        goto done_map;
    }
    if (!lcm_url && stop_requested) { /* stopped before the set began: the folder is untouched */
        fprintf(stderr,
                "railflex fatigue: interrupted by %s before the evaluation began: nothing written, %s "
                "untouched\n",
                stop_signal_name(), out_dir);
        sink.destroy(sink.self);
        goto done_map;
    }
    if (rf_result_set_begin(&set, out_dir, FATIGUE_SET_MARKER, "railflex fatigue", set_files, set_msg,
                            sizeof set_msg)) {
        fprintf(stderr, "railflex fatigue: %s\n", set_msg);
        sink.destroy(sink.self);
        rc = EXIT_FAILED;
        goto done_map;
    }
    rf_lcm_stream_report report;
    stop_sink stop;
    rf_sink guarded = stop_sink_wrap(&stop, &sink);
    rf_fatigue_summary sum;
    int feed_rc = 0;
    /* the records one after another into the same sink; a record that does not complete ends the sequence */
    for (size_t r = 0; r < n_records; r++) {
        memset(&report, 0, sizeof report);
        feed_rc = rec[r].channels ? rf_channels_csv_feed(rec[r].channels, out_dir, &guarded, &err)
                                  : feed_lcm(lcm_url, rec[r].log, case_id, start_timeout_s, idle_timeout_s,
                                             lcm_url ? &sink : &guarded, &inputs.field[0], &report, &err);
        rf_fatigue_sink_summary(&sink, &sum);
        if (feed_rc || sum.records_done != r + 1) break;
    }
    /* a signal's own message says it all (the stream's problems would only list what was left unread) */
    int interrupted = stop_requested != 0;
    if (feed_rc && !(interrupted && stop.stopped)) {
        if (n_records > 1)
            fprintf(stderr, "railflex fatigue: record %zu of %zu (%s): %s\n", sum.records_done + 1, n_records,
                    sources[sum.records_done < n_records ? sum.records_done : 0], err.text);
        else
            fprintf(stderr, "railflex fatigue: %s\n", err.text);
    }
    if (!channels && report.problems[0] && !interrupted)
        fprintf(stderr, "railflex fatigue: stream problems:\n%s", report.problems);
    if (!sum.began) {
        if (interrupted)
            fprintf(stderr,
                    "railflex fatigue: interrupted by %s before the first samples: nothing written; %s/%s "
                    "marks the folder\n",
                    stop_signal_name(), out_dir, FATIGUE_SET_MARKER);
        else if (!feed_rc)
            fprintf(stderr, "railflex fatigue: no run arrived\n");
        rc = channels || feed_rc ? EXIT_INPUT : EXIT_INCOMPLETE;
    } else if (!sum.completed) {
        /* one line: that it did not complete and why, what was written and where (the partial damage is named
         * only when it was written: a failed write leaves none) */
        char partial[4200], why[512];
        snprintf(partial, sizeof partial, "%s/%s", out_dir, RF_FATIGUE_PARTIAL_FILE);
        if (interrupted)
            snprintf(why, sizeof why, "interrupted by %s", stop_signal_name());
        else
            snprintf(why, sizeof why, "%s", sum.message ? sum.message : err.text);
        if (access(partial, F_OK) == 0)
            fprintf(stderr,
                    "railflex fatigue: the evaluation did not complete (%s): no life computed; the damage of "
                    "the %zu samples read "
                    "so far is in %s (not a life), and %s/%s marks the folder\n",
                    why, sum.n_samples, partial, out_dir, FATIGUE_SET_MARKER);
        else
            fprintf(stderr,
                    "railflex fatigue: the evaluation did not complete (%s): no life computed, no result "
                    "written; %s/%s "
                    "marks the folder\n",
                    why, out_dir, FATIGUE_SET_MARKER);
        rc = EXIT_INCOMPLETE;
    } else if (feed_rc == 0) {
        if (n_records > 1)
            printf(
                "sequence of %zu records (%.9g m): %zu nodes (%zu result points), %zu samples: shortest life "
                "%.6g repeats of the sequence = %.6g km at node %lld (%s, %s), dominant channel %s\n",
                n_records, sum.sequence_m, sum.n_nodes, sum.n_points, sum.n_samples, sum.worst_life_repeats,
                sum.worst_life_km, (long long)sum.worst_node, sum.worst_surface, sum.worst_element_set,
                sum.worst_channel);
        else
            printf("%zu nodes (%zu result points), %zu samples: shortest life %.6g repeats = %.6g km at node "
                   "%lld (%s, %s), "
                   "dominant channel %s\n",
                   sum.n_nodes, sum.n_points, sum.n_samples, sum.worst_life_repeats, sum.worst_life_km,
                   (long long)sum.worst_node, sum.worst_surface, sum.worst_element_set, sum.worst_channel);
        printf("results: %s/%s, %s/%s, %s/%s\n", out_dir, RF_FATIGUE_NODES_FILE, out_dir,
               RF_FATIGUE_HOTSPOTS_FILE, out_dir, RF_FATIGUE_SUMMARY_FILE);
        rc = 0;
    }
    if (rc == 0 && rf_result_set_complete(&set, set_msg, sizeof set_msg)) {
        fprintf(stderr, "railflex fatigue: %s\n", set_msg);
        rc = EXIT_FAILED;
    } else if (rc != 0) {
        char reason[128];
        snprintf(reason, sizeof reason, "interrupted by %s", stop_requested ? stop_signal_name() : "");
        rf_result_set_incomplete(&set, !lcm_url && stop_requested ? reason
                                       : sum.message              ? sum.message
                                       : err.text[0]              ? err.text
                                                                  : "no life computed");
    }
    sink.destroy(sink.self);
done_map:
    free_inputs(&inputs);
    if (!lcm_url) die_of_stop_signal(); /* channels and log: after the cleanup, die of the signal */
    return rc;
}

int main(int argc, char **argv) {
    static const rf_cli_program program = {"railflex fatigue", RF_LCM_VERSION_TEXT, usage, NULL};
    int standard = rf_cli_standard(argc, argv, stdout, &program);
    if (standard >= 0) return standard;
    if (argc > 255) {
        fprintf(stderr, "railflex fatigue: too many arguments\n");
        return EXIT_INPUT;
    }
    if (argc < 2 || strcmp(argv[1], "--help") == 0 || strcmp(argv[1], "-h") == 0) {
        usage(argc < 2 ? stderr : stdout);
        return argc < 2 ? EXIT_INPUT : 0;
    }
    if (strcmp(argv[1], "rainflow") == 0) return cmd_rainflow(argc, argv);
    if (strcmp(argv[1], "damage") == 0) return cmd_damage(argc, argv);
    if (strcmp(argv[1], "convert") == 0) return cmd_convert(argc, argv);
    return cmd_compute(argc, argv);
}
