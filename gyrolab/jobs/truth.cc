#include "gyrolab/jobs/truth.h"

#include <algorithm>
#include <cmath>

namespace gyrolab::jobs {
namespace {

bool TruthNameListed(std::initializer_list<std::string_view> names, const std::string& name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

void CopyTruthOfOneFigure(Figure& f, const Figures& truths) {
  for (const Figure& t : truths) {
    if (t.name == f.name) f.truth = t.value;
  }
}

}  // namespace

void SetTruth(Figures& figures, std::string_view name, double truth) {
  for (Figure& f : figures) {
    if (f.name == name) f.truth = truth;
  }
}

void SetTruthIfFinite(Figures& figures, std::string_view name, double truth) {
  if (std::isfinite(truth)) SetTruth(figures, name, truth);
}

void CopyTruthsByName(Figures& figures, const Figures& truths,
                      std::initializer_list<std::string_view> except) {
  for (Figure& f : figures) {
    if (!TruthNameListed(except, f.name)) CopyTruthOfOneFigure(f, truths);
  }
}

void CopyTruthsOfNames(Figures& figures, const Figures& truths,
                       std::initializer_list<std::string_view> only) {
  for (Figure& f : figures) {
    if (TruthNameListed(only, f.name)) CopyTruthOfOneFigure(f, truths);
  }
}

}  // namespace gyrolab::jobs
