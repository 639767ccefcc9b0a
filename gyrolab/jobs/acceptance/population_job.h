#pragma once
// A population study (handbook fig 17): a lot of N floated gyros drawn from manufacturing
// tolerances (instruments/gyro/manufacturing.h), each run through the six-position rate test
// on several days with a cold restart before each, and through one-hour drift runs with IA
// vertical and OA vertical; the lot is summarised as the handbook's frequency-distribution
// table of short-term σ and of the day-to-day spread and σ of the mass unbalances and
// restraints. The rung-1 model equation in a diagram (model_equation_gyro.h) keeps 130 gyros ×
// 5 days within seconds; every reading still passes through the lab's integrating meter.
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "gyrolab/instruments/gyro/floated_gyro_parameters.h"
#include "gyrolab/instruments/gyro/manufacturing.h"
#include "gyrolab/jobs/job_registry.h"
#include "gyrolab/lab/test_stand.h"
#include "gyrolab/procedures/catalog/six_position_rate.h"
#include "gyrolab/reduction/series/frequency_distribution.h"
#include "gyrolab/scenario/sections.h"

namespace gyrolab::scenario {
struct ScenarioDocument;
}  // namespace gyrolab::scenario

namespace gyrolab::jobs {

struct PopulationScenario {
  scenario::ScenarioHeader header{"population study of a gyro lot (fig 17)", "gyro-population", 1};
  instruments::FloatedGyroParameters nominal;
  instruments::GyroLotTolerances tolerances;
  lab::TestStandParameters stand;
  int gyros = 130;
  int days = 5;                                         // cold restarts per gyro
  procedures::SixPositionRateTestOptions six_position;  // each day's rate test
  double short_term_run_s = 3600.0;                     // the "one hour run"
  double short_term_sample_s = 60.0;                    // meter averaging of its samples
  // Class edges (deg/h, inclusive upper) at `class_resolution_deg_per_h`, as fig 17.
  std::vector<double> short_term_edges_deg_per_h = {0.001, 0.003, 0.005};
  std::vector<double> day_to_day_edges_deg_per_h = {0.010, 0.015, 0.020};
  double class_resolution_deg_per_h = 0.001;
  void Validate() const;  // ParameterError naming the field
};

// 130 navigation-grade gyros (ARW 0.0005 °/√h, no Markov drift) at the test lab, 5 days,
// spreads of the order of fig 17's.
PopulationScenario DefaultPopulationScenario();
// ConfigError "file:line:column: key: ..." for unknown keys and values out of range.
PopulationScenario ParsePopulationScenario(const scenario::ScenarioDocument& doc);
PopulationScenario ParsePopulationScenario(std::string_view text, const std::string& source);

struct GyroOfLot {
  // Per day, deg/h: the six-position reduction, and the injected values.
  std::vector<double> mu_ia, mu_sa, restraint, true_mu_ia, true_mu_sa, true_restraint;
  double short_term_iav = 0.0, short_term_oav = 0.0;  // σ of the one-hour runs, deg/h
  double true_short_term = 0.0;                       // N/√τ_sample, deg/h
};

struct PopulationResult {
  std::vector<GyroOfLot> gyros;
  std::vector<reduction::FrequencyDistribution> distributions;
  Figures figures;  // lot means with their standard errors and truth
};

PopulationResult RunPopulation(const PopulationScenario& scenario);

// The `gyrolab run` job for [scenario] procedure = "gyro-population".
JobOutput RunPopulationJob(const scenario::ScenarioDocument& doc,
                           std::optional<std::uint64_t> seed);

}  // namespace gyrolab::jobs
