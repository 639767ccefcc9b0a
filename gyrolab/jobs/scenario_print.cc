#include "gyrolab/jobs/scenario_print.h"

#include "gyrolab/jobs/job_registry.h"
#include "gyrolab/scenario/document.h"

namespace gyrolab::jobs {

std::string PrintScenarioDocument(const scenario::ScenarioDocument& doc) {
  JobOfDocument(doc).parse(doc);
  return scenario::ScenarioWithDefaults(doc);
}

std::string PrintScenario(const std::string& path, const std::vector<std::string>& overrides) {
  if (!path.empty()) return PrintScenarioDocument(scenario::ReadScenarioDocument(path, overrides));
  // The built-in job: its default scenario is what an empty document parses to.
  const scenario::ScenarioDocument doc = scenario::ParseScenarioDocument("", "built-in", overrides);
  FindJob(kDefaultJobProcedure)->parse(doc);
  return scenario::ScenarioWithDefaults(doc);
}

}  // namespace gyrolab::jobs
