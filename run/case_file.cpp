// SPDX-License-Identifier: MIT
#include "run/case_file.hpp"

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include "run/toml_file.hpp"

namespace ovaldem::run {

namespace {

constexpr double kKgfPerCm2 = 98066.5;  // Pa

std::string shortest(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

// "(lo, hi]" or "[lo, hi]" (a stream: GCC 12 warns falsely of "(" + string).
template <class T>
std::string interval(T lo, T hi, bool open_lo) {
  std::ostringstream out;
  out << (open_lo ? "(" : "[") << lo << ", " << hi << "]";
  return out.str();
}

class Parser {
 public:
  Parser(const std::string& text, const std::string& path, std::vector<CaseKeyRead>* log = nullptr)
      : path_(path), root_(parse_toml(text, path)), log_(log) {}

  [[noreturn]] void fail(const toml::node* node, const std::string& key, const std::string& what) const {
    fail_at(path_, node, key, what);
  }

  // Refuses keys of `table` outside `allowed`.
  void only(const toml::table& table, const std::string& prefix, std::set<std::string> allowed) const {
    for (const std::string& key : allowed) note(prefix + key, "", "", "");
    for (const auto& [k, v] : table) {
      const std::string key(k.str());
      if (!allowed.count(key)) fail(&v, prefix + key, "unknown key (misspelt?)");
    }
  }

  const toml::table& section(const std::string& name) const {
    const toml::node* node = root_.get(name);
    if (!node) fail(nullptr, "[" + name + "]", "missing section");
    if (!node->is_table()) fail(node, name, "must be a section [" + name + "]");
    return *node->as_table();
  }

  double number(const toml::table& t, const std::string& sec, const std::string& key, double fallback, double lo,
                double hi, bool open_lo = false) const {
    note(sec + "." + key, "number", shortest(fallback), interval(lo, hi, open_lo));
    const toml::node* node = t.get(key);
    if (!node) return fallback;
    std::optional<double> v = node->value<double>();
    if (!v) fail(node, sec + "." + key, "must be a number");
    check_range(node, sec + "." + key, *v, lo, hi, open_lo);
    return *v;
  }

  long integer(const toml::table& t, const std::string& sec, const std::string& key, long fallback, long lo,
               long hi) const {
    note(sec + "." + key, "whole number", std::to_string(fallback), interval(lo, hi, false));
    const toml::node* node = t.get(key);
    if (!node) return fallback;
    if (!node->is_integer()) fail(node, sec + "." + key, "must be a whole number");
    const long v = static_cast<long>(*node->value<std::int64_t>());
    if (v < lo || v > hi) {
      std::ostringstream msg;
      msg << "= " << v << " is out of range [" << lo << ", " << hi << "]";
      fail(node, sec + "." + key, msg.str());
    }
    return v;
  }

  std::string text(const toml::table& t, const std::string& sec, const std::string& key,
                   const std::string& fallback) const {
    note(sec + "." + key, "string", "\"" + fallback + "\"", "");
    const toml::node* node = t.get(key);
    if (!node) return fallback;
    if (!node->is_string()) fail(node, sec + "." + key, "must be a string");
    return *node->value<std::string>();
  }

  double stress(const toml::table& t, const std::string& sec, const std::string& key, double fallback) const {
    note(sec + "." + key, "stress", shortest(fallback) + " Pa", "(0, 1e+09] Pa");
    const toml::node* node = t.get(key);
    if (!node) return fallback;
    double v;
    if (node->is_string()) {
      try {
        v = parse_stress(*node->value<std::string>());
      } catch (const std::invalid_argument& e) {
        fail(node, sec + "." + key, e.what());
      }
    } else if (auto n = node->value<double>()) {
      v = *n;
    } else {
      fail(node, sec + "." + key, "must be a stress such as \"5.9 kPa\" or a number in Pa");
    }
    check_range(node, sec + "." + key, v, 0.0, 1e9, true);
    return v;
  }

  bool boolean(const toml::table& t, const std::string& sec, const std::string& key, bool fallback) const {
    note(sec + "." + key, "true or false", fallback ? "true" : "false", "");
    const toml::node* node = t.get(key);
    if (!node) return fallback;
    if (!node->is_boolean()) fail(node, sec + "." + key, "must be true or false");
    return *node->value<bool>();
  }

  const toml::table& root() const { return root_; }

 private:
  void check_range(const toml::node* node, const std::string& key, double v, double lo, double hi, bool open_lo) const {
    if (std::isfinite(v) && (open_lo ? v > lo : v >= lo) && v <= hi) return;
    std::ostringstream msg;
    msg << "= " << v << " is out of range " << (open_lo ? "(" : "[") << lo << ", " << hi << "]";
    fail(node, key, msg.str());
  }

  // The key's entry of the log: added once, its type, default and range
  // filled by the first call that reads it (the root's keys have no "." prefix).
  void note(const std::string& dotted, const std::string& type, const std::string& fallback,
            const std::string& range) const {
    if (!log_) return;
    const std::string key = dotted.rfind(".", 0) == 0 ? dotted.substr(1) : dotted;
    for (CaseKeyRead& k : *log_)
      if (k.key == key) {
        if (k.type.empty()) k = {key, type, fallback, range};
        return;
      }
    log_->push_back({key, type, fallback, range});
  }

  std::string path_;
  toml::table root_;
  std::vector<CaseKeyRead>* log_;
};

}  // namespace

double parse_stress(const std::string& text) {
  std::istringstream in(text);
  double value;
  std::string unit;
  if (!(in >> value)) throw std::invalid_argument("'" + text + "' does not start with a number");
  in >> unit;
  std::string rest;
  if (in >> rest) throw std::invalid_argument("'" + text + "' has trailing text");
  if (unit == "Pa" || unit.empty()) return value;
  if (unit == "kPa") return value * 1e3;
  if (unit == "MPa") return value * 1e6;
  if (unit == "kgf/cm2" || unit == "kgf/cm^2") return value * kKgfPerCm2;
  throw std::invalid_argument("'" + text + "': unknown unit '" + unit + "' (use Pa, kPa, MPa or kgf/cm2)");
}

std::string preparation_key(const Case& c) {
  std::ostringstream k;
  k.precision(17);
  const solver::WorldParams& w = c.world;
  const solver::PreparationParams& p = c.preparation;
  const solver::AssemblySpec& a = p.assembly;
  const solver::DensityTarget& d = p.density;
  auto law = [&k](const solver::ContactParams& l) {
    k << l.kn << ' ' << l.kt << ' ' << l.eta_n << ' ' << l.eta_t << ' ' << l.friction_deg << ' ' << l.cohesion << ' '
      << l.no_tension << ' ';
    // (Only where it resists rolling: the keys of specimens made before
    // the rolling resistance stay theirs.)
    if (l.rolling.friction > 0.0)
      k << "rolling " << l.rolling.friction << ' ' << l.rolling.stiffness << ' ' << l.rolling.damping << ' ';
  };
  k << w.width << ' ' << w.thickness << ' ' << w.density << ' ' << w.dt << ' ' << w.gravity_x << ' ' << w.gravity_y
    << ' ' << w.skin << ' ' << w.max_overlap_ratio << ' ';
  law(w.contact);
  law(w.wall);
  k << a.count << ' ' << a.d_min << ' ' << a.d_max << ' ' << a.flatness << ' ' << a.seed << ' '
    << p.deposition_friction_deg << ' ' << p.settled_ke_per_element << ' ' << p.settling_damping << ' ' << p.max_time
    << ' ' << p.sigma_v0 << ' ' << p.stress_tolerance << ' ' << p.servo_gain << ' ' << p.servo_max_speed << ' '
    << static_cast<int>(d.kind) << ' ' << d.value << ' ' << d.tolerance << ' ' << d.loosest_friction_deg << ' '
    << d.max_trials;
  // (Only for packed rows: the keys of lattice clouds stay theirs.)
  if (a.cloud == solver::AssemblySpec::Cloud::kRows) k << " rows";
  return k.str();
}

Case load_case(const std::string& path) {
  std::ifstream file(path);
  if (!file) throw CaseError("cannot read case file " + path);
  std::ostringstream text;
  text << file.rdbuf();
  return parse_case(text.str(), path);
}

namespace {

// [guard], optional: when a run stops (docs/model.md "Energy, regime and guards").
void read_guard(const Parser& in, const toml::table& root, Case& c) {
  const toml::node* node = root.get("guard");
  if (!node) return;
  if (!node->is_table()) in.fail(node, "guard", "must be a section [guard]");
  const toml::table& guard = *node->as_table();
  in.only(guard, "guard.", {"max_overlap_ratio", "max_energy_error"});
  c.world.max_overlap_ratio = in.number(guard, "guard", "max_overlap_ratio", c.world.max_overlap_ratio, 0.0, 1.0, true);
  c.shear.max_energy_error = in.number(guard, "guard", "max_energy_error", c.shear.max_energy_error, 0.0, 1e6, true);
}

}  // namespace

namespace {

// [elements]: the assembly's count, sizes and shape (paper Table 1).
void read_elements(const Parser& in, Case& c, long seed) {
  const toml::table& el = in.section("elements");
  in.only(el, "elements.", {"count", "diameter_min", "diameter_max", "flatness"});
  solver::AssemblySpec& a = c.preparation.assembly;
  a.count = static_cast<int>(in.integer(el, "elements", "count", a.count, 2, 1000000));
  a.d_min = in.number(el, "elements", "diameter_min", a.d_min, 0.0, 1.0, true);
  a.d_max = in.number(el, "elements", "diameter_max", a.d_max, a.d_min, 1.0);
  a.flatness = in.number(el, "elements", "flatness", a.flatness, 0.0, 1.0, true);
  a.seed = static_cast<std::uint64_t>(seed);
}

// [material]: the contact law's constants and the grains' density.
void read_material(const Parser& in, Case& c) {
  const toml::table& mat = in.section("material");
  in.only(mat, "material.",
          {"kn", "kt", "eta_n", "eta_t", "friction_deg", "cohesion", "density", "rolling_friction", "rolling_stiffness",
           "rolling_damping"});
  solver::ContactParams& k = c.world.contact;
  k.kn = in.number(mat, "material", "kn", k.kn, 0.0, 1e15, true);
  k.kt = in.number(mat, "material", "kt", k.kt, 0.0, 1e15);
  k.eta_n = in.number(mat, "material", "eta_n", k.eta_n, 0.0, 1e12);
  k.eta_t = in.number(mat, "material", "eta_t", k.eta_t, 0.0, 1e12);
  k.friction_deg = in.number(mat, "material", "friction_deg", k.friction_deg, 0.0, 89.9);
  k.cohesion = in.number(mat, "material", "cohesion", k.cohesion, 0.0, 1e12);
  // Rolling resistance (solver/rolling_law.hpp), none by default. Its
  // spring by default as Ai et al. (2011) give it for their model C,
  // k_r = 2.25 kn mu_r^2 R*^2 in torque units: k_roll = 2.25 kn mu_r^2.
  solver::RollingParams& r = k.rolling;
  r.friction = in.number(mat, "material", "rolling_friction", r.friction, 0.0, 10.0);
  r.stiffness = in.number(mat, "material", "rolling_stiffness", 2.25 * k.kn * r.friction * r.friction, 0.0, 1e15);
  r.damping = in.number(mat, "material", "rolling_damping", r.damping, 0.0, 1e12);
  if (r.friction > 0.0 && !(r.stiffness > 0.0))
    in.fail(mat.get("rolling_stiffness"), "material.rolling_stiffness",
            "must be > 0 N/m where material.rolling_friction > 0 (the spring holds the torque below its limit)");
  c.world.wall = k;  // plates: the same law (paper Fig. 3)
  c.world.density = in.number(mat, "material", "density", c.world.density, 0.0, 1e6, true);
}

// [cell]: the periodic cell and the time step.
void read_cell(const Parser& in, Case& c) {
  const toml::table& cell = in.section("cell");
  in.only(cell, "cell.", {"width", "thickness", "time_step"});
  c.world.width = in.number(cell, "cell", "width", c.world.width, 0.0, 100.0, true);
  c.world.thickness = in.number(cell, "cell", "thickness", c.world.thickness, 0.0, 100.0, true);
  c.world.dt = in.number(cell, "cell", "time_step", c.world.dt, 0.0, 1.0, true);
}

// [preparation] (free fall and settling) and its density target (specimen.hpp: DensityTarget).
void read_preparation(const Parser& in, Case& c) {
  const toml::table& prep = in.section("preparation");
  in.only(
      prep, "preparation.",
      {"cloud", "deposition_friction_deg", "settled_ke_per_element", "settling_damping", "max_time",
       "target_void_ratio", "target_relative_density", "density_tolerance", "loosest_friction_deg", "density_trials"});
  solver::PreparationParams& p = c.preparation;
  const std::string cloud = in.text(prep, "preparation", "cloud", "lattice");
  if (cloud == "lattice")
    p.assembly.cloud = solver::AssemblySpec::Cloud::kLattice;
  else if (cloud == "rows")
    p.assembly.cloud = solver::AssemblySpec::Cloud::kRows;
  else
    in.fail(prep.get("cloud"), "preparation.cloud", "must be \"lattice\" or \"rows\", not \"" + cloud + "\"");
  p.deposition_friction_deg =
      in.number(prep, "preparation", "deposition_friction_deg", p.deposition_friction_deg, 0.0, 89.9);
  p.settled_ke_per_element =
      in.number(prep, "preparation", "settled_ke_per_element", p.settled_ke_per_element, 0.0, 1.0, true);
  p.settling_damping = in.number(prep, "preparation", "settling_damping", p.settling_damping, 0.0, 1e6);
  p.max_time = in.number(prep, "preparation", "max_time", p.max_time, 0.0, 1e4, true);
  solver::DensityTarget& d = p.density;
  const toml::node* e_node = prep.get("target_void_ratio");
  const toml::node* dr_node = prep.get("target_relative_density");
  if (e_node && dr_node)
    in.fail(dr_node, "preparation.target_relative_density",
            "give target_void_ratio or target_relative_density, not both");
  if (e_node && prep.get("deposition_friction_deg"))
    in.fail(e_node, "preparation.target_void_ratio",
            "the search sets the deposition friction: leave deposition_friction_deg out");
  if (dr_node && prep.get("deposition_friction_deg"))
    in.fail(dr_node, "preparation.target_relative_density",
            "the search sets the deposition friction: leave deposition_friction_deg out");
  if (e_node) {
    d.kind = solver::DensityTarget::Kind::kVoidRatio;
    d.value = in.number(prep, "preparation", "target_void_ratio", 0.0, 0.0, 10.0, true);
  } else if (dr_node) {
    d.kind = solver::DensityTarget::Kind::kRelativeDensity;
    d.value = in.number(prep, "preparation", "target_relative_density", 0.0, 0.0, 1.0);
  }
  d.tolerance = in.number(prep, "preparation", "density_tolerance", d.tolerance, 0.0, 1.0, true);
  d.loosest_friction_deg =
      in.number(prep, "preparation", "loosest_friction_deg", d.loosest_friction_deg, 0.0, 89.9, true);
  d.max_trials = static_cast<int>(in.integer(prep, "preparation", "density_trials", d.max_trials, 1, 100));
}

// [compression]: one-dimensional compression to sigma_v0.
void read_compression(const Parser& in, Case& c) {
  solver::PreparationParams& p = c.preparation;
  const toml::table& comp = in.section("compression");
  in.only(comp, "compression.", {"sigma_v0", "tolerance", "servo_gain", "servo_max_speed"});
  p.sigma_v0 = in.stress(comp, "compression", "sigma_v0", p.sigma_v0);
  p.stress_tolerance = in.number(comp, "compression", "tolerance", p.stress_tolerance, 0.0, 0.5, true);
  p.servo_gain = in.number(comp, "compression", "servo_gain", p.servo_gain, 0.0, 1.0, true);
  p.servo_max_speed = in.number(comp, "compression", "servo_max_speed", p.servo_max_speed, 0.0, 10.0, true);
}

// [shear]: the loading, monotonic or cyclic, strain- or stress-controlled.
void read_shear(const Parser& in, Case& c) {
  const solver::PreparationParams& p = c.preparation;
  const toml::table& sh = in.section("shear");
  in.only(sh, "shear.",
          {"loading", "strain_rate", "final_strain", "amplitude", "cycles", "glue_reach", "csr", "waveform",
           "frequency", "servo_gain", "servo_integral_time", "servo_filter_time", "servo_max_rate",
           "liquefaction_sigma_ratio", "liquefaction_da_strain", "gravity"});
  solver::ShearParams& s = c.shear;
  const std::string loading = in.text(sh, "shear", "loading", "monotonic");
  bool known = false;
  for (const auto l : {solver::ShearParams::Loading::kMonotonic, solver::ShearParams::Loading::kCyclic,
                       solver::ShearParams::Loading::kCyclicStress})
    if (loading == solver::loading_name(l)) {
      s.loading = l;
      known = true;
    }
  if (!known)
    in.fail(sh.get("loading"), "shear.loading",
            "must be \"monotonic\", \"cyclic\" or \"cyclic-stress\", not \"" + loading + "\"");
  s.strain_rate = in.number(sh, "shear", "strain_rate", s.strain_rate, 0.0, 1e3, true);
  s.final_strain = in.number(sh, "shear", "final_strain", s.final_strain, 0.0, 10.0, true);
  s.amplitude = in.number(sh, "shear", "amplitude", s.amplitude, 0.0, 1.0, true);
  s.cycles = static_cast<int>(in.integer(sh, "shear", "cycles", s.cycles, 1, 1000));
  s.glue_reach = in.number(sh, "shear", "glue_reach", s.glue_reach, 0.0, 1.0);
  // Stress control (loading = "cyclic-stress").
  s.csr = in.number(sh, "shear", "csr", s.csr, 0.0, 10.0, true);
  const std::string waveform = in.text(sh, "shear", "waveform", "sine");
  if (waveform == "sine")
    s.waveform = solver::ShearParams::Waveform::kSine;
  else if (waveform == "triangle")
    s.waveform = solver::ShearParams::Waveform::kTriangle;
  else
    in.fail(sh.get("waveform"), "shear.waveform", "must be \"sine\" or \"triangle\", not \"" + waveform + "\"");
  s.frequency = in.number(sh, "shear", "frequency", s.frequency, 0.0, 1e4, true);
  s.servo_gain = in.number(sh, "shear", "servo_gain", s.servo_gain, 0.0, 1e6, true);
  s.servo_integral_time = in.number(sh, "shear", "servo_integral_time", s.servo_integral_time, 0.0, 1e3, true);
  s.servo_filter_time = in.number(sh, "shear", "servo_filter_time", s.servo_filter_time, 0.0, 1e3);
  s.servo_max_rate = in.number(sh, "shear", "servo_max_rate", s.servo_max_rate, 0.0, 1e3, true);
  s.liquefaction_sigma_ratio =
      in.number(sh, "shear", "liquefaction_sigma_ratio", s.liquefaction_sigma_ratio, 0.0, 0.99, true);
  s.liquefaction_da_strain = in.number(sh, "shear", "liquefaction_da_strain", s.liquefaction_da_strain, 0.0, 1.0, true);
  s.sigma_v0 = p.sigma_v0;  // the reference of csr and of the sigma_v criterion
  s.gravity = in.boolean(sh, "shear", "gravity", s.gravity);
}

// [output], optional: the series' and states' cadences, checkpoints, the window.
void read_output(const Parser& in, const toml::table& root, Case& c) {
  const toml::node* out_node = root.get("output");
  if (!out_node) return;
  if (!out_node->is_table()) in.fail(out_node, "output", "must be a section [output]");
  const toml::table& out = *out_node->as_table();
  in.only(out, "output.", {"sample_every", "state_every_strain", "checkpoint_minutes", "window"});
  c.output.sample_every = in.integer(out, "output", "sample_every", c.output.sample_every, 1, 1L << 40);
  c.output.state_every_strain = in.number(out, "output", "state_every_strain", c.output.state_every_strain, 0.0, 10.0);
  c.output.checkpoint_minutes =
      in.number(out, "output", "checkpoint_minutes", c.output.checkpoint_minutes, 0.0, 1e6, true);
  c.output.window = in.number(out, "output", "window", c.output.window, 0.0, 10.0, true);
}

}  // namespace

namespace {

Case parse(const std::string& text, const std::string& path, std::vector<CaseKeyRead>* log) {
  Parser in(text, path, log);
  Case c;
  c.path = path;
  c.text = text;
  const toml::table& root = in.root();
  in.only(root, "",
          {"name", "description", "seed", "threads", "elements", "material", "cell", "preparation", "compression",
           "shear", "output", "guard"});
  c.name = in.text(root, "", "name", "");
  if (c.name.empty()) in.fail(nullptr, "name", "missing (the case's name, used for output names)");
  c.description = in.text(root, "", "description", "");
  const long seed = in.integer(root, "", "seed", 1, 0, 1L << 62);
  c.threads = static_cast<int>(in.integer(root, "", "threads", 0, 0, 256));
  read_elements(in, c, seed);
  read_material(in, c);
  read_cell(in, c);
  read_preparation(in, c);
  read_compression(in, c);
  read_shear(in, c);
  read_guard(in, root, c);
  read_output(in, root, c);
  return c;
}

}  // namespace

Case parse_case(const std::string& text, const std::string& path) { return parse(text, path, nullptr); }

Case parse_case_logging(const std::string& text, const std::string& path, std::vector<CaseKeyRead>& log) {
  return parse(text, path, &log);
}

}  // namespace ovaldem::run
