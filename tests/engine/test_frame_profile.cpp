// The frame's speed profile ([frame] with a ramp, docs/theory.md "Frame speed profile"):
//  1. frame.s, frame.speed, frame.accel of a run against the closed form written here with ramp functions,
//     s = s0 + v0 t + a/2 ((t - t1)+^2 - (t - t2)+^2), v = v0 + a ((t - t1)+ - (t - t2)+) (independent of the
//     engine's phase-by-phase form): 1e-12 relative (rounding only); and a constant-speed run's exactly
//     s0 + v t, speed v, accel 0 (the expression the engine used before profiles, so bit-identical).
//  2. distance_m under a ramp: the case's end time is where s - s0 = d, found here by bisection on the
//     closed form: 1e-9 s.
//  3. A mass on a longitudinal spring in the slowing frame: the fictitious force -m a deflects it by m |a| /
//  k
//     forward while the frame slows (statics in the accelerating frame, Shabana 2005 eq. 2.180), and back to
//     0 after; 1e-4 relative (the settling of a damped oscillator, zeta 0.5, 20 time constants).
//  4. Bad input: each refused with file, line, key, expected and found; a body named "frame" too.
#include <cmath>
#include <string>
#include "engine_run.hpp"

static double ramp(double x) {
    return x > 0 ? x : 0;
}

static const std::string body = R"(
[[body]]
name = "mass"
mass_kg = 100
inertia_kg_m2 = [1, 1, 1]
free = ["x"]
)";

// k = 1e5 N/m, m = 100 kg: w = 31.6 rad/s; c = 2 zeta sqrt(k m) = 3162 N s/m (zeta 0.5).
static std::string ramp_case(const std::string &frame, const std::string &end) {
    return "[case]\nid = \"ramp\"\n[frame]\n" + frame + "\n[integrator]\n" + end +
           "\nrtol = 1e-10\natol = 1e-13\nmax_step_s = 0.002\n[output]\nrate_hz = 200\n" + body +
           spring_to_ground("mass", "[1e5, 0, 0]", "[3162.2776601683795, 0, 0]");
}

static std::string error_of(const std::string &name, const std::string &text) {
    std::string path = write_case(name, text);
    try {
        rf::PluginRegistry reg(rf::builtin_plugin_dir());
        rf::Case c = rf::load_case(path, {});
        rf::Model m(c, reg);
    } catch (const rf::Error &e) {
        std::string msg = e.what();
        size_t p;
        while ((p = msg.find(path)) != std::string::npos)
            msg.replace(p, path.size(), "CASE");
        printf("%s:\n  %s\n", name.c_str(), msg.c_str());
        return msg;
    }
    return "(no error)";
}

static bool has(const std::string &s, const char *part) {
    return s.find(part) != std::string::npos;
}

int main() {
    // 1. hold 20 m/s for 1 s, slow at 2 m/s^2 to 10 m/s (t2 = 6 s), hold to 8 s; s0 = 100 m.
    const double s0 = 100, v0 = 20, a = -2, t1 = 1, t2 = 6;
    Recorded r = run_case_text(
        "profile",
        ramp_case("speed_m_per_s = 20\ns0_m = 100\naccel_m_per_s2 = -2\nramp_start_s = 1\nend_speed_kmh = 36",
                  "t_end_s = 8"));
    check_true("ramp run completes", r.result.completed);
    double es = 0, ev = 0, ea = 0;
    for (size_t i = 0; i < r.t.size(); ++i) {
        const double t = r.t[i];
        const double s_ref =
            s0 + v0 * t + 0.5 * a * (ramp(t - t1) * ramp(t - t1) - ramp(t - t2) * ramp(t - t2));
        const double v_ref = v0 + a * (ramp(t - t1) - ramp(t - t2));
        const double a_ref = t > t1 && t <= t2 ? a : 0; // a corner sample: the phase that ends there
        es = std::fmax(es, std::fabs(r["frame.s"][i] - s_ref) / s_ref);
        ev = std::fmax(ev, std::fabs(r["frame.speed"][i] - v_ref) / v_ref);
        ea = std::fmax(ea, std::fabs(r["frame.accel"][i] - a_ref));
    }
    check_close("frame.s against the closed form, largest relative error", es, 0, 0, 1e-12);
    check_close("frame.speed against the closed form, largest relative error", ev, 0, 0, 1e-12);
    check_close("frame.accel: a in the ramp, 0 outside (largest error, m/s^2)", ea, 0, 0, 1e-15);
    check_close("frame.s at the end: s0 + 20 + 75 + 20 m", r["frame.s"].back(), 215.0, 1e-12, 0);

    // 3. the mass: x = -m a / k = +2 mm during the ramp (settled by 6 s), 0 again at 8 s.
    size_t i5 = 0, i8 = r.t.size() - 1;
    while (r.t[i5] < 5.5)
        ++i5;
    check_close("mass on a spring, deflection late in the ramp vs -m a / k = 2 mm", r["mass.pos.x"][i5], 2e-3,
                1e-4, 0);
    check_close("the same 2 s after the ramp: back to 0 (abs, m)", r["mass.pos.x"][i8], 0, 0, 1e-4 * 2e-3);

    // 1b. constant speed: s0 + v t exactly, speed v, accel 0.
    Recorded c = run_case_text("constant", ramp_case("speed_kmh = 72\ns0_m = 3", "t_end_s = 1"));
    bool exact = c.result.completed;
    for (size_t i = 0; i < c.t.size(); ++i)
        exact = exact && std::fabs(c["frame.s"][i] - (3 + (72 / 3.6) * c.t[i])) <= 1e-13 * 23 &&
                c["frame.speed"][i] == 72 / 3.6 && c["frame.accel"][i] == 0 && c["mass.pos.x"][i] == 0;
    // (the sink's sample times are t0 + k dt, not the solver's own: frame.s to 1e-13, the rest exactly)
    check_true("constant speed: frame.s = s0 + v t, speed v, accel 0, the mass at rest exactly", exact);

    // 2. distance_m = 60 m: 20 m in the hold, then 40 m of the ramp: t solved by bisection here.
    const std::string dcase =
        ramp_case("speed_m_per_s = 20\naccel_m_per_s2 = -2\nramp_start_s = 1\nend_speed_m_per_s = 10",
                  "distance_m = 60");
    const rf::Case dc = rf::load_case(write_case("distance_case", dcase), {});
    Recorded d = run_case_text("distance", dcase);
    double lo = 0, hi = 8;
    for (int k = 0; k < 200; ++k) {
        const double t = 0.5 * (lo + hi);
        const double s = v0 * t + 0.5 * a * (ramp(t - t1) * ramp(t - t1) - ramp(t - t2) * ramp(t - t2));
        (s < 60 ? lo : hi) = t;
    }
    check_close("distance_m = 60 m: the case's end time vs bisection (s)", dc.integrator.t_end_s, lo, 0,
                1e-9);
    check_true("its last output sample lies within one output period (5 ms) before that time",
               d.result.completed && d.t.back() <= lo && lo - d.t.back() < 0.005 + 1e-12);

    // 4. bad input.
    std::string e;
    e = error_of("end_without_accel", ramp_case("speed_kmh = 100\nend_speed_kmh = 90", "t_end_s = 1"));
    check_true("end speed without a ramp: file, line, key, expected, found",
               has(e, "CASE:5:") && has(e, "'end_speed_kmh'") &&
                   has(e, "accel_m_per_s2 or accel_kmh_per_s") && has(e, "found an integer 90"));
    e = error_of("start_without_accel", ramp_case("speed_kmh = 100\nramp_start_s = 5", "t_end_s = 1"));
    check_true("ramp start without a ramp: key, expected, found",
               has(e, "CASE:5:") && has(e, "'ramp_start_s'") && has(e, "no ramp start") &&
                   has(e, "found an integer 5"));
    e = error_of("accel_without_end", ramp_case("speed_kmh = 100\naccel_kmh_per_s = -1", "t_end_s = 1"));
    check_true("a ramp without an end speed: the missing key and what it is",
               has(e, "end_speed_kmh") && has(e, "the speed the ramp of accel_kmh_per_s ends at"));
    e = error_of("wrong_side",
                 ramp_case("speed_kmh = 100\naccel_kmh_per_s = -1\nend_speed_kmh = 120", "t_end_s = 1"));
    check_true("end speed above the start for a slowing ramp: line 6, expected below 100 km/h, found 120",
               has(e, "CASE:6:") && has(e, "'end_speed_kmh'") &&
                   has(e, "a speed below the start speed 100 km/h") && has(e, "found an integer 120"));
    e = error_of("both_spellings",
                 ramp_case("speed_kmh = 100\naccel_kmh_per_s = -1\naccel_m_per_s2 = -0.2\nend_speed_kmh = 90",
                           "t_end_s = 1"));
    check_true("both spellings of the acceleration", has(e, "either accel_m_per_s2 or accel_kmh_per_s"));
    e = error_of("accel_range",
                 ramp_case("speed_kmh = 100\naccel_m_per_s2 = -80\nend_speed_kmh = 90", "t_end_s = 1"));
    check_true("acceleration out of range: expected [-50, 50] m/s^2, found -80",
               has(e, "'accel_m_per_s2'") && has(e, "[-50, 50] m/s^2") && has(e, "found an integer -80"));
    e = error_of("never_there", ramp_case("speed_m_per_s = 20\naccel_m_per_s2 = -2\nend_speed_m_per_s = 0",
                                          "distance_m = 150"));
    check_true("distance_m beyond where the frame stops (100 m): key, expected, found",
               has(e, "'distance_m'") && has(e, "it stops after 100 m") && has(e, "found an integer 150"));
    e = error_of("body_named_frame",
                 ramp_case("speed_kmh = 100", "t_end_s = 1") +
                     "[[body]]\nname = \"frame\"\nmass_kg = 1\ninertia_kg_m2 = [1, 1, 1]\n");
    check_true("a body named 'frame' (the frame's own channels): refused, key name",
               has(e, "'name'") && has(e, "a name other than 'frame'") && has(e, "found a string \"frame\""));
    return check_finish();
}
