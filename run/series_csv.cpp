// SPDX-License-Identifier: MIT
#include "run/series_csv.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <variant>

namespace ovaldem::run {

namespace {

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::string field;
  std::istringstream in(line);
  while (std::getline(in, field, ',')) out.push_back(field);
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

// The columns of series.csv, in order: the one list that its header, its
// rows, their reading and the manual's table of them go through. Integers
// (the step, the cycle) are written as such. Stresses compressive positive.
using Field = std::variant<double solver::ShearSample::*, long solver::ShearSample::*, int solver::ShearSample::*>;
struct Column {
  const char* name;
  Field field;
  const char* what;      // the manual's description
  bool rolling = false;  // written only where the law resists rolling (the last columns)
};
constexpr Column kColumns[] = {
    {"time_s", &solver::ShearSample::time, "simulated time since the shear began [s]"},
    {"step", &solver::ShearSample::step, "time steps since the shear began"},
    {"cycle", &solver::ShearSample::cycle, "cyclic loading: the cycle, from 0; monotonic: 0"},
    {"gamma", &solver::ShearSample::gamma,
     "shear strain: the top plate's horizontal travel over the specimen's height"},
    {"tau_Pa", &solver::ShearSample::tau,
     "shear stress on the top plate: its horizontal force over the cell's width and thickness"},
    {"sigma_v_top_Pa", &solver::ShearSample::sigma_v_top, "vertical stress on the top plate"},
    {"sigma_v_bottom_Pa", &solver::ShearSample::sigma_v_bottom,
     "vertical stress on the bottom plate (with gravity, larger by the specimen's weight)"},
    {"sxx_Pa", &solver::ShearSample::sxx, "Love-Weber mean stress between the plates, xx"},
    {"syy_Pa", &solver::ShearSample::syy, "Love-Weber mean stress between the plates, yy"},
    {"sxy_Pa", &solver::ShearSample::sxy, "Love-Weber mean stress between the plates, xy"},
    {"friction_deg", &solver::ShearSample::friction_deg, "mobilised friction angle atan(tau / sigma_v_top) [deg]"},
    {"coordination", &solver::ShearSample::coordination, "particle-particle contacts per element, 2C/N"},
    {"kinetic_energy_J", &solver::ShearSample::kinetic_energy,
     "kinetic energy of the free elements (translation and rotation)"},
    {"inertial_number", &solver::ShearSample::inertial_number,
     "gamma_dot d_mean / sqrt(sigma_v_top / rho): quasi-static below 1e-3"},
    {"kappa", &solver::ShearSample::kappa,
     "stiffness number kn / (thickness sigma_v_top): rigid grains above 1e4 (infinite where sigma_v_top <= 0)"},
    {"mean_overlap_d", &solver::ShearSample::mean_overlap_d,
     "mean overlap of the pairs in contact over the mean diameter"},
    {"contact_depth_ratio", &solver::ShearSample::contact_depth_ratio,
     "the deepest contact's overlap over its depth limit (the run stops beyond guard.max_overlap_ratio)"},
    {"plate_work_J", &solver::ShearSample::plate_work,
     "work done on the specimen by the plates since the first sample"},
    {"gravity_work_J", &solver::ShearSample::gravity_work, "work done by gravity since the first sample"},
    {"elastic_energy_J", &solver::ShearSample::elastic_energy, "energy stored in the contacts' springs"},
    {"dissipated_normal_J", &solver::ShearSample::dissipated_normal,
     "energy dissipated by the normal dashpots since the first sample"},
    {"dissipated_tangential_J", &solver::ShearSample::dissipated_tangential,
     "energy dissipated by the tangential dashpots since the first sample"},
    {"dissipated_sliding_J", &solver::ShearSample::dissipated_sliding,
     "energy dissipated by the Coulomb sliders since the first sample"},
    {"energy_balance_error", &solver::ShearSample::energy_balance_error,
     "(work in - change of what is stored - dissipated) / work in; 0 while no work has been done"},
    {"rolling_energy_J", &solver::ShearSample::rolling_energy,
     "where the material resists rolling: of elastic_energy_J, what the rolling springs hold", true},
    {"dissipated_rolling_J", &solver::ShearSample::dissipated_rolling,
     "where the material resists rolling: energy dissipated by its dashpots and sliders since the first sample", true},
};

template <class T>
void append(std::string& out, T v) {
  char buf[32];
  out.append(buf, std::to_chars(buf, buf + sizeof buf, v).ptr);
}

// The columns a run writes: all but the rolling ones where its law does
// not resist rolling.
std::size_t column_count(bool rolling) {
  std::size_t n = 0;
  for (const Column& c : kColumns) n += rolling || !c.rolling;
  return n;
}

// Parses one complete row; false if it is not a number for every column.
bool parse_row(const std::string& line, solver::ShearSample& s, bool rolling) {
  const char* p = line.data();
  const char* end = p + line.size();
  const std::size_t n = column_count(rolling);
  for (std::size_t k = 0; k < n; ++k) {
    double v;
    const auto [next, ec] = std::from_chars(p, end, v);
    if (ec != std::errc() || (k + 1 < n ? next == end || *next != ',' : next != end)) return false;
    p = next + 1;
    // The step and the cycle are integers a run wrote: anything else (or out
    // of their types' range, where the conversion would be undefined) is no row.
    auto integral = [v](double limit) { return std::abs(v) <= limit && v == std::floor(v); };
    const Field& f = kColumns[k].field;
    if (auto* real = std::get_if<double solver::ShearSample::*>(&f)) {
      s.*(*real) = v;
    } else if (auto* big = std::get_if<long solver::ShearSample::*>(&f)) {
      if (!integral(9.0e18)) return false;
      s.*(*big) = static_cast<long>(v);
    } else {
      if (!integral(2.0e9)) return false;
      s.*std::get<int solver::ShearSample::*>(f) = static_cast<int>(v);
    }
  }
  return true;
}

}  // namespace

std::size_t TextTable::index(const std::string& column, const std::string& path) const {
  for (std::size_t k = 0; k < columns.size(); ++k)
    if (columns[k] == column) return k;
  std::string known;
  for (const std::string& c : columns) known += (known.empty() ? "" : ", ") + c;
  throw std::runtime_error(path + ": no column '" + column + "' (it has " + known + ")");
}

TextTable read_csv_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot open " + path);
  std::ostringstream all;
  all << in.rdbuf();
  return parse_csv_text(all.str(), path);
}

TextTable parse_csv_text(const std::string& text, const std::string& path) {
  TextTable t;
  std::vector<std::string> row;
  std::string field;
  bool quoted = false, any = false;
  long line = 1, row_line = 1;
  auto end_row = [&] {
    row.push_back(field);
    field.clear();
    if (t.columns.empty())
      t.columns = row;
    else if (row.size() != t.columns.size())
      throw std::runtime_error(path + ":" + std::to_string(row_line) + ": " + std::to_string(row.size()) +
                               " fields where the header has " + std::to_string(t.columns.size()));
    else
      t.rows.push_back(row);
    row.clear();
    any = false;
    row_line = line + 1;
  };
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (quoted) {
      if (c == '"' && i + 1 < text.size() && text[i + 1] == '"')
        field += text[++i];
      else if (c == '"')
        quoted = false;
      else
        field += c;
      line += c == '\n';
    } else if (c == '"') {
      quoted = any = true;
    } else if (c == ',') {
      row.push_back(field);
      field.clear();
      any = true;
    } else if (c == '\n') {
      if (any || !field.empty())
        end_row();
      else
        row_line = line + 1;
      ++line;
    } else if (c != '\r') {
      field += c;
      any = true;
    }
  }
  if (quoted) throw std::runtime_error(path + ":" + std::to_string(row_line) + ": a quoted field is not closed");
  if (any || !field.empty()) end_row();
  if (t.columns.empty()) throw std::runtime_error(path + ": empty file");
  return t;
}

std::vector<SeriesColumn> series_columns() {
  std::vector<SeriesColumn> out;
  for (const Column& c : kColumns) out.push_back({c.name, c.what ? c.what : ""});
  return out;
}

const std::string& series_header(bool rolling) {
  static const std::array<std::string, 2> headers = [] {
    std::string h[2];
    for (int with = 0; with < 2; ++with)
      for (std::size_t k = 0; k < column_count(with); ++k)
        h[with] += std::string(h[with].empty() ? "" : ",") + kColumns[k].name;
    return std::array<std::string, 2>{h[0] + '\n', h[1] + '\n'};
  }();
  return headers[rolling ? 1 : 0];
}

std::string series_row(const solver::ShearSample& s, bool rolling) {
  std::string row;
  row.reserve(512);
  for (std::size_t k = 0; k < column_count(rolling); ++k) {
    const Column& c = kColumns[k];
    if (!row.empty()) row += ',';
    std::visit([&](auto field) { append(row, s.*field); }, c.field);
  }
  row += '\n';
  return row;
}

SeriesPrefix read_series_prefix(const std::string& path, long last_step, bool rolling) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot open " + path);
  std::ostringstream all;
  all << in.rdbuf();
  const std::string text = all.str();
  const std::string& header = series_header(rolling);
  if (text.compare(0, header.size(), header) != 0) {
    const std::string& other = series_header(!rolling);
    if (text.compare(0, other.size(), other) == 0)
      throw std::runtime_error(path + ": a series " + (rolling ? "without" : "with") +
                               " the rolling columns, where this run's law " +
                               (rolling ? "resists rolling" : "does not resist rolling"));
    throw std::runtime_error(path + ": not a series written by this ovaldem (its header differs)");
  }
  SeriesPrefix prefix;
  std::size_t pos = header.size();
  while (pos < text.size()) {
    const std::size_t eol = text.find('\n', pos);
    if (eol == std::string::npos) break;  // a row cut short by the kill
    solver::ShearSample s{};
    if (!parse_row(text.substr(pos, eol - pos), s, rolling) || s.step > last_step) break;
    prefix.samples.push_back(s);
    pos = eol + 1;
  }
  prefix.text = text.substr(0, pos);
  return prefix;
}

const std::vector<double>& SeriesTable::column(const std::string& name) const {
  for (std::size_t k = 0; k < columns.size(); ++k)
    if (columns[k] == name) return values[k];
  throw std::runtime_error(path + ": no column '" + name + "'");
}

namespace {

SeriesTable parse_series(std::istream& in, const std::string& path) {
  SeriesTable t;
  t.path = path;
  std::string line;
  if (!std::getline(in, line)) throw std::runtime_error(path + ": empty file");
  if (!line.empty() && line.back() == '\r') line.pop_back();
  t.columns = split(line);
  t.values.resize(t.columns.size());
  long number = 1;
  while (std::getline(in, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    const std::vector<std::string> fields = split(line);
    if (fields.size() != t.columns.size())
      throw std::runtime_error(path + ":" + std::to_string(number) + ": " + std::to_string(fields.size()) +
                               " fields where the header has " + std::to_string(t.columns.size()));
    for (std::size_t k = 0; k < fields.size(); ++k) {
      const char* begin = fields[k].c_str();
      char* end = nullptr;
      const double v = std::strtod(begin, &end);
      if (end == begin || *end != '\0')
        throw std::runtime_error(path + ":" + std::to_string(number) + ": '" + fields[k] +
                                 "' is not a number (column " + t.columns[k] + ")");
      t.values[k].push_back(v);
    }
  }
  return t;
}

}  // namespace

SeriesTable read_series_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open " + path);
  return parse_series(in, path);
}

SeriesTable parse_series_csv(const std::string& text, const std::string& name) {
  std::istringstream in(text);
  return parse_series(in, name);
}

}  // namespace ovaldem::run
