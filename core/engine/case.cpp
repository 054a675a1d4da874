// Case-file loading and checking (see case.hpp). Keys carry their units; unknown keys are errors with
// the nearest valid key suggested; --set path.key=value overrides are parsed as TOML values.
#include "railflex/case.hpp"

#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include "case_frame.hpp"
#include "railflex/toml_depth.h"
#include "railflex/toml_keys.hpp"
#include "util.hpp"

namespace rf {

const char *const dof_names[6] = {"x", "y", "z", "roll", "pitch", "yaw"};

std::string where(const toml::value &v) {
    const auto loc = v.location();
    const std::string &file = loc.file_name();
    if (file.rfind("--set", 0) == 0) return file + ": ";
    if (loc.line() == 0) return file.empty() ? "" : file + ": ";
    return format("%s:%u:%u: ", file.c_str(), (unsigned)loc.line(), (unsigned)loc.column());
}

std::string describe_found(const toml::value &v) {
    std::string lit;
    try {
        std::string raw = toml::format(v, 0);
        for (char ch : raw) // one line, single spaces
            if (ch == '\n' || ch == ' ') {
                if (!lit.empty() && lit.back() != ' ') lit += ' ';
            } else
                lit += ch;
        while (!lit.empty() && lit.back() == ' ')
            lit.pop_back();
        for (size_t p; (p = lit.find(", ]")) != std::string::npos;)
            lit.replace(p, 3, "]");
        for (size_t p; (p = lit.find("[ ")) != std::string::npos;)
            lit.replace(p, 2, "[");
        if (lit.size() > 40) lit = lit.substr(0, 37) + "...";
    } catch (...) {
    }
    switch (v.type()) {
    case toml::value_t::boolean:
        return "a boolean " + lit;
    case toml::value_t::integer:
        return "an integer " + lit;
    case toml::value_t::floating:
        return "a number " + lit;
    case toml::value_t::string:
        return "a string " + lit;
    case toml::value_t::array:
        return "an array " + lit;
    case toml::value_t::table:
        return "a table";
    default:
        return "a date or time " + lit;
    }
}

TableReader::TableReader(const toml::value &table, std::string context)
    : table_(table), context_(std::move(context)) {
    if (!table_.is_table())
        throw Error(where(table_) + context_ + ": expected a table, found " + describe_found(table_));
}

bool TableReader::has(const std::string &key) const {
    return table_.as_table().count(key) != 0;
}

const toml::value &TableReader::raw(const std::string &key) {
    known_.push_back(key);
    return table_.as_table().at(key);
}

void TableReader::fail(const std::string &key, const std::string &expected) {
    const toml::value &v = table_.as_table().at(key);
    throw Error(where(v) + context_ + " key '" + key + "': expected " + expected + ", found " +
                describe_found(v));
}

void TableReader::missing(const std::string &key, const std::string &expected) {
    throw Error(where(table_) + context_ + ": missing required key '" + key + "' (" + expected + ")");
}

// toml11 saturates an integer literal beyond 64 bits at +-(2^63 - 1) without a word; those two values are
// refused, so that such a literal is never taken as a capped number (docs/hardening.md).
static bool integer_saturated(const toml::value &v) {
    return v.is_integer() && (v.as_integer() == std::numeric_limits<std::int64_t>::max() ||
                              v.as_integer() == std::numeric_limits<std::int64_t>::min());
}

static bool as_double(const toml::value &v, double &out) {
    if (v.is_floating()) return out = v.as_floating(), true;
    if (v.is_integer() && !integer_saturated(v)) return out = (double)v.as_integer(), true;
    return false;
}

static std::string range_text(const char *unit, double lo, double hi, bool lo_excl) {
    std::string u = unit && *unit ? std::string(" ") + unit : "";
    if (lo == 0 && lo_excl && std::isinf(hi))
        return "a positive number" + (u.empty() ? "" : " (" + u.substr(1) + ")");
    if (lo == 0 && !lo_excl && std::isinf(hi)) return "a number >= 0" + u;
    if (std::isinf(lo) && std::isinf(hi)) return "a number" + (u.empty() ? "" : " (" + u.substr(1) + ")");
    return format("a number in %s%g, %g]%s", lo_excl ? "(" : "[", lo, hi, u.c_str());
}

double TableReader::number(const std::string &key, const char *unit, bool required, double dflt, double lo,
                           double hi, bool lo_excl) {
    known_.push_back(key);
    std::string expected = range_text(unit, lo, hi, lo_excl);
    if (!has(key)) {
        if (required) missing(key, expected);
        return dflt;
    }
    double x;
    if (!as_double(table_.as_table().at(key), x) || !std::isfinite(x)) fail(key, expected);
    if (x < lo || x > hi || (lo_excl && x == lo)) fail(key, expected);
    return x;
}

std::string TableReader::string(const std::string &key, bool required, const std::string &dflt,
                                const std::vector<std::string> &allowed) {
    known_.push_back(key);
    std::string expected = "a string";
    if (!allowed.empty()) {
        expected = "one of";
        for (const auto &a : allowed)
            expected += " \"" + a + "\"";
    }
    if (!has(key)) {
        if (required) missing(key, expected);
        return dflt;
    }
    const toml::value &v = table_.as_table().at(key);
    if (!v.is_string()) fail(key, expected);
    std::string s = v.as_string().str;
    if (!allowed.empty()) {
        bool ok = false;
        for (const auto &a : allowed)
            ok = ok || a == s;
        if (!ok)
            throw Error(where(v) + context_ + " key '" + key + "': expected " + expected + ", found \"" + s +
                        "\"" + did_you_mean(s, allowed));
    }
    return s;
}

std::vector<double> TableReader::numbers(const std::string &key, const char *unit, bool required) {
    known_.push_back(key);
    std::string expected =
        std::string("an array of numbers") + (unit && *unit ? std::string(" (") + unit + ")" : "");
    if (!has(key)) {
        if (required) missing(key, expected);
        return {};
    }
    const toml::value &v = table_.as_table().at(key);
    if (!v.is_array()) fail(key, expected);
    std::vector<double> out;
    for (const auto &e : v.as_array()) {
        double x;
        if (!as_double(e, x) || !std::isfinite(x)) fail(key, expected);
        out.push_back(x);
    }
    return out;
}

Vec3 TableReader::vec3(const std::string &key, const char *unit, bool required, Vec3 dflt) {
    if (!has(key)) {
        known_.push_back(key);
        if (required) missing(key, std::string("an array of 3 numbers (") + unit + ")");
        return dflt;
    }
    std::vector<double> v = numbers(key, unit, required);
    if (v.size() != 3) fail(key, std::string("an array of 3 numbers (") + unit + ")");
    return {v[0], v[1], v[2]};
}

std::vector<std::string> TableReader::strings(const std::string &key, bool required,
                                              std::vector<std::string> dflt) {
    known_.push_back(key);
    if (!has(key)) {
        if (required) missing(key, "an array of strings");
        return dflt;
    }
    const toml::value &v = table_.as_table().at(key);
    if (!v.is_array()) fail(key, "an array of strings");
    std::vector<std::string> out;
    for (const auto &e : v.as_array()) {
        if (!e.is_string()) fail(key, "an array of strings");
        out.push_back(e.as_string().str);
    }
    return out;
}

bool TableReader::boolean(const std::string &key, bool required, bool dflt) {
    known_.push_back(key);
    if (!has(key)) {
        if (required) missing(key, "true or false");
        return dflt;
    }
    const toml::value &v = table_.as_table().at(key);
    if (!v.is_boolean()) fail(key, "true or false");
    return v.as_boolean();
}

void TableReader::finish() {
    if (const std::string *key = toml_unknown_key(table_, known_))
        throw Error(where(table_.as_table().at(*key)) + context_ + ": " +
                    toml_unknown_key_message(*key, known_));
}

// ---- --set overrides ----------------------------------------------------------------------------

static const std::set<std::string> named_arrays = {"body", "marker", "element", "joint"};

static const std::set<std::string> top_tables = {"case", "frame", "integrator", "output", "job"};

// What an override path most likely meant: an element, body... of that name, or the table holding the key.
static std::string override_hint(const toml::value &root, const std::vector<std::string> &parts, size_t at) {
    const std::string &p = parts[at];
    std::string rest;
    for (size_t i = at + 1; i < parts.size(); ++i)
        rest += "." + parts[i];
    for (const auto &arr : named_arrays) {
        if (!root.as_table().count(arr) || !root.as_table().at(arr).is_array()) continue;
        for (const auto &e : root.as_table().at(arr).as_array())
            if (e.is_table() && e.as_table().count("name") && e.as_table().at("name").is_string() &&
                e.as_table().at("name").as_string().str == p)
                return "no table '" + p + "' (did you mean '" + arr + "." + p + rest + "'?)";
    }
    static const std::map<std::string, std::vector<std::string>> core_keys = {
        {"case", {"id", "description", "seed", "gravity_m_per_s2"}},
        {"frame",
         {"speed_m_per_s", "speed_kmh", "s0_m", "accel_m_per_s2", "accel_kmh_per_s", "ramp_start_s",
          "end_speed_m_per_s", "end_speed_kmh"}},
        {"integrator",
         {"method", "rtol", "atol", "max_step_s", "initial_step_s", "max_steps", "jacobian", "t_end_s",
          "distance_m"}},
        {"output", {"rate_hz", "channels", "block_samples", "max_values"}},
        {"job", {"body_model", "modes", "modes_up_to_hz", "load_state"}}};
    for (const auto &kv : core_keys)
        for (const auto &k : kv.second)
            if (k == p)
                return "no key '" + p + "' at the top (did you mean '" + kv.first + "." + p + rest + "'?)";
    for (const auto &kv : root.as_table())
        if (kv.second.is_table() && kv.second.as_table().count(p))
            return "no key '" + p + "' at the top (did you mean '" + kv.first + "." + p + rest + "'?)";
    std::vector<std::string> tops(top_tables.begin(), top_tables.end());
    tops.insert(tops.end(), named_arrays.begin(), named_arrays.end());
    return "no table '" + p +
           "' in the case; expected one of case, frame, integrator, output, job, body.NAME, "
           "marker.NAME, element.NAME, joint.NAME" +
           did_you_mean(p, tops);
}

static toml::value parse_override_value(const std::string &text, const std::string &label) {
    size_t bad_line = 0, bad_column = 0; // toml11 must never see invalid UTF-8 (toml_depth.h)
    if (rf_toml_utf8_check(text.data(), text.size(), &bad_line, &bad_column))
        throw Error(label + ": not valid UTF-8 at byte " + std::to_string(bad_column));
    std::istringstream in("v = " + text);
    try {
        toml::value doc = toml::parse(in, label);
        return doc.as_table().at("v");
    } catch (const std::exception &) {
        // A bare word is taken as a string, so `--set integrator.method=ida` works without quotes.
        std::istringstream in2("v = \"" + text + "\"");
        toml::value doc = toml::parse(in2, label);
        return doc.as_table().at("v");
    }
}

static void apply_override(toml::value &root, const std::string &spec) {
    size_t eq = spec.find('=');
    if (eq == std::string::npos || eq == 0)
        throw Error("--set " + spec + ": expected path.key=value, found no '='");
    std::string path = spec.substr(0, eq), text = spec.substr(eq + 1);
    std::vector<std::string> parts;
    std::stringstream ss(path);
    for (std::string p; std::getline(ss, p, '.');)
        parts.push_back(p);
    toml::value *cur = &root;
    for (size_t i = 0; i + 1 < parts.size(); ++i) {
        auto &tab = cur->as_table();
        const std::string &p = parts[i];
        if (named_arrays.count(p) && tab.count(p) && tab.at(p).is_array()) {
            if (i + 2 >= parts.size())
                throw Error("--set " + spec + ": expected " + p +
                            ".NAME.key=value, found no key after the name");
            const std::string &name = parts[i + 1];
            toml::value *found = nullptr;
            std::vector<std::string> names;
            for (auto &e : tab.at(p).as_array()) {
                if (e.is_table() && e.as_table().count("name") && e.as_table().at("name").is_string()) {
                    names.push_back(e.as_table().at("name").as_string().str);
                    if (names.back() == name) found = &e;
                }
            }
            if (!found)
                throw Error("--set " + spec + ": no " + p + " named '" + name + "'" +
                            did_you_mean(name, names));
            cur = found;
            ++i;
            continue;
        }
        if (!tab.count(p)) {
            // Only the core's own tables may be created by an override; anything else is a typo.
            if (cur != &root || !top_tables.count(p))
                throw Error("--set " + spec + ": " + override_hint(root, parts, i));
            tab[p] = toml::table{};
        }
        cur = &tab.at(p);
        if (!cur->is_table()) throw Error("--set " + spec + ": '" + p + "' is not a table");
    }
    if (cur == &root) throw Error("--set " + spec + ": " + override_hint(root, parts, parts.size() - 1));
    cur->as_table()[parts.back()] = parse_override_value(text, "--set " + spec);
}

// ---- the case ------------------------------------------------------------------------------------

static void read_dofs(TableReader &t, BodySpec &b) {
    std::vector<std::string> names(dof_names, dof_names + 6);
    std::vector<std::string> free = t.strings("free", false, names);
    for (const auto &f : free) {
        bool ok = false;
        for (int k = 0; k < 6; ++k)
            if (f == dof_names[k]) {
                if (b.free[k])
                    throw Error(where(t.raw("free")) + t.context() +
                                " key 'free': expected each of x y z roll pitch yaw at most once, found \"" +
                                f + "\" twice");
                b.free[k] = ok = true;
            }
        if (!ok)
            throw Error(where(t.raw("free")) + t.context() +
                        " key 'free': expected names of x y z roll pitch yaw, found \"" + f + "\"" +
                        did_you_mean(f, names));
    }
}

static void copy3(const Vec3 &v, double *out) {
    for (int k = 0; k < 3; ++k)
        out[k] = v[k];
}

static std::string name_of(const toml::value &v, const char *what, size_t index) {
    if (!v.is_table())
        throw Error(where(v) + format("%s #%zu: expected a table, found ", what, index + 1) +
                    describe_found(v));
    TableReader t(v, format("%s #%zu", what, index + 1));
    return t.string("name", true, "");
}

static const toml::array &array_of_tables(TableReader &root, const char *key) {
    static const toml::array empty;
    if (!root.has(key)) {
        root.known(key);
        return empty;
    }
    const toml::value &v = root.raw(key);
    if (!v.is_array()) root.fail(key, std::string("an array of tables [[") + key + "]]");
    return v.as_array();
}

Case load_case(const std::string &path, const std::vector<std::string> &overrides) {
    Case c;
    c.path = path;
    c.dir = dir_of(path);
    std::string text = read_file(path);
    c.text_sha256 = sha256_hex(text);
    c.overrides = overrides;
    toml::value root;
    char guard[160];
    if (int bad = rf_toml_guard(text.data(), text.size(), guard, sizeof guard))
        throw Error(std::string(path) + ":" + guard + (bad == RF_TOML_TOO_DEEP ? " (a case nests 3)" : ""));
    try {
        std::istringstream in(text);
        root = toml::parse(in, path);
    } catch (const toml::syntax_error &e) {
        throw Error(std::string("syntax error in case file:\n") + e.what());
    }
    for (const auto &o : overrides)
        apply_override(root, o);
    TableReader top(root, "case file");

    {
        if (!top.has("case")) top.missing("case", "a [case] table with id");
        TableReader t(top.raw("case"), "[case]");
        c.id = t.string("id", true, "");
        for (char ch : c.id)
            if (!(isalnum((unsigned char)ch) || ch == '_' || ch == '-'))
                t.fail("id", "letters, digits, '_' and '-' only (it names files and LCM channels)");
        c.description = t.string("description", false, "");
        c.seed = (unsigned long long)t.number("seed", "", false, 1, 0, 9.007199254740992e15);
        c.gravity_m_per_s2 = t.number("gravity_m_per_s2", "m/s^2", false, 9.81, 0, 100);
        t.finish();
    }
    if (top.has("frame")) {
        TableReader t(top.raw("frame"), "[frame]");
        read_frame(t, c.frame);
    } else {
        top.known("frame");
    }
    {
        if (!top.has("integrator"))
            top.missing("integrator", "an [integrator] table with t_end_s or distance_m");
        TableReader t(top.raw("integrator"), "[integrator]");
        IntegratorSpec &I = c.integrator;
        I.method = t.string("method", false, "cvode", {"cvode", "ida"});
        I.rtol = t.number("rtol", "", false, 1e-6, 1e-14, 0.1);
        I.atol = t.number("atol", "", false, 1e-8, 1e-16, 1, false);
        I.max_step_s = t.number("max_step_s", "s", false, 0.01, 0, HUGE_VAL, true);
        I.initial_step_s = t.number("initial_step_s", "s", false, 0, 0, HUGE_VAL);
        I.max_steps = (long)t.number("max_steps", "", false, 1e8, 1, 1e12);
        I.jacobian = t.string("jacobian", false, "auto", {"auto", "elements", "fd"});
        bool has_t = t.has("t_end_s"), has_d = t.has("distance_m");
        if (has_t && has_d) t.fail("distance_m", "either t_end_s or distance_m, not both");
        if (!has_t && !has_d) t.missing("t_end_s", "simulated time in s, or distance_m");
        if (has_t) I.t_end_s = t.number("t_end_s", "s", true, 0, 0, HUGE_VAL, true);
        if (has_d) {
            double d = t.number("distance_m", "m", true, 0, 0, HUGE_VAL, true);
            const FrameProfile &f = c.frame;
            if (!f.ramps()) {
                if (f.v0_m_per_s <= 0) t.fail("distance_m", "t_end_s when [frame] speed is zero");
                I.t_end_s = d / f.v0_m_per_s; // as before profiles: constant-speed runs unchanged
            } else {
                I.t_end_s = f.time_at_distance(d);
                if (!std::isfinite(I.t_end_s))
                    t.fail("distance_m", format("a distance the [frame] covers: it stops after %.6g m",
                                                f.distance_at(f.ramp_end_s) - f.s0_m));
            }
        }
        t.finish();
    }
    if (top.has("output")) {
        TableReader t(top.raw("output"), "[output]");
        c.output.rate_hz = t.number("rate_hz", "Hz", false, 100, 0, 1e7, true);
        c.output.channels = t.strings("channels", false, {"*"});
        c.output.block_samples = (size_t)t.number("block_samples", "", false, 50, 1, 1e6);
        c.output.max_values = t.number("max_values", "", false, c.output.max_values, 1, 1e15);
        t.finish();
    } else {
        top.known("output");
    }

    // [job]: the settings of `railflex job` a case carries (tools/job/job_case.py reads them): the car body
    // model and its modes, and the load state (the empty car has no cargo loads in the fatigue load map,
    // docs/job.md "The empty car"). The solver does not use them; they are checked here so that railflex
    // run and railflex batch refuse a bad value with the file, the line and the key, as for every table.
    if (top.has("job")) {
        TableReader t(top.raw("job"), "[job]");
        t.string("body_model", false, "rigid", {"rigid", "flexible"});
        if (t.has("modes") && t.has("modes_up_to_hz"))
            t.fail("modes_up_to_hz", "either modes or modes_up_to_hz, not both");
        double modes = t.number("modes", "", false, 8, 1, 1e6);
        if (modes != std::floor(modes)) t.fail("modes", "a whole number in [1, 1e6]");
        t.number("modes_up_to_hz", "Hz", false, 0, 0, 1e6, true);
        t.string("load_state", false, "loaded", {"loaded", "empty"});
        t.finish();
    } else {
        top.known("job");
    }

    std::set<std::string> body_names{"ground"}, marker_names, element_names;
    const auto &bodies = array_of_tables(top, "body");
    for (size_t i = 0; i < bodies.size(); ++i) {
        std::string name = name_of(bodies[i], "[[body]]", i);
        TableReader t(bodies[i], "body '" + name + "'");
        BodySpec b;
        b.name = t.string("name", true, "");
        if (!body_names.insert(b.name).second) t.fail("name", "a name no other body (or 'ground') has");
        if (b.name == "frame")
            t.fail("name", "a name other than 'frame' (its channels frame.* are the frame's own)");
        b.type = t.string("type", false, "");
        if (!b.type.empty() && b.type.find('.') == std::string::npos)
            t.fail("type", "\"plugin.kind\" naming a body provided by a plugin (or no type: a rigid body)");
        if (b.type.empty()) {
            // physical bounds far above any rail vehicle's (a 40 000 t train is 4e7 kg), so that a typo
            // such as 1e308 is refused instead of overflowing the mass matrix
            b.mass_kg = t.number("mass_kg", "kg", true, 0, 0, 1e9, true);
            b.inertia_kg_m2 = t.vec3("inertia_kg_m2", "kg*m^2", true, {});
            for (double J : b.inertia_kg_m2)
                if (!(J > 0) || J > 1e12)
                    t.fail("inertia_kg_m2", "3 principal moments of inertia in (0, 1e12] kg*m^2");
        }
        read_dofs(t, b);
        copy3(t.vec3("position_m", "m", false, {0, 0, 0}), b.position_m);
        copy3(t.vec3("orientation_rad", "rad", false, {0, 0, 0}), b.orientation_rad);
        copy3(t.vec3("velocity_m_per_s", "m/s", false, {0, 0, 0}), b.velocity_m_per_s);
        copy3(t.vec3("angular_velocity_rad_per_s", "rad/s", false, {0, 0, 0}), b.angular_velocity_rad_per_s);
        if (std::fabs(b.orientation_rad[1]) > 1.4)
            t.fail("orientation_rad",
                   "a pitch angle within +-1.4 rad (Cardan angles are singular at +-pi/2)");
        if (b.type.empty())
            t.finish();
        else
            b.table = bodies[i]; // the kind's own keys are checked when the model is built
        c.bodies.push_back(b);
    }
    std::vector<std::string> body_list(body_names.begin(), body_names.end());
    const auto &markers = array_of_tables(top, "marker");
    for (size_t i = 0; i < markers.size(); ++i) {
        std::string name = name_of(markers[i], "[[marker]]", i);
        TableReader t(markers[i], "marker '" + name + "'");
        MarkerSpec m;
        m.name = t.string("name", true, "");
        if (!marker_names.insert(m.name).second) t.fail("name", "a name no other marker has");
        m.body = t.string("body", true, "");
        if (!body_names.count(m.body))
            throw Error(where(t.raw("body")) + t.context() +
                        " key 'body': expected the name of a body or \"ground\", found \"" + m.body + "\"" +
                        did_you_mean(m.body, body_list));
        m.node = t.string("node", false, "");
        std::string body_type;
        for (const auto &b : c.bodies)
            if (b.name == m.body) body_type = b.type;
        if (!m.node.empty() && body_type.empty())
            t.fail(
                "node",
                "no node: key 'node' places a marker at a node of a body provided by a plugin, and body '" +
                    m.body + "' is rigid (give position_m instead)");
        if (m.node.empty() && !body_type.empty())
            throw Error(where(markers[i]) + t.context() + ": body '" + m.body +
                        "' is provided by a plugin (" + body_type +
                        "); its markers sit at its nodes: expected key 'node'");
        if (!m.node.empty() && (t.has("position_m") || t.has("orientation_rad")))
            t.fail(t.has("position_m") ? "position_m" : "orientation_rad",
                   "no position_m or orientation_rad: a marker at a node takes the node's (key 'node')");
        copy3(t.vec3("position_m", "m", false, {0, 0, 0}), m.position_m);
        copy3(t.vec3("orientation_rad", "rad", false, {0, 0, 0}), m.orientation_rad);
        t.finish();
        m.table = markers[i];
        c.markers.push_back(m);
    }
    const auto &elements = array_of_tables(top, "element");
    for (size_t i = 0; i < elements.size(); ++i) {
        std::string name = name_of(elements[i], "[[element]]", i);
        ElementSpec e;
        e.name = name;
        if (!element_names.insert(name).second)
            throw Error(where(elements[i]) + "element '" + name + "': another element has the same name");
        TableReader t(elements[i], "element '" + name + "'");
        if (name == "frame")
            t.fail("name", "a name other than 'frame' (its channels frame.* are the frame's own)");
        e.type = t.string("type", true, "");
        if (e.type.find('.') == std::string::npos || e.type.front() == '.' || e.type.back() == '.')
            t.fail("type", "\"plugin.kind\", e.g. \"suspension.spring_damper\"");
        e.table = elements[i];
        c.elements.push_back(e);
    }
    const auto &joints = array_of_tables(top, "joint");
    std::vector<std::string> marker_list(marker_names.begin(), marker_names.end());
    for (size_t i = 0; i < joints.size(); ++i) {
        std::string name = name_of(joints[i], "[[joint]]", i);
        TableReader t(joints[i], "joint '" + name + "'");
        JointSpec j;
        j.name = name;
        t.string("name", true, "");
        j.type = t.string("type", true, "", {"spherical"});
        j.marker_i = t.string("marker_i", true, "");
        j.marker_j = t.string("marker_j", true, "");
        if (j.marker_i == j.marker_j)
            t.fail("marker_j", "a marker other than marker_i (a joint between a marker and itself constrains "
                               "nothing)");
        for (const char *k : {"marker_i", "marker_j"}) {
            std::string m = t.string(k, true, "");
            if (!marker_names.count(m))
                throw Error(where(t.raw(k)) + t.context() + " key '" + k +
                            "': expected the name of a marker, found \"" + m + "\"" +
                            did_you_mean(m, marker_list));
        }
        t.finish();
        j.table = joints[i];
        c.joints.push_back(j);
    }
    if (!c.joints.empty() && c.integrator.method != "ida")
        throw Error(where(joints[0]) + "joint '" + c.joints[0].name +
                    "': joints are kept as constraints only by [integrator] method = \"ida\", found \"" +
                    c.integrator.method + "\"");
    top.finish();
    return c;
}

} // namespace rf
