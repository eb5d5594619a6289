// SPDX-License-Identifier: MIT
#include "run/study_file.hpp"

#include <charconv>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

#include "run/case_file.hpp"
#include "run/paper_cases.hpp"  // generated: the compiled-in cases
#include "run/toml_file.hpp"

namespace ovaldem::run {

namespace {

namespace fs = std::filesystem;

// A case key and the study's node that gives it a value (for its line).
struct Override {
  std::string key;
  const toml::node* value;
};

class StudyParser {
 public:
  explicit StudyParser(const std::string& path) : path_(path) {}

  [[noreturn]] void fail(const toml::node* node, const std::string& key, const std::string& what) const {
    fail_at(path_, node, key, what);
  }

  std::string text(const toml::table& t, const std::string& key, const std::string& fallback) const {
    const toml::node* node = t.get(key);
    if (!node) return fallback;
    if (!node->is_string()) fail(node, key, "must be a string");
    return *node->value<std::string>();
  }

  // The keys of [set] or [axes], nested tables flattened to dotted keys
  // ([axes] elements.flatness = [...] is "elements.flatness" = [...]), in
  // the file's order.
  void flatten(const toml::table& t, const std::string& prefix, std::vector<Override>& out) const {
    for (const auto& [k, v] : t) {
      const std::string key = prefix + std::string(k.str());
      if (const toml::table* sub = v.as_table())
        flatten(*sub, key + ".", out);
      else
        out.push_back({key, &v});
    }
    std::stable_sort(out.begin(), out.end(), [](const Override& a, const Override& b) {
      return a.value->source().begin.line < b.value->source().begin.line;
    });
  }

  // The base case as TOML text: a compiled-in case by name, else a file
  // (relative to the study file).
  std::string base_text(const toml::node* node, const std::string& base) const {
    for (const PaperCase& pc : kPaperCases)
      if (base == pc.name) return pc.toml;
    fs::path file(base);
    if (file.is_relative()) file = fs::path(path_).parent_path() / file;
    std::ifstream in(file);
    if (!in) {
      std::string names;
      for (const PaperCase& pc : kPaperCases) names += std::string(names.empty() ? "" : ", ") + pc.name;
      fail(node, "base", "no case file " + file.string() + " and no compiled-in case '" + base + "' (" + names + ")");
    }
    std::ostringstream text;
    text << in.rdbuf();
    base_path_ = file.string();
    return text.str();
  }

  const std::string& base_path() const { return base_path_; }

 private:
  std::string path_;
  mutable std::string base_path_;
};

// A value as a point's name and the tables show it: 0.8, 2, cyclic.
std::string value_text(const toml::node& v) {
  if (const auto* d = v.as_floating_point()) {
    char buf[32];
    return std::string(buf, std::to_chars(buf, buf + sizeof buf, d->get()).ptr);
  }
  if (const auto* i = v.as_integer()) return std::to_string(i->get());
  if (const auto* s = v.as_string()) return s->get();
  if (const auto* b = v.as_boolean()) return b->get() ? "true" : "false";
  return "?";
}

// Characters a directory name keeps; others become '_'.
std::string file_safe(std::string s) {
  for (char& c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == '+')) c = '_';
  return s;
}

// Sets a dotted key of a case's table (sections made as needed); returns
// false when a part of the key names a value, not a section.
bool assign(toml::table& root, const std::string& dotted, const toml::node& value) {
  toml::table* t = &root;
  std::size_t begin = 0;
  for (std::size_t dot; (dot = dotted.find('.', begin)) != std::string::npos; begin = dot + 1) {
    const std::string part = dotted.substr(begin, dot - begin);
    if (!t->contains(part)) t->insert(part, toml::table{});
    t = t->get_as<toml::table>(part);
    if (!t) return false;
  }
  const std::string last = dotted.substr(begin);
  value.visit([&](const auto& v) { t->insert_or_assign(last, v); });
  return true;
}

}  // namespace

const StudyPoint* Study::find(const std::string& point) const {
  for (const StudyPoint& p : points)
    if (p.name == point) return &p;
  return nullptr;
}

namespace {

using Overrides = std::vector<std::pair<std::string, const toml::node*>>;

// The study's own keys: name, description, base, combine, compare, threads_per_run.
void read_header(const toml::table& root, StudyParser& in, Study& study, std::string& combine) {
  const std::set<std::string> known = {"name",    "description", "base", "combine", "threads_per_run",
                                       "compare", "set",         "axes"};
  for (const auto& [k, v] : root)
    if (!known.count(std::string(k.str()))) in.fail(&v, std::string(k.str()), "unknown key (misspelt?)");
  study.name = in.text(root, "name", "");
  if (study.name.empty()) in.fail(nullptr, "name", "missing (the study's name: its output directory)");
  if (file_safe(study.name) != study.name)
    in.fail(root.get("name"), "name", "use letters, digits, '.', '-' and '+' only");
  study.description = in.text(root, "description", "");
  study.base = in.text(root, "base", "");
  if (study.base.empty())
    in.fail(nullptr, "base", "missing (a compiled-in case such as \"monotonic-oval\", or a case file)");
  combine = in.text(root, "combine", "grid");
  if (combine != "grid" && combine != "zip")
    in.fail(root.get("combine"), "combine", "must be \"grid\" or \"zip\", not \"" + combine + "\"");
  study.compare = in.text(root, "compare", "");
  if (const toml::node* t = root.get("threads_per_run")) {
    const auto n = t->value<std::int64_t>();
    if (!t->is_integer() || *n < 1 || *n > 256) in.fail(t, "threads_per_run", "must be a whole number in [1, 256]");
    study.threads_per_run = static_cast<int>(*n);
  }
}

// [set] and [axes], flattened to dotted keys, each key in one place only.
void read_overrides(const toml::table& root, StudyParser& in, std::vector<Override>& set, std::vector<Override>& axes) {
  for (const char* section : {"set", "axes"}) {
    const toml::node* node = root.get(section);
    if (!node) continue;
    if (!node->is_table()) in.fail(node, section, std::string("must be a section [") + section + "]");
    in.flatten(*node->as_table(), "", section == std::string("set") ? set : axes);
  }
  if (axes.empty()) in.fail(nullptr, "[axes]", "missing or empty (at least one case key and its values)");
  std::set<std::string> keys;
  for (const Override& o : set) keys.insert(o.key);
  for (const Override& o : axes) {
    if (keys.count(o.key)) in.fail(o.value, o.key, "set in [set] and varied in [axes]: give it in one of them");
    keys.insert(o.key);
  }
  for (const std::vector<Override>* list : {&set, &axes})
    for (const Override& o : *list)
      if (o.key == "name" || o.key == "description" || o.key == "threads")
        in.fail(o.value, o.key,
                o.key == "threads" ? "set threads_per_run instead" : "given by the study to each point");
}

// Cases from the base and overrides; a refused one is reported at the
// study's line of the override that the case parser names.
struct CaseBuilder {
  const std::string& path;
  StudyParser& in;
  const Study& study;
  toml::table base;
  std::string base_name;

  std::string build(const Overrides& overrides, const std::string& name, const std::string& point) const {
    toml::table t = base;
    for (const auto& [key, value] : overrides)
      if (!assign(t, key, *value)) in.fail(value, key, "a part of the key is a value, not a section");
    t.insert_or_assign("name", name);
    t.insert_or_assign("description", study.description.empty() ? point : study.description + ": " + point);
    std::ostringstream text;
    text << "# Point " << point << " of the study " << path << " (base: " << base_name << ").\n" << t << "\n";
    try {
      parse_case(text.str(), name);
    } catch (const CaseError& e) {
      const toml::node* at = nullptr;
      for (const auto& [key, value] : overrides)
        if (e.key == key || e.key.rfind(key + ".", 0) == 0 || key.rfind(e.key + ".", 0) == 0) at = value;
      if (at) in.fail(at, e.key, e.problem + (point.empty() ? "" : " (point " + point + ")"));
      throw CaseError(path + ": point " + point + ": " + e.what(), e.key, e.problem);
    }
    return text.str();
  }
};

// Each axis' values, each checked on its own (with [set]).
std::vector<std::vector<const toml::node*>> axis_values(const std::vector<Override>& axes, const Overrides& fixed,
                                                        const CaseBuilder& cases, const std::string& combine,
                                                        Study& study) {
  StudyParser& in = cases.in;
  std::vector<std::vector<const toml::node*>> values(axes.size());
  for (std::size_t a = 0; a < axes.size(); ++a) {
    const toml::array* list = axes[a].value->as_array();
    if (!list) in.fail(axes[a].value, axes[a].key, "must be a list of values, e.g. [1.0, 0.5]");
    if (list->empty()) in.fail(axes[a].value, axes[a].key, "empty (give at least one value)");
    std::set<std::string> seen;
    for (const toml::node& v : *list) {
      if (v.is_table() || v.is_array()) in.fail(&v, axes[a].key, "values must be numbers, strings or booleans");
      if (!seen.insert(value_text(v)).second && combine == "grid")
        in.fail(&v, axes[a].key, "the value " + value_text(v) + " is repeated");
      Overrides one = fixed;
      one.push_back({axes[a].key, &v});
      cases.build(one, study.name, "");
      values[a].push_back(&v);
    }
    study.axes.push_back(axes[a].key);
  }
  if (combine == "zip")
    for (std::size_t a = 1; a < axes.size(); ++a)
      if (values[a].size() != values[0].size())
        in.fail(axes[a].value, axes[a].key,
                "has " + std::to_string(values[a].size()) + " values and " + axes[0].key + " " +
                    std::to_string(values[0].size()) + ": zipped axes need as many");
  return values;
}

// Labels in point names: the key's last part, unless two axes share it.
std::vector<std::string> axis_labels(const std::vector<Override>& axes) {
  std::vector<std::string> labels;
  for (const Override& o : axes) labels.push_back(o.key.substr(o.key.rfind('.') + 1));
  for (std::size_t a = 0; a < axes.size(); ++a)
    for (std::size_t b = 0; b < axes.size(); ++b)
      if (a != b && labels[a] == axes[b].key.substr(axes[b].key.rfind('.') + 1)) {
        labels[a] = axes[a].key;
        std::replace(labels[a].begin(), labels[a].end(), '.', '-');
      }
  return labels;
}

// The points: grid, an odometer with the last axis fastest; zip, all together.
void add_points(const std::vector<Override>& axes, const std::vector<std::vector<const toml::node*>>& values,
                const Overrides& fixed, const CaseBuilder& cases, bool zip, Study& study) {
  const std::vector<std::string> labels = axis_labels(axes);
  std::size_t count = zip ? values[0].size() : 1;
  if (!zip)
    for (const auto& v : values) count *= v.size();
  std::vector<std::size_t> index(axes.size(), 0);
  for (std::size_t k = 0; k < count; ++k) {
    std::size_t rest = k;
    for (std::size_t a = axes.size(); a-- > 0;) {
      if (zip) {
        index[a] = k;
      } else {
        index[a] = rest % values[a].size();
        rest /= values[a].size();
      }
    }
    StudyPoint p;
    Overrides overrides = fixed;
    for (std::size_t a = 0; a < axes.size(); ++a) {
      const toml::node& v = *values[a][index[a]];
      overrides.push_back({axes[a].key, &v});
      p.parameters.push_back({axes[a].key, value_text(v)});
      p.name += (a ? "_" : "") + labels[a] + "-" + file_safe(value_text(v));
    }
    p.case_text = cases.build(overrides, study.name + "/" + p.name, p.name);
    if (study.find(p.name))
      cases.in.fail(axes[0].value, "[axes]", "two points would both be " + p.name + " (zipped values repeat)");
    study.points.push_back(std::move(p));
  }
}

}  // namespace

bool is_study_file(const std::string& path) {
  std::ifstream file(path);
  if (!file) return false;
  std::ostringstream all;
  all << file.rdbuf();
  try {
    return toml::parse(all.str()).contains("axes");
  } catch (const toml::parse_error&) {
    return false;
  }
}

Study load_study(const std::string& path) {
  std::ifstream file(path);
  if (!file) throw std::runtime_error("cannot read study file " + path);
  std::ostringstream all;
  all << file.rdbuf();
  Study study;
  study.path = path;
  const toml::table root = parse_toml(all.str(), path);
  StudyParser in(path);
  std::string combine;
  read_header(root, in, study, combine);

  const std::string base_text = in.base_text(root.get("base"), study.base);
  CaseBuilder cases{path, in, study, {}, in.base_path().empty() ? study.base : in.base_path()};
  cases.base = parse_toml(base_text, cases.base_name);
  parse_case(base_text, cases.base_name);

  std::vector<Override> set, axes;
  read_overrides(root, in, set, axes);
  Overrides fixed;
  for (const Override& o : set) fixed.push_back({o.key, o.value});
  cases.build(fixed, study.name, "");
  const auto values = axis_values(axes, fixed, cases, combine, study);
  add_points(axes, values, fixed, cases, combine == "zip", study);
  return study;
}

}  // namespace ovaldem::run
