/* Deliberately broken plugins for the loader's tests, one defect per build variant:
 * BAD_abi (ABI major 2), BAD_short (descriptor smaller than ABI 1.0), BAD_noop (an element kind
 * without evaluate), BAD_noentry (no entry symbol), BAD_refuse (entry returns NULL with a reason);
 * and two that load but fail in a run after t = 0.05 s: BAD_fatal (a fatal code), BAD_nan (a NaN state rate).
 * ABI-version variants (plugin.h's version rules): BAD_minor0 is built as a plugin of ABI 1.0 (minor 0,
 * structs of the 1.0 size) and must load and run; BAD_future declares a newer minor than the host's with
 * larger structs and members the host does not know, and must load and run on what the host knows;
 * BAD_minor2 is built as a plugin of ABI 1.2, the minor before co-simulation: abi_minor 2 and an element kind
 * of the 1.2 size, followed in memory by co-simulation operations that fail when called, so that a host
 * reading past the struct_size it was given would stop the run; it must load and run as an ordinary element.
 * BAD_minor3 is built as a plugin of ABI 1.3, the minor before rf_eval_in.accel_m_per_s2 (it declares
 * abi_minor 3; its structs are those of 1.4): it must load and run. BAD_statesfail reports a failure of
 * states_v2 with a message; BAD_v2in10 sets a minor-1 member while declaring minor 0, which the host refuses.
 */
#include <stddef.h>
#include <stdio.h>
#include "railflex/plugin.h"

static int create(const rf_element_init *i, void **s, rf_error *e) {
    (void)i, (void)e;
    *s = (void *)1;
    return 0;
}
static void destroy(void *s) {
    (void)s;
}
static const char *const state_names[] = {"wear_m"};
static int states(void *s, size_t *n, const char *const **names, double *init, size_t cap) {
    (void)s, (void)cap;
    *n = 1, *names = state_names, init[0] = 0;
    return 0;
}
static int channels(void *s, size_t *n, const rf_channel_desc **o) {
    (void)s;
    *n = 0, *o = NULL;
    return 0;
}
__attribute__((unused)) static int states_v2(void *s, size_t *n, const char *const **names, double *init,
                                             size_t cap, rf_error *e) {
#ifdef BAD_statesfail
    (void)s, (void)n, (void)names, (void)init, (void)cap;
    snprintf(e->text, sizeof e->text, "wear table missing");
    return RF_FATAL;
#else
    (void)e;
    return states(s, n, names, init, cap);
#endif
}
__attribute__((unused)) static int channels_v2(void *s, size_t *n, const rf_channel_desc **o, rf_error *e) {
    (void)e;
    return channels(s, n, o);
}
static int evaluate(void *s, const rf_eval_in *in, rf_eval_out *out, rf_error *e) {
    (void)s, (void)e;
    out->state_derivatives[0] = 1e-3;
#ifdef BAD_fatal
    if (in->time_s > 0.05) return snprintf(e->text, sizeof e->text, "wedge jammed"), RF_FATAL;
#endif
#ifdef BAD_nan
    if (in->time_s > 0.05) out->state_derivatives[0] = 0.0 / 0.0;
#endif
    (void)in;
    return 0;
}

#ifdef BAD_minor2
/* Members a 1.2 plugin does not have: the host MUST NOT read them (its struct_size ends before them). */
static int macro_step_beyond(void *s, double *h, rf_error *e) {
    (void)s, (void)h;
    snprintf(e->text, sizeof e->text, "the host read macro_step past a 1.2 element kind's struct_size");
    return RF_FATAL;
}
static int commit_beyond(void *s, const rf_eval_in *in, rf_error *e) {
    (void)s, (void)in;
    snprintf(e->text, sizeof e->text, "the host read commit past a 1.2 element kind's struct_size");
    return RF_FATAL;
}
#endif

/* The kind and descriptor, with room after them for members a future minor would append. */
static const struct {
    rf_element_kind k;
    void *future[2];
} kind = {{
#if defined(BAD_minor0)
              offsetof(rf_element_kind, states_v2), /* as compiled against the 1.0 header */
#elif defined(BAD_minor2)
              offsetof(rf_element_kind, macro_step), /* as compiled against the 1.2 header */
#elif defined(BAD_future)
              sizeof(rf_element_kind) + 2 * sizeof(void *),
#else
              sizeof(rf_element_kind),
#endif
              "thing",
              "a test element",
              NULL,
              0,
              create,
              destroy,
              states,
              channels,
#ifdef BAD_noop
              NULL,
#else
              evaluate,
#endif
              NULL,
              NULL,
#if defined(BAD_minor0)
              NULL,
              NULL,
#else
              states_v2,
              channels_v2,
#endif
#if defined(BAD_minor2)
              macro_step_beyond,
              commit_beyond,
#endif
          },
          {NULL, NULL}};
static const rf_element_kind *const kinds[] = {&kind.k};

__attribute__((unused)) static const struct {
    rf_plugin_desc d;
    void *future[2];
} desc = {{
#if defined(BAD_abi)
              2,
              0,
#elif defined(BAD_minor0) || defined(BAD_v2in10)
              RF_ABI_MAJOR,
              0,
#elif defined(BAD_minor2)
              RF_ABI_MAJOR,
              2,
#elif defined(BAD_minor3)
              RF_ABI_MAJOR,
              3,
#elif defined(BAD_future)
              RF_ABI_MAJOR,
              RF_ABI_MINOR + 1,
#else
              RF_ABI_MAJOR,
              RF_ABI_MINOR,
#endif
#if defined(BAD_short)
              8,
#elif defined(BAD_future)
              sizeof(rf_plugin_desc) + 2 * sizeof(void *),
#else
              sizeof(rf_plugin_desc),
#endif
              "bad",
              "0.0.1",
              "a broken plugin",
              kinds,
              1,
          },
          {NULL, NULL}};

#ifdef BAD_noentry
RF_PLUGIN_EXPORT const rf_plugin_desc *railflex_plugin_entry_v0(const rf_host_api *h, rf_error *e) {
#else
RF_PLUGIN_EXPORT const rf_plugin_desc *railflex_plugin_entry_v1(const rf_host_api *h, rf_error *e) {
#endif
    (void)h;
#ifdef BAD_refuse
    snprintf(e->text, sizeof e->text, "licence file missing");
    return NULL;
#else
    (void)e;
    (void)evaluate;
    return &desc.d;
#endif
}
