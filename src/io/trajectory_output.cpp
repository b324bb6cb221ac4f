#include "io/trajectory_output.h"

#include <cerrno>
#include <charconv>
#include <cstring>

#include "model/error.h"

namespace gyrophase {
namespace {

std::array<double, kTrajectoryColumns.size()> Row(const TrajectorySample& s) {
  const AveragedObservables& o = s.observed;
  return {s.t,           o.L,           o.omega,       o.rho, o.sigma,
          s.state.n.x(), s.state.n.y(), s.state.n.z(), o.h,   o.U2};
}

std::string_view Unit(std::string_view column) {
  if (column == "t") return "s";
  if (column == "L") return "N m s";
  if (column == "omega") return "rad/s";
  if (column == "rho" || column == "sigma") return "rad";
  if (column == "U2") return "J";
  return "1";
}

void AppendHeader(std::string& out) {
  for (size_t i = 0; i < kTrajectoryColumns.size(); ++i) {
    if (i) out += ',';
    out += kTrajectoryColumns[i];
  }
  out += '\n';
}

void AppendRow(std::string& out, const TrajectorySample& s) {
  const auto row = Row(s);
  for (size_t i = 0; i < row.size(); ++i) {
    if (i) out += ',';
    AppendShortest(out, row[i]);
  }
  out += '\n';
}

}  // namespace

std::vector<io::CsvField> TrajectoryCsvFields() {
  const std::pair<std::string_view, std::string_view> meaning[] = {
      {"t", "time"},
      {"L", "|K|, the kinetic moment"},
      {"omega", "the spin Ω = L / I0"},
      {"rho", "polar angle of L from ξ3"},
      {"sigma", "azimuth of L about ξ3, continuous (not wrapped)"},
      {"nx", "direction n of L in body axes, x"},
      {"ny", "direction n of L in body axes, y"},
      {"nz", "direction n of L in body axes, z"},
      {"h", "n · d, d the unbalance direction"},
      {"U2", "the energy U2 of the portrait (docs/model.md §4)"}};
  std::vector<io::CsvField> fields;
  for (const auto& [name, description] : meaning)
    fields.push_back(
        {std::string(name), "number", std::string(Unit(name)), std::string(description)});
  return fields;
}

void AppendShortest(std::string& out, double value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  out.append(buffer, result.ptr);
}

std::string TrajectoryCsv(const Trajectory& trajectory) {
  std::string out;
  out.reserve(200 * (trajectory.samples.size() + 1));
  AppendHeader(out);
  for (const TrajectorySample& s : trajectory.samples) AppendRow(out, s);
  return out;
}

TrajectoryCsvStream::TrajectoryCsvStream(const std::string& target) : target_(target) {
  if (target_ == "-") {
    out_ = stdout;
  } else {
    file_ = std::make_unique<AtomicFile>(target_);
    out_ = std::fopen(file_->TemporaryPath().c_str(), "wb");
    if (out_ == nullptr)
      throw InputError("cannot write '" + target_ + "': " + std::strerror(errno));
  }
  buffer_.reserve(kCsvBlockBytes + 4096);
  AppendHeader(buffer_);
}

TrajectoryCsvStream::~TrajectoryCsvStream() {
  if (file_ && out_ != nullptr) std::fclose(out_);  // unfinished: AtomicFile removes the file
}

void TrajectoryCsvStream::Append(const TrajectorySample& sample) {
  AppendRow(buffer_, sample);
  if (buffer_.size() >= kCsvBlockBytes) Flush();
}

void TrajectoryCsvStream::Flush() {
  if (!buffer_.empty() && std::fwrite(buffer_.data(), 1, buffer_.size(), out_) != buffer_.size())
    throw InputError("cannot write '" + target_ + "': " + std::strerror(errno));
  buffer_.clear();
}

void TrajectoryCsvStream::Finish() {
  Flush();
  if (!file_) {
    if (std::fflush(out_) != 0) throw InputError("cannot write standard output");
    return;
  }
  std::FILE* out = out_;
  out_ = nullptr;
  if (std::fclose(out) != 0)
    throw InputError("cannot write '" + target_ + "': " + std::strerror(errno));
  file_->Commit();
}

nlohmann::json TrajectoryJson(const Trajectory& trajectory, const SimulationOptions& options,
                              const std::string& scene_name) {
  nlohmann::json j;
  j["scene"] = scene_name;
  j["integrator"] = {{"library", std::string(IntegratorLibrary(options.method))},
                     {"method", std::string(ToString(options.method))},
                     {"rtol", options.rtol},
                     {"atol", options.atol}};
  nlohmann::json termination = {{"reason", ToString(trajectory.termination)},
                                {"t", trajectory.end_time}};
  if (trajectory.stationary_speed) {
    termination["stationary_speed"] = *trajectory.stationary_speed;
    termination["stationary_tolerance"] = options.stationary_tolerance;
  }
  j["termination"] = termination;
  const CvodeStatistics& st = trajectory.statistics;
  j["statistics"] = {{"steps", st.steps},
                     {"rhs_evaluations", st.rhs_evaluations},
                     {"error_test_failures", st.error_test_failures},
                     {"nonlinear_convergence_failures", st.nonlinear_convergence_failures},
                     {"root_evaluations", st.root_evaluations},
                     {"projections", st.projections},
                     {"last_order", st.last_order},
                     {"last_step", st.last_step}};
  if (options.section_normal) {
    nlohmann::json times = nlohmann::json::array();
    for (const SectionCrossing& c : trajectory.section_crossings) times.push_back(c.t);
    j["section_times"] = times;
  }
  nlohmann::json units = nlohmann::json::object(), series = nlohmann::json::object();
  std::array<nlohmann::json, kTrajectoryColumns.size()> columns;
  for (auto& c : columns) c = nlohmann::json::array();
  for (const TrajectorySample& s : trajectory.samples) {
    const auto row = Row(s);
    for (size_t i = 0; i < row.size(); ++i) columns[i].push_back(row[i]);
  }
  for (size_t i = 0; i < kTrajectoryColumns.size(); ++i) {
    const std::string name(kTrajectoryColumns[i]);
    units[name] = Unit(name);
    series[name] = std::move(columns[i]);
  }
  j["units"] = units;
  j["columns"] = kTrajectoryColumns;
  j["series"] = series;
  return j;
}

}  // namespace gyrophase
