#include "frontend/diagnostics.hpp"

#include <algorithm>
#include <fmt/format.h>
#include <numeric>

#include "frontend/snippet.hpp"

namespace tino {

Diagnostic& DiagnosticEngine::report(Severity severity, std::string message, std::optional<SourceLoc> loc) {
  if (severity == Severity::error) ++error_count_;
  Diagnostic diagnostic;
  diagnostic.severity = severity;
  diagnostic.message = std::move(message);
  diagnostic.loc = loc;
  diagnostics_.push_back(std::move(diagnostic));
  return diagnostics_.back();
}

bool DiagnosticEngine::has_error_of(ErrorCategory category) const {
  return std::any_of(diagnostics_.begin(), diagnostics_.end(), [&](const Diagnostic& d) {
    return d.severity == Severity::error && d.category == category;
  });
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
    case Severity::help: return "help";
    case Severity::warning: return "warning";
    case Severity::error: return "error";
  }
  return "error";
}

}  // namespace

// "header\n  --> file:line:col\n" and the snippet; the arrow is indented by
// the gutter's width, as rustc does.
std::string DiagnosticEngine::render_located(std::string_view header, const SourceLoc& loc, std::string_view label) const {
  const SourceFile& file = sources_->file(loc.file);
  std::size_t gutter = snippet_gutter(file, loc);
  std::string out = fmt::format("{}\n{}--> {}\n", header, std::string(gutter + 1, ' '), position(loc));
  out += render_snippet(file, loc, label, gutter);
  return out;
}

std::string DiagnosticEngine::render(const Diagnostic& d) const {
  std::string header = fmt::format("{}: {}", severity_name(d.severity), d.message);
  if (!d.loc) header += '\n';
  std::string out = d.loc ? render_located(header, *d.loc, d.label) : header;
  std::size_t gutter = d.loc ? snippet_gutter(sources_->file(d.loc->file), *d.loc) : 1;
  std::string indent(gutter + 1, ' ');
  if (d.loc) {
    // An included file's error says how the file came in, innermost first.
    for (auto site = sources_->file(d.loc->file).included_from(); site;
         site = sources_->file(site->file).included_from()) {
      const SourceFile& including = sources_->file(site->file);
      out += fmt::format("{}= note: included from {}:{}\n", indent, including.path(), including.line_column(site->begin).line);
    }
  }
  std::vector<const DiagnosticNote*> located;
  for (const DiagnosticNote& note : d.notes) {
    if (note.loc) {
      located.push_back(&note);
    } else {
      out += fmt::format("{}= {}: {}\n", indent, severity_name(note.kind), note.message);
    }
  }
  if (d.loc && d.loc->expansion != 0) {
    const Expansion& e = sources_->expansion(d.loc->expansion);
    out += render_located("note: in this expansion of the family", e.family, fmt::format("with {}", e.bindings));
  }
  for (const DiagnosticNote* note : located) {
    out += render_located(fmt::format("{}: {}", severity_name(note->kind), note->message), *note->loc, note->label);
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
  // The same message at the same place is shown once (a goal's `A ⊓ (B ⊔ C)`
  // resolves `A` once per alternative).
  std::string out;
  const Diagnostic* previous = nullptr;
  for (std::size_t i : order) {
    const Diagnostic& d = diagnostics_[i];
    if (previous != nullptr && previous->severity == d.severity && previous->message == d.message && previous->loc == d.loc) {
      continue;
    }
    out += render(d);
    previous = &d;
  }
  return out;
}

namespace {
std::size_t edit_distance(std::string_view a, std::string_view b) {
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

std::optional<std::string> closest_name(std::string_view name, const std::vector<std::string>& candidates) {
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
