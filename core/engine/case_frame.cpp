// [frame]: start speed (speed_m_per_s or speed_kmh), s0_m, and an optional ramp: a constant acceleration
// (accel_m_per_s2 or accel_kmh_per_s) from ramp_start_s until the end speed (end_speed_m_per_s or
// end_speed_kmh), which is then held. docs/user-guide.md "[frame]" and docs/theory.md "Frame speed profile".
#include "case_frame.hpp"

#include <cmath>
#include "util.hpp"

namespace rf {

// One of two spellings of a quantity (SI or km/h based), or dflt when neither is given.
static double either(TableReader &t, const char *si_key, const char *si_unit, double si_lo, double si_hi,
                     const char *kmh_key, const char *kmh_unit, double dflt) {
    if (t.has(si_key) && t.has(kmh_key))
        t.fail(kmh_key, format("either %s or %s, not both", si_key, kmh_key));
    double x = t.number(si_key, si_unit, false, dflt, si_lo, si_hi);
    if (t.has(kmh_key)) x = t.number(kmh_key, kmh_unit, false, 0, 3.6 * si_lo, 3.6 * si_hi) / 3.6;
    return x;
}

void read_frame(TableReader &t, FrameProfile &f) {
    f.v0_m_per_s = either(t, "speed_m_per_s", "m/s", 0, 200, "speed_kmh", "km/h", 0);
    f.s0_m = t.number("s0_m", "m", false, 0, -HUGE_VAL, HUGE_VAL);
    // 50 m/s^2 (5 g) bounds any rail vehicle's acceleration or braking by far; km/h per s: 180.
    f.accel_m_per_s2 = either(t, "accel_m_per_s2", "m/s^2", -50, 50, "accel_kmh_per_s", "(km/h)/s", 0);
    const bool has_end = t.has("end_speed_m_per_s") || t.has("end_speed_kmh");
    const char *end_key = t.has("end_speed_kmh") ? "end_speed_kmh" : "end_speed_m_per_s";
    const double v1 = either(t, "end_speed_m_per_s", "m/s", 0, 200, "end_speed_kmh", "km/h", f.v0_m_per_s);
    f.ramp_start_s = t.number("ramp_start_s", "s", false, 0, 0, HUGE_VAL);
    const double a = f.accel_m_per_s2;
    if (a == 0) {
        if (has_end)
            t.fail(end_key,
                   "no end speed without a ramp: give accel_m_per_s2 or accel_kmh_per_s (not 0) with it");
        if (t.has("ramp_start_s"))
            t.fail("ramp_start_s",
                   "no ramp start without a ramp: give accel_m_per_s2 or accel_kmh_per_s (not 0)");
        f.v1_m_per_s = f.v0_m_per_s;
        f.ramp_end_s = f.ramp_start_s;
        t.finish();
        return;
    }
    const char *accel_key = t.has("accel_kmh_per_s") ? "accel_kmh_per_s" : "accel_m_per_s2";
    if (!has_end)
        t.missing("end_speed_kmh",
                  format("the speed the ramp of %s ends at (end_speed_kmh or end_speed_m_per_s; "
                         "0 to stop)",
                         accel_key));
    if ((a < 0 && !(v1 < f.v0_m_per_s)) || (a > 0 && !(v1 > f.v0_m_per_s)))
        t.fail(end_key, format("a speed %s the start speed %.6g km/h (%s %s)", a < 0 ? "below" : "above",
                               3.6 * f.v0_m_per_s, accel_key, a < 0 ? "< 0 slows down" : "> 0 speeds up"));
    f.v1_m_per_s = v1;
    f.ramp_end_s = f.ramp_start_s + (v1 - f.v0_m_per_s) / a;
    t.finish();
}

} // namespace rf
