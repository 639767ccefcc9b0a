#pragma once
// Truth attached to reduced figures by name: every job simulates, reduces the record as a lab
// file would be reduced, then sets each figure's truth from the model's parameters (or from a
// second reduction, where a figure has no closed form). One place, so that every job attaches
// truth the same way.
#include <initializer_list>
#include <string_view>

#include "gyrolab/core/figure.h"

namespace gyrolab::jobs {

// Sets the truth of every figure named `name` (no figure of that name: nothing happens).
void SetTruth(Figures& figures, std::string_view name, double truth);
// As SetTruth, but leaves the figure without truth when `truth` is not finite (a closed form
// that does not exist at this setting).
void SetTruthIfFinite(Figures& figures, std::string_view name, double truth);
// For each figure of `figures` not named in `except`, the value of the figure of the same name
// in `truths`, when there is one (the last, if several). `except` holds figures that are
// properties of the record rather than of the instrument (a fit's χ², the largest input).
void CopyTruthsByName(Figures& figures, const Figures& truths,
                      std::initializer_list<std::string_view> except = {});
// As CopyTruthsByName, for the figures named in `only` and no others.
void CopyTruthsOfNames(Figures& figures, const Figures& truths,
                       std::initializer_list<std::string_view> only);

}  // namespace gyrolab::jobs
