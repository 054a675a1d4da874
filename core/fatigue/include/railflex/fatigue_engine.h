/* The per-node fatigue engine: superposes unit-load stress tensors with the load channels
 * (sigma_ij(t) = sum_k sigma_ij,k / P_FEA,k * P_k(t)), reduces them to a scalar, counts rainflow
 * cycles per result point as samples stream in, and adds each closed cycle's Miner damage at once.
 * State per point is a few numbers plus its residue; nothing grows with the number of samples.
 */
#ifndef RAILFLEX_FATIGUE_ENGINE_H
#define RAILFLEX_FATIGUE_ENGINE_H

#include <stddef.h>

#include "railflex/equivalent.h"
#include "railflex/rainflow.h"
#include "railflex/sn_curve.h"
#include "railflex/stress_field.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct rf_fatigue_engine rf_fatigue_engine;

typedef struct rf_fatigue_engine_setup {
    const rf_stress_field *field;
    size_t n_channels;           /* load channels, in the order rf_fatigue_engine_push takes them */
    const size_t *channel_case;  /* n_channels: load case index in field */
    const double *channel_p_fea; /* n_channels: the FE load of that case, SI (N or N m) */
    const rf_sn_curve *curves;   /* the curves */
    const size_t *point_curve;   /* n_points: curve index per result point */
    rf_criterion criterion;
    rf_residue_mode residue;
    int n_threads; /* worker threads over point ranges (1 or more) */
} rf_fatigue_engine_setup;

/* Copies what it needs from setup (the field may be freed afterwards). 0 ok, -1 with a message. */
int rf_fatigue_engine_create(const rf_fatigue_engine_setup *setup, rf_fatigue_engine **engine, rf_error *err);

/* n samples of every channel, channel-major: loads[k * stride + t] is channel k at sample t, in SI.
 * The loads must be finite (the caller checks, naming the channel). 0 ok, -1 with a message. */
int rf_fatigue_engine_push(rf_fatigue_engine *e, const double *loads, size_t stride, size_t n, rf_error *err);

/* A sequence of records counted as one history (docs/fatigue.md, "A sequence of records"): from here on the
 * pushed loads are those of the next record, superposed with its own stresses and load cases (setup's field,
 * n_channels, channel_case, channel_p_fea), while every counter goes on where the last record left it (its
 * turning points, residue and damage), so that the cycles across the records' junction and the sequence's
 * largest cycle are counted. Point p of the engine is point field_point[p] of setup->field (NULL: the same
 * index, and the same number of points). The criterion and residue mode must be the first record's; the
 * S-N curves stay the first record's (setup's curves and point_curve are not read: the caller checks that
 * the record gives every point the same curve). Channel indices (rf_fatigue_engine_dominant_channel) then
 * run over the whole sequence: the first record's 0 .. K1-1, the next K1 .., and so on. 0 ok, -1 with a
 * message (the engine unchanged). */
int rf_fatigue_engine_next_record(rf_fatigue_engine *e, const rf_fatigue_engine_setup *setup,
                                  const size_t *field_point, rf_error *err);

/* Closes every residue as the residue mode says and adds its damage. After this, damage is the damage
 * of one repeat of the pushed history (of a sequence: of the whole sequence). 0 ok, -1 with a message. */
int rf_fatigue_engine_finish(rf_fatigue_engine *e, rf_error *err);

/* Damage of the closed cycles so far (after finish: of one repeat) per point: the worst of its planes. */
void rf_fatigue_engine_damage(const rf_fatigue_engine *e, double *damage_per_point);

/* Index of the channel whose range of load moves the point's stress most (of a sequence: over every record,
 * an earlier record winning a tie; the index runs over the whole sequence): argmax_k
 * von_mises(sigma_k / P_FEA,k) * (max_t P_k - min_t P_k). */
size_t rf_fatigue_engine_dominant_channel(const rf_fatigue_engine *e, size_t point);

size_t rf_fatigue_engine_samples(const rf_fatigue_engine *e);
size_t rf_fatigue_engine_residue_max(const rf_fatigue_engine *e); /* largest residue of any counter */

void rf_fatigue_engine_destroy(rf_fatigue_engine *e);

#ifdef __cplusplus
}
#endif
#endif
