// series_writer (post_processor): appends the rows of a time series that are
// new since its last call to `/<group>/<column>` in profiles.h5, flushed at
// each call so that an early stop leaves every row written so far readable.
#include "bedload/core/registry.hpp"
#include "bedload/data/time_series.hpp"
#include "bedload/io/state_archive.hpp"
#include "bedload/runtime/run_context.hpp"

namespace bedload {

namespace {

class SeriesWriter : public Node {
 public:
  static constexpr Kind kind = Kind::PostProcessor;
  static constexpr const char* type_name = "series_writer";

  static ParamDecl validParams() {
    ParamDecl decl("Writes a time series to profiles.h5, appending new rows at each call.");
    decl.addString("group", "HDF5 group the columns go to").defaultValue(std::string("/series"));
    return decl;
  }
  static Ports ports() { return Ports().input<TimeSeries>("series", "the series to write"); }

  explicit SeriesWriter(const ParamSet& params) : group_(params.getString("group")) {}

  void execute(RunContext& context) override { writeNewRows(context); }
  void finalize(RunContext& context) override { writeNewRows(context); }
  void saveState(const StateWriter& out) const override { out.put("written", static_cast<std::int64_t>(written_)); }
  // The restarted run's file starts empty: the rows written before the checkpoint go back in, no more.
  void restoreState(const StateReader& in, RunContext& context) override {
    const auto written = static_cast<std::size_t>(in.getInt("written"));
    written_ = 0;
    if (written > 0) writeRows(context, written);
  }

 private:
  void writeNewRows(RunContext& context) { writeRows(context, input<TimeSeries>("series").rows()); }

  // Appends rows [written_, rows).
  void writeRows(RunContext& context, std::size_t rows) {
    if (rows == written_ && written_ != 0) return;
    for (const auto& column : input<TimeSeries>("series").columns()) {
      const std::vector<double> fresh(column.values.begin() + static_cast<std::ptrdiff_t>(written_),
                                      column.values.begin() + static_cast<std::ptrdiff_t>(rows));
      context.output().appendDoubles(group_ + "/" + column.name, fresh, column.unit);
    }
    context.output().flush();
    written_ = rows;
  }

  std::string group_;
  std::size_t written_ = 0;
};

}  // namespace

void registerBuiltinTypes(Registrar& registrar) { registerType<SeriesWriter>(registrar); }

}  // namespace bedload
