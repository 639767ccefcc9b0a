#pragma once
// The fault-signature demonstration (handbook fig 22-28): a floated gyro (rung 1, the model
// equation with rung-3 noise) with the faults of instruments/gyro/drift_faults.h injected,
// tumbling with OA horizontal east-west on the tumble table (gravity sweeping the IA–SA plane
// once per cycle) under periodic slewing signals, its capture current read by the integrating
// meter; the drift-signature diagnosis (reduction/series/drift/drift_signature.h) names what it
// finds. Figures "<fault>_detected" (1 or 0) carry as truth whether that fault was injected.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "gyrolab/earth/site.h"
#include "gyrolab/instruments/gyro/drift_faults.h"
#include "gyrolab/instruments/gyro/floated_gyro_parameters.h"
#include "gyrolab/jobs/job_registry.h"
#include "gyrolab/reduction/series/drift/drift_signature.h"
#include "gyrolab/scenario/sections.h"

namespace gyrolab::scenario {
struct ScenarioDocument;
}  // namespace gyrolab::scenario

namespace gyrolab::jobs {

struct FaultSignatureScenario {
  scenario::ScenarioHeader header{"fault signatures of a floated gyro (fig 22-28)",
                                  "fault-signature", 1};
  instruments::FloatedGyroParameters gyro;
  instruments::DriftFaults faults;
  earth::Site site;
  int cycles = 3;
  double cycle_s = 3600.0;     // one table revolution
  double sample_s = 1.0;       // meter averaging
  double slew_period_s = 0.0;  // periodic slewing signals (0: none); the fault's slews follow it
  reduction::drift::SignatureOptions diagnosis;
};

FaultSignatureScenario DefaultFaultSignatureScenario();
FaultSignatureScenario ParseFaultSignatureScenario(const scenario::ScenarioDocument& doc);
FaultSignatureScenario ParseFaultSignatureScenario(std::string_view text,
                                                   const std::string& source);

struct FaultSignatureResult {
  reduction::drift::SignatureResult diagnosis;
  Figures figures;
};
FaultSignatureResult RunFaultSignature(const FaultSignatureScenario& scenario);

JobOutput RunFaultSignatureJob(const scenario::ScenarioDocument& doc,
                               std::optional<std::uint64_t> seed);

}  // namespace gyrolab::jobs
