#pragma once
// Visits every node of a statement, for passes that touch all of them
// (family expansion sets locations and substitutes `$X` in names).
//
// The visitor provides:
//   void node(ast::Node&);          every node, identifiers included
//   void name(ast::Identifier&);    every identifier that names something
//   void value(ast::Identifier&);   a behavior binding's argument (may be a number)
// Family statements are visited with their variables, rows and body.

#include "frontend/ast.hpp"

namespace tino::ast {

template <typename Visitor>
class Walker {
 public:
  using result_type = void;
  explicit Walker(Visitor& visitor) : v_(visitor) {}

  void operator()(Identifier& i) { v_.node(i), v_.name(i); }
  void operator()(RoleRef& r) { v_.node(r), (*this)(r.name); }
  void operator()(Top& t) { v_.node(t); }
  void operator()(ConceptName& c) { v_.node(c), (*this)(c.name); }
  void operator()(Fills& f) { v_.node(f), (*this)(f.role), (*this)(f.individual); }
  void operator()(NotKnown& n) { v_.node(n), (*this)(n.proposition); }
  void operator()(Kappa& k) { v_.node(k), (*this)(k.action); }
  void operator()(All& a) { v_.node(a), (*this)(a.role), (*this)(a.filler); }
  void operator()(x3::forward_ast<All>& a) { (*this)(a.get()); }
  void operator()(x3::forward_ast<Conjunction>& c) { (*this)(c.get()); }
  void operator()(Term& t) { t.apply_visitor(*this); }
  void operator()(Conjunction& c) {
    v_.node(c);
    for (Term& t : c.terms) (*this)(t);
  }
  void operator()(std::optional<Conjunction>& c) {
    if (c) (*this)(*c);
  }

  void operator()(ConceptDecl& s) { v_.node(s), names(s.names); }
  void operator()(Specialization& s) { v_.node(s), (*this)(s.name), (*this)(s.parent); }
  void operator()(Definition& s) { v_.node(s), (*this)(s.name), (*this)(s.definition); }
  void operator()(Disjoint& s) { v_.node(s), names(s.names); }
  void operator()(RoleDecl& s) { v_.node(s), names(s.names); }
  void operator()(IndividualDecl& s) { v_.node(s), (*this)(s.name), (*this)(s.description); }
  void operator()(Binding& b) {
    v_.node(b), (*this)(b.behavior);
    for (Identifier& a : b.arguments) v_.node(a), v_.value(a);
    if (b.timeout) v_.node(*b.timeout), v_.node(b.timeout->unit);  // a unit, not a name
  }
  void operator()(std::optional<Binding>& b) {
    if (b) (*this)(*b);
  }
  void operator()(MovingAction& s) { v_.node(s), (*this)(s.name), (*this)(s.binding); }
  void operator()(SensingAction& s) {
    v_.node(s), (*this)(s.name), (*this)(s.proposition), (*this)(s.negation), (*this)(s.binding);
  }
  void operator()(Rule& s) { v_.node(s), (*this)(s.lhs), (*this)(s.rhs); }
  void operator()(SenseRule& s) { v_.node(s), (*this)(s.action), (*this)(s.condition); }
  void operator()(Persist& s) {
    v_.node(s), names(s.concepts);
    for (RoleRef& r : s.actions) (*this)(r);
  }
  void operator()(Disjunction& s) {
    v_.node(s), (*this)(s.condition);
    for (ConceptName& c : s.alternatives) (*this)(c);
  }
  void operator()(Init& s) { v_.node(s), (*this)(s.description); }
  void operator()(Goal& s) {
    v_.node(s);
    if (s.name) (*this)(*s.name);
    for (Conjunction& alternative : s.alternatives) (*this)(alternative);
    (*this)(s.from);
  }
  void operator()(Include& s) { v_.node(s); }
  void operator()(Family& s) {
    v_.node(s), names(s.variables);
    for (auto& row : s.rows) {
      for (Identifier& value : row) v_.node(value), v_.value(value);
    }
    for (Statement& body : s.body) (*this)(body);
  }
  void operator()(x3::forward_ast<Family>& f) { (*this)(f.get()); }
  void operator()(Statement& s) { s.apply_visitor(*this); }

 private:
  void names(std::vector<Identifier>& list) {
    for (Identifier& i : list) (*this)(i);
  }
  Visitor& v_;
};

template <typename Visitor>
void walk(Statement& statement, Visitor& visitor) {
  Walker<Visitor> walker(visitor);
  walker(statement);
}

}  // namespace tino::ast
