// Document: the current text of one output file (host .cpp, device .cl, header) plus where every
// byte came from. Segments cover the text in order; a copy segment maps to bytes of the ORIGINAL
// source file, a generated one names the rule/generator that wrote it and the original span it
// replaces. Applying edits composes provenance, so it survives any number of phases.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "piece.h"
#include "source_text.h"
#include "span.h"

namespace gc2cl {

struct Segment {
  std::size_t out_begin = 0;
  std::size_t out_end = 0;
  bool generated = false;
  bool has_source = true;  // false: generated text standing for no source bytes
  Span source;             // copy: the bytes copied; generated: the original span it replaces
  std::string rule;        // generated: rule or generator id
};

struct Edit {
  Span span;         // in the document's current text
  std::string text;  // replacement
  std::string rule;
};

class Document {
 public:
  Document() = default;
  // The whole original file, unchanged (headers, rule examples).
  static Document from_source(std::string name, std::shared_ptr<const SourceText> original);
  // A translator-built document (split_cuda_tu's pieces).
  static Document from_pieces(std::string name, std::shared_ptr<const SourceText> original,
                              const std::vector<Piece>& pieces);

  const std::string& name() const { return m_name; }   // output path, e.g. "a.cl"
  const std::string& text() const;
  // The current text masked (comments, strings, preprocessor lines): made once per text version,
  // shared by the rule phases and the leftover scan. For an unchanged file it is the original.
  const SourceText& current() const { return *m_current; }
  std::string take_text() && { return text(); }
  const SourceText& original() const { return *m_original; }
  const std::shared_ptr<const SourceText>& original_ptr() const { return m_original; }
  const std::vector<Segment>& segments() const { return m_segments; }

  // The original-file offset an output offset stands for; false for generated text without one.
  bool source_offset(std::size_t out, std::size_t* source) const;

  // A new document with `edits` (sorted by span, non-overlapping) applied to this one's text.
  Document with_edits(const std::vector<Edit>& edits) const;

 private:
  std::string m_name;
  std::shared_ptr<const SourceText> m_original;
  std::shared_ptr<const SourceText> m_current;  // the text lives here
  std::vector<Segment> m_segments;
};

}  // namespace gc2cl
