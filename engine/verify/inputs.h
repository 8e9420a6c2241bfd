// Seeded inputs for one verify run: the bytes the harness reads, in parameter order (every input
// and in/out parameter; *_data/*_size outputs start zeroed and take none). Run kinds cycle:
// "uniform" draws from [0, 10) (counts, sizes and lengths are non-negative in most entry points,
// so the kernels have work), "zeros", "edge" (signed zeros, +-1, tiny and huge magnitudes, NaN and
// +-Inf for floating point; 0, +-1, +-2 and small counts for integers) and "signed" from
// [-10, 10). Variable-size inputs (*_data + *_size, emxArrays) take one length per run for the
// dimensions their code reads: 0 (zeros), 1 (edge), odd (signed), 2..40 (uniform). The same seed
// and run give the same bytes everywhere.
#pragma once
#include <cstdint>
#include <string>

#include "verify/entry_point.h"

namespace gc2cl {

const char* run_kind(int run);  // "uniform", "zeros", "edge", "signed"
// Inputs for attempt N of the coverage search (verify --budget), after the fixed runs left
// kernels unlaunched: structured families in turn (the MATLAB `arguments` defaults where the
// source has them, scaled uniform, ramp, reversed ramp, checkerboard, diagonally dominant square
// matrices), each at a drawn magnitude (10^-2..10^5) and length (1..256). *kind names the family,
// scale and length.
std::string make_search_inputs(const EntryPoint& entry, std::uint64_t seed, int attempt, std::string* kind);
std::string make_inputs(const EntryPoint& entry, std::uint64_t seed, int run);
// The size an input file for `entry` must have (what make_inputs writes and `--inputs FILE` must
// hold): every input and in/out parameter's elements in prototype order, little-endian, structs
// field by field; a *_data or emxArray input as its int32 sizes, then prod(sizes) elements. The
// sizes are read from `file`, so a file too short to hold them gives a size it does not have.
std::uint64_t input_bytes(const EntryPoint& entry, const std::string& file);

}  // namespace gc2cl
