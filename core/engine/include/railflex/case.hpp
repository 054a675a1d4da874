// The case file (TOML) as the core reads it: every key checked against what it may hold, every error
// naming file, line, column, key, what was expected and what was found. --set overrides are applied
// to the parsed tree before checking, so they are checked the same way.
#pragma once
#include <array>
#include <string>
#include <vector>
#include <toml.hpp>
#include "railflex/frame_profile.hpp"

namespace rf {

using Vec3 = std::array<double, 3>;

enum Dof { DOF_X = 0, DOF_Y, DOF_Z, DOF_ROLL, DOF_PITCH, DOF_YAW };
extern const char *const dof_names[6];

struct BodySpec {
    std::string name;
    std::string type;   // "" for a rigid body; "plugin.kind" for a body provided by a plugin (ABI 1.1)
    toml::value table;  // a plugin body's table: its own keys are checked against the kind at model build
    double mass_kg = 0; // rigid bodies only
    Vec3 inertia_kg_m2{};
    bool free[6] = {};
    double position_m[3] = {}, orientation_rad[3] = {};
    double velocity_m_per_s[3] = {}, angular_velocity_rad_per_s[3] = {};
};

struct MarkerSpec {
    std::string name, body; // body "ground" = fixed in the track frame
    std::string node;       // on a plugin body: the node the marker sits at (position/orientation not given)
    toml::value table;      // for error messages (where the node was named)
    double position_m[3] = {}, orientation_rad[3] = {};
};

struct ElementSpec {
    std::string name, type; // type "plugin.kind"
    toml::value table;      // the element's own keys, checked against the kind's declaration later
};

struct JointSpec {
    std::string name, type, marker_i, marker_j;
    toml::value table;
};

struct IntegratorSpec {
    std::string method = "cvode"; // cvode | ida
    double rtol = 1e-6, atol = 1e-8, max_step_s = 0.01, t_end_s = 0, initial_step_s = 0;
    long max_steps = 100000000;
    std::string jacobian = "auto"; // auto | elements | fd
};

struct OutputSpec {
    double rate_hz = 100;
    std::vector<std::string> channels{"*"};
    size_t block_samples = 50;
    // Output volume limit (samples x (channels + time)), checked before a run starts: 1e9 values are about
    // 26 GB of channels.csv and 8 GB of log. Raise it (output.max_values) for a run that really needs more.
    double max_values = 1e9;
};

struct Case {
    std::string path, dir, text_sha256;
    std::vector<std::string> overrides;
    std::string id, description;
    unsigned long long seed = 1;
    double gravity_m_per_s2 = 9.81;
    FrameProfile frame; // [frame]: its speed profile v(t), s(t)
    IntegratorSpec integrator;
    OutputSpec output;
    std::vector<BodySpec> bodies;
    std::vector<MarkerSpec> markers;
    std::vector<ElementSpec> elements;
    std::vector<JointSpec> joints;
};

// Reads and checks a case; throws Error with a precise message.
Case load_case(const std::string &path, const std::vector<std::string> &overrides);

// "file:line:col: " for a value (or "--set ...: " for an override); the prefix of every error.
std::string where(const toml::value &v);
std::string describe_found(const toml::value &v);

// Checks the keys of one table against what it may hold. Used for the core's tables and, by the model
// builder, for element tables against a plugin's declared parameters.
class TableReader {
  public:
    TableReader(const toml::value &table, std::string context);
    bool has(const std::string &key) const;
    const toml::value &raw(const std::string &key); // marks the key as known
    double number(const std::string &key, const char *unit, bool required, double dflt, double min_value,
                  double max_value, bool min_exclusive = false);
    std::string string(const std::string &key, bool required, const std::string &dflt,
                       const std::vector<std::string> &allowed = {});
    Vec3 vec3(const std::string &key, const char *unit, bool required, Vec3 dflt);
    std::vector<double> numbers(const std::string &key, const char *unit, bool required);
    std::vector<std::string> strings(const std::string &key, bool required, std::vector<std::string> dflt);
    bool boolean(const std::string &key, bool required, bool dflt);
    void known(const std::string &key) { known_.push_back(key); }
    // Throws for the first key that was never asked for.
    void finish();
    [[noreturn]] void fail(const std::string &key, const std::string &expected);
    [[noreturn]] void missing(const std::string &key, const std::string &expected);
    const std::string &context() const { return context_; }

  private:
    const toml::value &table_;
    std::string context_;
    std::vector<std::string> known_;
};

} // namespace rf
