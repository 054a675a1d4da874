// A failing element stops a run with a message naming the simulated time, the element and the state, and the
// run is reported as not completed: a fatal plugin code, and a NaN from a plugin.
#include <string>
#include "engine_run.hpp"

static const char *text = R"(
[case]
id = "failures"
[integrator]
t_end_s = 1.0
[[body]]
name = "mass"
mass_kg = 1
inertia_kg_m2 = [1, 1, 1]
free = ["z"]
[[element]]
name = "wedge"
type = "PLUGIN.thing"
)";

static bool has(const std::string &s, const char *part) {
    return s.find(part) != std::string::npos;
}

// The case of one variant of tests/engine/bad_plugin.c, the variant loaded into reg.
static rf::Case variant_case(rf::PluginRegistry &reg, const std::string &dir, const char *variant) {
    reg.load_file(dir + "/" + variant + ".so");
    std::string t = text;
    t.replace(t.find("PLUGIN"), 6, variant);
    return rf::load_case(write_case(variant, t), {});
}

int main(int argc, char **argv) {
    std::string dir = argc > 1 ? argv[1] : rf::program_dir() + "/plugins";
    for (const char *variant : {"bad_fatal", "bad_nan"}) {
        rf::PluginRegistry reg(rf::builtin_plugin_dir());
        rf::Case c = variant_case(reg, dir, variant);
        rf::Model m(c, reg);
        rf::RunResult r = rf::run_model(m, {}, {});
        printf("%s: %s\n", variant, r.message.c_str());
        check_true((std::string(variant) + ": run not completed").c_str(), !r.completed);
        check_true((std::string(variant) + ": stopped just after t = 0.05 s").c_str(),
                   r.t_reached_s > 0.04 && r.t_reached_s < 0.06);
        check_true((std::string(variant) + ": message names the element").c_str(),
                   has(r.message, "element 'wedge'"));
        if (std::string(variant) == "bad_fatal")
            check_true("fatal: the plugin's message is passed on", has(r.message, "wedge jammed"));
        else
            check_true("nan: says 'not a number'", has(r.message, "not a number"));
    }
    // ABI versions (plugin.h): plugins built as ABI 1.0 and as ABI 1.2 (the minor before co-simulation, with
    // failing co-simulation operations past its struct_size) and one declaring a future minor all run to the
    // end as ordinary elements (the element's state rate is 1e-3 /s, so the run is the same for all); a
    // states_v2 failure stops the model's construction with the plugin's message.
    for (const char *variant : {"bad_minor0", "bad_minor2", "bad_minor3", "bad_future"}) {
        rf::PluginRegistry reg(rf::builtin_plugin_dir());
        rf::Case c = variant_case(reg, dir, variant);
        rf::Model m(c, reg);
        rf::RunResult r = rf::run_model(m, {}, {});
        check_true((std::string(variant) + ": runs to t_end = 1 s").c_str(),
                   r.completed && r.t_reached_s >= 1.0);
        check_true((std::string(variant) + ": its state is the model's (wedge.wear_m)").c_str(),
                   m.n_y() == 3 && m.state_name(2).find("wear_m") != std::string::npos);
    }
    {
        rf::PluginRegistry reg(rf::builtin_plugin_dir());
        rf::Case c = variant_case(reg, dir, "bad_statesfail");
        std::string e;
        try {
            rf::Model m(c, reg);
        } catch (const rf::Error &x) {
            e = x.what();
        }
        printf("statesfail: %s\n", e.c_str());
        check_true("states_v2 failure: the element and the plugin's message",
                   has(e, "element 'wedge'") && has(e, "wear table missing"));
    }
    return check_finish();
}
