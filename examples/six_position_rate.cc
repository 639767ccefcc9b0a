// The six-position rate test assembled from the library's parts: a captured floated gyro
// (instruments), a test stand at a site (lab), the handbook procedure (procedures), the record
// (records) and the reduction (reduction) — the same chain `gyrolab run` drives from a
// scenario. Prints the recovered coefficients next to what was injected.
#include <cmath>
#include <iostream>

#include "gyrolab/core/units.h"
#include "gyrolab/instruments/gyro/captured_gyro.h"
#include "gyrolab/io/json_output.h"
#include "gyrolab/jobs/gyro/six_position_job.h"
#include "gyrolab/lab/rig.h"
#include "gyrolab/procedures/catalog/six_position_rate.h"
#include "gyrolab/procedures/run.h"
#include "gyrolab/reduction/gyro/six_position_rate.h"

int main() {
  namespace u = gyrolab::units;
  using namespace gyrolab;

  // The unit under test: the navigation-grade preset with a larger SA mass unbalance.
  instruments::FloatedGyroParameters gyro = instruments::NavigationGradeFloatedGyro();
  gyro.mass_unbalance_sa = (0.05 * u::deg_per_h_per_g).si();

  // Mounted on a test stand at 40.88° N.
  lab::TestStandParameters stand;
  stand.site = earth::Site::AtDegrees(40.88, -74.26, 100.0);
  // The capture current is read by an integrating meter at 10 Hz.
  const lab::TestRig rig = lab::MountOnTestStand(instruments::BuildCapturedFloatedGyro(gyro), stand,
                                                 {{"torquer_current", 100'000'000}});

  // The handbook's procedure: six positions, 2 s settle, 120 s record at 10 Hz.
  const procedures::Procedure procedure =
      procedures::SixPositionRateTest({.settle_s = 2.0, .record_s = 120.0, .sample_rate_hz = 10});
  std::cout << procedure.Describe() << '\n';

  procedures::RunOptions run;
  run.simulator.step_ns = 100'000;
  run.seed = 42;
  const records::TestRecord record = procedures::Run(procedure, rig, run);

  // Reduce exactly as a lab file would be reduced.
  const reduction::SixPositionRateResult result = reduction::ReduceSixPositionRateTest(record);
  Figures figures = result.ToFigures();
  jobs::AttachSixPositionTruth(gyro, stand.site, figures);
  std::cout << io::FiguresTable(figures);

  // Exit non-zero if the reduction misses the injected SA unbalance by more than 4σ.
  for (const auto& f : figures) {
    if (f.name == "MU_SA" && std::fabs(f.value - *f.truth) > 4 * f.uncertainty) return 1;
  }
  return 0;
}
