#pragma once
// Fusion adaptation of the AST structs the grammar fills by automatic
// attribute propagation. Structs with one member are filled by semantic
// actions instead (X3 handles single-element sequences poorly).

#include <boost/fusion/include/adapt_struct.hpp>

#include "frontend/ast.hpp"

BOOST_FUSION_ADAPT_STRUCT(tino::ast::Fills, role, individual)
BOOST_FUSION_ADAPT_STRUCT(tino::ast::All, role, filler)
BOOST_FUSION_ADAPT_STRUCT(tino::ast::Specialization, name, parent)
BOOST_FUSION_ADAPT_STRUCT(tino::ast::Definition, name, definition)
BOOST_FUSION_ADAPT_STRUCT(tino::ast::IndividualDecl, name, description)
BOOST_FUSION_ADAPT_STRUCT(tino::ast::BindingTimeout, amount, unit)
BOOST_FUSION_ADAPT_STRUCT(tino::ast::Binding, behavior, arguments, timeout)
BOOST_FUSION_ADAPT_STRUCT(tino::ast::MovingAction, name, binding, cost)
BOOST_FUSION_ADAPT_STRUCT(tino::ast::SensingAction, name, proposition, negation, binding, cost, prior)
BOOST_FUSION_ADAPT_STRUCT(tino::ast::Rule, lhs, rhs)
BOOST_FUSION_ADAPT_STRUCT(tino::ast::SenseRule, action, condition)
BOOST_FUSION_ADAPT_STRUCT(tino::ast::Disjunction, condition, alternatives)
BOOST_FUSION_ADAPT_STRUCT(tino::ast::Goal, name, alternatives, from)
BOOST_FUSION_ADAPT_STRUCT(tino::ast::Family, variables, rows, body)
