// series_writer (post_processor): appends the rows of a time series that are
// new since its last call to `/<group>/<column>` in profiles.h5, flushed at
// each call so that an early stop leaves every row written so far readable.
#include "bedload/core/registry.hpp"
#include "bedload/data/time_series.hpp"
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

 private:
  void writeNewRows(RunContext& context) {
    const auto& series = input<TimeSeries>("series");
    const std::size_t rows = series.rows();
    if (rows == written_ && written_ != 0) return;
    for (const auto& column : series.columns()) {
      const std::vector<double> fresh(column.values.begin() + static_cast<std::ptrdiff_t>(written_),
                                      column.values.end());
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
