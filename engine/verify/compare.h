// Comparing the outputs of the reference and the translation: integers and logicals exactly;
// floating point within `ulp` units in the last place (ordered bit patterns, so +0 and -0 are
// equal) or, with rtol > 0, |a - b| <= rtol * max(1, |a|, |b|) instead (relative, and absolute
// below magnitude 1, where cancellation leaves few significant bits: the Frenet case's own
// check); NaN equals NaN (any payload). Infinities must match exactly. By default (accuracy mode)
// an element beyond the ulp bound passes within twice the reference's own rounding error.
// A differing element count (a *_data output of another size) is a mismatch too.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "verify/entry_point.h"

namespace gc2cl {

struct Tolerance {
  std::uint64_t ulp = 4;
  double rtol = 0.0;  // > 0: relative tolerance instead of ULPs
  // > 0 (the default mode, 2): an element beyond `ulp` still passes when the translation's error
  // is within accuracy times the reference's own rounding error there, estimated as the largest
  // change of that element when the reference runs again rounding upward and downward. A result
  // that moves when its last bits round otherwise is only that accurate, on CUDA too.
  double accuracy = 2.0;
};

struct OutputComparison {
  std::string name;
  ElemType elem = ElemType::F64;
  bool pass = true;
  std::uint64_t reference_count = 0, translated_count = 0;
  std::uint64_t mismatches = 0;
  std::int64_t first_index = -1;         // first differing element (-1: none)
  std::string reference_value, translated_value;  // at first_index, printed
  double max_abs_error = 0.0;            // over the compared elements (floating point)
  std::uint64_t max_ulp_error = 0;
  std::uint64_t undefined = 0;           // reference elements that depend on unwritten memory
  // Accuracy mode: the reference's own largest rounding error (its directed-rounding spread), and
  // how many elements beyond the ulp bound passed within accuracy times it.
  double max_reference_error = 0.0;
  std::uint64_t within_accuracy = 0;
};

// Splits a harness output file into (count, bytes) per output; false if it is malformed.
bool read_outputs(const std::string& bytes, const std::vector<ElemType>& types,
                  std::vector<std::pair<std::uint64_t, std::string>>* out);

// `ref_alt` (optional, same count) is the reference run again with device memory poisoned with
// another byte: elements where the two differ were never written on the device (the program
// copies back memory no kernel wrote), are undefined on CUDA too, and are not compared.
// `rounded` (accuracy mode) holds the reference's outputs from runs rounding upward and downward;
// one of another size than `ref` is ignored.
OutputComparison compare_output(const std::string& name, ElemType elem, std::uint64_t ref_count,
                                const std::string& ref, std::uint64_t got_count,
                                const std::string& got, const Tolerance& tolerance,
                                const std::string* ref_alt = nullptr,
                                const std::vector<const std::string*>& rounded = {});

// ULP distance between two finite or infinite values of one precision (NaN handled by callers).
std::uint64_t ulp_distance(double a, double b);
std::uint64_t ulp_distance(float a, float b);

}  // namespace gc2cl
