// Writing summary.json (see summary.hpp).
#include "railflex/summary.hpp"

#include <klu.h>
#include <sundials/sundials_config.h>
#include <sundials/sundials_types.h>
#include <toml.hpp>
#include "util.hpp"

#include "railflex_revision.h" // generated: RAILFLEX_GIT_REV
#ifndef RF_BUILD_FLAGS
#define RF_BUILD_FLAGS "unknown"
#endif

namespace rf {

std::string build_info_json() {
    return format(
        "{\"git_revision\": \"%s\", \"compiler\": \"%s\", \"flags\": \"%s\", \"sundials\": \"%s\", "
        "\"klu\": \"%d.%d.%d\", \"toml11\": \"%d.%d.%d\", \"real\": \"double\", \"index_bits\": %d}",
        RAILFLEX_GIT_REV, json_escape(__VERSION__).c_str(), json_escape(RF_BUILD_FLAGS).c_str(),
        SUNDIALS_VERSION, KLU_MAIN_VERSION, KLU_SUB_VERSION, KLU_SUBSUB_VERSION, TOML11_VERSION_MAJOR,
        TOML11_VERSION_MINOR, TOML11_VERSION_PATCH, (int)(8 * sizeof(sunindextype)));
}

void write_summary(const std::string &path, const Model &m, const RunResult &r, PluginRegistry &plugins,
                   const std::string &output_dir) {
    const Case &c = m.spec();
    AtomicFile f(path);
    FILE *o = f.stream();
    fprintf(o, "{\n  \"case_id\": \"%s\",\n  \"case_file\": \"%s\",\n  \"case_sha256\": \"%s\",\n",
            json_escape(c.id).c_str(), json_escape(c.path).c_str(), c.text_sha256.c_str());
    fprintf(o, "  \"overrides\": [");
    for (size_t i = 0; i < c.overrides.size(); ++i)
        fprintf(o, "%s\"%s\"", i ? ", " : "", json_escape(c.overrides[i]).c_str());
    fprintf(o, "],\n  \"seed\": %llu,\n  \"output_dir\": \"%s\",\n", c.seed, json_escape(output_dir).c_str());
    fprintf(o, "  \"build\": %s,\n", build_info_json().c_str());
    fprintf(o, "  \"plugins\": [");
    bool first = true;
    for (const auto &e : m.elements()) {
        std::string plugin = e->type.substr(0, e->type.find('.'));
        const LoadedPlugin &p = plugins.get(plugin);
        fprintf(o, "%s{\"element\": \"%s\", \"type\": \"%s\", \"plugin_version\": \"%s\", \"file\": \"%s\"}",
                first ? "" : ", ", json_escape(e->name).c_str(), json_escape(e->type).c_str(),
                json_escape(p.desc->version).c_str(), json_escape(p.file).c_str());
        first = false;
    }
    // Bodies provided by plugins (ABI 1.2, e.g. flexbody.modal_body) are listed too, so that a rebuilt body
    // plugin is seen by whoever checks a result against its build (railflex batch's stale points).
    for (const Body &b : m.bodies()) {
        if (!b.plugin) continue;
        const std::string &type = b.spec.type;
        const LoadedPlugin &p = plugins.get(type.substr(0, type.find('.')));
        fprintf(o, "%s{\"body\": \"%s\", \"type\": \"%s\", \"plugin_version\": \"%s\", \"file\": \"%s\"}",
                first ? "" : ", ", json_escape(b.spec.name).c_str(), json_escape(type).c_str(),
                json_escape(p.desc->version).c_str(), json_escape(p.file).c_str());
        first = false;
    }
    const IntegratorSpec &I = c.integrator;
    fprintf(o,
            "],\n  \"integrator\": {\"method\": \"%s\", \"rtol\": %g, \"atol\": %g, \"max_step_s\": %g, "
            "\"t_end_s\": %.17g, "
            "\"jacobian\": \"%s\"},\n",
            I.method.c_str(), I.rtol, I.atol, I.max_step_s, I.t_end_s, r.jacobian.c_str());
    const StepStats &s = r.stats;
    fprintf(o,
            "  \"steps\": {\"steps\": %ld, \"rhs_evals\": %ld, \"rhs_evals_for_jacobian\": %ld, "
            "\"jacobian_evals\": %ld, "
            "\"linear_setups\": %ld, \"error_test_failures\": %ld, \"newton_iterations\": %ld, "
            "\"newton_failures\": %ld, "
            "\"last_step_s\": %g, \"min_step_s\": %g},\n",
            s.steps, s.rhs_evals, s.rhs_evals_jacobian, s.jac_evals, s.lin_setups, s.err_test_fails,
            s.nonlin_iters, s.nonlin_conv_fails, s.last_step_s, s.min_step_s);
    const FrameProfile &fp = c.frame;
    // distance_m covered from s0_m; a ramp adds its profile (speed_m_per_s is the start speed then).
    const double covered_m =
        fp.ramps() ? fp.distance_at(r.t_reached_s) - fp.s0_m : fp.v0_m_per_s * r.t_reached_s;
    fprintf(o, "  \"speed_m_per_s\": %.17g,\n  \"distance_m\": %.17g,\n", fp.v0_m_per_s, covered_m);
    if (fp.ramps())
        fprintf(
            o,
            "  \"frame_ramp\": {\"accel_m_per_s2\": %.17g, \"ramp_start_s\": %.17g, \"ramp_end_s\": %.17g, "
            "\"end_speed_m_per_s\": %.17g, \"speed_reached_m_per_s\": %.17g},\n",
            fp.accel_m_per_s2, fp.ramp_start_s, fp.ramp_end_s, fp.v1_m_per_s, fp.speed_at(r.t_reached_s));
    fprintf(o, "  \"output\": {\"rate_hz\": %g, \"samples\": %zu, \"channels\": [", c.output.rate_hz,
            r.output_samples);
    for (size_t i = 0; i < r.channels.size(); ++i)
        fprintf(o, "%s{\"name\": \"%s\", \"unit\": \"%s\", \"kind\": %d}", i ? ", " : "",
                json_escape(r.channels[i].name).c_str(), json_escape(r.channels[i].unit).c_str(),
                (int)r.channels[i].kind);
    fprintf(o,
            "]},\n  \"wall_s\": %.6g,\n  \"real_time_factor\": %.6g,\n  \"completed\": %s,\n  \"message\": "
            "\"%s\"\n}\n",
            r.wall_s, r.wall_s > 0 ? r.t_reached_s / r.wall_s : 0.0, r.completed ? "true" : "false",
            json_escape(r.message).c_str());
    f.commit();
}

} // namespace rf
