#pragma once
// A test rig: a fixture with the unit under test mounted on it, wired into one diagram.
// The fixture (lab/fixture.h contract) feeds the instrument's case inputs (w_ib_c, f_ib_c);
// the rig exports the fixture's command inputs and every instrument output, so a procedure
// drives the fixture and records readouts without knowing what the instrument is (procedures
// may not depend on instruments/).
#include <memory>
#include <string>
#include <vector>

#include "gyrolab/earth/site.h"
#include "gyrolab/lab/test_stand.h"
#include "gyrolab/sim/diagram.h"

namespace gyrolab::lab {

struct TestRig {
  std::shared_ptr<const sim::Diagram> diagram;
  earth::Site site;
  // Root input a MoveTo step sets (9: R_sc column-major), "" when the fixture has none.
  std::string attitude_input = "case_attitude";
};

// A lab readout of one instrument output through an IntegratingMeter at `period_ns`.
struct MeterReadout {
  std::string signal;  // instrument output, e.g. "torquer_current"
  TimeNs period_ns = 0;
};

// An instrument output wired to a fixture command input instead of exporting that input: a
// servo table slaved to the gyro pickoff (handbook p. 13), a capture loop closed through the
// table.
struct FixtureFeedback {
  std::string instrument_output;  // e.g. "pickoff_voltage"
  std::string fixture_input;      // e.g. "rate_command"
};

// Mounts `instrument` (a System with inputs w_ib_c and f_ib_c) on `fixture` (a System with the
// outputs of lab/fixture.h) at `site`. Exported: every fixture input not fed back, under its
// own name; every instrument input other than w_ib_c and f_ib_c, under its own name; every
// instrument output (through a meter as below); the fixture's w_ib_c as
// "case_rate", f_ib_c as "case_specific_force", and each other fixture output as
// "<fixture name>_<port>". Throws WiringError for a missing port or a size mismatch.
TestRig Mount(const std::shared_ptr<const sim::System>& instrument,
              const std::shared_ptr<const sim::System>& fixture, const earth::Site& site,
              const std::vector<MeterReadout>& meters = {},
              const std::vector<FixtureFeedback>& feedback = {});

// Mounts `instrument` (a System with inputs w_ib_c and f_ib_c) on a TestStand. Every output
// of the instrument is exported under its own name, except that an output read through a
// meter is exported as the meter's reading under that name and raw as "<name>_instantaneous".
// Also exported: "stand_R_nc", "case_rate" (w_ib_c) and "case_specific_force" (f_ib_c).
TestRig MountOnTestStand(const std::shared_ptr<const sim::System>& instrument,
                         const TestStandParameters& stand,
                         const std::vector<MeterReadout>& meters = {});

}  // namespace gyrolab::lab
