/// \file
/// \brief Natural ordering of file names ("frame2" before "frame10").
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace deck {

/// True when `a` sorts before `b`, comparing runs of digits by value (then by length, so that
/// "01" and "1" have a stable order) and everything else byte-wise.
bool NaturalLess(std::string_view a, std::string_view b);
/// Sorts in place with NaturalLess.
void NaturalSort(std::vector<std::string>* names);

}  // namespace deck
