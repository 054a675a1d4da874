// Test 5 of the platform: the plugin loader refuses each kind of broken plugin with its own message that
// names the plugin and the file, and nothing crashes; a good plugin loads and its kinds are found.
#include <string>
#include "engine_run.hpp"

static std::string dir;

static std::string load_error(const std::string &file) {
    rf::PluginRegistry reg(rf::builtin_plugin_dir());
    try {
        reg.load_file(file);
    } catch (const rf::Error &e) {
        printf("  %s\n", e.what());
        return e.what();
    }
    return "";
}

static bool has(const std::string &s, const char *part) {
    return s.find(part) != std::string::npos;
}

int main(int argc, char **argv) {
    dir = argc > 1 ? argv[1] : rf::program_dir() + "/plugins";
    std::string e;
    e = load_error(dir + "/bad_abi.so");
    check_true("wrong ABI major: refused, says 'built for ABI 2.0' and 'rebuild'",
               has(e, "built for ABI 2.0") && has(e, "rebuild") && has(e, "bad_abi.so"));
    e = load_error(dir + "/bad_short.so");
    check_true("short descriptor: refused, gives its struct_size 8",
               has(e, "struct_size 8") && has(e, "bad_short.so"));
    e = load_error(dir + "/bad_noop.so");
    check_true("missing operation: names kind 'thing' and operation 'evaluate'",
               has(e, "'thing'") && has(e, "'evaluate'"));
    e = load_error(dir + "/bad_noentry.so");
    check_true("missing entry symbol: names the symbol",
               has(e, "railflex_plugin_entry_v1") && has(e, "bad_noentry.so"));
    e = load_error(dir + "/bad_refuse.so");
    check_true("entry refused: passes the plugin's reason on", has(e, "licence file missing"));
    e = load_error(dir + "/bad_v2in10.so");
    check_true("minor-1 member in a descriptor declaring ABI 1.0: refused, says so",
               has(e, "states_v2/channels_v2") && has(e, "declares ABI 1.0"));
    for (const char *ok : {"bad_minor0", "bad_minor2", "bad_minor3", "bad_future"}) {
        e = load_error(dir + "/" + ok + ".so");
        check_true((std::string(ok) + ": loads (plugin.h: older and newer minors of major 1 load)").c_str(),
                   e.empty());
    }
    e = load_error(dir + "/does_not_exist.so");
    check_true("explicit file not found: says so", has(e, "file not found"));
    {
        rf::PluginRegistry reg(rf::builtin_plugin_dir());
        try {
            reg.get("no_such_plugin");
            check_true("plugin not on the path: refused", false);
        } catch (const rf::Error &x) {
            printf("  %s\n", x.what());
            check_true("plugin not on the path: lists the folders searched and RAILFLEX_PLUGIN_PATH",
                       has(x.what(), "no_such_plugin.so") && has(x.what(), "RAILFLEX_PLUGIN_PATH"));
        }
        const rf_element_kind &k = reg.kind("suspension.spring_damper");
        check_true("good plugin: suspension.spring_damper found", std::string(k.name) == "spring_damper");
        try {
            reg.kind("suspension.spring_dampr");
        } catch (const rf::Error &x) {
            printf("  %s\n", x.what());
            check_true("unknown kind: nearest kind suggested", has(x.what(), "did you mean 'spring_damper'"));
        }
    }
    return check_finish();
}
