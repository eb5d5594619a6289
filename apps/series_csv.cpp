#include "apps/series_csv.hpp"

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace ovaldem::app {

namespace {

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::string field;
  std::istringstream in(line);
  while (std::getline(in, field, ',')) out.push_back(field);
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

// The columns of series.csv and the sample's fields they hold, in order.
constexpr int kColumns = 14;

void append(std::string& out, double v) {
  char buf[32];
  out.append(buf, std::to_chars(buf, buf + sizeof buf, v).ptr);
}

void append(std::string& out, long v) {
  char buf[24];
  out.append(buf, std::to_chars(buf, buf + sizeof buf, v).ptr);
}

// Parses one complete row; false if it is not kColumns numbers.
bool parse_row(const std::string& line, ShearSample& s) {
  double v[kColumns];
  const char* p = line.data();
  const char* end = p + line.size();
  for (int k = 0; k < kColumns; ++k) {
    const auto [next, ec] = std::from_chars(p, end, v[k]);
    if (ec != std::errc() || (k + 1 < kColumns ? next == end || *next != ',' : next != end)) return false;
    p = next + 1;
  }
  // The step and the cycle are integers a run wrote: anything else (or out of
  // their types' range, where the conversion would be undefined) is no row.
  auto integral = [](double x, double limit) { return std::abs(x) <= limit && x == std::floor(x); };
  if (!integral(v[1], 9.0e18) || !integral(v[2], 2.0e9)) return false;
  s.time = v[0];
  s.step = static_cast<long>(v[1]);
  s.cycle = static_cast<int>(v[2]);
  s.gamma = v[3];
  s.tau = v[4];
  s.sigma_v_top = v[5];
  s.sigma_v_bottom = v[6];
  s.sxx = v[7];
  s.syy = v[8];
  s.sxy = v[9];
  s.friction_deg = v[10];
  s.coordination = v[11];
  s.kinetic_energy = v[12];
  s.inertial_number = v[13];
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
  const std::string text = all.str();
  TextTable t;
  std::vector<std::string> row;
  std::string field;
  bool quoted = false, any = false;
  long line = 1, row_line = 1;
  auto end_row = [&] {
    row.push_back(field);
    field.clear();
    if (t.columns.empty()) t.columns = row;
    else if (row.size() != t.columns.size())
      throw std::runtime_error(path + ":" + std::to_string(row_line) + ": " + std::to_string(row.size()) +
                               " fields where the header has " + std::to_string(t.columns.size()));
    else t.rows.push_back(row);
    row.clear();
    any = false;
    row_line = line + 1;
  };
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (quoted) {
      if (c == '"' && i + 1 < text.size() && text[i + 1] == '"') field += text[++i];
      else if (c == '"') quoted = false;
      else field += c;
      line += c == '\n';
    } else if (c == '"') {
      quoted = any = true;
    } else if (c == ',') {
      row.push_back(field);
      field.clear();
      any = true;
    } else if (c == '\n') {
      if (any || !field.empty()) end_row();
      else row_line = line + 1;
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

const std::string& series_header() {
  static const std::string header =
      "time_s,step,cycle,gamma,tau_Pa,sigma_v_top_Pa,sigma_v_bottom_Pa,sxx_Pa,syy_Pa,sxy_Pa,"
      "friction_deg,coordination,kinetic_energy_J,inertial_number\n";
  return header;
}

std::string series_row(const ShearSample& s) {
  std::string row;
  row.reserve(256);
  append(row, s.time);
  row += ',';
  append(row, s.step);
  row += ',';
  append(row, static_cast<long>(s.cycle));
  for (double v : {s.gamma, s.tau, s.sigma_v_top, s.sigma_v_bottom, s.sxx, s.syy, s.sxy, s.friction_deg,
                   s.coordination, s.kinetic_energy, s.inertial_number}) {
    row += ',';
    append(row, v);
  }
  row += '\n';
  return row;
}

SeriesPrefix read_series_prefix(const std::string& path, long last_step) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot open " + path);
  std::ostringstream all;
  all << in.rdbuf();
  const std::string text = all.str();
  const std::string& header = series_header();
  if (text.compare(0, header.size(), header) != 0)
    throw std::runtime_error(path + ": not a series written by this ovaldem (its header differs)");
  SeriesPrefix prefix;
  std::size_t pos = header.size();
  while (pos < text.size()) {
    const std::size_t eol = text.find('\n', pos);
    if (eol == std::string::npos) break;  // a row cut short by the kill
    ShearSample s{};
    if (!parse_row(text.substr(pos, eol - pos), s) || s.step > last_step) break;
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

SeriesTable read_series_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open " + path);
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

}  // namespace ovaldem::app
