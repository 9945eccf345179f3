#include "frontend/expand_families.hpp"

#include <algorithm>

#include <fmt/format.h>
#include <map>
#include <set>
#include <string>

#include "frontend/ast_walk.hpp"

namespace tino {
namespace {

bool is_name_start(char c) { return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || c == '_'; }
bool is_name_char(char c) { return is_name_start(c) || (c >= '0' && c <= '9'); }

bool is_reserved(std::string_view word) {
  static const std::set<std::string_view> reserved = {
      "concept", "disjoint", "role", "individual", "moving", "sensing", "sense", "persist",
      "init", "goal", "include", "for", "and", "or", "all", "forall",
      "exists", "top", "THING", "kappa", "notknown", "not_K", "exists_K", "E_K"};
  return reserved.contains(word);
}

bool is_valid_name(std::string_view text) {
  if (text.empty() || !is_name_start(text.front())) return false;
  for (char c : text) {
    if (!is_name_char(c)) return false;
  }
  return !is_reserved(text);
}

std::string join_names(const std::vector<ast::Identifier>& names) {
  std::string out;
  for (const ast::Identifier& n : names) {
    if (!out.empty()) out += ", ";
    out += n.text;
  }
  return out;
}

// The variables in scope, innermost last (an inner family shadows).
using Bindings = std::vector<std::pair<std::string, std::string>>;

std::string describe(const Bindings& bindings) {
  std::string out;
  for (const auto& [name, value] : bindings) out += fmt::format("{}{} = {}", out.empty() ? "" : ", ", name, value);
  return out;
}

// A name declared by a statement (what "name clash" is about).
struct Declared {
  std::string name;
  SourceLoc loc;
};

void declared_names(const ast::Statement& statement, std::vector<Declared>& out) {
  auto add = [&](const ast::Identifier& i) { out.push_back({std::string(i.text), i.loc}); };
  if (auto* s = boost::get<ast::ConceptDecl>(&statement.get())) {
    for (const auto& i : s->names) add(i);
  } else if (auto* r = boost::get<ast::RoleDecl>(&statement.get())) {
    for (const auto& i : r->names) add(i);
  } else if (auto* d = boost::get<ast::IndividualDecl>(&statement.get())) {
    add(d->name);
  } else if (auto* m = boost::get<ast::MovingAction>(&statement.get())) {
    add(m->name);
  } else if (auto* a = boost::get<ast::SensingAction>(&statement.get())) {
    add(a->name), add(a->proposition), add(a->negation);
  } else if (auto* p = boost::get<ast::Specialization>(&statement.get())) {
    add(p->name);
  } else if (auto* f = boost::get<ast::Definition>(&statement.get())) {
    add(f->name);
  }
}

class Expander {
 public:
  Expander(SourceManager& sources, DiagnosticEngine& diagnostics) : sources_(sources), diagnostics_(diagnostics) {}

  void expand_list(std::vector<ast::Statement>& in, const Bindings& bindings, std::uint32_t expansion,
                   std::vector<ast::Statement>& out) {
    for (ast::Statement& statement : in) {
      if (auto* family = boost::get<ast::x3::forward_ast<ast::Family>>(&statement.get())) {
        expand_family(family->get(), bindings, out);
      } else if (auto* include = boost::get<ast::Include>(&statement.get()); include && !bindings.empty()) {
        report_once(include->loc, "`include` is not allowed inside a family", expansion);
      } else if (bindings.empty()) {
        // Outside any family each statement is used once: moved, not copied.
        if (substitute(statement, bindings, expansion)) out.push_back(std::move(statement));
      } else {
        ast::Statement copy = statement;
        if (substitute(copy, bindings, expansion)) out.push_back(std::move(copy));
      }
    }
  }

  // A list without families (large generated KBs usually are): only `$X`
  // outside a family to report, done in place instead of into a second list
  // of statements the size of the first.
  std::vector<ast::Statement> check_in_place(std::vector<ast::Statement> statements) {
    auto kept = statements.begin();
    for (auto it = statements.begin(); it != statements.end(); ++it) {
      if (!substitute(*it, {}, 0)) continue;
      if (kept != it) *kept = std::move(*it);
      ++kept;
    }
    statements.erase(kept, statements.end());
    return statements;
  }

 private:
  void expand_family(ast::Family& family, const Bindings& outer, std::vector<ast::Statement>& out) {
    std::set<std::string> variables;
    bool ok = true;
    for (const ast::Identifier& v : family.variables) {
      if (v.text.find('$') != std::string_view::npos) {
        report_once(v.loc, fmt::format("a family variable is a plain name, not `{}`", v.text), 0);
        ok = false;
      } else if (!variables.emplace(v.text).second) {
        report_once(v.loc, fmt::format("the family variable `{}` is listed twice", v.text), 0);
        ok = false;
      }
    }
    if (!ok) return;

    std::map<std::string, std::string> first_declared_by;  // name -> bindings of the expansion
    for (auto& row : family.rows) {
      if (row.size() != family.variables.size()) {
        SourceLoc loc = row.front().loc;
        loc.end = row.back().loc.end;
        report_once(loc,
                    fmt::format("this row has {} value{} but the family has {} variable{} ({})", row.size(),
                                row.size() == 1 ? "" : "s", family.variables.size(),
                                family.variables.size() == 1 ? "" : "s", join_names(family.variables)),
                    0);
        continue;
      }
      Bindings bindings = outer;
      bool row_ok = true;
      for (std::size_t i = 0; i < row.size(); ++i) {
        std::optional<std::string> value = substitute_text(row[i], outer, 0, false);
        if (!value) {
          row_ok = false;
          break;
        }
        bindings.emplace_back(std::string(family.variables[i].text), *value);
      }
      if (!row_ok) continue;

      std::string description = describe(bindings);
      std::uint32_t expansion = sources_.add_expansion({family.loc, description});
      std::vector<ast::Statement> expanded;
      expand_list(family.body, bindings, expansion, expanded);

      std::vector<Declared> declared;
      for (const ast::Statement& s : expanded) declared_names(s, declared);
      std::set<std::string> in_this_row;
      for (const Declared& d : declared) {
        if (!in_this_row.insert(d.name).second) continue;  // a duplicate within one expansion is not a family clash
        auto [it, inserted] = first_declared_by.emplace(d.name, description);
        if (inserted) continue;
        if (!clashes_reported_.insert({d.name, d.loc.file, d.loc.begin}).second) continue;
        diagnostics_.error(fmt::format("family expands to a name clash: `{}` is declared by the expansions {} and {}",
                                       d.name, it->second, description),
                           d.loc);
      }
      for (ast::Statement& s : expanded) out.push_back(std::move(s));
    }
  }

  // Replaces `$X` / `${X}` in `id.text`; nullopt after reporting an error.
  std::optional<std::string> substitute_text(const ast::Identifier& id, const Bindings& bindings,
                                             std::uint32_t expansion, bool must_be_name) {
    std::string_view text = id.text;
    if (text.find('$') == std::string_view::npos) return std::string(text);
    SourceLoc loc = id.loc;
    loc.expansion = expansion;
    if (bindings.empty()) {
      report_once(loc, fmt::format("`{}` refers to a family variable outside any family", text), expansion);
      return std::nullopt;
    }
    std::string out;
    for (std::size_t i = 0; i < text.size();) {
      if (text[i] != '$') {
        out += text[i++];
        continue;
      }
      std::size_t start = i + 1;
      bool braced = start < text.size() && text[start] == '{';
      if (braced) ++start;
      std::size_t stop = start;
      while (stop < text.size() && is_name_char(text[stop])) ++stop;
      std::string_view variable = text.substr(start, stop - start);
      i = braced ? stop + 1 : stop;
      auto found = std::find_if(bindings.rbegin(), bindings.rend(), [&](const auto& b) { return b.first == variable; });
      if (found == bindings.rend()) {
        std::vector<std::string> names;
        for (const auto& b : bindings) names.push_back(b.first);
        if (Diagnostic* d = report_once(loc, fmt::format("unknown family variable `${}`", variable), expansion)) {
          if (auto close = closest_name(variable, names)) {
            d->help(fmt::format("did you mean `${}`?", *close));
          }
        }
        return std::nullopt;
      }
      out += found->second;
    }
    if (must_be_name && !is_valid_name(out)) {
      report_once(loc, fmt::format("`{}` expands to `{}`, which is not a valid name", text, out), expansion);
      return std::nullopt;
    }
    return out;
  }

  // Substitutes in every name of `statement` and tags every node with the
  // expansion; false if a name could not be substituted.
  bool substitute(ast::Statement& statement, const Bindings& bindings, std::uint32_t expansion) {
    struct Visitor {
      Expander& self;
      const Bindings& bindings;
      std::uint32_t expansion;
      bool ok = true;
      void node(ast::Node& n) {
        if (expansion != 0) n.loc.expansion = expansion;
      }
      void name(ast::Identifier& i) { replace(i, true); }
      void value(ast::Identifier& i) { replace(i, false); }
      void replace(ast::Identifier& i, bool must_be_name) {
        if (i.text.find('$') == std::string_view::npos) return;  // nothing to substitute, the usual case
        std::optional<std::string> text = self.substitute_text(i, bindings, expansion, must_be_name);
        if (text) {
          i.text = self.sources_.keep_name(std::move(*text));
        } else {
          ok = false;
        }
      }
    } visitor{*this, bindings, expansion};
    ast::walk(statement, visitor);
    return visitor.ok;
  }

  // Reports an error once per template position (every expansion of a
  // family would otherwise repeat it). Returns the new diagnostic (valid
  // until the next report) or nullptr if it had been reported already.
  Diagnostic* report_once(SourceLoc loc, std::string message, std::uint32_t expansion) {
    loc.expansion = expansion;
    if (!reported_.insert({loc.file, loc.begin, message}).second) return nullptr;
    return &diagnostics_.error(std::move(message), loc);
  }

  SourceManager& sources_;
  DiagnosticEngine& diagnostics_;
  std::set<std::tuple<FileId, std::uint32_t, std::string>> reported_;
  std::set<std::tuple<std::string, FileId, std::uint32_t>> clashes_reported_;
};

}  // namespace

std::vector<ast::Statement> expand_families(std::vector<ast::Statement> statements, SourceManager& sources,
                                            DiagnosticEngine& diagnostics) {
  Expander expander(sources, diagnostics);
  const bool has_family = std::any_of(statements.begin(), statements.end(), [](const ast::Statement& s) {
    return boost::get<ast::x3::forward_ast<ast::Family>>(&s.get()) != nullptr;
  });
  if (!has_family) return expander.check_in_place(std::move(statements));
  std::vector<ast::Statement> out;
  out.reserve(statements.size());
  expander.expand_list(statements, {}, 0, out);
  return out;
}

}  // namespace tino
