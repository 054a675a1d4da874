// The time loop: an integrator (integrator.hpp: CVODE or IDA) one step at a time, output samples
// interpolated at the fixed output rate, blocks to the sinks, status about once a second, step statistics,
// and failures reported with the simulated time and the state the error test blamed; and the sinks'
// lifecycle around a run (run_with_sinks).
#include "railflex/solver.hpp"

#include <chrono>
#include <cmath>
#include <cstring>
#include <fnmatch.h>
#include "integrator.hpp"
#include "util.hpp"

namespace rf {

std::vector<size_t> select_channels(const Model &m) {
    const auto &all = m.channels();
    std::vector<size_t> out;
    std::vector<char> taken(all.size(), 0);
    for (const auto &pat : m.spec().output.channels) {
        bool any = false;
        for (size_t i = 0; i < all.size(); ++i)
            if (fnmatch(pat.c_str(), all[i].name.c_str(), 0) == 0) {
                any = true;
                if (!taken[i]) taken[i] = 1, out.push_back(i);
            }
        if (!any) {
            std::vector<std::string> names;
            for (const auto &c : all)
                names.push_back(c.name);
            throw Error("[output] channels: pattern '" + pat + "' matches no channel" +
                        did_you_mean(pat, names));
        }
    }
    return out;
}

namespace {

using Clock = std::chrono::steady_clock;

// Output sampling and the sinks: rows of the selected channels, flushed every block_samples.
class OutputStream {
  public:
    OutputStream(Model &m, const std::vector<rf_sink *> &sinks, std::vector<size_t> sel)
        : m_(m), sinks_(sinks), sel_(std::move(sel)), all_(m.channels().size()) {
        block_ = m.spec().output.block_samples;
        rate_ = m.spec().output.rate_hz;
    }
    double next_time() const { return (double)k_ / rate_; }
    size_t count() const { return k_; }
    int add(const double *y, std::string &err) {
        double t = next_time();
        int rc = m_.outputs(t, y, all_.data());
        if (rc != 0) return err = m_.last_error(), rc;
        if (rows_.empty()) t_first_ = t;
        for (size_t i : sel_)
            rows_.push_back(all_[i]);
        ++k_;
        if (rows_.size() >= block_ * sel_.size()) return flush(err);
        return 0;
    }
    int flush(std::string &err) {
        if (rows_.empty()) return 0;
        size_t n = rows_.size() / std::max<size_t>(sel_.size(), 1);
        for (rf_sink *s : sinks_) {
            rf_error e;
            e.text[0] = '\0';
            if (s->samples && s->samples(s->self, t_first_, n, rows_.data(), &e) != 0)
                return err = std::string("output: ") + e.text, -1;
        }
        rows_.clear();
        return 0;
    }

  private:
    Model &m_;
    const std::vector<rf_sink *> &sinks_;
    std::vector<size_t> sel_;
    std::vector<double> all_, rows_;
    size_t block_, k_ = 0;
    double rate_, t_first_ = 0;
};

} // namespace

RunResult run_model(Model &m, const std::vector<rf_sink *> &sinks, const RunOptions &opt) {
    RunResult res;
    const IntegratorSpec &I = m.spec().integrator;
    const double t_end = I.t_end_s;
    std::vector<size_t> sel = select_channels(m);
    for (size_t i : sel)
        res.channels.push_back(m.channels()[i]);
    // Co-simulated elements (plugin.h minor 3): the integrator stops at every macro boundary k H, the
    // elements commit the accepted state there, and the integrator restarts (their forces may jump).
    const double macro_s = m.macro_step_s();
    if (macro_s > 0 && I.method == "ida")
        throw Error(format("the case has co-simulated elements (macro step %.6g s): they need the CVODE "
                           "integrator (integrator.method = \"cvode\")",
                           macro_s));
    // The [frame] ramp's corners (its start and end, where dv/dt jumps): the integrator stops there exactly
    // and restarts, as at a macro boundary, instead of cutting its step down to the jump (a BDF step across
    // it failed its error test until the step was 1e-12 s).
    std::vector<double> corners;
    const FrameProfile &fp = m.spec().frame;
    if (fp.ramps()) {
        if (I.method == "ida")
            throw Error("a [frame] ramp (accel_m_per_s2 or accel_kmh_per_s) needs the CVODE integrator "
                        "(integrator.method = \"cvode\"): the integrator restarts at the ramp's ends");
        for (double tc : {fp.ramp_start_s, fp.ramp_end_s})
            if (tc > 0 && tc < t_end) corners.push_back(tc);
    }
    size_t corner_k = 0;
    if (fp.ramps()) m.set_frame_interval(0.0);
    long macro_k = 1;
    // The next time the integrator must stop at: a macro boundary, a ramp corner, or the end.
    auto next_stop = [&]() {
        double ts = t_end;
        if (macro_s > 0) ts = std::min(ts, macro_k * macro_s);
        if (corner_k < corners.size()) ts = std::min(ts, corners[corner_k]);
        return ts;
    };
    std::unique_ptr<Integrator> integ = make_integrator(m);
    res.jacobian = integ->jacobian_kind();

    OutputStream out(m, sinks, sel);
    auto t0 = Clock::now();
    auto last_report = t0, last_status = t0;
    double t = 0;
    std::string err;
    bool failed = false;
    res.stats.min_step_s = HUGE_VAL;
    auto emit_status = [&](rf_run_state st, const char *msg) {
        double wall = std::chrono::duration<double>(Clock::now() - t0).count();
        rf_run_status s{st, t, m.distance_at(t), wall > 0 ? t / wall : 0, msg};
        for (rf_sink *k : sinks)
            if (k->status) {
                rf_error e;
                k->status(k->self, &s, &e);
            }
    };
    emit_status(RF_RUN_STARTING, "starting");
    if (macro_s > 0) {
        if (m.commit(0.0, integ->current_state()) != 0) {
            err = m.last_error();
            failed = true;
        } else if (integ->restart(0.0, next_stop(), err) != 0) {
            failed = true;
        }
    } else if (!corners.empty() && integ->restart(0.0, next_stop(), err) != 0) {
        failed = true;
    }
    // The first sample is the initial state.
    if (!failed && out.add(integ->current_state(), err) != 0) failed = true;
    while (!failed && out.next_time() <= t_end * (1 + 1e-12)) {
        if (integ->step(t_end, t, err) != 0) {
            failed = true;
            break;
        }
        if (++res.stats.steps > I.max_steps) {
            err = format("integration stopped at t = %.6f s (s = %.3f m): more than max_steps = %ld steps", t,
                         m.distance_at(t), I.max_steps);
            failed = true;
            break;
        }
        double h = integ->last_step_s();
        if (h > 0) res.stats.min_step_s = std::min(res.stats.min_step_s, h);
        while (out.next_time() <= t * (1 + 1e-12) + 1e-300 && out.next_time() <= t_end * (1 + 1e-12)) {
            double tk = out.next_time();
            const double *yk = integ->state_at(tk);
            if (!yk) {
                err = format("interpolation at t = %.6f s failed", tk);
                failed = true;
                break;
            }
            if (out.add(yk, err) != 0) {
                failed = true;
                break;
            }
        }
        const bool at_macro = macro_s > 0 && t >= macro_k * macro_s * (1 - 1e-12);
        const bool at_corner = corner_k < corners.size() && t >= corners[corner_k] * (1 - 1e-12);
        if (!failed && (at_macro || at_corner) && t < t_end) {
            // an accepted macro boundary: commit, then restart from the committed state; a ramp corner:
            // restart
            if (at_macro && m.commit(t, integ->current_state()) != 0) {
                err = m.last_error();
                failed = true;
                break;
            }
            if (at_macro) ++macro_k;
            while (corner_k < corners.size() && t >= corners[corner_k] * (1 - 1e-12))
                ++corner_k;
            if (at_corner) m.set_frame_interval(corners[corner_k - 1]);
            if (integ->restart(t, next_stop(), err) != 0) {
                failed = true;
                break;
            }
        }
        auto now = Clock::now();
        double wall = std::chrono::duration<double>(now - t0).count();
        if (opt.on_progress && std::chrono::duration<double>(now - last_report).count() >= 0.5) {
            last_report = now;
            double rtf = wall > 0 ? t / wall : 0;
            opt.on_progress({t, t_end, m.distance_at(t), wall, rtf, rtf > 0 ? (t_end - t) / rtf : 0});
        }
        if (std::chrono::duration<double>(now - last_status).count() >= opt.status_interval_s) {
            last_status = now;
            emit_status(RF_RUN_RUNNING, "running");
        }
        if (t >= t_end) break;
        if (opt.stop_requested && *opt.stop_requested) {
            err = format("interrupted by a signal at t = %.6f s (s = %.3f m)", t, m.distance_at(t));
            failed = true;
            break;
        }
    }
    if (!failed && out.flush(err) != 0) failed = true;
    res.t_reached_s = t;
    res.output_samples = out.count();
    res.wall_s = std::chrono::duration<double>(Clock::now() - t0).count();
    res.completed = !failed;
    res.message = err;
    emit_status(failed ? RF_RUN_FAILED : RF_RUN_FINISHED, failed ? err.c_str() : "finished");
    if (res.stats.min_step_s == HUGE_VAL) res.stats.min_step_s = 0;
    integ->statistics(res.stats);
    return res;
}

void check_output_volume(const Model &m, size_t n_channels) {
    size_t sel_size = n_channels == (size_t)-1 ? select_channels(m).size() : n_channels;
    const Case &c = m.spec();
    double samples = std::floor(c.output.rate_hz * c.integrator.t_end_s) + 1;
    double values = samples * (double)(sel_size + 1);
    if (!(values <= c.output.max_values))
        throw Error(
            format("output: the run would write %.4g samples of %zu channels (%.4g values, about %.3g GB "
                   "of channels.csv and %.3g GB of log: output.rate_hz = %g Hz x integrator.t_end_s = "
                   "%g s); the limit is output.max_values = %.4g: lower the rate, the duration or the "
                   "channels, or raise output.max_values",
                   samples, sel_size, values, values * 25e-9, values * 8e-9, c.output.rate_hz,
                   c.integrator.t_end_s, c.output.max_values));
}

RunResult run_with_sinks(Model &m, const std::vector<rf_sink *> &sinks, const RunOptions &opt,
                         const std::string &output_dir) {
    const Case &c = m.spec();
    std::vector<size_t> sel = select_channels(m);
    check_output_volume(m, sel.size());
    std::vector<rf_channel_info> infos;
    for (size_t i : sel)
        infos.push_back({m.channels()[i].name.c_str(), m.channels()[i].unit.c_str(), m.channels()[i].kind});
    rf_run_meta meta{c.id.c_str(),         c.path.c_str(), output_dir.c_str(), c.output.rate_hz,
                     c.integrator.t_end_s, c.seed,         infos.size(),       infos.data()};
    for (rf_sink *s : sinks) {
        rf_error e;
        e.text[0] = '\0';
        if (s->begin && s->begin(s->self, &meta, &e) != 0) throw Error(std::string("output: ") + e.text);
    }
    RunResult r;
    try {
        r = run_model(m, sinks, opt);
    } catch (const std::exception &e) {
        r.completed = false;
        r.message = e.what();
        r.setup_failed = true;
    }
    for (rf_sink *s : sinks) {
        rf_error e;
        e.text[0] = '\0';
        if (s->end && s->end(s->self, r.completed, &e) != 0) {
            r.sink_errors.push_back(e.text);
            r.completed = false;
        }
    }
    return r;
}

} // namespace rf
