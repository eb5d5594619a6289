// SPDX-License-Identifier: MIT
#include "run/reference.hpp"

#include <algorithm>
#include <iterator>
#include <stdexcept>

#include "run/case_file.hpp"
#include "run/series_csv.hpp"
#include "run/summary.hpp"

namespace ovaldem::run {

namespace {

// The unit and meaning of each key; `fallback` and `range` replace the
// parser's where its terms would mislead (a key read only when given, a
// bound set by another key).
struct KeyNote {
  const char* key;
  const char* unit;
  const char* what;
  const char* fallback = nullptr;
  const char* range = nullptr;
};
const KeyNote kKeyNotes[] = {
    {"name", "", "the case's name: the run's folder out/<name> and its files' titles", "(required)"},
    {"description", "", "one line on what the case is"},
    {"seed", "", "the random seed of the elements' sizes, places and orientations: one specimen per seed"},
    {"threads", "",
     "threads that step the solver; 0: automatic (the cores this process may use); the result does not depend on it"},
    {"elements", "", "the assembly (paper Table 1)", "(required)"},
    {"elements.count", "", "number of elements"},
    {"elements.diameter_min", "m",
     "the smallest equivalent diameter (of the disk of the same area); sizes uniform in [min, max]"},
    {"elements.diameter_max", "m", "the largest equivalent diameter", nullptr, "[diameter_min, 1]"},
    {"elements.flatness", "", "short over long axis: 1 disks, 0.5 the paper's ovals"},
    {"material", "", "the contact law (paper Table 1, Eqs. 1-4) and the grains' density", "(required)"},
    {"material.kn", "N/m", "normal spring stiffness per metre of thickness"},
    {"material.kt", "N/m", "tangential spring stiffness"},
    {"material.eta_n", "N s/m", "normal dashpot"},
    {"material.eta_t", "N s/m", "tangential dashpot"},
    {"material.friction_deg", "deg",
     "the Coulomb slider's friction angle phi_mu, between elements and with the plates"},
    {"material.cohesion", "N/m", "the slider's cohesion c"},
    {"material.rolling_friction", "",
     "rolling resistance mu_r (solver/rolling_law.hpp): the rolling torque is capped at mu_r R* Fn, R* the contact's "
     "effective radius of curvature; 0: none (the paper's elements roll freely)"},
    {"material.rolling_stiffness", "N/m",
     "the rolling spring k_roll on the rolling displacement R* theta (a torsion spring k_roll R*^2)",
     "2.25 kn rolling_friction^2 (Ai et al. 2011)"},
    {"material.rolling_damping", "N s/m", "the rolling dashpot on the rolling velocity R* (omega_j - omega_i)"},
    {"material.density", "kg/m^3", "the grains' density"},
    {"cell", "", "the periodic cell and the time step", "(required)"},
    {"cell.width", "m", "the cell's width, periodic left and right (the paper's 8 cm)"},
    {"cell.thickness", "m", "out of plane: forces and stresses are per this thickness"},
    {"cell.time_step", "s", "the time step (Table 1: 2e-6)"},
    {"preparation", "", "free fall, settling and the density target", "(required)"},
    {"preparation.cloud", "",
     "how the cloud stands before it falls: \"lattice\" (a square lattice spaced by the largest element) or "
     "\"rows\" (packed by each element's own extent: a shorter fall)"},
    {"preparation.deposition_friction_deg", "deg",
     "friction during the fall and settling: the dense/loose knob (5 dense, 27 loose); the material's is restored "
     "before compression"},
    {"preparation.settled_ke_per_element", "J", "settled: the settling energy per element below this"},
    {"preparation.settling_damping", "1/s",
     "viscous damping of the landed bed until it settles (0: none); a numerical aid for frictionless depositions"},
    {"preparation.max_time", "s", "the most simulated time per stage of the preparation"},
    {"preparation.target_void_ratio", "",
     "search the deposition friction for this void ratio after compression (instead of deposition_friction_deg)",
     "none", "(0, 10]"},
    {"preparation.target_relative_density", "",
     "search for this relative density D_r = (e_max - e) / (e_max - e_min) of the assembly", "none", "[0, 1]"},
    {"preparation.density_tolerance", "", "the search stops within this of the target void ratio"},
    {"preparation.loosest_friction_deg", "deg", "the deposition friction that makes e_max"},
    {"preparation.density_trials", "", "the most bisection trials after the two ends"},
    {"compression", "", "one-dimensional compression to sigma_v0 by the top plate's servo", "(required)"},
    {"compression.sigma_v0", "Pa",
     "the vertical stress to compress to: \"0.06 kgf/cm2\", \"5.9 kPa\" or a number in Pa"},
    {"compression.tolerance", "", "relative stress error held at the end of compression"},
    {"compression.servo_gain", "m/(s Pa)", "the top plate's speed per pascal of stress error"},
    {"compression.servo_max_speed", "m/s", "cap on the top plate's speed"},
    {"shear", "", "the loading at constant volume", "(required)"},
    {"shear.loading", "",
     "\"monotonic\", \"cyclic\" (strain amplitude) or \"cyclic-stress\" (stress amplitude, servo-controlled)"},
    {"shear.strain_rate", "1/s", "|d gamma / dt| of strain-controlled shear"},
    {"shear.final_strain", "", "monotonic: stop at this gamma"},
    {"shear.amplitude", "", "cyclic: the strain amplitude (paper Fig. 7: 6%)"},
    {"shear.cycles", "", "cyclic: full cycles; cyclic-stress: the most"},
    {"shear.glue_reach", "m", "elements this close to a plate are glued to it: its rough layer"},
    {"shear.csr", "", "cyclic-stress: tau amplitude over sigma_v0"},
    {"shear.waveform", "", "cyclic-stress: \"sine\" or \"triangle\""},
    {"shear.frequency", "Hz", "cyclic-stress: the loading's frequency"},
    {"shear.servo_gain", "1/s", "cyclic-stress: d gamma/dt per unit of tau error over sigma_v0"},
    {"shear.servo_integral_time", "s", "cyclic-stress: the servo's integral time"},
    {"shear.servo_filter_time", "s",
     "cyclic-stress: the low-pass time of the tau the servo reads (0: unfiltered; it keeps the dashpots' instant "
     "reply out of the loop)"},
    {"shear.servo_max_rate", "1/s", "cyclic-stress: cap on |d gamma / dt|"},
    {"shear.liquefaction_sigma_ratio", "",
     "cyclic-stress: liquefied when sigma_v falls to this times sigma_v0 (and the strain criterion holds)"},
    {"shear.liquefaction_da_strain", "",
     "cyclic-stress: liquefied when the double-amplitude strain of a cycle reaches this"},
    {"shear.gravity", "", "gravity during shear (the preparation always has it)"},
    {"output", "", "what a run writes, and how often", "(optional)"},
    {"output.sample_every", "steps", "steps between series.csv rows"},
    {"output.state_every_strain", "", "shear strain between state snapshots in states/ (0: none)"},
    {"output.checkpoint_minutes", "min", "wall time between checkpoints that --resume goes on from"},
    {"output.window", "", "the strain window of incremental fields: dux and drotation movies, the active band"},
    {"guard", "", "when a run stops as unsound", "(optional)"},
    {"guard.max_overlap_ratio", "", "stop when a contact's overlap passes this fraction of its depth limit"},
    {"guard.max_energy_error", "", "stop when the energy balance error passes this"},
};

const KeyNote* note_of(const std::string& key) {
  for (const KeyNote& n : kKeyNotes)
    if (key == n.key) return &n;
  return nullptr;
}

// Every key as the parser reads it: a case with every section and no keys
// (each key then reads its default), and the two density targets, which
// are read only when given.
std::vector<CaseKeyRead> keys_read() {
  const std::string sections =
      "name = \"reference\"\n[elements]\n[material]\n[cell]\n[compression]\n[shear]\n[output]\n[guard]\n";
  std::vector<CaseKeyRead> log;
  parse_case_logging(sections + "[preparation]\n", "reference", log);
  parse_case_logging(sections + "[preparation]\ntarget_void_ratio = 0.2\n", "reference", log);
  parse_case_logging(sections + "[preparation]\ntarget_relative_density = 0.5\n", "reference", log);
  return log;
}

bool is_section(const std::string& key, const std::vector<CaseKeyRead>& log) {
  for (const CaseKeyRead& k : log)
    if (k.key.rfind(key + ".", 0) == 0) return true;
  return false;
}

std::string cell(const std::string& text) {  // a Markdown table cell
  std::string out;
  for (char c : text) out += c == '|' ? std::string("\\|") : std::string(1, c);
  return out;
}

std::string code(const std::string& text) { return text.empty() ? "" : "`" + text + "`"; }

}  // namespace

// In the order of kKeyNotes (the case files' order, each section's keys
// after it); keys without a note last.
std::vector<CaseKey> case_keys() {
  std::vector<CaseKeyRead> log = keys_read();
  const auto rank = [](const CaseKeyRead& k) {
    const KeyNote* n = note_of(k.key);
    return n ? n - kKeyNotes : std::end(kKeyNotes) - kKeyNotes;
  };
  std::stable_sort(log.begin(), log.end(),
                   [&](const CaseKeyRead& a, const CaseKeyRead& b) { return rank(a) < rank(b); });
  std::vector<CaseKey> keys;
  for (const CaseKeyRead& k : log) {
    const KeyNote* n = note_of(k.key);
    const bool section = is_section(k.key, log);
    CaseKey out{section ? "[" + k.key + "]" : k.key, section ? "section" : k.type, "", k.fallback, k.range, ""};
    if (n) {
      out.unit = n->unit;
      out.what = n->what;
      if (n->fallback) out.fallback = n->fallback;
      if (n->range) out.range = n->range;
    }
    keys.push_back(out);
  }
  return keys;
}

std::vector<std::string> undescribed_case_keys() {
  std::vector<std::string> out;
  for (const CaseKeyRead& k : keys_read()) {
    const KeyNote* n = note_of(k.key);
    if (!n || std::string(n->what).empty()) out.push_back(k.key);
  }
  return out;
}

std::vector<std::string> stale_case_key_descriptions() {
  const std::vector<CaseKeyRead> log = keys_read();
  std::vector<std::string> out;
  for (const KeyNote& n : kKeyNotes) {
    bool read = false;
    for (const CaseKeyRead& k : log) read = read || k.key == n.key;
    if (!read) out.push_back(n.key);
  }
  return out;
}

const std::vector<std::string>& reference_table_names() {
  static const std::vector<std::string> names = {"case-keys", "series-columns", "summary-keys"};
  return names;
}

std::string reference_table(const std::string& name) {
  std::string md;
  if (name == "case-keys") {
    md = "| key | type | unit | default | range | what it does |\n|---|---|---|---|---|---|\n";
    for (const CaseKey& k : case_keys())
      md += "| " + code(k.key) + " | " + k.type + " | " + cell(k.unit) + " | " + cell(code(k.fallback)) + " | " +
            cell(k.range) + " | " + cell(k.what) + " |\n";
  } else if (name == "series-columns") {
    md = "| column | what it holds |\n|---|---|\n";
    for (const SeriesColumn& c : series_columns()) md += "| " + code(c.name) + " | " + cell(c.what) + " |\n";
  } else if (name == "summary-keys") {
    md = "| key | what it holds |\n|---|---|\n";
    for (const SummaryKey& k : summary_keys()) md += "| " + code(k.key) + " | " + cell(k.what) + " |\n";
  } else {
    throw std::invalid_argument("no reference table '" + name + "' (case-keys, series-columns or summary-keys)");
  }
  return md;
}

}  // namespace ovaldem::run
