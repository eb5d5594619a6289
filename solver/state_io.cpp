// SPDX-License-Identifier: MIT
#include "solver/state_io.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string_view>
#include <type_traits>

#include "solver/crc32.hpp"
#include "solver/output_file.hpp"

namespace ovaldem::solver {

namespace {

static_assert(std::endian::native == std::endian::little, "state files are little-endian: this host is not");

constexpr char kMagic[8] = {'O', 'V', 'A', 'L', 'D', 'E', 'M', '\0'};
// 2: the neighbour list keeps the angles at its build and its turn limit.
// 3: the shear's start step, stress control and liquefaction trackers.
// 4: every value field by field (no structs, no padding), the file's length
//    in the header and a CRC-32 after the contents.
// 5: the geometry guard's ratio in place of the overlap fraction, the
//    world's energy ledger, the shear's energy reference and energy guard.
// 6: no forces of the last step among the elements' arrays.
// 7: the rolling resistance (rolling_law.hpp): each law's parameters, its
//    losses in the ledger, the plates' and the pairs' rolling springs
//    (empty arrays where the law has none). Older files have none.
constexpr std::uint32_t kVersion = 8;
constexpr std::size_t kHeaderBytes = 8 + 4 + 4;           // magic, version, flags
constexpr std::size_t kV4HeaderBytes = kHeaderBytes + 8;  // and the file's length

// Values in their fixed-width little-endian form: bool as u8, an enum as its
// underlying integer, int as i32, long as i64, double as f64.
template <class T>
constexpr bool kPlainValue = std::is_arithmetic_v<T> || std::is_enum_v<T>;

class Writer {
 public:
  template <class T>
  void value(const T& v) {
    static_assert(kPlainValue<T>, "state files hold numbers only: write a struct field by field");
    if constexpr (std::is_same_v<T, bool>) {
      bytes_.push_back(v ? '\1' : '\0');
    } else {
      bytes_.append(reinterpret_cast<const char*>(&v), sizeof v);
    }
  }
  template <class T>
  void array(const std::vector<T>& v) {
    static_assert(kPlainValue<T> && !std::is_same_v<T, bool>);
    value<std::uint64_t>(v.size());
    if (!v.empty()) bytes_.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
  }
  std::string& bytes() { return bytes_; }

 private:
  std::string bytes_;
};

class Reader {
 public:
  Reader(std::string_view bytes, const std::string& path) : bytes_(bytes), path_(path) {}
  template <class T>
  T value() {
    static_assert(kPlainValue<T>);
    if constexpr (std::is_same_v<T, bool>) {
      const auto b = value<std::uint8_t>();
      if (b > 1) fail("damaged (a flag that is neither 0 nor 1)");
      return b != 0;
    } else {
      T v;
      std::memcpy(&v, take(sizeof v), sizeof v);
      return v;
    }
  }
  template <class T>
  std::vector<T> array(std::uint64_t expected) {
    if (value<std::uint64_t>() != expected) fail("inconsistent array length");
    return values<T>(expected);
  }
  template <class T>
  std::vector<T> array() {
    return values<T>(value<std::uint64_t>());
  }
  std::uint64_t count() { return value<std::uint64_t>(); }
  void skip(std::size_t n) { take(n); }
  std::size_t position() const { return at_; }
  [[noreturn]] void fail(const std::string& why) const { throw std::runtime_error("state file " + path_ + ": " + why); }

 private:
  const char* take(std::size_t n) {
    if (n > bytes_.size() - at_) fail("truncated");
    const char* p = bytes_.data() + at_;
    at_ += n;
    return p;
  }
  template <class T>
  std::vector<T> values(std::uint64_t n) {
    static_assert(kPlainValue<T> && !std::is_same_v<T, bool>);
    // Checked against what is left before anything is allocated.
    if (n > (bytes_.size() - at_) / sizeof(T)) fail("truncated (an array longer than the file)");
    std::vector<T> v(n);
    if (n > 0) std::memcpy(v.data(), take(n * sizeof(T)), n * sizeof(T));  // an empty vector's data() may be null
    return v;
  }

  std::string_view bytes_;
  std::size_t at_ = 0;
  std::string path_;
};

// The visitors take const or mutable structs alike (writing or reading).
template <class Visitor, class Contact>
void visit_contact(Visitor& v, Contact& c, std::uint32_t version) {
  v(c.kn);
  v(c.kt);
  v(c.eta_n);
  v(c.eta_t);
  v(c.friction_deg);
  v(c.cohesion);
  v(c.no_tension);
  if (version < 7) return;
  v(c.rolling.friction);
  v(c.rolling.stiffness);
  v(c.rolling.damping);
}

// Versions 1-4 end with the old guard's overlap fraction (of the smallest
// semi-minor axis), which has no meaning now: it is read and dropped, and
// the world gets the default guard.
template <class Visitor, class Params>
void visit_params(Visitor& v, Params& w, std::uint32_t version) {
  v(w.width);
  v(w.thickness);
  v(w.density);
  v(w.dt);
  v(w.gravity_x);
  v(w.gravity_y);
  v(w.skin);
  visit_contact(v, w.contact, version);
  visit_contact(v, w.wall, version);
  if (version >= 5) {
    v(w.max_overlap_ratio);
  } else {
    double old_fraction = 0.0;
    v(old_fraction);
  }
}

template <class Visitor, class Ledger>
void visit_ledger(Visitor& v, Ledger& l, std::uint32_t version) {
  v(l.plate_work);
  v(l.dissipated.normal);
  v(l.dissipated.tangential);
  v(l.dissipated.sliding);
  if (version >= 7) v(l.dissipated.rolling);
}

template <class Visitor, class PlateT>
void visit_plate_scalars(Visitor& v, PlateT& p) {
  v(p.active);
  v(p.drive);
  v(p.y);
  v(p.x);
  v(p.vx);
  v(p.vy);
  v(p.target_stress);
  v(p.servo_gain);
  v(p.max_speed);
  v(p.fx);
  v(p.fy);
  v(p.contacts);
  v(p.layer_fx);
  v(p.layer_fy);
}

template <class Visitor, class Warm>
void visit_warm_start(Visitor& v, Warm& w) {
  v(w.nx);
  v(w.ny);
  v(w.inv_sa);
  v(w.inv_sb);
  v(w.inv_g2);
}

// Versions 1-3 wrote two structs raw, with their padding (as zeros): a pair
// record (i, j: i32; shift, spring: f64; the warm start: 5 f64; touching: u8;
// 7 bytes of padding) and the shear parameters below.
constexpr std::size_t kPairPaddingV1 = 7;

// The shear parameters of the first solver: loading (i32), 4 bytes of padding,
// strain_rate, final_strain, amplitude (f64), cycles (i32), 4 bytes of
// padding, glue_reach (f64); version 4 writes them without the padding.
template <class Visitor, class Params>
void visit_shear_params(Visitor& v, Params& p, bool padded) {
  v(p.loading);
  if (padded) v.padding(4);
  v(p.strain_rate);
  v(p.final_strain);
  v(p.amplitude);
  v(p.cycles);
  if (padded) v.padding(4);
  v(p.glue_reach);
}

// The shear test's progress: scalars, then the reference arrays.
template <class Visitor, class Arrays, class State>
void visit_shear(Visitor& scalar, Arrays& arrays, State& s) {
  scalar(s.path);
  scalar(s.height);
  scalar(s.d_mean);
  arrays(s.x0);
  arrays(s.y0);
  arrays(s.theta0);
}

// Version 3 on, after the above: when the shear began, the stress-control
// parameters and the liquefaction trackers.
template <class Visitor, class State>
void visit_shear_v3(Visitor& v, State& s) {
  v(s.start_step);
  v(s.params.waveform);
  v(s.params.csr);
  v(s.params.sigma_v0);
  v(s.params.frequency);
  v(s.params.servo_gain);
  v(s.params.servo_integral_time);
  v(s.params.servo_max_rate);
  v(s.params.liquefaction_sigma_ratio);
  v(s.params.liquefaction_da_strain);
  v(s.extremes_cycle);
  v(s.gamma_hi);
  v(s.gamma_lo);
  v(s.liquefied_sigma_at);
  v(s.liquefied_strain_at);
  v(s.servo_integral);
  v(s.params.gravity);
}

// Version 5 on: the energy guard and the balance's reference.
template <class Visitor, class State>
void visit_shear_v5(Visitor& v, State& s) {
  v(s.params.max_energy_error);
  v(s.energy_reference);
  v(s.energy0.kinetic);
  v(s.energy0.elastic);
  v(s.energy0.potential);
}

// Version 8 on: the stress servo's filter and what it reads.
template <class Visitor, class State>
void visit_shear_v8(Visitor& v, State& s) {
  v(s.params.servo_filter_time);
  v(s.servo_tau);
}

// Writes each scalar it is shown.
struct Put {
  Writer& out;
  template <class T>
  void operator()(const T& x) {
    out.value(x);
  }
  void padding(std::size_t) {}
};

// Reads each scalar it is shown (padding of the old layouts skipped).
struct Get {
  Reader& in;
  template <class T>
  void operator()(T& x) {
    x = in.value<T>();
  }
  void padding(std::size_t n) { in.skip(n); }
};

template <class E>
bool enum_at_most(E e, E last) {
  using U = std::underlying_type_t<E>;
  return static_cast<U>(e) >= 0 && static_cast<U>(e) <= static_cast<U>(last);
}

// What a reader can check that the structures themselves do not: values the
// solver would index with, divide by or allocate from.
void check_world(const Reader& in, const WorldParams& params, const Particles& p) {
  auto finite = [](double x) { return std::isfinite(x); };
  if (!finite(params.width) || params.width <= 0.0 || !finite(params.skin) || params.skin <= 0.0 ||
      params.skin > params.width)
    in.fail("implausible cell width or skin");
  const std::size_t n = p.size();
  std::vector<char> seen(n, 0);
  for (std::size_t k = 0; k < n; ++k) {
    const std::int32_t id = p.id[k];
    if (id < 0 || static_cast<std::size_t>(id) >= n || seen[static_cast<std::size_t>(id)])
      in.fail("element ids are not 0 .. n-1, each once");
    seen[static_cast<std::size_t>(id)] = 1;
    if (!(p.semi_minor[k] > 0.0) || !(p.semi_major[k] >= p.semi_minor[k]) || !finite(p.semi_major[k]) ||
        !finite(p.x[k]) || !finite(p.y[k]) || !finite(p.theta[k]) || !(p.mass[k] > 0.0) || !(p.inertia[k] > 0.0))
      in.fail("element " + std::to_string(id) + " has no plausible shape, mass or position");
    if (p.layer[k] > kTopLayer) in.fail("element " + std::to_string(id) + " is in no known layer");
  }
}

}  // namespace

class StateCodec {
 public:
  static void write(Writer& out, const World& world) {
    Put scalar{out};
    visit_params(scalar, world.params_, kVersion);
    visit_ledger(scalar, world.ledger_, kVersion);
    out.value(world.time_);
    out.value(world.steps_);
    out.value<std::uint64_t>(world.p_.size());
    auto arrays = [&](const auto& a) { out.array(a); };
    world.p_.for_each_array(arrays);
    for (const Plate* plate : {&world.bottom_, &world.top_}) {
      visit_plate_scalars(scalar, *plate);
      out.array(plate->spring);
      out.array(plate->touching);
      out.array(plate->rolling);
    }
    const NeighborList& n = world.neighbors_;
    out.value(n.skin_);
    out.value(n.width_);
    out.value(n.rebuilds_);
    // (The built pose is kept in single precision, written as doubles: the
    // file format stays, and a file read back gives the same floats.)
    for (const std::vector<float>* built : {&n.x_built_, &n.y_built_, &n.theta_built_})
      out.array(std::vector<double>(built->begin(), built->end()));
    out.value(n.turn_limit_);
    const ContactPairs& pairs = n.pairs_;
    out.value<std::uint64_t>(pairs.size());
    for (std::size_t k = 0; k < pairs.size(); ++k) {
      out.value(pairs.i[k]);
      out.value(pairs.j[k]);
      out.value(pairs.wrap[k] * n.width_);  // the image offset [m]
      out.value(pairs.spring[k]);
      const ContactWarmStart warm = pairs.warm(k);
      visit_warm_start(scalar, warm);
      out.value(static_cast<bool>(pairs.touching[k]));
    }
    out.array(pairs.rolling);
  }

  static World read(Reader& in, std::uint32_t version) {
    WorldParams params;
    Get scalar{in};
    visit_params(scalar, params, version);
    EnergyLedger ledger;
    if (version >= 5) visit_ledger(scalar, ledger, version);
    const auto time = in.value<double>();
    const auto steps = in.value<long>();
    const std::uint64_t n = in.count();
    Particles p;
    auto arrays = [&](auto& a) {
      a = in.array<typename std::remove_reference_t<decltype(a)>::value_type>(n);
      if (version < 6 && static_cast<const void*>(&a) == &p.omega)
        for (int skipped = 0; skipped < 3; ++skipped) in.array<double>(n);  // the last step's fx, fy, torque
    };
    p.for_each_array(arrays);
    check_world(in, params, p);
    std::optional<World> made;
    try {
      made.emplace(params, std::move(p));
    } catch (const std::invalid_argument& e) {
      in.fail(e.what());
    }
    World& world = *made;
    world.ledger_ = ledger;
    world.time_ = time;
    world.steps_ = steps;
    for (Plate* plate : {&world.bottom_, &world.top_}) {
      visit_plate_scalars(scalar, *plate);
      if (!enum_at_most(plate->drive, PlateDrive::kStress)) in.fail("a plate has no known drive");
      plate->spring = in.array<double>(n);
      plate->touching = in.array<std::uint8_t>(n);
      if (version >= 7) plate->rolling = in.array<double>(plate->rolling.size());  // as the wall law keeps them
    }
    NeighborList& list = world.neighbors_;
    list.skin_ = in.value<double>();
    list.width_ = in.value<double>();
    list.rebuilds_ = in.value<long>();
    auto floats = [](const std::vector<double>& v) { return std::vector<float>(v.begin(), v.end()); };
    list.x_built_ = floats(in.array<double>());
    if (!list.x_built_.empty() && list.x_built_.size() != n) in.fail("the neighbour list was built for other elements");
    list.y_built_ = floats(in.array<double>(list.x_built_.size()));
    if (version >= 2) {
      list.theta_built_ = floats(in.array<double>(list.x_built_.size()));
      list.turn_limit_ = in.value<double>();
      list.set_checks();
    } else {
      list.assume_built_angles(world.p_);
    }
    const std::uint64_t pairs = in.count();
    list.pairs_.keeps_warm = !world.p_.all_disks();
    for (std::uint64_t k = 0; k < pairs; ++k) {
      const auto i = in.value<std::int32_t>();
      const auto j = in.value<std::int32_t>();
      const auto shift = in.value<double>();
      const auto spring = in.value<double>();
      ContactWarmStart warm{};
      visit_warm_start(scalar, warm);
      const auto touching = in.value<bool>();
      if (version < 4) in.skip(kPairPaddingV1);
      if (i < 0 || j < 0 || static_cast<std::uint64_t>(i) >= n || static_cast<std::uint64_t>(j) >= n)
        in.fail("contact list names an element that does not exist");
      const std::int8_t wrap = shift > 0.0 ? 1 : shift < 0.0 ? -1 : 0;
      list.pairs_.push(i, j, wrap, touching ? spring : 0.0, warm, touching);
    }
    if (version >= 7) list.pairs_.rolling = in.array<double>(list.pairs_.rolling.size());  // as the law keeps them
    return std::move(world);
  }
};

namespace {

std::string encode(const World& world, const ShearTest* shear) {
  Writer out;
  out.bytes().append(kMagic, sizeof kMagic);
  out.value(kVersion);
  out.value<std::uint32_t>(shear ? 1u : 0u);
  out.value<std::uint64_t>(0);  // the file's length, known at the end
  StateCodec::write(out, world);
  if (shear) {
    Put scalar{out};
    auto arrays = [&](const auto& a) { out.array(a); };
    const ShearState& state = shear->state();
    visit_shear_params(scalar, state.params, /*padded=*/false);
    visit_shear(scalar, arrays, state);
    visit_shear_v3(scalar, state);
    visit_shear_v5(scalar, state);
    visit_shear_v8(scalar, state);
  }
  std::string& bytes = out.bytes();
  const std::uint64_t length = bytes.size() + sizeof(std::uint32_t);
  std::memcpy(bytes.data() + kHeaderBytes, &length, sizeof length);
  out.value(crc32(bytes));
  return std::move(bytes);
}

}  // namespace

void save_state(const std::string& path, const World& world, const ShearTest* shear) {
  write_file_atomically(path, encode(world, shear));
}

SavedState parse_state(std::string_view bytes, const std::string& path) {
  Reader in(bytes, path);
  if (bytes.size() < kHeaderBytes || std::memcmp(bytes.data(), kMagic, sizeof kMagic) != 0)
    in.fail("not an ovaldem state file");
  in.skip(sizeof kMagic);
  const auto version = in.value<std::uint32_t>();
  if (version < 1 || version > kVersion) in.fail("unsupported format version " + std::to_string(version));
  const auto flags = in.value<std::uint32_t>();
  if (flags > 1u) in.fail("damaged (unknown content flags)");
  std::size_t end = bytes.size();
  if (version >= 4) {
    const auto length = in.value<std::uint64_t>();
    if (length != bytes.size())
      in.fail(length > bytes.size()
                  ? "truncated (" + std::to_string(bytes.size()) + " of " + std::to_string(length) + " bytes)"
                  : "damaged (its header gives a length of " + std::to_string(length) + " bytes, the file has " +
                        std::to_string(bytes.size()) + ")");
    if (length < kV4HeaderBytes + sizeof(std::uint32_t)) in.fail("truncated");
    end = bytes.size() - sizeof(std::uint32_t);
    std::uint32_t stored;
    std::memcpy(&stored, bytes.data() + end, sizeof stored);
    if (stored != crc32(bytes.substr(0, end))) in.fail("damaged (checksum mismatch)");
  }
  Reader body(bytes.substr(0, end), path);
  body.skip(in.position());
  World world = StateCodec::read(body, version);
  std::optional<ShearState> shear;
  if (flags & 1u) {
    ShearState s;
    const std::uint64_t n = world.particles().size();
    Get scalar{body};
    auto arrays = [&](auto& a) { a = body.array<typename std::remove_reference_t<decltype(a)>::value_type>(n); };
    visit_shear_params(scalar, s.params, /*padded=*/version < 4);
    if (!enum_at_most(s.params.loading, ShearParams::Loading::kCyclicStress)) body.fail("unknown loading");
    visit_shear(scalar, arrays, s);
    // Older files do not say when the shear began: its steps count from here.
    s.start_step = world.step_count();
    if (version >= 3) visit_shear_v3(scalar, s);
    if (version >= 5) visit_shear_v5(scalar, s);
    // Older files' servo read tau unfiltered: they resume as they ran.
    s.params.servo_filter_time = 0.0;
    if (version >= 8) visit_shear_v8(scalar, s);
    if (!enum_at_most(s.params.waveform, ShearParams::Waveform::kTriangle)) body.fail("unknown waveform");
    shear = std::move(s);
  }
  if (body.position() != end)
    body.fail("damaged (" + std::to_string(end - body.position()) + " bytes after the state)");
  return {std::move(world), std::move(shear)};
}

SavedState load_state(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) throw std::runtime_error("cannot open state file " + path);
  std::string bytes((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  if (file.bad()) throw std::runtime_error("cannot read state file " + path);
  return parse_state(bytes, path);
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

}  // namespace ovaldem::solver
