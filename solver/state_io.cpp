#include "solver/state_io.hpp"

#include <cstdio>
#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <type_traits>

namespace ovaldem {

namespace {

constexpr char kMagic[8] = {'O', 'V', 'A', 'L', 'D', 'E', 'M', '\0'};
// 2: the neighbour list keeps the angles at its build and its turn limit.
constexpr std::uint32_t kVersion = 3;

class Writer {
 public:
  explicit Writer(std::ostream& out) : out_(out) {}
  template <class T>
  void value(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    out_.write(reinterpret_cast<const char*>(&v), sizeof v);
  }
  template <class T>
  void array(const std::vector<T>& v) {
    value<std::uint64_t>(v.size());
    out_.write(reinterpret_cast<const char*>(v.data()), static_cast<std::streamsize>(v.size() * sizeof(T)));
  }

 private:
  std::ostream& out_;
};

class Reader {
 public:
  Reader(std::istream& in, const std::string& path) : in_(in), path_(path) {}
  template <class T>
  T value() {
    T v;
    in_.read(reinterpret_cast<char*>(&v), sizeof v);
    if (!in_) fail("truncated");
    return v;
  }
  template <class T>
  std::vector<T> array(std::uint64_t expected, bool checked = true) {
    const auto n = checked ? value<std::uint64_t>() : expected;
    if (n != expected) fail("inconsistent array length");
    if (n > (std::uint64_t{1} << 32)) fail("implausible array length");
    std::vector<T> v(n);
    in_.read(reinterpret_cast<char*>(v.data()), static_cast<std::streamsize>(n * sizeof(T)));
    if (!in_) fail("truncated");
    return v;
  }
  template <class T>
  std::vector<T> array() {
    return array<T>(value<std::uint64_t>(), /*checked=*/false);
  }
  std::uint64_t count() { return value<std::uint64_t>(); }
  [[noreturn]] void fail(const char* why) const {
    throw std::runtime_error("state file " + path_ + ": " + why);
  }

 private:
  std::istream& in_;
  std::string path_;
};

// The visitors take const or mutable structs alike (writing or reading).
template <class Visitor, class Contact>
void visit_contact(Visitor& v, Contact& c) {
  v(c.kn); v(c.kt); v(c.eta_n); v(c.eta_t); v(c.friction_deg); v(c.cohesion); v(c.no_tension);
}

template <class Visitor, class Params>
void visit_params(Visitor& v, Params& w) {
  v(w.width); v(w.thickness); v(w.density); v(w.dt); v(w.gravity_x); v(w.gravity_y); v(w.skin);
  visit_contact(v, w.contact);
  visit_contact(v, w.wall);
  v(w.max_overlap_fraction);
}

template <class Visitor, class PlateT>
void visit_plate_scalars(Visitor& v, PlateT& p) {
  v(p.active); v(p.drive); v(p.y); v(p.x); v(p.vx); v(p.vy); v(p.target_stress);
  v(p.servo_gain); v(p.max_speed); v(p.fx); v(p.fy); v(p.contacts); v(p.layer_fx); v(p.layer_fy);
}

// A pair as format version 1 lays it out: the in-memory record of the first
// solver (72 bytes; the 7 bytes of padding written as zeros).
struct PairRecordV1 {
  std::int32_t i, j;
  double shift, spring;
  ContactWarmStart warm;
  std::uint8_t touching;
  std::uint8_t padding[7];
};
static_assert(sizeof(PairRecordV1) == 72);

std::vector<PairRecordV1> pair_records(const ContactPairs& pairs) {
  std::vector<PairRecordV1> records(pairs.size());  // value-initialised: padding zero
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    PairRecordV1& r = records[k];
    r.i = pairs.i[k];
    r.j = pairs.j[k];
    r.shift = pairs.shift[k];
    r.spring = pairs.spring[k];
    r.warm = pairs.warm(k);
    r.touching = static_cast<std::uint8_t>(pairs.touching[k]);
  }
  return records;
}

// The shear parameters as versions 1 and 2 lay them out (the raw struct of
// the first solver, 48 bytes; its 8 bytes of padding written as zeros).
// Version 3 writes the stress-control parameters after them, field by field.
struct ShearParamsV1 {
  ShearParams::Loading loading;
  double strain_rate, final_strain, amplitude;
  int cycles;
  double glue_reach;
};
static_assert(sizeof(ShearParamsV1) == 48);

// The fields the two layouts share, either way.
template <class From, class To>
void copy_v1_fields(const From& in, To& out) {
  out.loading = in.loading;
  out.strain_rate = in.strain_rate;
  out.final_strain = in.final_strain;
  out.amplitude = in.amplitude;
  out.cycles = in.cycles;
  out.glue_reach = in.glue_reach;
}

ShearParamsV1 v1_layout(const ShearParams& in) {
  ShearParamsV1 out;
  std::memset(static_cast<void*>(&out), 0, sizeof out);
  copy_v1_fields(in, out);
  return out;
}

// The shear test's progress: scalars, then the reference arrays.
template <class Visitor, class Arrays, class State>
void visit_shear(Visitor& scalar, Arrays& arrays, State& s) {
  scalar(s.path); scalar(s.height); scalar(s.d_mean);
  arrays(s.x0); arrays(s.y0); arrays(s.theta0);
}

// Version 3 after the above: when the shear began, the stress-control
// parameters and the liquefaction trackers.
template <class Visitor, class State>
void visit_shear_v3(Visitor& v, State& s) {
  v(s.start_step);
  v(s.params.waveform); v(s.params.csr); v(s.params.sigma_v0); v(s.params.frequency); v(s.params.servo_gain);
  v(s.params.servo_integral_time); v(s.params.servo_max_rate); v(s.params.liquefaction_sigma_ratio);
  v(s.params.liquefaction_da_strain);
  v(s.extremes_cycle); v(s.gamma_hi); v(s.gamma_lo); v(s.liquefied_sigma_at); v(s.liquefied_strain_at);
  v(s.servo_integral);
  v(s.params.gravity);
}

}  // namespace

class StateCodec {
 public:
  static void write(Writer& out, const World& world) {
    auto scalar = [&](const auto& x) { out.value(x); };
    visit_params(scalar, world.params_);
    out.value(world.time_);
    out.value(world.steps_);
    out.value<std::uint64_t>(world.p_.size());
    auto arrays = [&](const auto& a) { out.array(a); };
    world.p_.for_each_array(arrays);
    for (const Plate* plate : {&world.bottom_, &world.top_}) {
      visit_plate_scalars(scalar, *plate);
      out.array(plate->spring);
      out.array(plate->touching);
    }
    const NeighborList& n = world.neighbors_;
    out.value(n.skin_);
    out.value(n.width_);
    out.value(n.rebuilds_);
    out.array(n.x_built_);
    out.array(n.y_built_);
    out.array(n.theta_built_);
    out.value(n.turn_limit_);
    out.array(pair_records(n.pairs_));
  }

  static World read(Reader& in, std::uint32_t version) {
    WorldParams params;
    auto scalar = [&](auto& x) { x = in.value<std::remove_reference_t<decltype(x)>>(); };
    visit_params(scalar, params);
    const auto time = in.value<double>();
    const auto steps = in.value<long>();
    const std::uint64_t n = in.count();
    Particles p;
    auto arrays = [&](auto& a) { a = in.array<typename std::remove_reference_t<decltype(a)>::value_type>(n); };
    p.for_each_array(arrays);
    World world(params, std::move(p));
    world.time_ = time;
    world.steps_ = steps;
    for (Plate* plate : {&world.bottom_, &world.top_}) {
      visit_plate_scalars(scalar, *plate);
      plate->spring = in.array<double>(n);
      plate->touching = in.array<std::uint8_t>(n);
    }
    NeighborList& list = world.neighbors_;
    list.skin_ = in.value<double>();
    list.width_ = in.value<double>();
    list.rebuilds_ = in.value<long>();
    list.x_built_ = in.array<double>();
    list.y_built_ = in.array<double>(list.x_built_.size());
    if (version >= 2) {
      list.theta_built_ = in.array<double>(list.x_built_.size());
      list.turn_limit_ = in.value<double>();
    } else {
      list.assume_built_angles(world.p_);
    }
    for (const PairRecordV1& r : in.array<PairRecordV1>()) {
      if (r.i < 0 || r.j < 0 || static_cast<std::uint64_t>(r.i) >= n || static_cast<std::uint64_t>(r.j) >= n)
        in.fail("contact list names an element that does not exist");
      list.pairs_.push(r.i, r.j, r.shift, r.spring, r.warm, r.touching != 0);
    }
    list.index_elements(n);
    return world;
  }
};

void save_state(const std::string& path, const World& world, const ShearTest* shear) {
  const std::string temp = path + ".part";
  {
    std::ofstream file(temp, std::ios::binary | std::ios::trunc);
    if (!file) throw std::runtime_error("cannot write state file " + path);
    Writer out(file);
    file.write(kMagic, sizeof kMagic);
    out.value(kVersion);
    out.value<std::uint32_t>(shear ? 1u : 0u);
    StateCodec::write(out, world);
    if (shear) {
      auto scalar = [&](const auto& x) { out.value(x); };
      auto arrays = [&](const auto& a) { out.array(a); };
      const ShearState& state = shear->state();
      out.value(v1_layout(state.params));
      visit_shear(scalar, arrays, state);
      visit_shear_v3(scalar, state);
    }
    file.flush();
    if (!file) {
      std::remove(temp.c_str());
      throw std::runtime_error("cannot write state file " + path);
    }
  }
  if (std::rename(temp.c_str(), path.c_str()) != 0) {
    std::remove(temp.c_str());
    throw std::runtime_error("cannot write state file " + path);
  }
}

SavedState load_state(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) throw std::runtime_error("cannot open state file " + path);
  Reader in(file, path);
  char magic[sizeof kMagic];
  file.read(magic, sizeof magic);
  if (!file || std::memcmp(magic, kMagic, sizeof kMagic) != 0) in.fail("not an ovaldem state file");
  const auto version = in.value<std::uint32_t>();
  if (version < 1 || version > kVersion) in.fail("unsupported format version");
  const auto flags = in.value<std::uint32_t>();
  World world = StateCodec::read(in, version);
  std::optional<ShearState> shear;
  if (flags & 1u) {
    ShearState s;
    const std::uint64_t n = world.particles().size();
    auto scalar = [&](auto& x) { x = in.value<std::remove_reference_t<decltype(x)>>(); };
    auto arrays = [&](auto& a) { a = in.array<typename std::remove_reference_t<decltype(a)>::value_type>(n); };
    copy_v1_fields(in.value<ShearParamsV1>(), s.params);
    visit_shear(scalar, arrays, s);
    // Older files do not say when the shear began: its steps count from here.
    s.start_step = world.step_count();
    if (version >= 3) visit_shear_v3(scalar, s);
    shear = std::move(s);
  }
  return {std::move(world), std::move(shear)};
}

std::vector<std::string> state_files(const std::string& dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  std::vector<std::string> files;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec))
    if (it->path().extension() == ".bin" || it->path().extension() == ".state") files.push_back(it->path().string());
  if (ec) throw std::runtime_error("cannot read the directory " + dir + ": " + ec.message());
  if (files.empty()) throw std::runtime_error("no state files (*.bin, *.state) in " + dir);
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace ovaldem
