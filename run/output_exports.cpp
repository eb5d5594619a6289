// States exported as a shear goes (run/shear_output.hpp; export/), on
// their own thread, every --export-every-strain.

#include <cmath>

#include "export/export_sink.hpp"
#include "run/shear_output.hpp"
#include "solver/snapshot_sink.hpp"

namespace ovaldem::app {

namespace {

class ExportsOutput : public ShearOutput {
 public:
  explicit ExportsOutput(const ShearRun& run) : run_(run) {
    const MovieRequest& m = run.movie;
    sink_ = std::make_unique<AsyncSink>(
        std::make_unique<exports::ExportSink>(m.export_dir, exports::export_format(m.export_format),
                                              run.k_start > 0 ? run.world.step_count() : -1),
        4);
    every_ = std::max(1L, std::lround(m.export_every_strain / (run.c.shear.strain_rate * run.c.world.dt)));
  }

  void before_step(long k) override {
    if (k % every_ == 0) sink_->consume(make_snapshot(run_.world, &run_.test.state(), run_.c.name));
  }

  void finish() override {
    sink_->consume(make_snapshot(run_.world, &run_.test.state(), run_.c.name));
    sink_->close();
  }

 private:
  const ShearRun& run_;
  std::unique_ptr<SnapshotSink> sink_;
  long every_ = 1;
};

}  // namespace

std::unique_ptr<ShearOutput> exports_output(const ShearRun& run) {
  if (run.movie.export_dir.empty()) return nullptr;
  return std::make_unique<ExportsOutput>(run);
}

}  // namespace ovaldem::app
