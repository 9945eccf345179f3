#include "frontend/diagnostics.hpp"

#include <algorithm>
#include <fmt/format.h>
#include <numeric>

namespace tino {

Diagnostic& DiagnosticEngine::report(Severity severity, std::string message, std::optional<SourceLoc> loc) {
  if (severity == Severity::error) ++error_count_;
  diagnostics_.push_back(Diagnostic{severity, std::move(message), loc, {}});
  return diagnostics_.back();
}

std::string DiagnosticEngine::position(const SourceLoc& loc) const {
  const SourceFile& file = sources_->file(loc.file);
  LineColumn lc = file.line_column(loc.begin);
  return fmt::format("{}:{}:{}", file.path(), lc.line, lc.column);
}

namespace {

std::string_view severity_name(Severity severity) {
  switch (severity) {
    case Severity::note: return "note";
    case Severity::warning: return "warning";
    case Severity::error: return "error";
  }
  return "error";
}

// The source line with a caret run under [begin, end), clipped to the line.
std::string snippet(const SourceFile& file, const SourceLoc& loc) {
  LineColumn start = file.line_column(loc.begin);
  std::string_view line = file.line_text(start.line);
  LineColumn stop = file.line_column(std::max(loc.end, loc.begin + 1));
  std::uint32_t line_length = count_code_points(line);
  std::uint32_t width = stop.line == start.line && stop.column > start.column ? stop.column - start.column
                                                                             : std::max<std::uint32_t>(1, line_length + 1 - start.column);
  std::string gutter(fmt::formatted_size("{}", start.line), ' ');
  std::string caret_prefix;
  // Keep tabs as tabs so that the caret lines up in a terminal.
  std::uint32_t column = 1;
  for (std::size_t i = 0; i < line.size() && column < start.column; ++i) {
    if ((static_cast<unsigned char>(line[i]) & 0xC0U) == 0x80U) continue;
    caret_prefix += line[i] == '\t' ? '\t' : ' ';
    ++column;
  }
  return fmt::format("{0} |\n{1} | {2}\n{0} | {3}{4}\n", gutter, start.line, line, caret_prefix,
                     std::string(std::max<std::uint32_t>(width, 1), '^'));
}

}  // namespace

std::string DiagnosticEngine::render(const Diagnostic& d) const {
  std::string out = fmt::format("{}: {}\n", severity_name(d.severity), d.message);
  if (d.loc) {
    const SourceFile& file = sources_->file(d.loc->file);
    LineColumn lc = file.line_column(d.loc->begin);
    out += fmt::format("  --> {}:{}:{}\n", file.path(), lc.line, lc.column);
    out += snippet(file, *d.loc);
  }
  if (d.loc && d.loc->expansion != 0) {
    const Expansion& e = sources_->expansion(d.loc->expansion);
    out += fmt::format("  = note: in the family expanded at {} with {}\n", position(e.family), e.bindings);
  }
  for (const DiagnosticNote& note : d.notes) {
    if (note.loc) {
      out += fmt::format("  = {} (at {})\n", note.message, position(*note.loc));
    } else {
      out += fmt::format("  = {}\n", note.message);
    }
  }
  return out;
}

std::string DiagnosticEngine::render() const {
  std::vector<std::size_t> order(diagnostics_.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    const auto& la = diagnostics_[a].loc;
    const auto& lb = diagnostics_[b].loc;
    if (!la || !lb) return la.has_value() && !lb.has_value();
    return std::pair(la->file, la->begin) < std::pair(lb->file, lb->begin);
  });
  std::string out;
  for (std::size_t i : order) out += render(diagnostics_[i]);
  return out;
}

namespace {
std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  std::iota(row.begin(), row.end(), 0);
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}
}  // namespace

std::optional<std::string> closest_name(const std::string& name, const std::vector<std::string>& candidates) {
  std::size_t limit = std::clamp<std::size_t>(name.size() / 3, 1, 3);
  std::optional<std::string> best;
  std::size_t best_distance = limit + 1;
  for (const std::string& candidate : candidates) {
    std::size_t d = edit_distance(name, candidate);
    if (d < best_distance && d > 0) {
      best_distance = d;
      best = candidate;
    }
  }
  return best;
}

}  // namespace tino
