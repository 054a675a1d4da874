// The speed profile of the track-following frame ([frame] in a case, docs/theory.md "Frame speed profile"):
// the start speed v0 held until ramp_start_s, then a constant acceleration a until the end speed v1, which
// is held from then on. v(t) and s(t) in closed form; with a = 0 the frame runs at v0, s = s0 + v0 t (the
// same expression as before profiles existed, so constant-speed runs are unchanged bit for bit).
#pragma once
#include <cmath>

namespace rf {

struct FrameProfile {
    double s0_m = 0;           // distance at t = 0
    double v0_m_per_s = 0;     // speed at t = 0, held until ramp_start_s
    double accel_m_per_s2 = 0; // during the ramp; 0: no ramp (constant speed v0)
    double ramp_start_s = 0;   // the ramp starts here
    double ramp_end_s = 0;     // and ends here, at v1
    double v1_m_per_s = 0;     // speed after the ramp (v0 without a ramp)

    bool ramps() const { return accel_m_per_s2 != 0; }

    // v(t) = v0 (t <= t1), v0 + a (t - t1) (t1 < t < t2), v1 (t >= t2).
    double speed_at(double t) const {
        if (!ramps() || t <= ramp_start_s) return v0_m_per_s;
        if (t >= ramp_end_s) return v1_m_per_s;
        return v0_m_per_s + accel_m_per_s2 * (t - ramp_start_s);
    }
    // dv/dt: a inside the ramp, 0 outside (a step at both ends of the ramp).
    double accel_at(double t) const {
        return ramps() && t > ramp_start_s && t < ramp_end_s ? accel_m_per_s2 : 0.0;
    }
    // s(t) = s0 + integral of v: v0 t up to t1, then v0 tau + a tau^2 / 2 (tau = t - t1), then v1 (t - t2).
    double distance_at(double t) const {
        if (!ramps() || t <= ramp_start_s) return s0_m + v0_m_per_s * t;
        const double tau = std::fmin(t, ramp_end_s) - ramp_start_s;
        double s = s0_m + v0_m_per_s * ramp_start_s + v0_m_per_s * tau + 0.5 * accel_m_per_s2 * tau * tau;
        if (t > ramp_end_s) s += v1_m_per_s * (t - ramp_end_s);
        return s;
    }
    // The time at which the frame has covered d metres from s0 (d > 0), or NaN when it never does (it stops
    // before). The inverse of distance_at, phase by phase; within the ramp tau solves
    // a tau^2 / 2 + v0 tau = d_r by tau = 2 d_r / (v0 + sqrt(v0^2 + 2 a d_r)) (no cancellation for small a).
    double time_at_distance(double d) const {
        if (!ramps()) return v0_m_per_s > 0 ? d / v0_m_per_s : NAN;
        const double d_hold = v0_m_per_s * ramp_start_s;
        if (d <= d_hold) return d / v0_m_per_s;
        const double dr = d - d_hold;
        const double T = ramp_end_s - ramp_start_s;
        const double d_ramp = v0_m_per_s * T + 0.5 * accel_m_per_s2 * T * T;
        if (dr <= d_ramp) {
            const double disc = v0_m_per_s * v0_m_per_s + 2 * accel_m_per_s2 * dr;
            if (disc < 0) return NAN;
            return ramp_start_s + 2 * dr / (v0_m_per_s + std::sqrt(disc));
        }
        return v1_m_per_s > 0 ? ramp_end_s + (dr - d_ramp) / v1_m_per_s : NAN;
    }
};

} // namespace rf
