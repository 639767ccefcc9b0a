#include "gyrolab/jobs/truth.h"

#include <cmath>

namespace gyrolab::jobs {

void SetTruth(Figures& figures, std::string_view name, double truth) {
  for (Figure& f : figures) {
    if (f.name == name) f.truth = truth;
  }
}

void SetTruthIfFinite(Figures& figures, std::string_view name, double truth) {
  if (std::isfinite(truth)) SetTruth(figures, name, truth);
}

void CopyTruthsByName(Figures& figures, const Figures& truths) {
  for (Figure& f : figures) {
    for (const Figure& t : truths) {
      if (t.name == f.name) f.truth = t.value;
    }
  }
}

}  // namespace gyrolab::jobs
