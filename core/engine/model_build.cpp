// Model assembly from a case: bodies, markers and joints; each element's parameters bound from its
// case-file table against its kind's declarations (types, ranges, units, markers, files looked up next to
// the case and then in share/railflex), created through its plugin, its states and channels declared.
#include "railflex/model.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <set>
#include "host.hpp"
#include "util.hpp"

namespace rf {

bool Element::has_jacobian() const {
    return kind->struct_size >= offsetof(rf_element_kind, jacobian) + sizeof(void *) && kind->jacobian;
}

static bool has_track_eval(const rf_element_kind *k) {
    return k->struct_size >= offsetof(rf_element_kind, track_eval) + sizeof(void *) && k->track_eval;
}

static bool file_readable(const std::string &p) {
    FILE *f = fopen(p.c_str(), "r");
    if (f) fclose(f);
    return f != nullptr;
}

Model::Model(const Case &c, PluginRegistry &plugins) : case_(c) {
    std::map<std::string, int> body_index;
    for (const auto &bs : case_.bodies) {
        Body b;
        b.spec = bs;
        double q0[6] = {bs.position_m[0],      bs.position_m[1],      bs.position_m[2],
                        bs.orientation_rad[0], bs.orientation_rad[1], bs.orientation_rad[2]};
        for (int k = 0; k < 6; ++k) {
            b.q_fixed[k] = q0[k];
            b.coord[k] = bs.free[k] ? (int)n_q_++ : -1;
        }
        if (!bs.type.empty()) build_plugin_body(b, plugins);
        body_index[bs.name] = (int)bodies_.size();
        bodies_.push_back(b);
    }
    if (!plugin_bodies_.empty() && case_.integrator.method == "ida")
        throw Error("integrator.method = \"ida\": bodies provided by plugins run with \"cvode\" only for now "
                    "(the DAE form has no mass matrix of theirs yet)");
    std::map<std::string, int> marker_index;
    for (const auto &ms : case_.markers) {
        Marker m;
        m.name = ms.name;
        m.body = ms.body == "ground" ? -1 : body_index.at(ms.body);
        for (int k = 0; k < 3; ++k)
            m.p_local[k] = ms.position_m[k];
        m.R_local = cardan_rotation(ms.orientation_rad[0], ms.orientation_rad[1], ms.orientation_rad[2]);
        const PluginBody *pb = m.body >= 0 ? bodies_[m.body].plugin : nullptr;
        if (!ms.node.empty() && !pb)
            throw Error("marker '" + ms.name +
                        "': key 'node' places a marker at a node of a body provided by a "
                        "plugin, and body '" +
                        ms.body + "' is rigid (give position_m instead)");
        if (pb && ms.node.empty())
            throw Error("marker '" + ms.name + "': body '" + ms.body +
                        "' is provided by a plugin; its markers sit at its nodes: expected key 'node'");
        if (pb) {
            rf_error err;
            err.text[0] = '\0';
            if (pb->kind->node(pb->self, ms.node.c_str(), &m.node, &err) != 0 || m.node < 0)
                throw Error(where(ms.table.as_table().at("node")) + "marker '" + ms.name +
                            "' key 'node': body '" + ms.body + "' has no node \"" + ms.node + "\"" +
                            (err.text[0] ? std::string(": ") + err.text : std::string()));
        }
        marker_index[ms.name] = (int)markers_.size();
        markers_.push_back(m);
    }
    for (const auto &js : case_.joints) {
        joints_.push_back({js.name, marker_index.at(js.marker_i), marker_index.at(js.marker_j)});
        for (int mi : {joints_.back().marker_i, joints_.back().marker_j})
            if (markers_[mi].node >= 0)
                throw Error(
                    "joint '" + js.name + "': marker '" + markers_[mi].name +
                    "' sits at a node of a plugin body; joints there are not supported yet (connect it "
                    "through a stiff element)");
    }
    // Body channels first, then element channels in case order, plugin bodies' and the frame's (below).
    static const char *pos_names[6] = {"pos.x", "pos.y", "pos.z", "angle.roll", "angle.pitch", "angle.yaw"};
    static const char *vel_names[6] = {"vel.x", "vel.y", "vel.z", "rate.roll", "rate.pitch", "rate.yaw"};
    for (const auto &b : bodies_) {
        for (int k = 0; k < 6; ++k)
            channels_.push_back({b.spec.name + "." + pos_names[k], k < 3 ? "m" : "rad",
                                 k < 3 ? RF_KIND_DISPLACEMENT : RF_KIND_ANGLE});
        for (int k = 0; k < 6; ++k)
            channels_.push_back(
                {b.spec.name + "." + vel_names[k], k < 3 ? "m/s" : "rad/s", RF_KIND_VELOCITY});
        for (int k = 0; k < 3; ++k)
            channels_.push_back({b.spec.name + ".acc." + "xyz"[k], "m/s^2", RF_KIND_ACCELERATION});
    }
    try {
        for (const auto &es : case_.elements)
            build_element(es, plugins);
    } catch (...) {
        for (auto &e : elements_)
            if (e->self) e->kind->destroy(e->self);
        throw;
    }
    // Plugin bodies' own channels come last (after the elements').
    for (auto &b : bodies_)
        if (b.plugin) {
            b.plugin->chan_offset = channels_.size();
            for (const auto &cd : b.plugin->channels)
                channels_.push_back({b.spec.name + "." + cd.name, cd.unit ? cd.unit : "", cd.kind});
        }
    // The frame along the route last: its distance, speed and acceleration ([frame]'s profile).
    frame_chan_offset_ = channels_.size();
    channels_.push_back({"frame.s", "m", RF_KIND_DISPLACEMENT});
    channels_.push_back({"frame.speed", "m/s", RF_KIND_VELOCITY});
    channels_.push_back({"frame.accel", "m/s^2", RF_KIND_ACCELERATION});
    kin_.resize(bodies_.size());
    force_.resize(3 * bodies_.size());
    torque_.resize(3 * bodies_.size());
    try {
        start_plugin_bodies_static();
    } catch (...) {
        for (auto &e : elements_)
            if (e->self) e->kind->destroy(e->self);
        throw;
    }
}

Model::~Model() {
    for (auto &e : elements_)
        if (e->self) e->kind->destroy(e->self);
}

// Reads the declared parameters of an element or body kind from its table (markers only for elements).
void Model::read_params(TableReader &t, const rf_param_desc *params, size_t n, std::vector<rf_value> &values,
                        std::vector<std::string> &strings, std::vector<std::vector<double>> &arrays,
                        std::vector<int> *markers, const std::string &owner) {
    values.resize(n);
    strings.resize(n);
    arrays.resize(n);
    std::vector<std::string> marker_names;
    for (const auto &m : markers_)
        marker_names.push_back(m.name);
    for (size_t i = 0; i < n; ++i) {
        const rf_param_desc &p = params[i];
        rf_value &v = values[i];
        memset(&v, 0, sizeof v);
        v.marker = -1;
        std::string key = p.name, unit = p.unit ? p.unit : "";
        v.present = t.has(key);
        bool req = p.required || p.type == RF_PARAM_MARKER;
        switch (p.type) {
        case RF_PARAM_NUMBER:
            v.number = t.number(key, unit.c_str(), req, p.default_number, p.min, p.max);
            break;
        case RF_PARAM_INTEGER:
            v.number = t.number(key, unit.c_str(), req, p.default_number, p.min, p.max);
            if (v.present && v.number != std::floor(v.number)) t.fail(key, "an integer");
            break;
        case RF_PARAM_BOOL:
            v.number = t.boolean(key, req, p.default_number != 0) ? 1 : 0;
            break;
        case RF_PARAM_STRING:
            strings[i] = t.string(key, req, p.default_string ? p.default_string : "");
            v.string = strings[i].c_str();
            break;
        case RF_PARAM_VEC3: {
            double d = p.default_number;
            Vec3 x = t.vec3(key, unit.c_str(), req, {d, d, d});
            for (double c : x)
                if (c < p.min || c > p.max)
                    t.fail(key, format("3 numbers in [%g, %g] %s", p.min, p.max, unit.c_str()));
            arrays[i].assign(x.begin(), x.end());
            v.array = arrays[i].data();
            v.array_len = 3;
            break;
        }
        case RF_PARAM_ARRAY:
            arrays[i] = t.numbers(key, unit.c_str(), req);
            v.array = arrays[i].data();
            v.array_len = arrays[i].size();
            break;
        case RF_PARAM_MARKER: {
            if (!markers)
                throw Error(owner + ": parameter '" + key +
                            "' is a marker, which a body provided by a plugin "
                            "cannot take (its kind is built wrongly)");
            strings[i] = t.string(key, true, "");
            auto it = std::find(marker_names.begin(), marker_names.end(), strings[i]);
            if (it == marker_names.end())
                throw Error(where(t.raw(key)) + t.context() + " key '" + key +
                            "': expected the name of a marker, found \"" + strings[i] + "\"" +
                            did_you_mean(strings[i], marker_names));
            int index = (int)(it - marker_names.begin());
            // an element between a marker and itself has no relative motion: always a slip in the case
            for (size_t k = 0; k < i; ++k)
                if (params[k].type == RF_PARAM_MARKER && values[k].marker >= 0 &&
                    (*markers)[values[k].marker] == index)
                    t.fail(key, std::string("a marker other than '") + params[k].name + "' (\"" + strings[k] +
                                    "\"): an element between a marker and itself");
            v.string = strings[i].c_str();
            v.marker = (int32_t)markers->size();
            markers->push_back(index);
            break;
        }
        case RF_PARAM_FILE: {
            std::string f = t.string(key, req, p.default_string ? p.default_string : "");
            if (!f.empty()) {
                std::string found;
                std::vector<std::string> tried;
                if (f[0] == '/')
                    tried.push_back(f);
                else {
                    tried.push_back(case_.dir + "/" + f);
                    tried.push_back(data_dir() + "/" + f);
                }
                for (const auto &c : tried)
                    if (found.empty() && file_readable(c)) found = c;
                if (found.empty()) {
                    std::string list;
                    for (const auto &c : tried)
                        list += " " + c;
                    if (v.present) t.fail(key, "a readable file (looked for" + list + ")");
                    throw Error(t.context() + " key '" + key + "': default file not found (looked for" +
                                list + ")");
                }
                f = found;
            }
            strings[i] = f;
            v.string = strings[i].empty() ? nullptr : strings[i].c_str();
            break;
        }
        default:
            throw Error(t.context() + format(": parameter '%s' has an unknown type %d", p.name, (int)p.type));
        }
    }
}

void Model::build_element(const ElementSpec &es, PluginRegistry &plugins) {
    auto owned = std::make_unique<Element>();
    Element &e = *owned;
    e.name = es.name;
    e.type = es.type;
    try {
        e.kind = &plugins.kind(es.type);
    } catch (const Error &err) {
        throw Error(where(es.table.as_table().at("type")) + "element '" + es.name + "': " + err.what());
    }
    TableReader t(es.table, "element '" + es.name + "' (" + es.type + ")");
    t.known("name");
    t.known("type");
    const rf_element_kind &k = *e.kind;
    read_params(t, k.params, k.n_params, e.values, e.strings, e.arrays, &e.markers,
                "element '" + e.name + "'");
    t.finish();
    rf_element_init init{&PluginRegistry::host_api(),
                         this,
                         e.name.c_str(),
                         e.values.data(),
                         e.values.size(),
                         case_.dir.c_str()};
    rf_error err;
    err.text[0] = '\0';
    int rc = k.create(&init, &e.self, &err);
    err.text[RF_ERROR_TEXT_LEN - 1] = '\0';
    if (rc != 0 || !e.self)
        throw Error(where(es.table) + "element '" + e.name + "' (" + e.type +
                    "): " + (err.text[0] ? err.text : "create failed"));
    elements_.push_back(std::move(owned));
    Element &el = e;
    const char *const *names = nullptr;
    size_t n = 0;
    std::vector<double> init_states(4096);
    err.text[0] = '\0';
    rc = kind_states(k, el.self, &n, &names, init_states.data(), init_states.size(), &err);
    err.text[RF_ERROR_TEXT_LEN - 1] = '\0';
    if (rc != 0 || n > init_states.size())
        throw Error("element '" + el.name + "': states: " +
                    (rc != 0 ? (err.text[0] ? err.text : "failed without a message")
                             : format("%zu states, more than the host's %zu", n, init_states.size())));
    el.n_states = n;
    el.state_offset = n_states_; // relative to the element-state block; made absolute in initial_state
    n_states_ += n;
    for (size_t i = 0; i < n; ++i)
        el.state_names.push_back(names && names[i] ? names[i] : format("state%zu", i));
    const rf_channel_desc *cd = nullptr;
    size_t nc = 0;
    err.text[0] = '\0';
    if (kind_channels(k, el.self, &nc, &cd, &err) != 0)
        throw Error("element '" + el.name + "': channels: " +
                    (err.text[0] ? std::string(err.text) : std::string("failed without a message")));
    for (size_t i = 0; i < nc; ++i) {
        el.channels.push_back(cd[i]);
        channels_.push_back({el.name + "." + cd[i].name, cd[i].unit ? cd[i].unit : "", cd[i].kind});
    }
    if (has_track_eval(el.kind)) {
        if (track_element_ >= 0)
            throw Error(where(es.table) + "element '" + el.name + "': a case has one track, and element '" +
                        elements_[track_element_]->name + "' is already it");
        track_element_ = (int)elements_.size() - 1;
    }
    if (kind_is_cosimulated(k)) { // plugin.h minor 3: one macro step for every co-simulated element
        double H = 0;
        rf_error herr;
        herr.text[0] = '\0';
        if (k.macro_step(el.self, &H, &herr) != 0 || !(H > 0) || !std::isfinite(H))
            throw Error(where(es.table) + "element '" + el.name + "' (" + el.type +
                        "): macro_step failed or gave no positive step" +
                        (herr.text[0] ? ": " + std::string(herr.text) : ""));
        if (macro_step_s_ > 0 && std::fabs(H - macro_step_s_) > 1e-12 * macro_step_s_)
            throw Error(
                where(es.table) + "element '" + el.name + "' (" + el.type +
                format("): macro step %.9g s differs from the %.9g s of another co-simulated element: "
                       "a case's co-simulated elements share one macro step",
                       H, macro_step_s_));
        macro_step_s_ = H;
    }
    // Initial states are stored for initial_state().
    el.arrays.push_back(std::vector<double>(init_states.begin(), init_states.begin() + n));
}

std::string Model::state_name(size_t i) const {
    static const char *pos[6] = {"x", "y", "z", "roll", "pitch", "yaw"};
    for (const auto &b : bodies_) {
        for (int k = 0; k < 6; ++k) {
            if (b.coord[k] == (int)i) return b.spec.name + "." + pos[k];
            if (b.coord[k] >= 0 && b.coord[k] + n_q_ == i) return b.spec.name + "." + pos[k] + "_rate";
        }
        if (b.plugin)
            for (size_t j = 0; j < b.plugin->n_elastic; ++j) {
                if (b.elastic_coord + j == i) return b.spec.name + "." + b.plugin->coord_names[j];
                if (b.elastic_coord + j + n_q_ == i)
                    return b.spec.name + "." + b.plugin->coord_names[j] + "_rate";
            }
    }
    for (const auto &ep : elements_)
        if (const Element &e = *ep;
            i >= 2 * n_q_ + e.state_offset && i < 2 * n_q_ + e.state_offset + e.n_states)
            return e.name + "." + e.state_names[i - 2 * n_q_ - e.state_offset];
    return format("state %zu", i);
}

} // namespace rf
