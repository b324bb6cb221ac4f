// CSV and JSON writers of trajectories (io/trajectory_output.h): header, columns, full
// precision.

#include "io/trajectory_output.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <sstream>

#include "test_scenes.h"

namespace gyrophase {
namespace {

Trajectory ShortRun(SimulationOptions& options) {
  const SceneProblem problem = MakeSceneProblem(testing::DefaultScene());
  options.t_end = 2.0;
  options.dt = 0.25;
  options.section_normal = Eigen::Vector3d::UnitX();
  return Simulate(problem.equations, problem.initial, options);
}

std::vector<std::string> Split(const std::string& line, char separator) {
  std::vector<std::string> parts;
  std::stringstream in(line);
  for (std::string part; std::getline(in, part, separator);) parts.push_back(part);
  return parts;
}

TEST(TrajectoryOutput, CsvHasAHeaderAndRowsThatReadBackExactly) {
  SimulationOptions options;
  const Trajectory trajectory = ShortRun(options);
  ASSERT_EQ(trajectory.samples.size(), 9u);  // t = 0, 0.25, ..., 2
  std::stringstream csv(TrajectoryCsv(trajectory));
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line, "t,L,omega,rho,sigma,nx,ny,nz,h,U2");
  size_t rows = 0;
  for (; std::getline(csv, line); ++rows) {
    const auto fields = Split(line, ',');
    ASSERT_EQ(fields.size(), kTrajectoryColumns.size());
    const TrajectorySample& s = trajectory.samples[rows];
    const double expected[] = {
        s.t,           s.observed.L,  s.observed.omega, s.observed.rho, s.observed.sigma,
        s.state.n.x(), s.state.n.y(), s.state.n.z(),    s.observed.h,   s.observed.U2};
    for (size_t i = 0; i < fields.size(); ++i)
      EXPECT_EQ(std::strtod(fields[i].c_str(), nullptr), expected[i])  // bit for bit
          << kTrajectoryColumns[i] << " in row " << rows;
  }
  EXPECT_EQ(rows, trajectory.samples.size());
  EXPECT_EQ(trajectory.samples[4].t, 1.0);
}

TEST(TrajectoryOutput, JsonHasSeriesUnitsAndTheRunsSummary) {
  SimulationOptions options;
  const Trajectory trajectory = ShortRun(options);
  const nlohmann::json j =
      nlohmann::json::parse(TrajectoryJson(trajectory, options, "default").dump());
  EXPECT_EQ(j["scene"], "default");
  EXPECT_EQ(j["integrator"]["method"], "adams");
  EXPECT_EQ(j["termination"]["reason"], "t_end");
  EXPECT_EQ(j["termination"]["t"].get<double>(), 2.0);
  EXPECT_GT(j["statistics"]["steps"].get<long>(), 0);
  EXPECT_EQ(j["units"]["rho"], "rad");
  EXPECT_EQ(j["units"]["omega"], "rad/s");
  ASSERT_EQ(j["series"]["U2"].size(), trajectory.samples.size());
  for (size_t i = 0; i < trajectory.samples.size(); ++i) {
    EXPECT_EQ(j["series"]["U2"][i].get<double>(), trajectory.samples[i].observed.U2);
    EXPECT_EQ(j["series"]["nz"][i].get<double>(), trajectory.samples[i].state.n.z());
  }
  EXPECT_TRUE(j.contains("section_times"));
}

}  // namespace
}  // namespace gyrophase
