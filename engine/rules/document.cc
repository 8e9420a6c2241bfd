// Document construction and edit application with provenance composition.
#include "rules/document.h"

#include <algorithm>

namespace gc2cl {
namespace {

// Appends `seg` to `out`, merging it into the previous segment when both are contiguous copies.
void push_segment(std::vector<Segment>* out, Segment seg) {
  if (seg.out_begin == seg.out_end) return;
  if (!out->empty()) {
    Segment& prev = out->back();
    if (!prev.generated && !seg.generated && prev.out_end == seg.out_begin &&
        prev.source.end == seg.source.begin) {
      prev.out_end = seg.out_end;
      prev.source.end = seg.source.end;
      return;
    }
  }
  out->push_back(std::move(seg));
}

}  // namespace

const std::string& Document::text() const {
  static const std::string k_empty;
  return m_current ? m_current->bytes() : k_empty;
}

Document Document::from_source(std::string name, std::shared_ptr<const SourceText> original) {
  Document doc;
  doc.m_name = std::move(name);
  const std::size_t n = original->size();
  if (n > 0) doc.m_segments.push_back(Segment{0, n, false, true, Span{0, n}, {}});
  doc.m_current = original;
  doc.m_original = std::move(original);
  return doc;
}

Document Document::from_pieces(std::string name, std::shared_ptr<const SourceText> original,
                               const std::vector<Piece>& pieces) {
  Document doc;
  doc.m_name = std::move(name);
  std::string text;
  const std::string& bytes = original->bytes();
  for (const Piece& piece : pieces) {
    Segment seg;
    seg.out_begin = text.size();
    if (piece.kind == Piece::Kind::Copy) {
      const std::size_t b = std::min(piece.source.begin, bytes.size());
      const std::size_t e = std::min(std::max(piece.source.end, b), bytes.size());
      text.append(bytes, b, e - b);
      seg.source = Span{b, e};
    } else {
      text += piece.text;
      seg.generated = true;
      seg.source = piece.source;
      seg.has_source = !(piece.source.empty() && piece.source.begin == 0);
      seg.rule = piece.rule;
    }
    seg.out_end = text.size();
    push_segment(&doc.m_segments, std::move(seg));
  }
  doc.m_current = std::make_shared<const SourceText>(doc.m_name, std::move(text));
  doc.m_original = std::move(original);
  return doc;
}

bool Document::source_offset(std::size_t out, std::size_t* source) const {
  if (m_segments.empty()) return false;
  auto it = std::upper_bound(m_segments.begin(), m_segments.end(), out,
                             [](std::size_t o, const Segment& s) { return o < s.out_begin; });
  if (it != m_segments.begin()) --it;
  const Segment& seg = *it;
  if (seg.generated) {
    if (!seg.has_source) return false;
    *source = seg.source.begin;
    return true;
  }
  *source = seg.source.begin + std::min(out, seg.out_end) - seg.out_begin;
  return true;
}

Document Document::with_edits(const std::vector<Edit>& edits) const {
  Document doc;
  doc.m_name = m_name;
  doc.m_original = m_original;
  const std::string& m_text = text();
  std::string out_text;
  out_text.reserve(m_text.size() + m_text.size() / 8);
  doc.m_segments.reserve(m_segments.size() + 2 * edits.size() + 1);
  std::size_t seg_index = 0;  // first segment that may overlap the current position
  // Copies old text [b, e) with its provenance.
  auto copy_range = [&](std::size_t b, std::size_t e) {
    if (b >= e) return;
    while (seg_index < m_segments.size() && m_segments[seg_index].out_end <= b) ++seg_index;
    for (std::size_t i = seg_index; i < m_segments.size() && m_segments[i].out_begin < e; ++i) {
      const Segment& s = m_segments[i];
      const std::size_t ob = std::max(b, s.out_begin);
      const std::size_t oe = std::min(e, s.out_end);
      Segment n = s;
      n.out_begin = out_text.size() + (ob - b);
      n.out_end = n.out_begin + (oe - ob);
      if (!s.generated) n.source = Span{s.source.begin + (ob - s.out_begin), s.source.begin + (oe - s.out_begin)};
      push_segment(&doc.m_segments, std::move(n));
    }
    out_text.append(m_text, b, e - b);
  };
  // The original span that old text [b, e) stands for (hull of its segments' sources).
  auto source_hull = [&](std::size_t b, std::size_t e, bool* has) -> Span {
    *has = false;
    Span hull;
    while (seg_index < m_segments.size() && m_segments[seg_index].out_end <= b &&
           m_segments[seg_index].out_end < e) {
      ++seg_index;
    }
    for (std::size_t i = seg_index; i < m_segments.size(); ++i) {
      const Segment& s = m_segments[i];
      if (s.out_begin > e || (s.out_begin == e && b != e)) break;
      if (s.out_end < b) continue;
      if (s.generated && !s.has_source) continue;
      Span part = s.source;
      if (!s.generated) {
        const std::size_t ob = std::max(b, s.out_begin);
        const std::size_t oe = std::min(e, s.out_end);
        part = Span{s.source.begin + (ob - s.out_begin), s.source.begin + (oe - s.out_begin)};
      }
      if (!*has) {
        hull = part;
        *has = true;
      } else {
        hull.begin = std::min(hull.begin, part.begin);
        hull.end = std::max(hull.end, part.end);
      }
      if (b == e) break;
    }
    return hull;
  };
  std::size_t pos = 0;
  for (const Edit& edit : edits) {
    copy_range(pos, edit.span.begin);
    bool has = false;
    Span src = source_hull(edit.span.begin, edit.span.end, &has);
    Segment seg;
    seg.out_begin = out_text.size();
    out_text += edit.text;
    seg.out_end = out_text.size();
    seg.generated = true;
    seg.has_source = has;
    seg.source = src;
    seg.rule = edit.rule;
    push_segment(&doc.m_segments, std::move(seg));
    pos = edit.span.end;
  }
  copy_range(pos, m_text.size());
  doc.m_current = std::make_shared<const SourceText>(doc.m_name, std::move(out_text));
  return doc;
}

}  // namespace gc2cl
