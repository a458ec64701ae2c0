// A console reporter that also keeps the real time of each benchmark run, in
// seconds, by "function/arguments", so that a benchmark's main can print
// ratios of runs made in the same process.
#ifndef MESHLESS_BENCHMARK_RATIO_REPORTER_H
#define MESHLESS_BENCHMARK_RATIO_REPORTER_H

#include <benchmark/benchmark.h>

#include <map>
#include <string>
#include <vector>

class Ratio_reporter : public benchmark::ConsoleReporter {
 public:
  std::map<std::string, double> seconds;
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const auto& r : runs)
      if (r.run_type == Run::RT_Iteration || r.aggregate_name == "median")
        seconds[r.run_name.function_name + "/" + r.run_name.args] =
            r.GetAdjustedRealTime() / benchmark::GetTimeUnitMultiplier(r.time_unit);
    ConsoleReporter::ReportRuns(runs);
  }
};

#endif  // MESHLESS_BENCHMARK_RATIO_REPORTER_H
