// The cargo plugin (cargo.so): element kind "granular", the coal as ODE particles in the car body's box,
// co-simulated under plugin.h minor 3 (macro_step, commit). It applies the held panel loads, less the rigid
// proxy's link (the added-mass correction), to the car body at its box marker and reports each panel's force
// and centre of pressure. docs/cargo.md.
#include "railflex/atomic_file.h"
#include "railflex/plugin.h"

#include "cargo.hpp"
#include "coupling.hpp"

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>
#include <sys/stat.h>
#include <vector>

using namespace rfcargo;

namespace {

void set_error(rf_error *err, const std::string &s) {
    if (!err) return;
    std::snprintf(err->text, RF_ERROR_TEXT_LEN, "%s", s.c_str());
}

enum {
    P_MARKER,
    P_PROXY_MARKER,
    P_PROXY_INERTIA,
    P_CUTOFF,
    P_FILL_FILE,
    P_MACRO,
    P_LENGTH,
    P_WIDTH,
    P_HEIGHT,
    P_ZONES,
    P_BINS,
    P_MASS,
    P_DMIN,
    P_DMAX,
    P_DENSITY,
    P_FRICTION,
    P_WALL_FRICTION,
    P_ROLLING,
    P_TANGENTIAL,
    P_RESTITUTION,
    P_STIFFNESS,
    P_STEP,
    P_ITER,
    P_THREADS,
    P_RIDE_ITER,
    P_SETTLE_SPEED,
    P_SETTLE_TIME,
    P_MAX_SPEED,
    P_SEED,
    P_SNAPSHOT,
    P_COUNT
};

const Params kDefaults;

const rf_param_desc kParams[P_COUNT] = {
    {"marker", RF_PARAM_MARKER, "", 1, 0, nullptr, 0, 0,
     "marker at the centre of the box's floor on the car body; its axes are the box's (x to the front wall)"},
    {"proxy_marker", RF_PARAM_MARKER, "", 1, 0, nullptr, 0, 0,
     "marker at the centre of mass of the rigid proxy: a body of mass cargo_mass_kg on a stiff link to the "
     "car "
     "body, carrying the fill's rigid-body inertia implicitly (docs/cargo.md, the added-mass instability)"},
    {"proxy_inertia_kg_m2", RF_PARAM_VEC3, "kg*m^2", 1, 0, nullptr, 1e-12, 1e12,
     "the proxy body's principal moments of inertia about proxy_marker, in its axes (as the case's body)"},
    {"residual_cutoff_Hz", RF_PARAM_NUMBER, "Hz", 0, 1.0, nullptr, 1e-6, 1e3,
     "corner of the low-pass through which the granular loads' departure from the proxy reaches the car "
     "body"},
    {"fill_file", RF_PARAM_STRING, "", 0, 0, "cargo.fill", 0, 0,
     "fill file: an absolute path, or a name read beside the case when it is there, else in the cache folder "
     "($XDG_CACHE_HOME or ~/.cache)/railflex/cargo/ under NAME-<key digest>, poured and written there first"},
    {"macro_step_s", RF_PARAM_NUMBER, "s", 0, 0.005, nullptr, 1e-5, 1.0,
     "co-simulation macro step: a whole multiple of step_s"},
    {"box_length_m", RF_PARAM_NUMBER, "m", 0, kDefaults.box_length_m, nullptr, 0.01, 100, "inner length"},
    {"box_width_m", RF_PARAM_NUMBER, "m", 0, kDefaults.box_width_m, nullptr, 0.01, 100, "inner width"},
    {"box_height_m", RF_PARAM_NUMBER, "m", 0, kDefaults.box_height_m, nullptr, 0.01, 100, "wall height"},
    {"floor_zones", RF_PARAM_INTEGER, "1", 0, (double)kDefaults.floor_zones, nullptr, 1, 100,
     "floor load channels along x"},
    {"wall_bins", RF_PARAM_INTEGER, "1", 0, (double)kDefaults.wall_bins, nullptr, 1, 1000,
     "height bins of the wall pressure profiles"},
    {"cargo_mass_kg", RF_PARAM_NUMBER, "kg", 0, kDefaults.cargo_mass_kg, nullptr, 1e-6, 1e7, "fill mass"},
    {"diameter_min_m", RF_PARAM_NUMBER, "m", 0, kDefaults.diameter_min_m, nullptr, 1e-6, 10,
     "smallest sphere"},
    {"diameter_max_m", RF_PARAM_NUMBER, "m", 0, kDefaults.diameter_max_m, nullptr, 1e-6, 10,
     "largest sphere"},
    {"particle_density_kg_per_m3", RF_PARAM_NUMBER, "kg/m^3", 0, kDefaults.particle_density_kg_per_m3,
     nullptr, 1, 1e5, "solid density"},
    {"friction_1", RF_PARAM_NUMBER, "1", 0, kDefaults.friction_1, nullptr, 0, 10,
     "particle-particle Coulomb"},
    {"wall_friction_1", RF_PARAM_NUMBER, "1", 0, kDefaults.wall_friction_1, nullptr, 0, 10,
     "particle-wall Coulomb"},
    {"rolling_resistance_1", RF_PARAM_NUMBER, "1", 0, kDefaults.rolling_resistance_1, nullptr, 0, 10,
     "rolling torque <= mu_r R N"},
    {"tangential_stiffness_ratio_1", RF_PARAM_NUMBER, "1", 0, kDefaults.tangential_stiffness_ratio_1, nullptr,
     0, 1,
     "0: ODE's friction without history; > 0: Cundall-Strack tangential spring k_t / k_n (docs/cargo.md)"},
    {"restitution_1", RF_PARAM_NUMBER, "1", 0, kDefaults.restitution_1, nullptr, 1e-6, 1,
     "normal restitution"},
    {"contact_stiffness_N_per_m", RF_PARAM_NUMBER, "N/m", 0, kDefaults.contact_stiffness_N_per_m, nullptr,
     1e-6, 1e12, "normal contact spring"},
    {"step_s", RF_PARAM_NUMBER, "s", 0, kDefaults.step_s, nullptr, 1e-8, 0.1, "ODE's own step"},
    {"solver_iterations", RF_PARAM_INTEGER, "1", 0, (double)kDefaults.solver_iterations, nullptr, 1, 100000,
     "ODE quickstep sweeps"},
    {"solver_threads", RF_PARAM_INTEGER, "1", 0, (double)kDefaults.solver_threads, nullptr, 1, 64,
     "threads of ODE's quickstep (its own pool; the results do not depend on it)"},
    {"ride_solver_iterations", RF_PARAM_INTEGER, "1", 0, 0, nullptr, 0, 100000,
     "quickstep sweeps after the fill is poured or read; 0: solver_iterations (the pour's, a fill key's "
     "peer)"},
    {"settle_speed_m_per_s", RF_PARAM_NUMBER, "m/s", 0, kDefaults.settle_speed_m_per_s, nullptr, 1e-9, 100,
     "the pour ends when every particle is slower"},
    {"settle_time_max_s", RF_PARAM_NUMBER, "s", 0, kDefaults.settle_time_max_s, nullptr, 1e-6, 1e4,
     "the pour fails after this simulated time"},
    {"max_speed_m_per_s", RF_PARAM_NUMBER, "m/s", 0, kDefaults.max_speed_m_per_s, nullptr, 1e-6, 1e4,
     "a faster particle is an explosion"},
    {"seed", RF_PARAM_INTEGER, "1", 0, -1, nullptr, -1, 9.0e15, "size draw seed; -1: the case's seed"},
    {"snapshot_file", RF_PARAM_STRING, "", 0, 0, "", 0, 0,
     "when set: the initial fill for railflex render, FILE.bdf and FILE.csv (relative to the case)"},
};

struct Granular {
    std::string name;
    std::unique_ptr<Cargo> cargo;
    std::unique_ptr<Coupling> coupling;
    const rf_host_api *host = nullptr;
    const void *host_ctx = nullptr;
    bool started = false;
    std::vector<std::string> channel_names;
    std::vector<rf_channel_desc> channels;
    double commit_s = 0; // wall time in commit (the exchange and ODE's steps), for RAILFLEX_CARGO_TIMING
    uint64_t commits = 0;
};

bool file_exists(const std::string &f) {
    struct stat st;
    return stat(f.c_str(), &st) == 0;
}

// Where the fill is read or written (docs/cargo.md, "Fill"): an absolute path as given; a relative name
// beside the case when a file of that name is there (a fill shipped with the case); else in the user's cache
// folder, named by the keys' digest, so that a read-only install and a sweep over fill keys both work.
std::string fill_path(const std::string &name, const std::string &case_dir, const Params &p) {
    if (name.empty()) throw CargoError("cargo: key fill_file: expected a file name, found an empty string");
    if (name[0] == '/') return name;
    const std::string beside = case_dir + "/" + name;
    if (file_exists(beside)) return beside;
    const char *xdg = std::getenv("XDG_CACHE_HOME"), *home = std::getenv("HOME");
    std::string cache;
    if (xdg && xdg[0] == '/')
        cache = xdg;
    else if (home && home[0])
        cache = std::string(home) + "/.cache";
    else
        throw CargoError(
            "cargo: key fill_file: no cache folder for the fill (neither XDG_CACHE_HOME nor HOME "
            "is set): give an absolute fill_file");
    cache += "/railflex/cargo";
    char failed[512] = "";
    if (rf_make_dirs(cache.c_str(), failed, sizeof failed) != 0)
        throw CargoError("cargo: cannot make the fill cache folder " + std::string(failed) + ": " +
                         std::strerror(errno) + " (set XDG_CACHE_HOME, or give an absolute fill_file)");
    std::string stem = name;
    const size_t slash = stem.find_last_of('/');
    if (slash != std::string::npos) stem = stem.substr(slash + 1);
    const size_t dot = stem.rfind(".fill");
    if (dot != std::string::npos && dot + 5 == stem.size()) stem = stem.substr(0, dot);
    return cache + "/" + stem + "-" + fill_key_digest(p) + ".fill";
}

int granular_create(const rf_element_init *init, void **self, rf_error *err) {
    try {
        const rf_value *v = init->values;
        Params p;
        p.box_length_m = v[P_LENGTH].number;
        p.box_width_m = v[P_WIDTH].number;
        p.box_height_m = v[P_HEIGHT].number;
        p.floor_zones = (int)v[P_ZONES].number;
        p.wall_bins = (int)v[P_BINS].number;
        p.cargo_mass_kg = v[P_MASS].number;
        p.diameter_min_m = v[P_DMIN].number;
        p.diameter_max_m = v[P_DMAX].number;
        p.particle_density_kg_per_m3 = v[P_DENSITY].number;
        p.friction_1 = v[P_FRICTION].number;
        p.wall_friction_1 = v[P_WALL_FRICTION].number;
        p.rolling_resistance_1 = v[P_ROLLING].number;
        p.tangential_stiffness_ratio_1 = v[P_TANGENTIAL].number;
        p.restitution_1 = v[P_RESTITUTION].number;
        p.contact_stiffness_N_per_m = v[P_STIFFNESS].number;
        p.step_s = v[P_STEP].number;
        p.solver_iterations = (int)v[P_ITER].number;
        p.solver_threads = (int)v[P_THREADS].number;
        p.settle_speed_m_per_s = v[P_SETTLE_SPEED].number;
        p.settle_time_max_s = v[P_SETTLE_TIME].number;
        p.max_speed_m_per_s = v[P_MAX_SPEED].number;
        p.seed = v[P_SEED].number < 0 ? init->host->case_seed(init->host_ctx) : (uint64_t)v[P_SEED].number;
        auto g = std::make_unique<Granular>();
        g->name = init->instance_name;
        g->host = init->host;
        g->host_ctx = init->host_ctx;
        g->cargo = std::make_unique<Cargo>(p);
        g->coupling = std::make_unique<Coupling>(*g->cargo, v[P_MACRO].number);
        g->coupling->set_proxy(RigidProxy(p.cargo_mass_kg, v[P_PROXY_INERTIA].array), v[P_CUTOFF].number);
        const std::string fill =
            fill_path(v[P_FILL_FILE].string ? v[P_FILL_FILE].string : "cargo.fill", init->case_dir, p);
        if (file_exists(fill)) {
            g->cargo->load_fill(fill);
        } else {
            g->cargo->pour();
            g->cargo->save_fill(fill);
        }
        if (v[P_RIDE_ITER].number > 0) g->cargo->set_solver_iterations((int)v[P_RIDE_ITER].number);
        std::string snap = v[P_SNAPSHOT].string ? v[P_SNAPSHOT].string : "";
        if (!snap.empty()) {
            if (snap[0] != '/') snap = std::string(init->case_dir) + "/" + snap;
            write_snapshot(*g->cargo, snap + ".bdf", snap + ".csv");
        }
        for (int i = 0; i < g->cargo->n_panels(); ++i)
            for (const char *q : {"force.x", "force.y", "force.z", "cop.x", "cop.y", "cop.z"})
                g->channel_names.push_back(g->cargo->panel_name(i) + "." + q);
        for (const char *q : {"residual.force.x", "residual.force.y", "residual.force.z"})
            g->channel_names.push_back(q);
        for (size_t i = 0; i < g->channel_names.size(); ++i) {
            const bool force = i % 6 < 3 || i >= 6 * (size_t)g->cargo->n_panels();
            g->channels.push_back({g->channel_names[i].c_str(), force ? "N" : "m",
                                   force ? RF_KIND_FORCE : RF_KIND_DISPLACEMENT});
        }
        *self = g.release();
        return RF_OK;
    } catch (const std::exception &e) {
        set_error(err, std::string("cargo.granular: ") + e.what());
        return RF_FATAL;
    }
}

// RAILFLEX_CARGO_TIMING set: the element's wall-time split on stderr when it ends (docs/PERFORMANCE.md).
void granular_destroy(void *self) {
    Granular *g = static_cast<Granular *>(self);
    if (std::getenv("RAILFLEX_CARGO_TIMING") && g->cargo) {
        const Cargo::StepTiming t = g->cargo->step_timing();
        std::fprintf(stderr,
                     "cargo.granular '%s': %llu commits in %.2f s (wall); %llu ODE steps: collision %.2f s, "
                     "quickstep %.2f s, rest %.2f s; exchange outside the steps %.2f s\n",
                     g->name.c_str(), (unsigned long long)g->commits, g->commit_s,
                     (unsigned long long)t.steps, t.collide_s, t.solve_s, t.other_s,
                     g->commit_s - t.collide_s - t.solve_s - t.other_s);
    }
    delete g;
}

int granular_states(void *, size_t *n, const char *const **names, double *, size_t) {
    *n = 0;
    *names = nullptr;
    return RF_OK;
}

int granular_channels(void *self, size_t *n, const rf_channel_desc **out) {
    Granular *g = static_cast<Granular *>(self);
    *n = g->channels.size();
    *out = g->channels.data();
    return RF_OK;
}

// Pure: the held loads of the last commit, whatever the trial state.
int granular_evaluate(void *self, const rf_eval_in *in, rf_eval_out *out, rf_error *) {
    Granular *g = static_cast<Granular *>(self);
    double f[3], m[3];
    g->coupling->held_wrench(f, m);
    for (int k = 0; k < 3; ++k) {
        out->force_N[0][k] = f[k];
        out->torque_Nm[0][k] = m[k];
    }
    if (in->want_channels && out->channel_values) {
        const auto &h = g->coupling->held();
        for (size_t i = 0; i < h.size(); ++i)
            for (int k = 0; k < 3; ++k) {
                out->channel_values[6 * i + k] = h[i].force_N[k];
                out->channel_values[6 * i + 3 + k] = h[i].centre_of_pressure_m[k];
            }
        for (int k = 0; k < 3; ++k) // the residual the car body gets on top of the proxy's link
            out->channel_values[6 * h.size() + k] = f[k];
    }
    return RF_OK;
}

int granular_macro_step(void *self, double *H, rf_error *) {
    *H = static_cast<Granular *>(self)->coupling->macro_step_s();
    return RF_OK;
}

BoxMotion motion_of(const rf_marker_state &s) {
    BoxMotion m;
    for (int k = 0; k < 3; ++k) {
        m.position_m[k] = s.position_m[k];
        m.velocity_m_per_s[k] = s.velocity_m_per_s[k];
        m.angular_velocity_rad_per_s[k] = s.angular_velocity_rad_per_s[k];
    }
    for (int k = 0; k < 9; ++k)
        m.rotation[k] = s.rotation[k];
    return m;
}

int granular_commit(void *self, const rf_eval_in *in, rf_error *err) {
    Granular *g = static_cast<Granular *>(self);
    const auto t0 = std::chrono::steady_clock::now();
    try {
        const BoxMotion m = motion_of(in->markers[0]), proxy = motion_of(in->markers[1]);
        // Gravity less the track-following frame's own acceleration, in frame axes: along x the [frame]
        // profile's dv/dt (ABI 1.4), across the centripetal v^2 kappa (the frame's rotation terms, of order
        // (V kappa)^2 r and 2 V kappa v, are left out: docs/cargo.md).
        rf_track_point tp;
        rf_error terr;
        const double grav = g->host->gravity_m_per_s2(g->host_ctx);
        double eff[3] = {0, 0, -grav};
        if (g->host->track_at(g->host_ctx, in->s_m, &tp, &terr) == 0) {
            const double cr = std::cos(tp.cant_rad), sr = std::sin(tp.cant_rad);
            const double an = in->speed_m_per_s * in->speed_m_per_s * tp.curvature_1_per_m;
            eff[1] = -grav * sr - cr * an;
            eff[2] = -grav * cr + sr * an;
        }
        if (g->host->abi_minor >= 4 && in->accel_m_per_s2 != 0) eff[0] = -in->accel_m_per_s2;
        g->cargo->set_gravity(eff);
        if (!g->started) {
            g->coupling->start(m, in->time_s, &proxy);
            g->started = true;
        } else {
            g->coupling->advance(m, &proxy);
        }
        g->commit_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        ++g->commits;
        return RF_OK;
    } catch (const std::exception &e) {
        set_error(err, "cargo.granular '" + g->name + "': " + e.what());
        return RF_FATAL;
    }
}

const rf_element_kind kGranular = {
    sizeof(rf_element_kind),
    "granular",
    "bulk cargo as ODE particles in the car body's box (co-simulated, ABI 1.3): "
    "per-panel forces and centres of pressure",
    kParams,
    P_COUNT,
    granular_create,
    granular_destroy,
    granular_states,
    granular_channels,
    granular_evaluate,
    nullptr, // jacobian: finite differences (the held force does not depend on the state)
    nullptr, // track_eval
    nullptr, // states_v2 (minor 1)
    nullptr, // channels_v2 (minor 1)
    granular_macro_step,
    granular_commit};
const rf_element_kind *const kKinds[] = {&kGranular};
const rf_plugin_desc kPlugin = {RF_ABI_MAJOR,
                                RF_ABI_MINOR,
                                sizeof(rf_plugin_desc),
                                "cargo",
                                "1.0.0",
                                "granular cargo (ODE particles in the car body's box)",
                                kKinds,
                                1};

} // namespace

extern "C" RF_PLUGIN_EXPORT const rf_plugin_desc *railflex_plugin_entry_v1(const rf_host_api *host,
                                                                           rf_error *err) {
    if (!host || host->abi_major != RF_ABI_MAJOR) {
        set_error(err, "cargo: host ABI major differs from the plugin's");
        return nullptr;
    }
    if (host->abi_minor < 3) {
        set_error(err, "cargo: the granular element is co-simulated and needs a host of ABI 1.3 or later");
        return nullptr;
    }
    return &kPlugin;
}
