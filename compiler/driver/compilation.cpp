#include "driver/compilation.hpp"

namespace tino::driver {

bool Compilation::parse(const std::vector<std::string>& paths) {
  parsed_ = pipeline::parse(session_, paths);
  return parsed_.has_value();
}

bool Compilation::parse_text(std::string display_path, std::string text) {
  parsed_ = pipeline::parse_text(session_, std::move(display_path), std::move(text));
  return parsed_.has_value();
}

bool Compilation::elaborate() {
  if (parsed_) elaborated_ = pipeline::elaborate(session_, *parsed_);
  return elaborated_.has_value();
}

bool Compilation::reason() {
  if (elaborated_) reasoned_ = pipeline::reason(session_, *elaborated_);
  return reasoned_.has_value();
}

std::optional<kb::Expr> Compilation::resolve_expression(const std::string& origin, const std::string& text) {
  return elaborated_->resolve_expression(session_, origin, text);
}

std::optional<std::vector<kb::Expr>> Compilation::resolve_goal(const std::string& origin, const std::string& text) {
  return elaborated_->resolve_goal(session_, origin, text);
}

bool Compilation::check_initial_state(const kb::Expr& init) { return reasoned_->check_initial_state(session_, init); }

pipeline::Extension& Compilation::extension(std::size_t max_states) {
  if (!extension_) extension_.emplace(*reasoned_, max_states);
  return *extension_;
}

foe::Foe& Compilation::foe_from(const kb::Expr& init, std::size_t max_states) {
  return extension(max_states).from(session_, init);
}

bool Compilation::make_foe(const std::optional<kb::Expr>& init_override, bool build_whole, std::size_t max_states) {
  const std::optional<kb::Expr>& init = init_override ? init_override : model().init;
  if (!init) {
    diagnostics().error("the KB has no initial state: write `init C;` or pass --init");
    return false;
  }
  pipeline::Extension& foes = extension(max_states);
  foe_ = &foes.from(session_, *init);
  if (build_whole) return foes.complete(session_, *init);
  if (foe_->problem()) {
    report_foe_problem(*foe_, *init, sources(), diagnostics());
    return false;
  }
  return true;
}

}  // namespace tino::driver
