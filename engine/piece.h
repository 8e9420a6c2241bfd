// Piece: one run of an output document, either copied from the source or generated text. A list of
// pieces is how generators describe a new document (host .cpp, device .cl) so that every output
// byte keeps its provenance: the source span it came from, or the rule/generator that wrote it.
#pragma once
#include <string>
#include <vector>

#include "span.h"

namespace gc2cl {

struct Piece {
  enum class Kind { Copy, Text };
  Kind kind = Kind::Copy;
  Span source;        // Copy: the bytes copied. Text: the source span this text replaces or stands
                      // for (may be empty), used for provenance and diff annotation.
  std::string text;   // Text only
  std::string rule;   // Text only: rule or generator id, e.g. "generator/launch"

  static Piece copy(Span source) { return Piece{Kind::Copy, source, {}, {}}; }
  static Piece generated(Span replaces, std::string text, std::string rule) {
    return Piece{Kind::Text, replaces, std::move(text), std::move(rule)};
  }
};

}  // namespace gc2cl
